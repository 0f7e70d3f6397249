// `mpirun -np 3 fingergait train|eval` on localhost (issue 13): the policy file and the eval
// report equal one process's apart from run metadata and timing, and a rank killed with SIGKILL
// ends the job in bounded time, after which --resume finishes with the uninterrupted result.
#include <signal.h>

#include <chrono>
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
using fg::test::spawn;
using fg::test::wait_exit;

std::vector<std::string> mpirun(int ranks, const std::vector<std::string>& args) {
  std::vector<std::string> all = {
      FG_MPIRUN, "--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
      "-np",     std::to_string(ranks), FG_CLI_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  return all;
}

std::vector<std::string> alone(const std::vector<std::string>& args) {
  std::vector<std::string> all = {FG_CLI_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  return all;
}

std::vector<std::string> train_args(const std::string& out, int states) {
  return {"train",
          "--task",
          "knob",
          "--states",
          std::to_string(states),
          "--sweeps",
          "1",
          "--generations",
          "2",
          "--threads",
          "1",
          "--seed",
          "5",
          "--quiet",
          "--out",
          out};
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The policy without what says how it was run (threads, ranks, seconds).
nlohmann::json learned_part(nlohmann::json policy) {
  policy.erase("training");
  return policy;
}

// The report of `args` printed to stdout by `command` (a pipe, as the tests of eval do).
nlohmann::json report_of(const std::vector<std::string>& command) {
  std::string line;
  for (const std::string& a : command) line += "'" + a + "' ";
  const fg::test::Outcome o = fg::test::run_shell(line, "2>/dev/null");
  EXPECT_EQ(o.status, 0) << o.out;
  return nlohmann::json::parse(o.out);
}

void drop_timing(nlohmann::json& report) {
  report["summary"].erase("wall_seconds");
  report["summary"].erase("episodes_per_second");
  report["summary"].erase("wall_per_simulated_second");
  if (report["summary"].contains("planner"))
    report["summary"]["planner"].erase("rollouts_per_second");
}

class MpiCli : public ::testing::Test {
 protected:
  MpiCli() : dir(fs::temp_directory_path() / ("fg_mpi_test_" + std::to_string(getpid()))) {
    fs::create_directories(dir);
  }
  ~MpiCli() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(MpiCli, TrainOnThreeRanksWritesTheOneProcessPolicy) {
  const std::string one = (dir / "one.json").string(), three = (dir / "three.json").string();
  ASSERT_EQ(wait_exit(spawn(alone(train_args(one, 3)))), 0);
  ASSERT_EQ(wait_exit(spawn(mpirun(3, train_args(three, 3)))), 0);
  const nlohmann::json a = read_json(one), b = read_json(three);
  EXPECT_EQ(learned_part(a), learned_part(b));
  EXPECT_EQ(b["training"]["ranks"], 3);
  EXPECT_EQ(a["training"]["ranks"], 1);
  EXPECT_FALSE(fs::exists(three + ".checkpoint.json"));
}

TEST_F(MpiCli, EvalOnThreeRanksReportsWhatOneProcessDoes) {
  const std::vector<std::string> knob = {"eval",   "--task", "knob",   "--goals",   "7",
                                         "--seed", "3",      "--json", "--threads", "1"};
  nlohmann::json a = report_of(alone(knob)), b = report_of(mpirun(3, knob));
  drop_timing(a);
  drop_timing(b);
  EXPECT_EQ(a, b);
  // With the planner: every goal's search is seeded by its index, whichever rank runs it.
  const std::vector<std::string> ball = {
      "eval", "--task",   "ball", "--goals",         "4", "--seed", "2",         "--seconds",
      "2",    "--refine", "1",    "--refine-lambda", "4", "--json", "--threads", "1"};
  a = report_of(alone(ball));
  b = report_of(mpirun(3, ball));
  drop_timing(a);
  drop_timing(b);
  EXPECT_EQ(a, b);
}

TEST_F(MpiCli, AKilledRankEndsTheJobAndResumeFinishesIt) {
  const std::string whole = (dir / "whole.json").string(), cut = (dir / "cut.json").string();
  ASSERT_EQ(wait_exit(spawn(alone(train_args(whole, 6)))), 0);

  const pid_t job = spawn(mpirun(3, train_args(cut, 6)));
  // Once two states are checkpointed, kill rank 1 (found by its MPI environment).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  auto rows = [&] {
    std::ifstream in(cut + ".curve.csv");
    int n = 0;
    for (std::string l; std::getline(in, l);) ++n;
    return n - 1;
  };
  while (rows() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const fg::test::Outcome pid =
      fg::test::run_shell("for p in $(pgrep -f '" + cut +
                              "'); do tr '\\0' '\\n' < /proc/$p/environ 2>/dev/null | "
                              "grep -qx OMPI_COMM_WORLD_RANK=1 && echo $p; done",
                          "");
  ASSERT_FALSE(pid.out.empty()) << "rank 1 not found (the job ended too soon?)";
  const auto killed_at = std::chrono::steady_clock::now();
  kill(std::stoi(pid.out), SIGKILL);
  const int status = wait_exit(job);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  EXPECT_NE(status, 0);
  EXPECT_LT(seconds, 60) << "the job took this long to end after a rank died";
  ASSERT_FALSE(fs::exists(cut)) << "a policy was written before the run finished";
  ASSERT_TRUE(fs::exists(cut + ".checkpoint.json"));

  std::vector<std::string> resume = train_args(cut, 6);
  resume.push_back("--resume");
  ASSERT_EQ(wait_exit(spawn(mpirun(3, resume))), 0);
  EXPECT_EQ(learned_part(read_json(whole)), learned_part(read_json(cut)));
}

}  // namespace
