// libFuzzer harness of the hand reader (load_hand_model, assets/hand.json): any input either
// loads or is refused with an AssetError; anything else is a finding.

#include "engine/hand_model.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fg::fuzz::write_file("hand.json", data, size);
  fg::fuzz::expect_asset_error_only([&] { (void)fg::load_hand_model(path); });
  return 0;
}
