// libFuzzer harness of the policy file reader (load_policy_file, assets/policies/<task>.json)
// against the shipped knob and ball assets, followed by a k-NN query of a policy that loads. The
// seeds carry the shipped assets' hash, so mutations get past it. A refusal is an AssetError;
// anything else is a finding.

#include "engine/assets.h"
#include "policy/formats/policy_file.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fg::Assets knob = fg::load_assets(fg::fuzz::shipped_assets(), "knob");
  static const fg::Assets ball = fg::load_assets(fg::fuzz::shipped_assets(), "ball");
  const std::string path = fg::fuzz::write_file("policy.json", data, size);
  for (const fg::Assets* assets : {&knob, &ball}) {
    fg::fuzz::expect_asset_error_only([&] {
      const fg::PolicyFile p = fg::load_policy_file(path, *assets);
      fg::PolicyState near = p.policy.state(0);
      near.angle += 0.1;
      (void)p.policy.action(near);
      (void)p.policy.value(near);
    });
  }
  return 0;
}
