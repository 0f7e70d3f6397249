// Policy files: round trip, and each kind of corruption refused with a message naming it.
#include "policy/formats/policy_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "engine/asset_error.h"

namespace fg {
namespace {

namespace fs = std::filesystem;

class PolicyFileTest : public ::testing::Test {
 protected:
  PolicyFileTest() : assets(load_assets(FG_ASSETS_DIR, "ball")) {
    dir = fs::temp_directory_path() / ("fg_policy_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    file.task = "ball";
    file.asset_hash = asset_hash(assets);
    file.basis = build_pose_basis(assets.poses);
    for (int i = 0; i < 5; ++i) {
      PolicyState s;
      s.q.setConstant(0.1 * i);
      s.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * i, Eigen::Vector3d::UnitY()));
      s.position = Eigen::Vector3d(0.01 * i, -0.02, 1.0 / 3.0);
      file.policy.add(s, -0.123456789 * i, ActionVector::LinSpaced(0.1 * i, 1.0 / 7.0));
    }
  }
  ~PolicyFileTest() override { fs::remove_all(dir); }

  std::string path(const std::string& name) const { return (dir / name).string(); }
  std::string read(const std::string& p) const {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void write(const std::string& p, const std::string& text) const { std::ofstream(p) << text; }
  // The error message of loading `p`, or "" when it loads.
  std::string load_error(const std::string& p) const {
    try {
      load_policy_file(p, assets);
    } catch (const AssetError& e) {
      return e.what();
    }
    return "";
  }

  Assets assets;
  fs::path dir;
  PolicyFile file;
};

TEST_F(PolicyFileTest, RoundTripIsExact) {
  save_policy_file(path("p.json"), file);
  const PolicyFile back = load_policy_file(path("p.json"), assets);
  ASSERT_EQ(back.policy.size(), file.policy.size());
  for (int i = 0; i < file.policy.size(); ++i) {
    EXPECT_EQ(back.policy.stored_value(i), file.policy.stored_value(i));
    EXPECT_EQ(back.policy.stored_action(i), file.policy.stored_action(i));
    EXPECT_EQ(back.policy.state(i).q, file.policy.state(i).q);
    EXPECT_EQ(back.policy.state(i).position, file.policy.state(i).position);
    EXPECT_EQ(back.policy.state(i).rotation.coeffs(), file.policy.state(i).rotation.coeffs());
  }
  EXPECT_EQ(back.basis.components, file.basis.components);
  EXPECT_EQ(back.basis.mean, file.basis.mean);
  // Atomic write: no temporary file left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(PolicyFileTest, TruncatedFileIsRefused) {
  save_policy_file(path("p.json"), file);
  const std::string text = read(path("p.json"));
  write(path("t.json"), text.substr(0, text.size() / 2));
  const std::string e = load_error(path("t.json"));
  EXPECT_NE(e.find("t.json"), std::string::npos) << e;
  EXPECT_NE(e.find("invalid JSON"), std::string::npos) << e;
}

TEST_F(PolicyFileTest, WrongVersionIsRefused) {
  save_policy_file(path("p.json"), file);
  std::string text = read(path("p.json"));
  text.replace(text.find("fingergait-policy/2"), 19, "fingergait-policy/9");
  write(path("v.json"), text);
  const std::string e = load_error(path("v.json"));
  EXPECT_NE(e.find("format"), std::string::npos) << e;
  EXPECT_NE(e.find("fingergait-policy/9"), std::string::npos) << e;
}

TEST_F(PolicyFileTest, WrongAssetHashIsRefused) {
  file.asset_hash ^= 1;
  save_policy_file(path("h.json"), file);
  const std::string e = load_error(path("h.json"));
  EXPECT_NE(e.find("asset_hash"), std::string::npos) << e;
  EXPECT_NE(e.find("retrain"), std::string::npos) << e;
}

TEST_F(PolicyFileTest, NonFiniteNumbersAreRefused) {
  save_policy_file(path("p.json"), file);
  std::string text = read(path("p.json"));
  // JSON has no NaN: a writer that emits one produces null (nlohmann) or a bare NaN token.
  const size_t at = text.find("\"value\":") + 8;
  const size_t end = text.find_first_of(",}", at);
  for (const char* bad : {"null", "NaN", "\"nan\"", "1e999"}) {
    std::string t = text;
    t.replace(at, end - at, bad);
    write(path("n.json"), t);
    const std::string e = load_error(path("n.json"));
    EXPECT_FALSE(e.empty()) << bad;
    EXPECT_NE(e.find("n.json"), std::string::npos) << e;
  }
}

TEST_F(PolicyFileTest, PolicyOfAnotherTaskIsRefused) {
  file.task = "knob";
  save_policy_file(path("k.json"), file);
  const std::string e = load_error(path("k.json"));
  EXPECT_NE(e.find("task"), std::string::npos) << e;
}

CycleRecord test_record(double x) {
  CycleRecord r;
  r.q.setConstant(x);
  r.q_end.setConstant(-x);
  r.position = Eigen::Vector3d(0.001, 0.002, x / 100);
  r.rotation = Eigen::Vector3d(0.1, x, 0.3);
  r.shift = Eigen::Vector3d(-0.001, 0, 0.0005);
  for (JointVector& p : r.poses.pose) p.setConstant(x + 1);
  return r;
}

// The records come back as they were written; the scoring is the task file's, not the
// policy's (it can be tuned without retraining).
TEST_F(PolicyFileTest, RecordedCyclesRoundTripAndTakeTheirScoringFromTheTask) {
  file.library.add(test_record(0.25));
  file.library.add(test_record(0.5));
  save_policy_file(path("lib.json"), file);
  const PolicyFile back = load_policy_file(path("lib.json"), assets);
  ASSERT_EQ(back.library.size(), 2u);
  EXPECT_EQ(back.library.record(1).q, file.library.record(1).q);
  EXPECT_EQ(back.library.record(1).rotation, file.library.record(1).rotation);
  const CycleLibraryParams task = load_cycle_library_params(assets.task->config());
  EXPECT_EQ(back.library.params().k, task.k);
  EXPECT_EQ(back.library.params().distance_cost, task.distance_cost);
  // The records are in the cycles file beside the policy, which names it.
  EXPECT_TRUE(fs::exists(path("lib.cycles")));
  EXPECT_EQ(nlohmann::json::parse(read(path("lib.json")))["cycles"]["file"], "lib.cycles");
  // A policy file moved with its cycles file still loads.
  fs::create_directories(dir / "moved");
  fs::rename(path("lib.json"), path("moved/lib.json"));
  fs::rename(path("lib.cycles"), path("moved/lib.cycles"));
  EXPECT_EQ(load_policy_file(path("moved/lib.json"), assets).library.size(), 2u);
  remove_policy_file(path("moved/lib.json"));
  EXPECT_FALSE(fs::exists(path("moved/lib.json")) || fs::exists(path("moved/lib.cycles")));
}

TEST_F(PolicyFileTest, TheCyclesFileIsNamedBesideAnyPolicyName) {
  EXPECT_EQ(cycles_file_path("/a/ball.json"), "/a/ball.cycles");
  EXPECT_EQ(cycles_file_path("/a/ball.json.checkpoint.json"), "/a/ball.json.checkpoint.cycles");
  EXPECT_EQ(cycles_file_path("/a/ball"), "/a/ball.cycles");
  EXPECT_EQ(cycles_file_path("/a/ball.policy"), "/a/ball.policy.cycles");
}

// A cycles file missing, of another policy, or named outside the policy's folder is refused
// with a line naming the file and the field.
TEST_F(PolicyFileTest, AMissingOrMismatchedCyclesFileIsRefused) {
  file.library.add(test_record(0.25));
  save_policy_file(path("a.json"), file);
  file.library.add(test_record(0.5));
  save_policy_file(path("b.json"), file);
  const nlohmann::json a = nlohmann::json::parse(read(path("a.json")));

  fs::copy_file(path("b.cycles"), path("a.cycles"), fs::copy_options::overwrite_existing);
  EXPECT_NE(load_error(path("a.json")).find("cycles.bytes: the cycles file"), std::string::npos)
      << load_error(path("a.json"));
  nlohmann::json same_size = a;
  same_size["cycles"]["bytes"] = fs::file_size(path("b.cycles"));
  write(path("a.json"), same_size.dump());
  EXPECT_NE(load_error(path("a.json")).find("cycles.crc32"), std::string::npos)
      << load_error(path("a.json"));

  fs::remove(path("a.cycles"));
  write(path("a.json"), a.dump());
  EXPECT_NE(load_error(path("a.json")).find(path("a.cycles") + ": cannot open file (named by"),
            std::string::npos)
      << load_error(path("a.json"));

  nlohmann::json outside = a;
  outside["cycles"]["file"] = "../b.cycles";
  write(path("a.json"), outside.dump());
  EXPECT_NE(load_error(path("a.json")).find("cycles.file: expected the name of a file"),
            std::string::npos)
      << load_error(path("a.json"));

  // Records written inline (an older format).
  nlohmann::json inline_records = a;
  inline_records["cycles"] = {{"poses", nlohmann::json::array()},
                              {"records", nlohmann::json::array()}};
  write(path("a.json"), inline_records.dump());
  EXPECT_NE(load_error(path("a.json")).find("older format"), std::string::npos)
      << load_error(path("a.json"));
}

// A cycles file that cannot be written leaves neither file behind, nor a changed policy.
TEST_F(PolicyFileTest, AFailedWriteLeavesThePairAsItWas) {
  file.library.add(test_record(0.25));
  save_policy_file(path("p.json"), file);
  const std::string before = read(path("p.json"));
  fs::remove(path("p.cycles"));
  fs::create_directory(path("p.cycles"));  // a folder where the cycles file would go
  file.library.add(test_record(0.5));
  EXPECT_THROW(save_policy_file(path("p.json"), file), std::runtime_error);
  EXPECT_EQ(read(path("p.json")), before);
  EXPECT_TRUE(fs::is_directory(path("p.cycles")));
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(PolicyFileTest, RecordedCyclesNeedTheTasksLibrarySection) {
  const fs::path copy = dir / "assets";
  fs::create_directories(copy / "tasks");
  for (const char* f : {"hand.json", "world.json", "poses.json"})
    fs::copy_file(fs::path(FG_ASSETS_DIR) / f, copy / f);
  nlohmann::json task = assets.task->config().document;
  task.erase("library");
  write((copy / "tasks" / "ball.json").string(), task.dump(2));
  const Assets without = load_assets(copy.string(), "ball");
  file.library.add(test_record(0.25));
  save_policy_file(path("lib.json"), file);
  std::string e;
  try {
    load_policy_file(path("lib.json"), without);
  } catch (const AssetError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("cycles"), std::string::npos) << e;
  EXPECT_NE(e.find("\"library\" section"), std::string::npos) << e;
}

// The goal range and the hold tolerance are what is asked of a policy: changing them keeps
// its asset hash; changing what it learned from (the ball's mass) does not.
TEST_F(PolicyFileTest, TheAskedFieldsAreNotHashed) {
  const fs::path copy = dir / "asked";
  fs::create_directories(copy / "tasks");
  for (const char* f : {"hand.json", "world.json", "poses.json"})
    fs::copy_file(fs::path(FG_ASSETS_DIR) / f, copy / f);
  const auto hash_with = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json task = assets.task->config().document;
    edit(task);
    write((copy / "tasks" / "ball.json").string(), task.dump(2));
    return asset_hash(load_assets(copy.string(), "ball"));
  };
  const uint64_t shipped = asset_hash(assets);
  EXPECT_EQ(hash_with([](nlohmann::json&) {}), shipped);
  EXPECT_EQ(hash_with([](nlohmann::json& t) {
              t["goal"]["max_rotation"] = 1.0;
              t["goal"]["max_offset"] = 0.005;
              t["goal"]["palm_normal"] = {0, 1, 0};
              t["goal"]["default_quat"] = {1, 0, 0, 0};
              t["goal"]["default_pos"] = {0, 0, 0};
              t["controller"]["goal_tolerance_rotation"] = 0.3;
              t["controller"]["goal_tolerance_position"] = 0.005;
            }),
            shipped);
  // Nor when a hold ends and how the hand holds (rollouts end when a hold begins).
  EXPECT_EQ(hash_with([](nlohmann::json& t) {
              t["controller"]["resume_ratio"] = 3.0;
              t["controller"]["hold_in_place"] = true;
            }),
            shipped);
  EXPECT_NE(hash_with([](nlohmann::json& t) { t["object"]["mass"] = 0.07; }), shipped);
  EXPECT_NE(hash_with([](nlohmann::json& t) { t["goal"]["position_scale"] = 20.0; }), shipped);
}

}  // namespace
}  // namespace fg
