// What drives the viewer's hand: the shipped policy by default, the task's fixed cycle when
// there is none or it is refused, policies chosen later, and goal changes reaching a policy at
// its next cycle.
#include "app/viewer/session/session.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/snapshot.h"
#include "policy/acting/policy_controller.h"
#include "policy/core/policy_state.h"
#include "policy/learning/learning_setup.h"

namespace fg::viewer {
namespace {

namespace fs = std::filesystem;

// A copy of the shipped assets without policies, so each test decides which exist.
class SessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fg_session_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const fs::path from = default_assets_dir();
    fs::create_directories(dir_ / "policies");
    for (const char* f : {"hand.json", "world.json", "poses.json"}) fs::copy(from / f, dir_ / f);
    fs::copy(from / "tasks", dir_ / "tasks", fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string policy_path(const std::string& name) const {
    return (dir_ / "policies" / name).string();
  }
  // A one-neighbour knob policy: action `below` while the dial is short of its goal, `above`
  // once it is past it.
  void write_knob_policy(const std::string& name, const ActionVector& below,
                         const ActionVector& above) const {
    const Assets assets = load_assets(dir_.string(), "knob");
    PolicyFile p;
    p.task = "knob";
    p.asset_hash = asset_hash(assets);
    p.basis = make_learning_setup(assets).basis;
    p.policy = KnnPolicy(1);
    PolicyState s;
    s.q = assets.start_pose();
    s.angle = -1;
    p.policy.add(s, 0, below);
    s.angle = 1;
    p.policy.add(s, 0, above);
    save_policy_file(policy_path(name), p);
  }
  static GaitPoses decoded(const Session& s, const ActionVector& a) {
    return decode_action(make_learning_setup(s.assets()).basis, s.assets().hand, a);
  }
  static bool same(const GaitPoses& a, const GaitPoses& b) {
    for (int i = 0; i < 3; ++i) {
      if (!a.pose[i].isApprox(b.pose[i], 1e-12)) return false;
    }
    return true;
  }

  fs::path dir_;
};

TEST_F(SessionTest, WithoutAShippedPolicyTheFixedCycleRunsTheController) {
  Session s(dir_.string(), "knob");
  EXPECT_FALSE(s.has_policy());
  EXPECT_EQ(s.driver_label(), Session::kFixedCycleLabel);
  EXPECT_NE(s.policy_error().find("no shipped policy for task knob"), std::string::npos);
  EXPECT_NE(s.policy_error().find("fingergait train --task knob"), std::string::npos);
  ASSERT_TRUE(s.episode().controller_active());
  const LearningSetup setup = make_learning_setup(s.assets());
  const GaitPoses expected = decode_action(setup.basis, s.assets().hand, setup.initial_action);
  EXPECT_TRUE(same(s.fixed_cycle(), expected));
  EXPECT_TRUE(same(s.episode().current_poses(), expected));
  // The real phase machine runs: phases change, and the plot samples follow it.
  bool changed = false;
  for (int i = 0; i < 300; ++i) {
    s.step();
    EXPECT_EQ(s.history().back().phase, s.episode().controller().phase);
    changed |= s.episode().controller().phase != Phase::kApproach;
  }
  EXPECT_TRUE(changed);
  EXPECT_NE(s.episode().controller().last_reason, TransitionReason::kNone);
  EXPECT_TRUE(same(s.episode().current_poses(), expected));
}

TEST_F(SessionTest, TheShippedPolicyDrivesByDefault) {
  const LearningSetup setup = [&] {
    const Assets a = load_assets(dir_.string(), "knob");
    return make_learning_setup(a);
  }();
  const ActionVector below = setup.initial_action;
  const ActionVector above = setup.initial_action + ActionVector::Constant(0.2);
  write_knob_policy("knob.json", below, above);
  Session s(dir_.string(), "knob");
  ASSERT_TRUE(s.has_policy()) << s.policy_error();
  EXPECT_EQ(s.policy_error(), "");
  EXPECT_EQ(s.driver_label(), "knob.json");
  EXPECT_EQ(s.policy_path(), policy_path("knob.json"));
  EXPECT_EQ(s.policy()->policy.size(), 2);
  // The dial starts at 0 and the default goal is +90 degrees: the dial is below its goal.
  EXPECT_TRUE(same(s.episode().current_poses(), decoded(s, below)));
}

TEST_F(SessionTest, ANewGoalReachesThePolicyAtTheNextCycle) {
  const Assets a = load_assets(dir_.string(), "knob");
  const ActionVector below = make_learning_setup(a).initial_action;
  const ActionVector above = below + ActionVector::Constant(0.2);
  write_knob_policy("knob.json", below, above);
  Session s(dir_.string(), "knob");
  ASSERT_TRUE(s.has_policy()) << s.policy_error();
  for (int i = 0; i < 5; ++i) s.step();
  Goal g = s.episode().goal();
  g.angle = -1.5;  // now the dial is above its goal
  s.set_goal(g);
  const int cycles = s.episode().controller().cycles;
  int steps = 0;
  while (s.episode().controller().cycles == cycles && steps < 2000) {
    // The running cycle keeps its poses until it ends.
    EXPECT_TRUE(same(s.episode().current_poses(), decoded(s, below))) << steps;
    s.step();
    ++steps;
  }
  ASSERT_GT(s.episode().controller().cycles, cycles) << "no cycle completed in 2000 steps";
  EXPECT_TRUE(same(s.episode().current_poses(), decoded(s, above)));
}

TEST_F(SessionTest, RefusedPoliciesKeepTheCurrentDriver) {
  write_knob_policy("knob.json", ActionVector::Zero(), ActionVector::Zero());
  std::ofstream(policy_path("broken.json")) << "{\"format\": ";
  Session s(dir_.string(), "ball");
  EXPECT_FALSE(s.has_policy());
  // A knob policy on the ball task: one line naming the file and the task.
  EXPECT_FALSE(s.load_policy(policy_path("knob.json")));
  EXPECT_FALSE(s.has_policy());
  EXPECT_EQ(s.driver_label(), Session::kFixedCycleLabel);
  EXPECT_NE(s.policy_error().find("knob.json"), std::string::npos);
  EXPECT_NE(s.policy_error().find("\"knob\""), std::string::npos);
  EXPECT_EQ(s.policy_error().find('\n'), std::string::npos);
  EXPECT_FALSE(s.load_policy(policy_path("broken.json")));
  EXPECT_NE(s.policy_error().find("broken.json"), std::string::npos);
  EXPECT_FALSE(s.load_policy(policy_path("missing.json")));
  EXPECT_NE(s.policy_error().find("missing.json"), std::string::npos);
  EXPECT_TRUE(s.episode().controller_active());

  // On the knob task the knob policy loads; a refused file then leaves it running.
  Session k(dir_.string(), "knob");
  ASSERT_TRUE(k.has_policy());
  EXPECT_FALSE(k.load_policy(policy_path("broken.json")));
  EXPECT_TRUE(k.has_policy());
  EXPECT_EQ(k.driver_label(), "knob.json");
  EXPECT_NE(k.policy_error(), "");
  k.use_fixed_cycle();
  EXPECT_EQ(k.policy_error(), "");
  EXPECT_FALSE(k.has_policy());
  EXPECT_EQ(k.policy(), nullptr);
  EXPECT_EQ(k.driver_label(), Session::kFixedCycleLabel);
  EXPECT_TRUE(same(k.episode().current_poses(), k.fixed_cycle()));
  EXPECT_TRUE(k.load_policy(policy_path("knob.json")));
  EXPECT_EQ(k.policy_error(), "");
}

TEST_F(SessionTest, ListsPolicyFilesOnly) {
  write_knob_policy("knob.json", ActionVector::Zero(), ActionVector::Zero());
  std::ofstream(policy_path("knob.json.curve.csv")) << "x\n";
  std::ofstream(policy_path("ball.json.checkpoint.json")) << "{}\n";
  Session s(dir_.string(), "knob");
  EXPECT_EQ(s.policy_files(), std::vector<std::string>{"knob.json"});
  std::ofstream(policy_path("ball.json")) << "{}\n";
  s.refresh_policy_files();
  EXPECT_EQ(s.policy_files(), (std::vector<std::string>{"ball.json", "knob.json"}));
  EXPECT_EQ(s.policy_file_path("ball.json"), policy_path("ball.json"));
}

TEST_F(SessionTest, ResetKeepsGoalAndDriver) {
  write_knob_policy("knob.json", ActionVector::Zero(), ActionVector::Zero());
  Session s(dir_.string(), "knob");
  Goal g = s.episode().goal();
  g.angle = 0.5;
  s.set_goal(g);
  for (int i = 0; i < 100; ++i) s.step();
  s.reset();
  EXPECT_TRUE(s.history().empty());
  EXPECT_EQ(s.episode().sim().time(), 0);
  EXPECT_EQ(s.episode().controller().phase, Phase::kApproach);
  EXPECT_EQ(s.episode().controller().cycles, 0);
  EXPECT_EQ(s.episode().goal().angle, 0.5);
  EXPECT_TRUE(s.has_policy());
}

// The ball task asks for online refinement (its "refine" section), the knob does not; with it
// on a planner serves the cycles, switched off the stored actions run from the next cycle on.
TEST(Session, TheBallPolicyIsRefinedOnlineUntilSwitchedOff) {
  const auto same = [](const GaitPoses& a, const GaitPoses& b) {
    return a.pose[0] == b.pose[0] && a.pose[1] == b.pose[1] && a.pose[2] == b.pose[2];
  };
  Session knob(default_assets_dir(), "knob");
  EXPECT_FALSE(knob.can_refine());
  EXPECT_FALSE(knob.refine_enabled());
  EXPECT_EQ(knob.planner(), nullptr);
  Session ball(default_assets_dir(), "ball");
  ASSERT_TRUE(ball.has_policy()) << ball.policy_error();
  ASSERT_TRUE(ball.refine_enabled());
  ASSERT_NE(ball.planner(), nullptr);
  EXPECT_EQ(ball.planner()->stats().cycles, 1);
  ball.set_refine_enabled(false);
  EXPECT_FALSE(ball.refine_enabled());
  EXPECT_EQ(ball.planner(), nullptr);
  EXPECT_TRUE(ball.has_policy());
  const Episode& e = ball.episode();
  const GaitPoses stored =
      policy_action_source(*ball.policy(), ball.assets().hand)(e.sim(), e.goal());
  EXPECT_TRUE(same(e.current_poses(), stored));
}

// The render loop never waits for the planner: with a search far bigger than a cycle, stepping
// the session crosses cycle boundaries while the plan is still in flight.
TEST(Session, SimulatedTimeAdvancesWhileAPlanIsInFlight) {
  Session ball(default_assets_dir(), "ball");
  ASSERT_NE(ball.planner(), nullptr);
  Goal far;
  far.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(1.3, Eigen::Vector3d::UnitX()));
  ball.set_goal(far);
  ball.reset();
  const RefineParams& r = ball.refine_params();
  const long full_search = 2 + r.neighbours + static_cast<long>(r.generations) * r.lambda;
  const int steps = 120;  // about six ball cycles
  for (int i = 0; i < steps; ++i) ball.step();
  EXPECT_NEAR(ball.episode().sim().time(), steps * ball.episode().sim().dt(), 1e-9);
  const PlannerStats s = ball.planner()->stats();
  EXPECT_GE(s.cycles, 3);
  // Waiting for each plan would have cost a full search per cycle.
  EXPECT_LT(s.rollouts, (s.cycles - 1) * full_search);
  EXPECT_EQ(s.planned + s.stored_better + s.fell_back, s.cycles);
}

TEST(Session, IsDeterministicWithTheShippedAssets) {
  for (const char* task : {"knob", "ball", "jar"}) {
    uint64_t hashes[2];
    for (uint64_t& h : hashes) {
      Session s(default_assets_dir(), task, PlannerClock::kBudgeted);
      for (int i = 0; i < 150; ++i) s.step();
      h = snapshot_hash(s.episode().sim().save());
    }
    EXPECT_EQ(hashes[0], hashes[1]) << task;
  }
}

}  // namespace
}  // namespace fg::viewer
