// `fingergait regress` and the physics fingerprint: a suite the shipped knob policy cannot meet
// exits 1 naming the case and field, a met one exits 0, a malformed one gets one line and exit
// 2; the JUnit file parses back; --update rewrites only the expectations; state_hash is the same
// for 1 and 2 threads and changes with one asset number. Every eval is a few knob goals.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <nlohmann/json.hpp>

#include "tests/cli_runner.h"

namespace {

namespace fs = std::filesystem;

using fg::test::Outcome;

// Runs the binary with `args`; `streams` picks what is captured ("2>&1", "2>/dev/null", ...).
Outcome run(const std::string& args, const std::string& streams = "2>&1") {
  return fg::test::run_fingergait(args, streams);
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class RegressCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fg_regress_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  fs::path dir_;
};

// Three knob goals: measured success rate 1, no drops, median time to goal ~2.9 s.
constexpr const char* kSmallEval = R"(["--task", "knob", "--goals", "3", "--seed", "1"])";

std::string suite_with(const std::string& expect) {
  return std::string(R"({"cases": [{"name": "knob-small", "eval": )") + kSmallEval +
         R"(, "expect": )" + expect + "}]}";
}

TEST_F(RegressCli, UnmetExpectationExitsOneAndNamesCaseAndField) {
  const std::string suite =
      write("unmet.json", suite_with(R"({"success_rate": {"min": 0.5}, "drops": {"max": 0},
                                   "median_time_to_goal": {"max": 0.01}})"));
  const Outcome o = run("regress " + suite + " --threads 1");
  EXPECT_EQ(o.status, 1) << o.out;
  EXPECT_TRUE(std::regex_search(o.out, std::regex("FAILED knob-small: median_time_to_goal measured "
                                                  "[0-9.]+, expected <= 0.01")))
      << o.out;
  EXPECT_EQ(o.out.find("FAILED knob-small: drops"), std::string::npos) << o.out;
}

TEST_F(RegressCli, MetSuiteExitsZeroAndPrintsTheTable) {
  const std::string suite =
      write("met.json", suite_with(R"({"success_rate": {"min": 0.5}, "drops": {"max": 0},
                                       "mean_cycles": {"min": 1, "max": 20}})"));
  const Outcome o = run("regress " + suite + " --threads 1");
  EXPECT_EQ(o.status, 0) << o.out;
  EXPECT_NE(o.out.find("case"), std::string::npos);
  EXPECT_NE(o.out.find("knob-small"), std::string::npos);
  EXPECT_NE(o.out.find("3 of 3 expectations passed"), std::string::npos) << o.out;
}

// A relative --goals-file is the suite's neighbour, whatever the working directory (ctest runs
// this binary in the source folder).
TEST_F(RegressCli, GoalsFileIsFoundBesideTheSuite) {
  write("goals.jsonl", "{\"angle\": 0.8}\n{\"angle\": -0.6}\n");
  const std::string suite = write(
      "beside.json",
      R"({"cases": [{"name": "from-file", "eval": ["--task", "knob", "--goals-file", "goals.jsonl"],
                     "expect": {"goals": {"equals": 2}}}]})");
  const Outcome o = run("regress " + suite + " --threads 1");
  EXPECT_EQ(o.status, 0) << o.out;
}

TEST_F(RegressCli, MalformedSuiteGetsOneLineAndExitTwo) {
  struct Bad {
    std::string name, text, expected_in_line;
  };
  const std::vector<Bad> bad = {
      {"syntax.json", R"({"cases": [)", "syntax.json: invalid JSON"},
      {"unknown_summary_field.json", suite_with(R"({"succes_rate": {"min": 1}})"),
       "unknown_summary_field.json: cases[knob-small].expect.succes_rate: unknown summary field"},
      {"unknown_kind.json", suite_with(R"({"drops": {"below": 1}})"),
       "unknown_kind.json: cases[knob-small].expect.drops.below: unknown expectation kind"},
      {"unknown_suite_field.json", R"({"cases": [], "tolerance": 1})",
       "unknown_suite_field.json: tolerance: unknown suite field"},
      {"no_eval.json", R"({"cases": [{"name": "knob-small", "expect": {"drops": {"max": 0}}}]})",
       "no_eval.json: cases[knob-small].eval: missing required field"},
      {"bad_eval_option.json",
       R"({"cases": [{"name": "c", "eval": ["--goals", "2", "--bogus"], "expect": {"drops": {"max": 0}}}]})",
       "bad_eval_option.json: cases[c].eval: bad eval arguments"},
      {"hash_bound.json", suite_with(R"({"state_hash": {"min": 1}})"),
       "hash_bound.json: cases[knob-small].expect.state_hash"},
  };
  for (const Bad& b : bad) {
    const std::string path = write(b.name, b.text);
    const Outcome err = run("regress " + path + " --threads 1", "2>&1 >/dev/null");
    EXPECT_EQ(err.status, 2) << b.name << ": " << err.out;
    EXPECT_EQ(std::count(err.out.begin(), err.out.end(), '\n'), 1) << b.name << ": " << err.out;
    EXPECT_NE(err.out.find(b.expected_in_line), std::string::npos) << b.name << ": " << err.out;
    EXPECT_EQ(run("regress " + path + " --threads 1", "2>/dev/null").out, "") << b.name;
  }
}

TEST_F(RegressCli, JunitFileParsesBackWithTheCounts) {
  const std::string suite = write("two_cases.json",
                                  R"({"cases": [
           {"name": "knob-small", "eval": )" +
                                      std::string(kSmallEval) + R"(,
            "expect": {"success_rate": {"min": 0.5}, "median_time_to_goal": {"max": 0.01},
                       "drops": {"max": 0}}},
           {"name": "knob-one", "eval": ["--task", "knob", "--goals", "1", "--seed", "2"],
            "expect": {"goals": {"equals": 1}, "mean_cycles": {"max": 0}}}]})");
  const std::string junit = (dir_ / "out" / "junit.xml").string();
  fs::create_directories(dir_ / "out");
  const Outcome o = run("regress " + suite + " --threads 1 --junit " + junit);
  ASSERT_EQ(o.status, 1) << o.out;

  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(junit.c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* suites = doc.FirstChildElement("testsuites");
  ASSERT_NE(suites, nullptr);
  EXPECT_EQ(suites->IntAttribute("tests"), 5);
  EXPECT_EQ(suites->IntAttribute("failures"), 2);
  int testsuites = 0, testcases = 0, failures = 0;
  for (const auto* ts = suites->FirstChildElement("testsuite"); ts;
       ts = ts->NextSiblingElement("testsuite")) {
    ++testsuites;
    int in_suite = 0;
    for (const auto* tc = ts->FirstChildElement("testcase"); tc;
         tc = tc->NextSiblingElement("testcase")) {
      ++in_suite;
      if (const auto* f = tc->FirstChildElement("failure")) {
        ++failures;
        const std::string message = f->Attribute("message");
        EXPECT_NE(message.find(std::string(tc->Attribute("name")) + " measured "),
                  std::string::npos)
            << message;
      }
    }
    EXPECT_EQ(ts->IntAttribute("tests"), in_suite);
    testcases += in_suite;
  }
  EXPECT_EQ(testsuites, 2);
  EXPECT_EQ(testcases, 5);
  EXPECT_EQ(failures, 2);
  // Written through a temporary file renamed into place: nothing else is left in the folder.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "out"), fs::directory_iterator()), 1);
}

TEST_F(RegressCli, UpdateRewritesOnlyTheExpectationsWithTheSuitesMargin) {
  const std::string text = R"({
  "description": "kept as it is",
  "margin": "50%",
  "cases": [
    {"name": "knob-small",   "eval": )" +
                           std::string(kSmallEval) +
                           R"(,
     "expect": {"success_rate": {"min": 0.999, "margin": 0.1},
                "median_time_to_goal":   {"max": 0.01},
                "state_hash": {"equals": "0000000000000000"}}}
  ]
}
)";
  const std::string suite = write("update.json", text);
  const std::string results = (dir_ / "results.json").string();
  ASSERT_EQ(run("regress " + suite + " --threads 1 --json " + results).status, 1);
  const auto measured = nlohmann::json::parse(read_file(results))["cases"][0]["summary"];

  const Outcome updated = run("regress " + suite + " --threads 1 --update");
  ASSERT_EQ(updated.status, 0) << updated.out;
  const std::string after = read_file(suite);
  const auto doc = nlohmann::json::parse(after);
  const auto& expect = doc["cases"][0]["expect"];
  const double median = measured["median_time_to_goal"];
  // min = measured - 0.1, max = measured * 1.5, both rounded outward to 4 digits.
  EXPECT_NEAR(expect["success_rate"]["min"].get<double>(),
              measured["success_rate"].get<double>() - 0.1, 1e-9);
  EXPECT_GE(expect["median_time_to_goal"]["max"].get<double>(), median * 1.5);
  EXPECT_NEAR(expect["median_time_to_goal"]["max"].get<double>(), median * 1.5, 1e-3 * median);
  EXPECT_EQ(expect["state_hash"]["equals"], measured["state_hash"]);
  // Every other byte is as it was: same text once the three values are put back.
  std::string restored = after;
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{expect["success_rate"]["min"].dump(), "0.999"},
        {expect["median_time_to_goal"]["max"].dump(), "0.01"},
        {expect["state_hash"]["equals"].dump(), "\"0000000000000000\""}}) {
    const size_t at = restored.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    restored.replace(at, from.size(), to);
  }
  EXPECT_EQ(restored, text);
  EXPECT_EQ(run("regress " + suite + " --threads 2").status, 0);
}

TEST_F(RegressCli, ResultsDoNotDependOnThreads) {
  const std::string suite =
      write("threads.json", suite_with(R"({"success_rate": {"min": 0}, "mean_cycles": {"min": 0},
                                           "state_hash": {"equals": "0000000000000000"}})"));
  const std::string one = (dir_ / "one.json").string(), two = (dir_ / "two.json").string();
  ASSERT_EQ(run("regress " + suite + " --threads 1 --json " + one).status, 1);
  ASSERT_EQ(run("regress " + suite + " --threads 2 --json " + two).status, 1);
  const auto a = nlohmann::json::parse(read_file(one)), b = nlohmann::json::parse(read_file(two));
  EXPECT_EQ(a["cases"][0]["expectations"], b["cases"][0]["expectations"]);
  EXPECT_EQ(a["failed"], 1);
}

TEST(StateHash, EvalHashesAreTheSameForOneAndTwoThreads) {
  const std::string args = "eval --task knob --goals 4 --seed 3 --json";
  const Outcome one = run(args + " --threads 1", "2>/dev/null");
  const Outcome two = run(args + " --threads 2", "2>/dev/null");
  ASSERT_EQ(one.status, 0);
  ASSERT_EQ(two.status, 0);
  const auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  const std::regex hex16("[0-9a-f]{16}");
  const std::string summary_hash = a["summary"]["state_hash"];
  EXPECT_TRUE(std::regex_match(summary_hash, hex16)) << summary_hash;
  EXPECT_EQ(a["summary"]["state_hash"], b["summary"]["state_hash"]);
  ASSERT_EQ(a["goals"].size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const std::string h = a["goals"][i]["state_hash"];
    EXPECT_TRUE(std::regex_match(h, hex16)) << h;
    EXPECT_EQ(a["goals"][i]["state_hash"], b["goals"][i]["state_hash"]) << i;
  }
  // Different episodes end in different states.
  EXPECT_NE(a["goals"][0]["state_hash"], a["goals"][1]["state_hash"]);
}

TEST_F(RegressCli, RunHashChangesWithOneAssetNumber) {
  const fs::path assets = dir_ / "assets";
  fs::copy(FG_ASSETS_DIR, assets, fs::copy_options::recursive);
  const std::string args = "run --task knob --pose power --seconds 1 --json";
  const Outcome shipped = run(args, "2>/dev/null");
  const Outcome copy = run(args + " --assets " + assets.string(), "2>/dev/null");
  ASSERT_EQ(shipped.status, 0);
  ASSERT_EQ(copy.status, 0);
  const std::string hash = nlohmann::json::parse(shipped.out)["state_hash"];
  EXPECT_TRUE(std::regex_match(hash, std::regex("[0-9a-f]{16}"))) << hash;
  EXPECT_EQ(nlohmann::json::parse(copy.out)["state_hash"], hash);  // an identical copy

  auto world = nlohmann::json::parse(read_file(assets / "world.json"));
  world["gravity"] = world["gravity"].get<double>() + 0.01;
  std::ofstream(assets / "world.json") << world.dump(2);
  const Outcome changed = run(args + " --assets " + assets.string(), "2>/dev/null");
  ASSERT_EQ(changed.status, 0);
  EXPECT_NE(nlohmann::json::parse(changed.out)["state_hash"], hash);
}

}  // namespace
