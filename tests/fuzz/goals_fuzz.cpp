// libFuzzer harness of goal text: the goals file of `eval --goals-file` (load_goals_file, one
// JSON goal per line) for the knob, the ball and the box (whose goals may name a face), the first
// line as a number list (parse_number_list, as `--targets` reads it) and the first two lines as the
// ball's
// `--goal-quat` and `--goal-pos` (GoalText::resolve). The goals file refuses with an AssetError,
// goal text with std::invalid_argument; anything else is a finding.

#include <stdexcept>

#include "engine/assets.h"
#include "engine/goal_text.h"
#include "policy/measuring/evaluation.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fg::Assets knob = fg::load_assets(fg::fuzz::shipped_assets(), "knob");
  static const fg::Assets ball = fg::load_assets(fg::fuzz::shipped_assets(), "ball");
  static const fg::Assets box = fg::load_assets(fg::fuzz::shipped_assets(), "box");
  const std::string path = fg::fuzz::write_file("goals.jsonl", data, size);
  for (const fg::Assets* assets : {&knob, &ball, &box}) {
    fg::fuzz::expect_asset_error_only([&] { (void)fg::load_goals_file(path, *assets->task); });
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t newline = text.find('\n');
  const std::string line = text.substr(0, newline);
  for (size_t n : {3, 4, 20}) {
    try {
      (void)fg::parse_number_list(line, n, "--targets");
    } catch (const std::invalid_argument&) {
    }
  }
  // The first two lines as --goal-quat and --goal-pos of the ball.
  fg::GoalText goal;
  goal.quat = line;
  if (newline != std::string::npos) {
    const size_t end = text.find('\n', newline + 1);
    goal.pos = text.substr(newline + 1, end == std::string::npos ? end : end - newline - 1);
  }
  try {
    (void)goal.resolve(*ball.task);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
