// Value iteration on a tiny problem with a known optimum, and the training run's persistence.
#include "policy/learning/value_iteration.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/json_reader.h"

namespace fg {
namespace {

// A dial that can turn one notch per cycle toward 0 (or stay): states -4..4 notches of 0.1 rad.
// The optimal policy always steps toward 0; with R(s') = -|s'| the optimal values are
// V*(s) = -sum_{t>=1} gamma^(t-1) |s_t| along that path, known in closed form.
double optimal_value(int s, double gamma) {
  double v = 0, discount = 1;
  for (int n = std::abs(s) - 1; n >= 0; --n) {
    v -= discount * 0.1 * n;
    discount *= gamma;
  }
  return v;
}

TEST(ValueIteration, BellmanSweepsConvergeToTheKnownOptimum) {
  const double gamma = 0.9, alpha = 0.5;
  KnnPolicy values(1);
  for (int s = -4; s <= 4; ++s) {
    PolicyState st;
    st.angle = 0.1 * s;
    values.add(st, 0.0, ActionVector::Zero());
  }
  std::vector<bool> visited(values.size(), false);
  for (int sweep = 0; sweep < 60; ++sweep) {
    for (int i = 0; i < values.size(); ++i) {
      const int s = i - 4;
      // OPTIMIZE(s): the best of "step toward 0" and "stay", judged by R + gamma V(s').
      int best_next = s;
      double best = -1e9;
      for (int next : {s - (s > 0) + (s < 0), s}) {
        const double q = -0.1 * std::abs(next) + gamma * values.stored_value(next + 4);
        if (q > best) {
          best = q;
          best_next = next;
        }
      }
      const double updated =
          bellman_update(values.stored_value(i), visited[i], -0.1 * std::abs(best_next),
                         values.stored_value(best_next + 4), gamma, alpha);
      values.update(i, updated, ActionVector::Zero());
      visited[i] = true;
    }
  }
  for (int s = -4; s <= 4; ++s)
    EXPECT_NEAR(values.stored_value(s + 4), optimal_value(s, gamma), 1e-6) << s;
}

TEST(ValueIteration, BellmanUpdateBlendsAfterTheFirstVisit) {
  EXPECT_DOUBLE_EQ(bellman_update(123.0, false, -1.0, -2.0, 0.5, 0.25), -2.0);
  // target = -1 + 0.5 * -2 = -2; blend 0.25 * -2 + 0.75 * -4 = -3.5.
  EXPECT_DOUBLE_EQ(bellman_update(-4.0, true, -1.0, -2.0, 0.5, 0.25), -3.5);
}

// Found with tests/fuzz (checkpoint): an asset_hash that was not hex threw std::invalid_argument
// out of --resume instead of an AssetError, and "-1" or "12zz" were read as numbers.
TEST(TrainingRun, SavedRunLoadsAndABadHashIsAnAssetError) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("fg_training_run_test_" + std::to_string(getpid()) + ".json"))
                               .string();
  TrainingRun run;
  run.task = "knob";
  run.seed = 3;
  run.sweeps = 2;
  run.asset_hash = 0x84cdf202c4ae1264ull;
  run.entries.resize(2);
  run.entries[1].visited = true;
  run.sweep_size = 2;
  run.next = 1;
  save_training_run(path, run);
  const TrainingRun back = load_training_run(path);
  EXPECT_EQ(back.asset_hash, run.asset_hash);
  EXPECT_EQ(back.entries.size(), 2u);
  EXPECT_EQ(back.next, 1);
  for (const char* bad : {"zz", "-1", "12zz", "84cdf202c4ae12640"}) {
    nlohmann::json d = JsonReader::parse_file(path);
    d["asset_hash"] = bad;
    std::ofstream(path) << d.dump();
    try {
      load_training_run(path);
      ADD_FAILURE() << bad << " loaded";
    } catch (const AssetError& e) {
      EXPECT_EQ(std::string(e.what()), path + ": asset_hash: expected 16 hexadecimal digits");
    }
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fg
