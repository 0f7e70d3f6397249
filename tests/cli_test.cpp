// The `fingergait` binary end to end. Each malformed-asset case copies assets/ to a temporary
// folder, breaks one file, runs `fingergait run --assets DIR` and checks: the process exits by
// itself (no signal) with status 2, prints nothing on stdout, and prints exactly one line on
// stderr that names the broken file and the field.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kBinary = FG_CLI_BINARY;
const std::string kAssets = FG_ASSETS_DIR;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

struct Outcome {
  bool exited = false;  // false: killed by a signal (a crash)
  int status = -1;      // exit status when exited
  int signal = 0;
  std::string out;
  std::string err;
};

// Runs the binary with `args`, capturing stdout and stderr through files in `scratch`.
Outcome run_cli(const std::vector<std::string>& args, const fs::path& scratch) {
  const fs::path out_file = scratch / "stdout.txt", err_file = scratch / "stderr.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* o = std::freopen(out_file.c_str(), "w", stdout);
    FILE* e = std::freopen(err_file.c_str(), "w", stderr);
    if (!o || !e) _exit(127);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(kBinary.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(kBinary.c_str(), argv.data());
    _exit(127);
  }
  Outcome r;
  int wstatus = 0;
  if (pid < 0 || waitpid(pid, &wstatus, 0) != pid) return r;
  r.exited = WIFEXITED(wstatus);
  if (r.exited) r.status = WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) r.signal = WTERMSIG(wstatus);
  r.out = read_text(out_file);
  r.err = read_text(err_file);
  return r;
}

// Number of lines in `text` (a final line without '\n' counts).
int line_count(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  if (!text.empty() && text.back() != '\n') ++n;
  return n;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::temp_directory_path() /
               ("fg_cli_test_" + std::to_string(getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
    assets_ = scratch_ / "assets";
    fs::copy(kAssets, assets_, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(scratch_); }

  // Edits the JSON document of `file` (relative to the copied assets folder).
  void edit(const std::string& file, const std::function<void(json&)>& f) {
    json doc = json::parse(read_text(assets_ / file));
    f(doc);
    write_text(assets_ / file, doc.dump(2));
  }
  // Replaces the first occurrence of `from` in `file` with `to`.
  void replace_text(const std::string& file, const std::string& from, const std::string& to) {
    std::string text = read_text(assets_ / file);
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    write_text(assets_ / file, text);
  }

  Outcome run(std::vector<std::string> args) { return run_cli(args, scratch_); }
  Outcome run_on_copy(const std::string& task = "knob") {
    return run({"run", "--assets", assets_.string(), "--task", task, "--seconds", "0.1"});
  }

  // A bad input: status 2, no crash, nothing on stdout, one stderr line containing every part.
  void expect_one_line_error(const Outcome& r, const std::vector<std::string>& parts,
                             int status = 2) {
    EXPECT_TRUE(r.exited) << "killed by signal " << r.signal;
    if (status >= 0) {
      EXPECT_EQ(r.status, status);
    } else {
      EXPECT_NE(r.status, 0);
    }
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(line_count(r.err), 1) << r.err;
    EXPECT_FALSE(r.err.empty());
    for (const std::string& p : parts)
      EXPECT_NE(r.err.find(p), std::string::npos) << "missing \"" << p << "\" in: " << r.err;
  }

  fs::path scratch_;
  fs::path assets_;
};

// ---- the copy itself is good, so every failure below comes from the one edit ----

TEST_F(CliTest, UneditedCopyRuns) {
  for (const char* task : {"knob", "ball", "jar"}) {
    const Outcome r = run_on_copy(task);
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
  }
}

// ---- malformed asset files ----

TEST_F(CliTest, MissingField) {
  edit("hand.json", [](json& d) { d["fingers"][2]["segments"][0].erase("mass"); });
  expect_one_line_error(run_on_copy(), {"hand.json", "fingers[2].segments[0].mass", "missing"});
}

TEST_F(CliTest, MissingFieldInTaskFile) {
  edit("tasks/ball.json", [](json& d) { d["object"].erase("drop_distance"); });
  expect_one_line_error(run_on_copy("ball"), {"ball.json", "object.drop_distance", "missing"});
}

TEST_F(CliTest, ThreeJointsInAFinger) {
  edit("hand.json", [](json& d) { d["fingers"][1]["joints"].erase(3); });
  expect_one_line_error(run_on_copy(),
                        {"hand.json", "fingers[1].joints", "expected 4 joints, got 3"});
}

TEST_F(CliTest, NegativeMass) {
  edit("hand.json", [](json& d) { d["fingers"][0]["segments"][1]["mass"] = -0.01; });
  expect_one_line_error(run_on_copy(),
                        {"hand.json", "fingers[0].segments[1].mass", "expected a number in"});
}

// Values that once made ODE fail an assertion, made `train` hang or gave meaningless output
// are now refused at load by their physical range.
TEST_F(CliTest, OutOfRangeHandValuesAreRefusedAtLoad) {
  const std::vector<std::pair<std::function<void(json&)>, std::string>> cases = {
      {[](json& d) { d["fingers"][0]["segments"][0]["mass"] = 1e308; },
       "fingers[0].segments[0].mass"},
      {[](json& d) { d["fingers"][0]["segments"][0]["mass"] = 1e-300; },
       "fingers[0].segments[0].mass"},
      {[](json& d) { d["fingers"][2]["segments"][1]["length"] = 1e308; },
       "fingers[2].segments[1].length"},
      {[](json& d) { d["palm"]["half_extents"][1] = 1e308; }, "palm.half_extents[1]"},
      {[](json& d) { d["fingers"][1]["base_position"][0] = 1e308; }, "fingers[1].base_position[0]"},
  };
  const std::string original = read_text(assets_ / "hand.json");
  for (const auto& [change, field] : cases) {
    write_text(assets_ / "hand.json", original);
    edit("hand.json", change);
    expect_one_line_error(run_on_copy(), {"hand.json", field, "expected a number in"});
  }
}

TEST_F(CliTest, OutOfRangeTaskValuesAreRefusedAtLoad) {
  struct Case {
    std::string task;
    std::function<void(json&)> change;
    std::string field;
  };
  const std::vector<Case> cases = {
      {"knob", [](json& d) { d["object"]["position"][0] = 1e308; }, "object.position[0]"},
      {"ball", [](json& d) { d["object"]["position"][2] = 1e308; }, "object.position[2]"},
      {"knob", [](json& d) { d["hand"]["position"][1] = 1e308; }, "hand.position[1]"},
      {"knob",
       [](json& d) {
         d["object"]["hinge_axis"] = {1e308, 0, 0};
       },
       "object.hinge_axis[0]"},
      {"ball", [](json& d) { d["grasp"]["quality_target"] = 1e308; }, "grasp.quality_target"},
  };
  for (const Case& c : cases) {
    const std::string file = "tasks/" + c.task + ".json";
    fs::copy_file(kAssets + "/" + file, assets_ / file, fs::copy_options::overwrite_existing);
    edit(file, c.change);
    expect_one_line_error(run_on_copy(c.task), {c.task + ".json", c.field, "expected a number in"});
  }
}

// Every command checks every section of the task file as it starts: `optimize` reads the
// optimizer section, and `run`, which does not use it, refuses it too.
TEST_F(CliTest, OutOfRangeOptimizerSigmaIsRefusedAtLoad) {
  edit("tasks/knob.json", [](json& d) { d["optimizer"]["sigma"] = 1e308; });
  expect_one_line_error(run({"optimize", "--assets", assets_.string(), "--task", "knob",
                             "--generations", "1", "--threads", "1"}),
                        {"knob.json", "optimizer.sigma", "expected a number in"});
  expect_one_line_error(run_on_copy(), {"knob.json", "optimizer.sigma", "expected a number in"});
}

// A bad section that only training reads (dataset aggregation) is reported by `run` and
// `eval` at start.
TEST_F(CliTest, BadSectionIsReportedByEveryCommand) {
  edit("tasks/ball.json", [](json& d) { d["aggregate"]["rounds"] = 0; });
  expect_one_line_error(run_on_copy("ball"), {"ball.json", "aggregate.rounds", "expected"});
  expect_one_line_error(run({"eval", "--assets", assets_.string(), "--task", "ball", "--goals", "1",
                             "--threads", "1"}),
                        {"ball.json", "aggregate.rounds", "expected"});
}

// The task file's sections are read once as the assets load, so a bad field is reported at
// start by a command that never uses its section: a bad "eval" field by `run` with fixed targets
// (no evaluation), a bad "refine" field by `optimize` and `run` (no planner).
TEST_F(CliTest, BadEvalOrRefineFieldIsReportedByACommandThatDoesNotUseIt) {
  edit("tasks/knob.json", [](json& d) { d["eval"]["hold_seconds"] = -1; });
  expect_one_line_error(run_on_copy(), {"knob.json", "eval.hold_seconds", "expected"});
  expect_one_line_error(run({"run", "--assets", assets_.string(), "--task", "knob", "--pose",
                             "power", "--seconds", "0.1", "--json"}),
                        {"knob.json", "eval.hold_seconds", "expected"});
  edit("tasks/ball.json", [](json& d) { d["refine"]["lambda"] = 2; });
  expect_one_line_error(run({"optimize", "--assets", assets_.string(), "--task", "ball",
                             "--generations", "1", "--threads", "1"}),
                        {"ball.json", "refine.lambda", "expected"});
  expect_one_line_error(run_on_copy("ball"), {"ball.json", "refine.lambda", "expected"});
}

TEST_F(CliTest, ThreadsBeyondTheLimitAreRefused) {
  for (const char* command : {"eval", "train", "optimize"}) {
    const Outcome r = run({command, "--task", "knob", "--threads", "100000"});
    EXPECT_TRUE(r.exited) << command;
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_EQ(r.out, "") << command;
    EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("256"), std::string::npos) << r.err;
  }
}

TEST_F(CliTest, TraceToAFullDeviceFailsCleanly) {
  expect_one_line_error(run({"run", "--task", "knob", "--seconds", "1", "--trace", "/dev/full"}),
                        {"/dev/full", "write failed"});
}

TEST_F(CliTest, TraceIntoAMissingFolderFailsBeforeRunning) {
  const std::string path = (scratch_ / "missing" / "trace.csv").string();
  expect_one_line_error(run({"run", "--task", "knob", "--seconds", "1", "--trace", path}),
                        {path, "cannot write"});
}

TEST_F(CliTest, NegativeObjectMass) {
  edit("tasks/knob.json", [](json& d) { d["object"]["mass"] = -0.1; });
  expect_one_line_error(run_on_copy(), {"knob.json", "object.mass"});
}

TEST_F(CliTest, NanAsAString) {
  edit("world.json", [](json& d) { d["dt"] = "NaN"; });
  expect_one_line_error(run_on_copy(), {"world.json", "dt", "expected a number"});
}

TEST_F(CliTest, NullWhereANumberIsExpected) {
  edit("tasks/knob.json", [](json& d) { d["object"]["radius"] = nullptr; });
  expect_one_line_error(run_on_copy(),
                        {"knob.json", "object.radius", "expected a number, got null"});
}

TEST_F(CliTest, NullInAPose) {
  edit("poses.json", [](json& d) { d["poses"][4]["angles"][7] = nullptr; });
  expect_one_line_error(run_on_copy(), {"poses.json", "poses[4].angles[7]", "expected a number"});
}

TEST_F(CliTest, LiteralNanIsAParseError) {
  replace_text("world.json", "9.81", "NaN");
  expect_one_line_error(run_on_copy(), {"world.json", "invalid JSON", "line"});
}

TEST_F(CliTest, TruncatedJson) {
  const std::string text = read_text(assets_ / "tasks/knob.json");
  write_text(assets_ / "tasks/knob.json", text.substr(0, text.size() / 2));
  expect_one_line_error(run_on_copy(), {"knob.json", "invalid JSON", "line"});
}

TEST_F(CliTest, EmptyFile) {
  write_text(assets_ / "poses.json", "");
  expect_one_line_error(run_on_copy(), {"poses.json", "invalid JSON"});
}

TEST_F(CliTest, MissingFile) {
  fs::remove(assets_ / "world.json");
  expect_one_line_error(run_on_copy(), {"world.json", "cannot open file"});
}

TEST_F(CliTest, MissingAssetsFolder) {
  expect_one_line_error(
      run({"run", "--assets", (scratch_ / "nowhere").string(), "--seconds", "0.1"}),
      {"nowhere", "does not exist"});
}

TEST_F(CliTest, UnknownTaskName) {
  expect_one_line_error(run({"run", "--assets", assets_.string(), "--task", "cube"}),
                        {"unknown task", "cube"});
}

TEST_F(CliTest, TaskFileNamingAnotherTask) {
  edit("tasks/knob.json", [](json& d) { d["task"] = "ball"; });
  expect_one_line_error(run_on_copy(), {"knob.json", "task", "expected \"knob\""});
}

TEST_F(CliTest, UnknownObjectShape) {
  edit("tasks/knob.json", [](json& d) { d["object"]["shape"] = "cube"; });
  expect_one_line_error(run_on_copy(), {"knob.json", "object.shape", "cube"});
}

TEST_F(CliTest, UnknownStartPose) {
  edit("tasks/ball.json", [](json& d) { d["hand"]["start_pose"] = "jazz_hands"; });
  expect_one_line_error(run_on_copy("ball"), {"ball.json", "hand.start_pose", "jazz_hands"});
}

TEST_F(CliTest, PoseWith19Angles) {
  edit("poses.json", [](json& d) { d["poses"][3]["angles"].erase(19); });
  expect_one_line_error(run_on_copy(), {"poses.json", "poses[3].angles", "20", "got 19"});
}

TEST_F(CliTest, PoseOutOfJointLimits) {
  edit("poses.json", [](json& d) { d["poses"][2]["angles"][2] = 2.5; });  // index PIP upper 1.9
  expect_one_line_error(run_on_copy(), {"poses.json", "poses[2].angles[2]", "index_pip", "2.5"});
}

TEST_F(CliTest, JointLimitOutsideTheStopRange) {
  edit("hand.json", [](json& d) { d["fingers"][4]["joints"][3]["lower"] = -3.5; });
  expect_one_line_error(run_on_copy(), {"hand.json", "fingers[4].joints[3].lower"});
}

TEST_F(CliTest, WrongFormatTag) {
  edit("world.json", [](json& d) { d["format"] = "fingergait-world/9"; });
  expect_one_line_error(run_on_copy(), {"world.json", "format"});
}

TEST_F(CliTest, NotAnObject) {
  write_text(assets_ / "hand.json", "[1, 2, 3]");
  expect_one_line_error(run_on_copy(), {"hand.json", "expected an object"});
}

TEST_F(CliTest, NumberTooLargeForADoubleFailsCleanly) {
  replace_text("hand.json", "\"friction\": 1.0", "\"friction\": 1e400");
  expect_one_line_error(run_on_copy(), {"1e400"});
}

// Engine bug (json_reader.cpp parse_file catches only parse_error): nlohmann reports 1e400 as
// out_of_range.406, which reaches main() without the file name. Enable when fixed.
TEST_F(CliTest, NumberTooLargeForADoubleNamesTheFile) {
  replace_text("hand.json", "\"friction\": 1.0", "\"friction\": 1e400");
  expect_one_line_error(run_on_copy(), {"hand.json", "1e400"});
}

// ---- bad command lines ----

TEST_F(CliTest, TargetsWith19Numbers) {
  std::string targets = "0";
  for (int i = 1; i < 19; ++i) targets += ",0";
  expect_one_line_error(run({"run", "--task", "knob", "--targets", targets}),
                        {"--targets", "expected 20", "got 19"});
}

TEST_F(CliTest, TargetsNotNumbers) {
  expect_one_line_error(run({"run", "--task", "knob", "--targets", "abc"}), {"--targets", "abc"});
  std::string targets = "0";
  for (int i = 1; i < 20; ++i) targets += i == 7 ? ",nan" : ",0";
  expect_one_line_error(run({"run", "--task", "knob", "--targets", targets}), {"--targets", "nan"});
}

TEST_F(CliTest, KnobGoalOutOfRange) {
  expect_one_line_error(run({"run", "--task", "knob", "--goal", "5"}), {"goal", "5", "outside"});
}

TEST_F(CliTest, BallGoalOutOfRange) {
  expect_one_line_error(run({"run", "--task", "ball", "--goal-pos", "0,0,0.5"}),
                        {"goal", "offset"});
  expect_one_line_error(run({"run", "--task", "ball", "--goal-quat", "0,0,0,0"}), {"--goal-quat"});
}

TEST_F(CliTest, GoalOptionOfTheOtherTask) {
  expect_one_line_error(run({"run", "--task", "knob", "--goal-quat", "1,0,0,0"}), {"--goal-quat"});
  expect_one_line_error(run({"run", "--task", "ball", "--goal", "1"}), {"--goal"});
}

TEST_F(CliTest, UnknownPoseName) {
  expect_one_line_error(run({"run", "--task", "knob", "--pose", "jazz_hands"}),
                        {"jazz_hands", "poses.json"});
}

// Unknown options and failed option checks are reported by CLI11. Today `app.exit(e)` prints
// them as two lines ("The following argument was not expected: --bogus" and "Run with --help
// for more information."): see the report. Enable when the CLI prints one line.
TEST_F(CliTest, UnknownOptionIsOneLine) {
  expect_one_line_error(run({"run", "--task", "knob", "--bogus"}), {"--bogus"}, -1);
  expect_one_line_error(run({"run", "--seconds", "-1"}), {"--seconds"}, -1);
}

// What holds today for an unknown option: a non-zero status, no crash, nothing run, and the
// first stderr line names the option.
TEST_F(CliTest, UnknownOptionFails) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"run", "--task", "knob", "--bogus"}, "--bogus"},
      {{"--bogus"}, "--bogus"},
      {{"run", "--seconds", "-1"}, "--seconds"},
  };
  for (const auto& [args, name] : cases) {
    const Outcome r = run(args);
    EXPECT_TRUE(r.exited);
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.substr(0, r.err.find('\n')).find(name), std::string::npos) << r.err;
  }
}

// ---- what `run` reports ----

json run_json(const Outcome& r) {
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(line_count(r.out), 1);
  return json::parse(r.out);
}

TEST_F(CliTest, BallFallsFromTheFlatHand) {
  const json j = run_json(
      run({"run", "--assets", kAssets, "--task", "ball", "--pose", "flat_spread", "--json"}));
  EXPECT_EQ(j.at("dropped"), true);
  EXPECT_EQ(j.at("task"), "ball");
}

// --goal-face 2 asks for face 2 (+x) turned up: a quarter turn about -y; the box itself stays
// flat in the cupped hand, face 1 up, under the start pose's fixed targets.
TEST_F(CliTest, BoxGoalNamesAFace) {
  const json j = run_json(
      run({"run", "--assets", kAssets, "--task", "box", "--goal-face", "2", "--json"}));
  const std::vector<double> q = j.at("goal").at("quat").get<std::vector<double>>();
  ASSERT_EQ(q.size(), 4u);
  EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(q[2], -std::sqrt(0.5), 1e-9);
  EXPECT_EQ(j.at("dropped"), false);
  expect_one_line_error(run({"run", "--task", "box", "--goal-face", "0"}),
                        {"--goal-face", "expected 1 to 6"});
  expect_one_line_error(run({"run", "--task", "ball", "--goal-face", "1"}),
                        {"--goal-face", "numbered faces"});
}

TEST_F(CliTest, BallStaysInTheCuppedHand) {
  const json j = run_json(run({"run", "--assets", kAssets, "--task", "ball", "--json"}));
  EXPECT_EQ(j.at("dropped"), false);
  EXPECT_EQ(j.at("warnings").at("nan_resets"), 0);
}

TEST_F(CliTest, KnobPowerGraspReportsContacts) {
  const json j = run_json(run({"run", "--assets", kAssets, "--task", "knob", "--pose", "power",
                               "--seconds", "1.5", "--json"}));
  int pushing = 0;
  for (const auto& [finger, force] : j.at("finger_forces").items())
    pushing += force.get<double>() > 1e-3;
  EXPECT_GE(pushing, 3);
  EXPECT_GT(j.at("grasp_quality").get<double>(), 0);
  EXPECT_FALSE(j.at("contacts").empty());
  EXPECT_EQ(j.at("steps"), 88);
  // The dial only turns: its position relative to the start stays put.
  for (const auto& x : j.at("object").at("position")) EXPECT_LT(std::abs(x.get<double>()), 1e-6);
}

// --chain optimises cycles one after another, each from where the last ended: the next
// cycle starts with the error the previous one left.
TEST_F(CliTest, OptimizeChainContinuesFromWhereTheLastCycleEnded) {
  const json j = run_json(run({"optimize", "--assets", kAssets, "--task", "ball", "--goal-quat",
                               "0.7071068,0.7071068,0,0", "--generations", "2", "--threads", "1",
                               "--chain", "3", "--json"}));
  const json& chain = j.at("chain");
  ASSERT_GE(chain.size(), 1u);
  ASSERT_LE(chain.size(), 3u);
  EXPECT_DOUBLE_EQ(chain[0].at("orientation_error_before").get<double>(), M_PI / 2);
  for (size_t c = 1; c < chain.size(); ++c) {
    EXPECT_DOUBLE_EQ(chain[c].at("orientation_error_before").get<double>(),
                     chain[c - 1].at("orientation_error_after").get<double>());
  }
  EXPECT_EQ(chain.back(), j.at("progress"));
}

TEST_F(CliTest, TextReportNamesTheTask) {
  const Outcome r = run({"run", "--assets", kAssets, "--task", "knob", "--seconds", "0.2"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("task knob: 12 steps", 0), 0u) << r.out;
}

}  // namespace
