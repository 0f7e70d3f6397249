// libFuzzer harness of the value-iteration checkpoint reader (load_training_run,
// OUT.checkpoint.json of `fingergait train`, read by --resume). A refusal is an AssetError;
// anything else is a finding.

#include "policy/learning/value_iteration.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fg::fuzz::write_file("checkpoint.json", data, size);
  fg::fuzz::expect_asset_error_only([&] { (void)fg::load_training_run(path); });
  return 0;
}
