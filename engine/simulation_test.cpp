// The ODE world: the hand tracks commanded poses, joint signs agree with the kinematics, the
// knob turns only about its hinge under a grasp, the ball stays in a cupped hand and falls
// from a flat tipped one, and no task produces a non-finite state.

#include "engine/simulation.h"

#include <cmath>
#include <limits>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "engine/assets.h"
#include "engine/episode.h"
#include "engine/hand_kinematics.h"
#include "engine/tasks/ball.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

constexpr double kSettleSeconds = 1.5;

int steps_for(double seconds, const WorldConfig& w) {
  return static_cast<int>(std::lround(seconds / w.dt));
}

// Every body of the saved state is finite.
bool finite_state(const Simulation& sim) {
  const SimSnapshot s = sim.save();
  for (const BodyState& b : s.bodies) {
    for (double v : b.position) {
      if (!std::isfinite(v)) return false;
    }
    for (double v : b.quaternion) {
      if (!std::isfinite(v)) return false;
    }
    for (double v : b.linear_velocity) {
      if (!std::isfinite(v)) return false;
    }
    for (double v : b.angular_velocity) {
      if (!std::isfinite(v)) return false;
    }
  }
  return true;
}

// Fingertip of finger f in the hand frame, from the simulated distal segment.
Eigen::Vector3d simulated_tip(const Simulation& sim, int f) {
  const double length = sim.hand().fingers[f].segments[2].length;
  return sim.hand_to_world().inverse() * (sim.segment_pose(f, 2) * Eigen::Vector3d(length, 0, 0));
}

// Angle (rad) of the rotation between a and b, accurate for small angles.
double small_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2 * std::asin(std::min(1.0, d.vec().norm()));
}

// Gravity torque about each joint axis of finger f at the current state, in the sense that
// increases that joint's angle: sum over the distal segments of (c - p) x (m g) . axis.
Eigen::Vector4d gravity_torques(const Simulation& sim, const WorldConfig& world, int f) {
  const HandModel& h = sim.hand();
  const Eigen::Vector3d g(0, 0, -world.gravity);
  std::array<Eigen::Vector3d, kSegmentsPerFinger> com, anchor, flex_axis;
  for (int s = 0; s < kSegmentsPerFinger; ++s) {
    const Eigen::Isometry3d frame = sim.segment_pose(f, s);
    com[s] = frame * Eigen::Vector3d(h.fingers[f].segments[s].length / 2, 0, 0);
    anchor[s] = frame.translation();
    flex_axis[s] = frame.linear() * -Eigen::Vector3d::UnitY();  // flexion turns +x toward +z
  }
  auto torque = [&](int first, const Eigen::Vector3d& p, const Eigen::Vector3d& axis) {
    double t = 0;
    for (int s = first; s < kSegmentsPerFinger; ++s) {
      t += (com[s] - p).cross(h.fingers[f].segments[s].mass * g).dot(axis);
    }
    return t;
  };
  const Eigen::Vector3d abd_axis =
      sim.hand_to_world().linear() * finger_base_rotation(h.fingers[f]) * Eigen::Vector3d::UnitZ();
  return Eigen::Vector4d(torque(0, anchor[0], flex_axis[0]), torque(0, anchor[0], abd_axis),
                         torque(1, anchor[1], flex_axis[1]), torque(2, anchor[2], flex_axis[2]));
}

class SimulationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    knob_ = new Assets(load_assets(kAssets, "knob"));
    ball_ = new Assets(load_assets(kAssets, "ball"));
  }
  static void TearDownTestSuite() {
    delete knob_;
    delete ball_;
  }
  static Assets* knob_;
  static Assets* ball_;
};
Assets* SimulationTest::knob_ = nullptr;
Assets* SimulationTest::ball_ = nullptr;

TEST_F(SimulationTest, SetHandPoseThenJointAnglesRoundTrips) {
  for (const Assets* a : {knob_, ball_}) {
    Simulation sim(a->hand, a->world, *a->task, a->start_pose());
    std::vector<JointVector> poses;
    for (const auto& p : a->poses.poses) poses.push_back(p.second);
    // And random poses anywhere inside the limits.
    std::mt19937_64 rng(11);
    const JointVector lo = a->hand.lower_limits(), hi = a->hand.upper_limits();
    for (int k = 0; k < 20; ++k) {
      JointVector q;
      for (int i = 0; i < kNumJoints; ++i) q[i] = lo[i] + (hi[i] - lo[i]) * uniform01(rng);
      poses.push_back(q);
    }
    for (const JointVector& q : poses) {
      sim.set_hand_pose(q);
      EXPECT_LT((sim.joint_angles() - q).cwiseAbs().maxCoeff(), 1e-6);
      EXPECT_EQ(sim.targets(), q);
      EXPECT_EQ(sim.joint_velocities(), JointVector::Zero());
      // The bodies sit where the kinematics put them.
      for (int f = 0; f < kNumFingers; ++f) {
        const FingerFrames frames = finger_frames(a->hand, f, q);
        for (int s = 0; s < kSegmentsPerFinger; ++s) {
          const Eigen::Isometry3d expected = sim.hand_to_world() * frames.segment[s];
          EXPECT_LT((sim.segment_pose(f, s).matrix() - expected.matrix()).cwiseAbs().maxCoeff(),
                    1e-12);
        }
      }
    }
  }
}

TEST_F(SimulationTest, SetTargetsClampsToTheLimits) {
  Simulation sim(knob_->hand, knob_->world, *knob_->task, knob_->start_pose());
  sim.set_targets(JointVector::Constant(5.0));
  EXPECT_EQ(sim.targets(), knob_->hand.upper_limits());
  sim.set_targets(JointVector::Constant(-5.0));
  EXPECT_EQ(sim.targets(), knob_->hand.lower_limits());
}

// Without gravity the implicit PD reaches the commanded pose: every joint within 1e-4 rad
// after 1.5 s (the bound is 0.02 rad), for poses that do not touch the knob.
TEST_F(SimulationTest, SettlesToACommandedPoseWithoutGravity) {
  WorldConfig world = knob_->world;
  world.gravity = 0;
  for (const char* pose : {"open", "relaxed"}) {
    SCOPED_TRACE(pose);
    Simulation sim(knob_->hand, world, *knob_->task, knob_->start_pose());
    const JointVector target = knob_->poses.get(pose);
    sim.set_targets(target);
    // As `run --pose` does: from the start pose (which touches the dial), then the pose; the
    // fingers are off the knob for the last half second.
    const int steps = steps_for(kSettleSeconds, world);
    for (int i = 0; i < steps; ++i) {
      sim.step();
      if (i >= steps - steps_for(0.5, world)) {
        ASSERT_TRUE(sim.contacts().empty()) << "step " << i;
      }
    }
    EXPECT_LT((sim.joint_angles() - target).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_LT(sim.joint_velocities().cwiseAbs().maxCoeff(), 1e-3);
  }
}

// With gravity (knob task: palm down) each joint sags by its static deflection tau_g / kp
// (up to 0.043 rad at the middle MCP with kp = 0.4), so the 0.02 rad cannot hold
// here; instead each joint's error must match that prediction within 1e-4 rad (measured
// < 1e-5), and the whole pose must be within 0.06 rad.
TEST_F(SimulationTest, SettlesToACommandedPoseUnderGravityByTheStaticDeflection) {
  const Assets& a = *knob_;
  for (const char* pose : {"open", "relaxed"}) {
    SCOPED_TRACE(pose);
    Simulation sim(a.hand, a.world, *a.task, a.start_pose());
    const JointVector target = a.poses.get(pose);
    sim.set_targets(target);
    // From the start pose; no contacts for the last half second.
    const int steps = steps_for(kSettleSeconds, a.world);
    for (int i = 0; i < steps; ++i) {
      sim.step();
      if (i >= steps - steps_for(0.5, a.world)) {
        ASSERT_TRUE(sim.contacts().empty()) << "step " << i;
      }
    }
    const JointVector q = sim.joint_angles();
    EXPECT_LT((q - target).cwiseAbs().maxCoeff(), 0.06);
    EXPECT_LT(sim.joint_velocities().cwiseAbs().maxCoeff(), 1e-3);
    for (int f = 0; f < kNumFingers; ++f) {
      const Eigen::Vector4d tau = gravity_torques(sim, a.world, f);
      for (int j = 0; j < kJointsPerFinger; ++j) {
        const int i = f * kJointsPerFinger + j;
        const double predicted = tau[j] / a.hand.joint(i).stiffness;
        EXPECT_NEAR(q[i] - target[i], predicted, 1e-4) << joint_name(i);
      }
    }
  }
}

// Positive flexion moves the fingertip toward the palmar side (+z of the hand frame; for the
// thumb, +z of its base frame), both in the kinematics and in the simulated bodies, and the
// simulated joint angles read positive.
TEST_F(SimulationTest, FlexionSignsAgreeWithTheKinematics) {
  WorldConfig world = knob_->world;
  world.gravity = 0;
  const Assets& a = *knob_;
  Simulation open(a.hand, world, *a.task, a.poses.get("open"));
  Simulation flexed(a.hand, world, *a.task, a.poses.get("open"));
  const JointVector target = a.poses.get("relaxed");
  flexed.set_targets(target);
  for (int i = 0; i < steps_for(kSettleSeconds, world); ++i) {
    open.step();
    flexed.step();
  }
  const JointVector q = flexed.joint_angles();
  for (int f = 0; f < kNumFingers; ++f) {
    SCOPED_TRACE(kFingerNames[f]);
    for (int j : {0, 2, 3}) {
      const int i = f * kJointsPerFinger + j;
      if (target[i] > 0.1) {
        EXPECT_GT(q[i], 0.5 * target[i]) << joint_name(i);
      }
    }
    // The simulated tip is where the kinematics put it for the simulated angles.
    const Eigen::Vector3d tip = simulated_tip(flexed, f);
    EXPECT_LT((tip - fingertip(a.hand, f, q)).norm(), 1e-4);
    // And it has moved palmward from the open hand's tip.
    const Eigen::Matrix3d base = finger_base_rotation(a.hand.fingers[f]);
    const double palmward = (base.transpose() * (tip - simulated_tip(open, f))).z();
    EXPECT_GT(palmward, 0.01);
    if (f != kThumb) {
      EXPECT_GT(tip.z() - simulated_tip(open, f).z(), 0.01);
    }
  }
}

// One joint at a time: +0.5 rad on a single flexion joint turns that finger's tip toward +z
// of the finger base frame.
TEST_F(SimulationTest, SingleJointFlexionSign) {
  WorldConfig world = knob_->world;
  world.gravity = 0;
  const Assets& a = *knob_;
  for (int i : {0, 2, 3, 6, 14, 16, 18, 19}) {
    SCOPED_TRACE(joint_name(i));
    const int f = i / kJointsPerFinger;
    Simulation sim(a.hand, world, *a.task, a.poses.get("open"));
    const Eigen::Vector3d before = simulated_tip(sim, f);
    JointVector target = a.poses.get("open");
    target[i] = 0.5;
    sim.set_targets(target);
    for (int k = 0; k < steps_for(kSettleSeconds, world); ++k) sim.step();
    EXPECT_NEAR(sim.joint_angles()[i], 0.5, 1e-3);
    const Eigen::Matrix3d base = finger_base_rotation(a.hand.fingers[f]);
    EXPECT_GT((base.transpose() * (simulated_tip(sim, f) - before)).z(), 0.005);
  }
}

TEST_F(SimulationTest, NoNanInTenSecondsOfAnyTask) {
  for (const Assets* a : {knob_, ball_}) {
    for (const std::string& pose : {a->task->config().start_pose, std::string("power")}) {
      SCOPED_TRACE(a->task->name() + " " + pose);
      Simulation sim(a->hand, a->world, *a->task, a->start_pose());
      sim.set_targets(a->poses.get(pose));
      for (int i = 0; i < steps_for(10.0, a->world); ++i) {
        ASSERT_EQ(sim.step(), StepStatus::kOk) << "step " << i;
        ASSERT_TRUE(finite_state(sim)) << "step " << i;
        ASSERT_TRUE(sim.joint_angles().allFinite());
        ASSERT_TRUE(std::isfinite(sim.grasp_quality()));
      }
      EXPECT_EQ(sim.warnings().nan_resets, 0);
      EXPECT_NEAR(sim.time(), steps_for(10.0, a->world) * a->world.dt, 1e-9);
      EXPECT_EQ(sim.steps(), steps_for(10.0, a->world));
    }
  }
}

// Closing the hand on the knob: start pose, then "power" for 1.5 s.
TEST_F(SimulationTest, PowerGraspOnTheKnob) {
  const Assets& a = *knob_;
  Simulation sim(a.hand, a.world, *a.task, a.start_pose());
  sim.set_targets(a.poses.get("power"));
  const Eigen::Vector3d axis = a.task->angle_goal()->axis;
  double max_offset = 0, max_off_axis = 0;
  for (int i = 0; i < steps_for(kSettleSeconds, a.world); ++i) {
    sim.step();
    const ObjectState s = sim.object_state();
    max_offset = std::max(max_offset, s.position.norm());
    // Hand-frame orientation is the hinge rotation by the unwrapped angle.
    max_off_axis = std::max(
        max_off_axis,
        small_angle_between(Eigen::Quaterniond(Eigen::AngleAxisd(s.angle, axis)), s.orientation));
  }
  // The hinge holds the dial in place and only lets it turn about its axis. The grasp turns
  // the dial a little (0.06 rad measured), so the axis check also tests the angle's sign.
  EXPECT_LT(max_offset, 1e-6);
  EXPECT_LT(max_off_axis, 1e-6);
  EXPECT_GT(std::abs(sim.object_state().angle), 0.01);
  // World-frame check of the same: the dial's local z stays on the hinge axis.
  const Eigen::Vector3d world_axis = sim.hand_to_world().linear() * axis;
  EXPECT_LT((sim.object_pose().linear().col(2) - world_axis).norm(), 1e-6);

  // At least three fingers push on the knob.
  std::set<int> pushing;
  for (const Contact& c : sim.contacts()) {
    EXPECT_TRUE(c.force.allFinite());
    EXPECT_NEAR(c.normal.norm(), 1, 1e-9);
    if (c.finger != kPalm && c.force.norm() > 1e-3) pushing.insert(c.finger);
  }
  EXPECT_GE(pushing.size(), 3u);
  int fingers_with_force = 0;
  for (double f : sim.finger_forces()) fingers_with_force += f > 1e-3;
  EXPECT_GE(fingers_with_force, 3);
  EXPECT_GT(sim.grasp_quality(), 0);
  EXPECT_EQ(sim.warnings().nan_resets, 0);
}

// The contact normal is the push on the object: it points from the contact into the object.
TEST_F(SimulationTest, ContactNormalsPointIntoTheObject) {
  const Assets& a = *knob_;
  Simulation sim(a.hand, a.world, *a.task, a.start_pose());
  sim.set_targets(a.poses.get("power"));
  for (int i = 0; i < steps_for(kSettleSeconds, a.world); ++i) sim.step();
  ASSERT_FALSE(sim.contacts().empty());
  const Eigen::Vector3d center = sim.object_pose().translation();
  for (const Contact& c : sim.contacts()) {
    EXPECT_GT(c.normal.dot(center - c.position), 0);
    // The force on the object has a positive normal part (contacts only push).
    EXPECT_GT(c.force.dot(c.normal), 0);
  }
}

// The ball resting in the cupped hand stays there for 10 s.
TEST_F(SimulationTest, BallStaysInTheCuppedHand) {
  const Assets& a = *ball_;
  ASSERT_EQ(a.task->config().start_pose, "cup");
  Episode episode(a, a.task->default_goal());
  episode.set_targets(a.poses.get("cup"));
  double max_distance = 0;
  for (int i = 0; i < steps_for(10.0, a.world); ++i) {
    episode.step();
    max_distance = std::max(max_distance, episode.sim().object_state().position.norm());
  }
  EXPECT_FALSE(episode.stats().dropped);
  EXPECT_FALSE(a.task->dropped(episode.sim().object_state()));
  EXPECT_LT(max_distance, dynamic_cast<const BallTask&>(*a.task).settings().drop_distance);
  EXPECT_FALSE(episode.sim().object_on_floor());
  EXPECT_FALSE(episode.sim().contacts().empty());
}

// Opening the hand flat and tipping it 35 degrees more fingers-down drops the ball.
TEST_F(SimulationTest, BallFallsFromAFlatTippedHand) {
  TaskConfig config = ball_->task->config();
  // World pitch about +y turns the fingers (+x) downward.
  config.hand_to_world.linear() =
      Eigen::AngleAxisd(35 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      config.hand_to_world.linear();
  EXPECT_LT((config.hand_to_world.linear() * Eigen::Vector3d::UnitX()).z(),
            -std::sin(45 * M_PI / 180));
  Assets a = load_assets(kAssets, "ball");
  a.task = std::make_unique<BallTask>(config);
  Episode episode(a, a.task->default_goal());
  episode.set_targets(a.poses.get("flat_spread"));
  for (int i = 0; i < steps_for(3.0, a.world); ++i) episode.step();
  EXPECT_TRUE(episode.stats().dropped);
  EXPECT_GT(episode.stats().drop_time, 0);
  EXPECT_LT(episode.stats().drop_time, 3.0);
  EXPECT_TRUE(a.task->dropped(episode.sim().object_state()));
  // Reset brings the ball back into the hand and clears the statistics.
  episode.reset();
  EXPECT_FALSE(episode.stats().dropped);
  EXPECT_FALSE(a.task->dropped(episode.sim().object_state()));
}

// The shipped ball task already drops the ball when the hand is held flat.
TEST_F(SimulationTest, BallFallsFromTheShippedHandHeldFlat) {
  const Assets& a = *ball_;
  Episode episode(a, a.task->default_goal());
  episode.set_targets(a.poses.get("flat_spread"));
  for (int i = 0; i < steps_for(10.0, a.world); ++i) episode.step();
  EXPECT_TRUE(episode.stats().dropped);
}

// Soft skin (rolling resistance rho, task data) against the closed form: a ball of radius r
// on a flat palm tilted by theta stays put iff rho * N >= m g sin(theta) * r, i.e.
// tan(theta) <= rho / r; with rigid contacts it rolls at any tilt.
TEST_F(SimulationTest, SoftSkinHoldsABallBelowTheClosedFormTilt) {
  const TaskConfig& shipped = ball_->task->config();
  const double rho = ball_->task->contact_resistance().rolling, r = shipped.object_radius;
  ASSERT_GT(rho, 0);
  const double critical = std::atan(rho / r);
  auto drift_on_flat_palm = [&](double tilt, double rolling) {
    TaskConfig config = shipped;
    config.document["object"]["rolling_resistance"] = rolling;
    config.hand_to_world.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).matrix();
    // On the middle of the palm, clear of the fingers.
    config.object_position = Eigen::Vector3d(0, 0, ball_->hand.palm_half_extents.z() + r + 1e-4);
    const BallTask task(config);
    Simulation sim(ball_->hand, ball_->world, task, ball_->poses.get("flat_spread"));
    sim.set_targets(ball_->poses.get("flat_spread"));
    for (int i = 0; i < steps_for(0.3, ball_->world); ++i) sim.step();
    const Eigen::Vector3d settled = sim.object_state().position;
    for (int i = 0; i < steps_for(1.0, ball_->world); ++i) sim.step();
    return (sim.object_state().position - settled).norm();
  };
  EXPECT_LT(drift_on_flat_palm(0.8 * critical, rho), 5e-4) << "soft skin below the critical tilt";
  EXPECT_GT(drift_on_flat_palm(1.25 * critical, rho), 5e-3) << "soft skin above the critical tilt";
  EXPECT_GT(drift_on_flat_palm(0.8 * critical, 0), 5e-3) << "rigid contact below the critical tilt";
}

TEST_F(SimulationTest, TimeAndStepsCount) {
  Simulation sim(knob_->hand, knob_->world, *knob_->task, knob_->start_pose());
  EXPECT_EQ(sim.steps(), 0);
  EXPECT_EQ(sim.time(), 0);
  for (int i = 0; i < 10; ++i) sim.step();
  EXPECT_EQ(sim.steps(), 10);
  EXPECT_NEAR(sim.time(), 10 * knob_->world.dt, 1e-12);
  EXPECT_DOUBLE_EQ(sim.dt(), 0.017);
}

// A blown-up state is detected, counted and reset to the start, never stepped on as garbage.
TEST_F(SimulationTest, BlownUpStateIsDetectedAndReset) {
  for (Assets* a : {knob_, ball_}) {
    Simulation sim(a->hand, a->world, *a->task, a->start_pose());
    for (int i = 0; i < 5; ++i) ASSERT_EQ(sim.step(), StepStatus::kOk);
    SimSnapshot bad = sim.save();
    bad.bodies[3].linear_velocity[1] = 1e6;  // finite, but an explosion
    bad.bodies[7].angular_velocity[2] = 1e5;
    sim.restore(bad);
    EXPECT_EQ(sim.step(), StepStatus::kResetAfterNaN) << a->task->name();
    EXPECT_EQ(sim.warnings().nan_resets, 1);
    EXPECT_EQ(snapshot_hash(sim.save()), snapshot_hash(sim.initial_snapshot()));
    EXPECT_TRUE(sim.joint_angles().allFinite());
    // And it keeps running normally from there.
    for (int i = 0; i < 20; ++i) EXPECT_EQ(sim.step(), StepStatus::kOk);
    EXPECT_EQ(sim.warnings().nan_resets, 1);
  }
}

TEST_F(SimulationTest, NonFiniteSnapshotIsRefused) {
  Simulation sim(knob_->hand, knob_->world, *knob_->task, knob_->start_pose());
  sim.step();
  const uint64_t before = snapshot_hash(sim.save());
  SimSnapshot bad = sim.save();
  bad.bodies[3].angular_velocity[1] = std::nan("");
  EXPECT_THROW(sim.restore(bad), std::invalid_argument);
  bad = sim.save();
  bad.targets[4] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(sim.restore(bad), std::invalid_argument);
  EXPECT_EQ(snapshot_hash(sim.save()), before);
}

// The episode resets its statistics and controller with the simulation.
TEST_F(SimulationTest, EpisodeRestartsAfterANanReset) {
  Episode episode(*knob_, knob_->task->default_goal());
  episode.set_targets(knob_->poses.get("power"));
  for (int i = 0; i < 60; ++i) episode.step();
  ASSERT_GT(episode.stats().max_grasp_quality, 0);
  SimSnapshot bad = episode.sim().save();
  bad.bodies[kNumSegments].position[0] = 5e3;  // the object flung a few kilometres away
  episode.sim().restore(bad);
  EXPECT_EQ(episode.step(), StepStatus::kResetAfterNaN);
  EXPECT_EQ(episode.stats().max_grasp_quality, 0);
  EXPECT_EQ(episode.sim().time(), 0);
}

}  // namespace
}  // namespace fg
