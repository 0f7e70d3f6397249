// libFuzzer harness of the pose library reader (load_pose_library, assets/poses.json, checked
// against the shipped hand), followed by what learning builds from a loaded library: the
// natural-pose basis. The reader refuses with an AssetError; the basis with the
// std::invalid_argument it documents (fewer than 2 poses). Anything else is a finding.

#include <stdexcept>

#include "engine/hand_model.h"
#include "engine/pose_library.h"
#include "policy/core/pose_basis.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fg::HandModel hand = fg::load_hand_model(fg::fuzz::shipped_assets() + "/hand.json");
  const std::string path = fg::fuzz::write_file("poses.json", data, size);
  fg::fuzz::expect_asset_error_only([&] {
    const fg::PoseLibrary poses = fg::load_pose_library(path, hand);
    try {
      (void)fg::build_pose_basis(poses);
    } catch (const std::invalid_argument&) {
    }
  });
  return 0;
}
