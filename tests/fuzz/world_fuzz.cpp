// libFuzzer harness of the world reader (load_world_config, assets/world.json): any input
// either loads or is refused with an AssetError; anything else is a finding.

#include "engine/world_config.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fg::fuzz::write_file("world.json", data, size);
  fg::fuzz::expect_asset_error_only([&] { (void)fg::load_world_config(path); });
  return 0;
}
