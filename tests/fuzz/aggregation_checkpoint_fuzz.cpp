// libFuzzer harness of the dataset-aggregation checkpoint reader (load_aggregation_run,
// OUT.checkpoint.json of `fingergait train --aggregate`, read by --resume). A refusal is an
// AssetError; anything else is a finding.

#include "policy/learning/aggregation.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fg::fuzz::write_file("aggregation.checkpoint.json", data, size);
  fg::fuzz::expect_asset_error_only([&] { (void)fg::load_aggregation_run(path); });
  return 0;
}
