// `fingergait train` end to end on a small configuration: killed with SIGKILL mid-run and
// resumed, it ends with exactly the policy of an uninterrupted run; and `eval` of the shipped
// policies clears lower bars than the (to catch regressions, not to measure).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli_runner.h"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> train_args(const std::string& out) {
  return {FG_CLI_BINARY, "train", "--task",        "knob",  "--states",  "3",
          "--sweeps",    "2",     "--generations", "3",     "--threads", "2",
          "--seed",      "5",     "--quiet",       "--out", out};
}

using fg::test::spawn;
using fg::test::wait_exit;

int curve_rows(const std::string& path) {
  std::ifstream in(path);
  int lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  return lines - 1;  // header
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

class TrainCli : public ::testing::Test {
 protected:
  TrainCli() : dir(fs::temp_directory_path() / ("fg_train_test_" + std::to_string(getpid()))) {
    fs::create_directories(dir);
  }
  ~TrainCli() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(TrainCli, KilledAndResumedRunEqualsAnUninterruptedOne) {
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  ASSERT_EQ(wait_exit(spawn(train_args(a))), 0);

  const pid_t pid = spawn(train_args(b));
  // Kill once two states are checkpointed (the curve is written right after the checkpoint).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (curve_rows(b + ".curve.csv") < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  ASSERT_EQ(wait_exit(pid), 128 + SIGKILL) << "the run finished before it could be killed";
  ASSERT_FALSE(fs::exists(b)) << "a policy was written before the run finished";
  ASSERT_TRUE(fs::exists(b + ".checkpoint.json"));

  std::vector<std::string> resume = train_args(b);
  resume.push_back("--resume");
  ASSERT_EQ(wait_exit(spawn(resume)), 0);
  const nlohmann::json pa = read_json(a), pb = read_json(b);
  EXPECT_EQ(pa["states"], pb["states"]);
  EXPECT_EQ(pa["basis"], pb["basis"]);
  EXPECT_GE(pa["states"].size(), 3u);
  EXPECT_FALSE(fs::exists(b + ".checkpoint.json"));
  EXPECT_EQ(curve_rows(a + ".curve.csv"), curve_rows(b + ".curve.csv"));
}

TEST_F(TrainCli, ResumeRefusesACheckpointOfAnotherSeed) {
  const std::string out = (dir / "c.json").string();
  const pid_t pid = spawn(train_args(out));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out + ".checkpoint.json") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  wait_exit(pid);
  std::vector<std::string> args = train_args(out);
  args[13] = "6";  // another seed
  args.push_back("--resume");
  EXPECT_EQ(wait_exit(spawn(args)), 2);
}

// An assets copy whose ball "library" section grows a tiny library (a few goals per stage).
std::string tiny_library_assets(const fs::path& dir) {
  const fs::path copy = dir / "assets";
  fs::copy(FG_ASSETS_DIR, copy, fs::copy_options::recursive);
  const fs::path task = copy / "tasks" / "ball.json";
  nlohmann::json doc = read_json(task.string());
  nlohmann::json& l = doc["library"];
  l["base_goals"] = 2;
  l["planner_goals"] = 1;
  l["rounds"] = 1;
  l["goals_per_round"] = 2;
  l["sequential_rounds"] = 1;
  l["goals_per_sequence"] = 2;
  l["tight_rounds"] = 1;
  std::ofstream(task) << doc.dump(2) << "\n";
  return copy.string();
}

std::vector<std::string> library_args(const std::string& assets, const std::string& out) {
  return {FG_CLI_BINARY, "train", "--task",    "ball",
          "--assets",    assets,  "--library", assets + "/policies/ball.json",
          "--seed",      "3",     "--threads", "2",
          "--quiet",     "--out", out};
}

// `train --library`: killed after its first stage and resumed (on one thread instead of two), it
// writes the library an uninterrupted run writes; every stage is in the log.
TEST_F(TrainCli, KilledAndResumedLibraryRunEqualsAnUninterruptedOne) {
  const std::string assets = tiny_library_assets(dir);
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  ASSERT_EQ(wait_exit(spawn(library_args(assets, a))), 0);
  // base, planner, round, sequential round, tight round
  EXPECT_EQ(curve_rows(a + ".library.csv"), 5);

  const pid_t pid = spawn(library_args(assets, b));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(b + ".checkpoint.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  ASSERT_EQ(wait_exit(pid), 128 + SIGKILL) << "the run finished before it could be killed";
  ASSERT_FALSE(fs::exists(b));
  std::vector<std::string> resume = library_args(assets, b);
  resume[11] = "1";  // resumed on one thread: the same records
  resume.push_back("--resume");
  ASSERT_EQ(wait_exit(spawn(resume)), 0);
  const nlohmann::json pa = read_json(a), pb = read_json(b);
  ASSERT_TRUE(pa.contains("cycles"));
  EXPECT_GT(pa["cycles"]["records"].get<int>(), 5);
  // The same records: the cycles files beside the two policies are equal byte for byte.
  const auto bytes = [](const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const auto cycles_file = [](const std::string& policy, const nlohmann::json& doc) {
    return (fs::path(policy).parent_path() / doc["cycles"]["file"].get<std::string>()).string();
  };
  ASSERT_TRUE(fs::exists(cycles_file(a, pa)));
  EXPECT_NE(cycles_file(a, pa), cycles_file(b, pb));
  EXPECT_EQ(bytes(cycles_file(a, pa)), bytes(cycles_file(b, pb)));
  EXPECT_EQ(pa["cycles"]["crc32"], pb["cycles"]["crc32"]);
  EXPECT_EQ(pa["states"], pb["states"]);
  EXPECT_FALSE(fs::exists(b + ".checkpoint.json"));
  EXPECT_FALSE(fs::exists(b + ".checkpoint.cycles"));
}

}  // namespace
