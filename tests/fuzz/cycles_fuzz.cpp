// libFuzzer harness of the cycles file reader (decode_cycle_records, the binary file beside a
// policy with a cycle library), followed by a choice from the library it decodes. A refusal is
// an AssetError; anything else is a finding.

#include "policy/formats/cycle_codec.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  fg::fuzz::expect_asset_error_only([&] {
    fg::CycleLibrary library;
    for (fg::CycleRecord& r : fg::decode_cycle_records(bytes, "fuzz.cycles"))
      library.add(std::move(r));
    if (library.empty()) return;
    const fg::CycleRecord& first = library.record(0);
    fg::ObjectState s;
    s.position = first.position;
    (void)library.choose(first.q_end, s, fg::Goal{});
  });
  return 0;
}
