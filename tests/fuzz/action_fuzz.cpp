// libFuzzer harness of the action file reader (load_action_file: `optimize --save`, `run
// --action`) for every registered task with the shipped hand. A refusal is an AssetError;
// anything else is a finding.

#include "engine/assets.h"
#include "engine/hand_model.h"
#include "policy/formats/action_file.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fg::HandModel hand = fg::load_hand_model(fg::fuzz::shipped_assets() + "/hand.json");
  const std::string path = fg::fuzz::write_file("action.json", data, size);
  for (const fg::TaskEntry& task : fg::registered_tasks())
    fg::fuzz::expect_asset_error_only([&] { (void)fg::load_action_file(path, hand, task.name); });
  return 0;
}
