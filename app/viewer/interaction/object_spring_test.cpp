// The object pull (Ctrl+right-drag): where a ray grabs the ball and the knob, the spring's force
// against its closed form and its clamp, and pulls through a headless session.
#include "app/viewer/interaction/object_spring.h"

#include <cmath>

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "app/viewer/session/scene.h"
#include "app/viewer/session/session.h"

namespace fg::viewer {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kDt = 0.017;

PullObject ball_object() {
  PullObject o;
  o.radius = 0.033;
  o.mass = 0.06;
  return o;
}

PullObject knob_object() {
  PullObject o;
  o.hinged = true;
  o.radius = 0.03;
  o.height = 0.03;
  o.mass = 0.1;
  o.friction_torque = 0.03;
  return o;
}

Isometry3d pose_at(const Vector3d& centre) {
  Isometry3d p = Isometry3d::Identity();
  p.linear() = Eigen::AngleAxisd(0.6, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  p.translation() = centre;
  return p;
}

TEST(ObjectSpring, GrabsTheBallWhereTheRayEntersIt) {
  const PullObject object = ball_object();
  const double r = object.radius;
  const Vector3d centre(0.05, 0.02, 0.3);
  const Isometry3d pose = pose_at(centre);
  // A ray passing h from the centre enters it at depth sqrt(r^2 - h^2) before the closest point.
  const Vector3d dir = Vector3d(1, -0.5, -0.2).normalized();
  const Vector3d side = dir.cross(Vector3d::UnitZ()).normalized();
  const double h = 0.6 * r;
  const Ray ray{centre - 0.4 * dir + h * side, dir};
  const auto pull = start_pull(ray, object, pose);
  ASSERT_TRUE(pull);
  const Vector3d expected = centre + h * side - std::sqrt(r * r - h * h) * dir;
  EXPECT_LT((pull->grab_point(pose) - expected).norm(), 1e-12);
  EXPECT_LT((pull->local_point - pose.inverse() * expected).norm(), 1e-12);
  EXPECT_LT((pull->target - expected).norm(), 1e-12);
  // The target's plane goes through the grab point and faces the camera.
  EXPECT_LT((pull->plane_point - expected).norm(), 1e-12);
  EXPECT_LT((pull->plane_normal - dir).norm(), 1e-12);
  // The grab point rides with the ball.
  Isometry3d moved = pose;
  moved.translation() += Vector3d(0.01, 0, 0);
  moved.linear() = Eigen::AngleAxisd(1.0, Vector3d::UnitZ()) * pose.linear();
  EXPECT_NEAR((pull->grab_point(moved) - moved.translation()).norm(), r, 1e-12);
  // Passing just outside misses.
  const Ray miss{centre - 0.4 * dir + 1.01 * r * side, dir};
  EXPECT_FALSE(start_pull(miss, object, pose));
}

TEST(ObjectSpring, GrabsTheKnobOnItsCapAndItsSide) {
  const PullObject object = knob_object();
  const double r = object.radius, half = object.height / 2;
  const Isometry3d pose = pose_at(Vector3d(0.1, 0, 0.2));
  const Vector3d axis = pose.linear().col(2), across = pose.linear().col(0);
  const Vector3d c = pose.translation();
  // Down the axis, off centre: onto the cap.
  const Ray down{c + 0.5 * r * across + 0.3 * axis, -axis};
  const auto cap = intersect_object(down, object, pose);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(*cap, 0.3 - half, 1e-12);
  // Square to the axis: onto the side.
  const Ray in{c + 0.3 * across + 0.2 * half * axis, -across};
  const auto side = intersect_object(in, object, pose);
  ASSERT_TRUE(side);
  EXPECT_NEAR(*side, 0.3 - r, 1e-12);
  // Past the rim, beyond the cap, and the eye inside.
  EXPECT_FALSE(intersect_object(Ray{c + 1.1 * r * across + 0.3 * axis, -axis}, object, pose));
  EXPECT_FALSE(intersect_object(Ray{c + 0.3 * across + 1.1 * half * axis, -across}, object, pose));
  EXPECT_EQ(*intersect_object(Ray{c, across}, object, pose), 0);
  // Slanted rays from above and outside: through the side just below the cap's edge, or
  // starting higher, onto the cap just inside it.
  const Vector3d slant = (-across - 0.2 * axis).normalized();
  const Ray low{c + 0.1 * across + (half + 0.01) * axis, slant};
  const auto t_low = intersect_object(low, object, pose);
  ASSERT_TRUE(t_low);
  const Vector3d p_low = pose.inverse() * low.at(*t_low);
  EXPECT_NEAR(std::hypot(p_low.x(), p_low.y()), r, 1e-12);
  EXPECT_NEAR(p_low.z(), half - 0.004, 1e-12);
  const Ray high{c + 0.1 * across + (half + 0.018) * axis, slant};
  const auto t_high = intersect_object(high, object, pose);
  ASSERT_TRUE(t_high);
  const Vector3d p_high = pose.inverse() * high.at(*t_high);
  EXPECT_NEAR(std::hypot(p_high.x(), p_high.y()), 0.01, 1e-12);
  EXPECT_NEAR(p_high.z(), half, 1e-12);
}

TEST(ObjectSpring, TheTargetFollowsTheCursorInThePlaneFacingTheCamera) {
  const PullObject object = ball_object();
  const Isometry3d pose = pose_at(Vector3d(0, 0, 0.3));
  const Vector3d eye(0.4, -0.1, 0.45);
  auto pull = start_pull(Ray{eye, (pose.translation() - eye).normalized()}, object, pose);
  ASSERT_TRUE(pull);
  const Vector3d aim = pose.translation() + Vector3d(0.02, 0.05, 0.04);
  const Ray ray{eye, (aim - eye).normalized()};
  move_pull(*pull, ray);
  EXPECT_NEAR((pull->target - pull->plane_point).dot(pull->plane_normal), 0, 1e-12);
  EXPECT_NEAR((pull->target - eye).cross(ray.direction).norm(), 0, 1e-12);
  // A ray away from the plane leaves the target where it was.
  const Vector3d before = pull->target;
  move_pull(*pull, Ray{eye, -ray.direction});
  EXPECT_EQ(pull->target, before);
}

TEST(ObjectSpring, TheBallsSpringIsItsMassAlongTheRadiusAndLessAcross) {
  const PullObject object = ball_object();
  const double m = object.mass, r = object.radius;
  const SpringParams params;
  const double w = params.omega;  // 25 rad/s is within the stability bound at 17 ms
  ASSERT_LT(w * kDt, params.max_omega_dt);
  ObjectMotion motion;
  motion.pose = pose_at(Vector3d(0, 0, 0.3));
  const Vector3d u = Vector3d(1, 1, 0).normalized(), across = Vector3d(0, 0, 1);
  ObjectPull pull;
  pull.local_point = motion.pose.linear().transpose() * (r * u);
  const Vector3d grab = pull.grab_point(motion.pose);
  const auto force = [&](const Vector3d& stretch) {
    pull.target = grab + stretch;
    return pull_force(pull, object, motion, kDt, params);
  };
  // Along the radius the whole mass follows: F = m w^2 s.
  EXPECT_LT((force(0.01 * u) - m * w * w * 0.01 * u).norm(), 1e-12);
  // Across it the ball also turns, 1/m + r^2/I = 3.5/m for a solid sphere: F = m/3.5 w^2 s.
  EXPECT_LT((force(0.01 * across) - m / 3.5 * w * w * 0.01 * across).norm(), 1e-12);
  // Anything else is the sum of the two (same direction, a closed-form size).
  const Vector3d s = 0.01 * u + 0.02 * across;
  const Vector3d f = force(s);
  EXPECT_LT((f - (m * w * w * 0.01 * u + m / 3.5 * w * w * 0.02 * across)).norm(), 1e-12);
  EXPECT_GT(f.dot(s), 0);
  // Damping of the grab point's velocity, critical: -2 w m v along the radius.
  pull.target = grab;
  motion.linear_velocity = 0.1 * u;
  EXPECT_LT((pull_force(pull, object, motion, kDt, params) + 2 * w * m * 0.1 * u).norm(), 1e-12);
  // Spin moves the grab point too, across the radius: w x o.
  motion.linear_velocity.setZero();
  motion.angular_velocity = Vector3d(0, 0, 2.0);
  const Vector3d v = motion.angular_velocity.cross(r * u);
  EXPECT_LT((pull_force(pull, object, motion, kDt, params) + 2 * w * m / 3.5 * v).norm(), 1e-12);
  // Long steps lower omega to keep the explicit step stable.
  motion.angular_velocity.setZero();
  pull.target = grab + 0.01 * u;
  const double slow = params.max_omega_dt / 0.05;
  EXPECT_LT((pull_force(pull, object, motion, 0.05, params) - m * slow * slow * 0.01 * u).norm(),
            1e-12);
}

TEST(ObjectSpring, TheKnobsSpringTurnsItAndCarriesTheHingeFriction) {
  const PullObject object = knob_object();
  const double m = object.mass, r = object.radius;
  const SpringParams params;
  const double w = params.omega;
  ObjectMotion motion;
  motion.pose = pose_at(Vector3d(0.1, 0, 0.2));
  const Vector3d axis = motion.pose.linear().col(2);
  const Vector3d out = motion.pose.linear().col(0), tangent = axis.cross(out);
  ObjectPull pull;
  pull.local_point = Vector3d(r, 0, 0.01);  // on the side, off the middle
  const Vector3d grab = pull.grab_point(motion.pose);
  const auto force = [&](const Vector3d& stretch) {
    pull.target = grab + stretch;
    return pull_force(pull, object, motion, kDt, params);
  };
  // Along the tangent: the inertia about the hinge over the lever squared, I = m r^2 / 2, plus
  // the friction torque over the lever ramping in with the stretch.
  const double s = 0.004;
  const Vector3d expected =
      (0.5 * m * w * w * s + object.friction_torque / r * std::tanh(s / params.friction_ramp)) *
      tangent;
  EXPECT_LT((force(s * tangent) - expected).norm(), 1e-12);
  EXPECT_LT((force(-s * tangent) + expected).norm(), 1e-12);
  // The hinge takes pulls along the lever and the axis: no force.
  EXPECT_LT(force(0.01 * out).norm(), 1e-12);
  EXPECT_LT(force(0.01 * axis).norm(), 1e-12);
  // The feed-forward never exceeds the friction: with no stretch nothing at all.
  EXPECT_LT(force(Vector3d::Zero()).norm(), 1e-12);
  EXPECT_LT(force(1e-4 * tangent).norm() * r, object.friction_torque);
  // Damping the rim's speed: -2 w (I / r^2) v.
  pull.target = grab;
  motion.angular_velocity = 3.0 * axis;
  EXPECT_LT(
      (pull_force(pull, object, motion, kDt, params) + 2 * w * 0.5 * m * 3.0 * r * tangent).norm(),
      1e-12);
}

PullObject box_object() {
  PullObject o;
  o.box_size = Vector3d(0.04, 0.05, 0.03);
  o.radius = 0.5 * o.box_size.norm();
  o.mass = 0.06;
  return o;
}

TEST(ObjectSpring, GrabsTheBoxOnTheFaceTheRayMeets) {
  const PullObject object = box_object();
  const Isometry3d pose = pose_at(Vector3d(0.05, 0.02, 0.3));
  // Straight down the box's local -z, off centre: it enters the +z face at that point.
  const Vector3d on_face(0.01, -0.015, 0.015);
  const Vector3d down = -pose.linear().col(2);
  const Ray ray{pose * on_face - 0.2 * down, down};
  const auto pull = start_pull(ray, object, pose);
  ASSERT_TRUE(pull);
  EXPECT_LT((pull->local_point - on_face).norm(), 1e-12);
  // Past the 4 cm edge along x it misses, though inside the bounding sphere.
  const Ray beside{pose * Vector3d(0.021, 0, 0.015) - 0.2 * down, down};
  EXPECT_FALSE(start_pull(beside, object, pose));
}

// At the centre of the box's +z face a pull along the normal moves the whole mass; one along the
// box's x also turns it about y: 1/m + (c/2)^2 / I_yy with I_yy = m (a^2 + c^2) / 12.
TEST(ObjectSpring, TheBoxsSpringIsItsMassAlongTheNormalAndLessAcross) {
  const PullObject object = box_object();
  const double m = object.mass;
  const Vector3d s = object.box_size;
  const SpringParams params;
  const double w = params.omega;
  ObjectMotion motion;
  motion.pose = pose_at(Vector3d(0, 0, 0.3));
  ObjectPull pull;
  pull.local_point = Vector3d(0, 0, s.z() / 2);
  const Vector3d grab = pull.grab_point(motion.pose);
  const Vector3d normal = motion.pose.linear().col(2), along_x = motion.pose.linear().col(0);
  pull.target = grab + 0.01 * normal;
  EXPECT_LT((pull_force(pull, object, motion, kDt, params) - m * w * w * 0.01 * normal).norm(),
            1e-12);
  const double inertia_y = m * (s.x() * s.x() + s.z() * s.z()) / 12;
  const double lever = s.z() / 2;
  const double felt = 1 / (1 / m + lever * lever / inertia_y);
  pull.target = grab + 0.01 * along_x;
  EXPECT_LT((pull_force(pull, object, motion, kDt, params) - felt * w * w * 0.01 * along_x).norm(),
            1e-12);
}

TEST(ObjectSpring, TheForceIsClampedKeepingItsDirection) {
  for (const PullObject& object : {ball_object(), knob_object()}) {
    SpringParams params;
    ObjectMotion motion;
    motion.pose = pose_at(Vector3d(0, 0, 0.2));
    ObjectPull pull;
    pull.local_point = Vector3d(object.radius, 0, 0);
    const Vector3d grab = pull.grab_point(motion.pose);
    const Vector3d tangent = motion.pose.linear().col(1);
    pull.target = grab + 0.01 * tangent;
    const Vector3d small = pull_force(pull, object, motion, kDt, params);
    ASSERT_LT(small.norm(), params.max_acceleration * object.mass);
    pull.target = grab + 5.0 * tangent;  // a cursor dragged far off
    const Vector3d big = pull_force(pull, object, motion, kDt, params);
    EXPECT_NEAR(big.norm(), params.max_acceleration * object.mass, 1e-9);
    EXPECT_NEAR(big.normalized().dot(tangent), 1, 1e-9);
    // The knob's lever is floored near the axis, so its force stays bounded there too.
    pull.local_point = Vector3d(1e-6, 0, 0);
    pull.target = pull.grab_point(motion.pose) + 0.01 * tangent;
    EXPECT_LE(pull_force(pull, object, motion, kDt, params).norm(),
              params.max_acceleration * object.mass + 1e-9);
  }
}

// A headless session on the shipped ball task, driven by its stored actions (deterministic).
class PullSession : public ::testing::Test {
 protected:
  void SetUp() override {
    session_ = std::make_unique<Session>(default_assets_dir(), "ball");
    session_->set_refine_enabled(false);
    for (int i = 0; i < 30; ++i) session_->step();
  }
  Vector3d centre() const { return session_->episode().sim().object_pose().translation(); }
  // The ray from the default camera's eye through the ball's centre.
  Ray camera_ray() const {
    const OrbitCamera c = default_camera(session_->episode().sim());
    return Ray{c.eye(), (centre() - c.eye()).normalized()};
  }
  double stretch() const {
    const ObjectPull* p = session_->pull();
    return (p->target - p->grab_point(session_->episode().sim().object_pose())).norm();
  }

  std::unique_ptr<Session> session_;
};

TEST_F(PullSession, ADragLiftsTheBallToTheTargetAndThePolicyCarriesOn) {
  const Ray ray = camera_ray();
  ASSERT_TRUE(session_->begin_pull(ray)) << "the hand hides the ball from the default camera";
  const TaskConfig& task = session_->assets().task->config();
  const double r = task.object_radius;
  EXPECT_NEAR((session_->pull()->target - centre()).norm(), r, 1e-9);
  EXPECT_EQ(session_->pull_force(), Vector3d::Zero());
  // Drag the cursor 12 cm up the screen, out of the cupped hand (and mostly out of the fingers'
  // reach: at 8 cm the shipped policy's fingers touched the ball every few steps).
  const Vector3d start = centre();
  const Vector3d aim = session_->pull()->target + Vector3d(0, 0, 0.12);
  session_->pull_to(Ray{ray.origin, (aim - ray.origin).normalized()});
  const double initial = stretch();
  ASSERT_GT(initial, 0.07);
  double fastest = 0;
  // The fingers go on cycling and knock the ball now and then (about every 0.6 s with the
  // shipped policy, for 0.3 s each time): the stretch is sampled once no finger has touched it
  // for 10 steps.
  std::vector<double> untouched;
  int last_touch = 0;
  for (int i = 0; i < 300; ++i) {
    session_->step();
    ASSERT_LE(session_->pull_force().norm(),
              SpringParams().max_acceleration * task.object_mass + 1e-9);
    if (!session_->episode().sim().contacts().empty()) last_touch = i;
    if (i >= 100) {
      fastest = std::max(fastest, session_->episode().sim().object_state().linear_velocity.norm());
      if (i - last_touch >= 10) untouched.push_back(stretch());
    }
  }
  // Out of the hand it hangs from the spring, its weight stretching it by g / omega^2 (1.6 cm),
  // the knocks move it at most 1 m/s, and nothing blew up.
  ASSERT_GE(untouched.size(), 5u);
  std::sort(untouched.begin(), untouched.end());
  EXPECT_NEAR(untouched.front(), 9.81 / (25.0 * 25.0), 0.004);
  EXPECT_NEAR(untouched.back(), 9.81 / (25.0 * 25.0), 0.004);
  EXPECT_GT(centre().z() - start.z(), 0.03);
  EXPECT_LT(fastest, 1.0);
  EXPECT_EQ(session_->episode().sim().warnings().nan_resets, 0);
  // Let go: the pull force stops, the ball falls and the controller keeps cycling.
  session_->end_pull();
  EXPECT_EQ(session_->pull(), nullptr);
  const int cycles = session_->episode().controller().cycles;
  const double lifted = centre().z();
  for (int i = 0; i < 120; ++i) session_->step();
  EXPECT_EQ(session_->pull_force(), Vector3d::Zero());
  EXPECT_LT(centre().z(), lifted - 0.02);
  EXPECT_TRUE(session_->episode().controller_active());
  EXPECT_GT(session_->episode().controller().cycles, cycles);
}

TEST_F(PullSession, OnlyAVisibleObjectIsGrabbedAndResetLetsGo) {
  // Beside the ball: no pull, and dragging or stepping without one changes nothing.
  const Ray ray = camera_ray();
  const Vector3d side = ray.direction.cross(Vector3d::UnitZ()).normalized();
  EXPECT_FALSE(session_->begin_pull(Ray{ray.origin + 0.05 * side, ray.direction}));
  EXPECT_EQ(session_->pull(), nullptr);
  session_->pull_to(ray);
  session_->step();
  EXPECT_EQ(session_->pull_force(), Vector3d::Zero());
  // From under the palm the ball is behind the hand.
  const Vector3d below = centre() - Vector3d(0, 0, 0.3);
  const Ray up{below, (centre() - below).normalized()};
  ASSERT_TRUE(intersect_object(up, pull_object(*session_->assets().task),
                               session_->episode().sim().object_pose()));
  EXPECT_FALSE(session_->begin_pull(up));
  // Reset ends a pull.
  ASSERT_TRUE(session_->begin_pull(ray));
  session_->step();
  session_->reset();
  EXPECT_EQ(session_->pull(), nullptr);
  EXPECT_EQ(session_->pull_force(), Vector3d::Zero());
}

// Grabs a hinged object's rim where the default camera sees it past the fingers and drags the
// cursor `drag` metres along the grab point's tangent (positive: a right-handed turn about the
// cylinder's z, the task's hinge axis, which object_state().angle measures). False when the
// fingers hide the whole rim.
bool drag_rim_round(Session& s, double drag) {
  const Simulation& sim = s.episode().sim();
  const Isometry3d pose = sim.object_pose();
  const Vector3d axis = pose.linear().col(2), centre = pose.translation();
  const Vector3d eye = default_camera(sim).eye();
  for (int k = 0; k < 16 && !s.pull(); ++k) {
    const Vector3d out =
        pose.linear() * Vector3d(std::cos(k * M_PI / 8), std::sin(k * M_PI / 8), 0);
    const Vector3d rim = centre + 0.9 * sim.task().config().object_radius * out;
    s.begin_pull(Ray{eye, (rim - eye).normalized()});
  }
  if (!s.pull()) return false;
  const Vector3d grab = s.pull()->target;
  const Vector3d aim = grab + drag * axis.cross(grab - centre).normalized();
  s.pull_to(Ray{eye, (aim - eye).normalized()});
  return true;
}

// The box is grabbed where the camera sees it and lifted out of the hand by a drag up the
// screen (the fixed cycle moves the fingers meanwhile), and nothing blows up.
TEST(PullSessionBox, ADragLiftsTheBox) {
  Session s(default_assets_dir(), "box");
  s.use_fixed_cycle();
  const Vector3d start = s.episode().sim().object_pose().translation();
  const OrbitCamera c = default_camera(s.episode().sim());
  const Ray ray{c.eye(), (start - c.eye()).normalized()};
  ASSERT_TRUE(s.begin_pull(ray)) << "the hand hides the box from the default camera";
  const Vector3d aim = s.pull()->target + Vector3d(0, 0, 0.12);
  s.pull_to(Ray{ray.origin, (aim - ray.origin).normalized()});
  for (int i = 0; i < 200; ++i) s.step();
  EXPECT_GT(s.episode().sim().object_pose().translation().z() - start.z(), 0.03);
  EXPECT_EQ(s.episode().sim().warnings().nan_resets, 0);
  s.end_pull();
}

// The dial turns the way it is pulled, against the hinge friction and the fingers: compared
// with where the fixed cycle alone takes it in the same time.
TEST(PullSessionKnob, PullingTheDialTurnsIt) {
  constexpr int kSteps = 120;
  double unpulled = 0;
  {
    Session s(default_assets_dir(), "knob");
    s.use_fixed_cycle();
    for (int i = 0; i < kSteps; ++i) s.step();
    unpulled = s.episode().sim().object_state().angle;
  }
  for (const double direction : {1.0, -1.0}) {
    Session s(default_assets_dir(), "knob");
    s.use_fixed_cycle();
    const Simulation& sim = s.episode().sim();
    ASSERT_TRUE(drag_rim_round(s, direction * 0.03)) << "the fingers hide the whole rim";
    for (int i = 0; i < kSteps; ++i) s.step();
    EXPECT_GT(direction * (sim.object_state().angle - unpulled), 0.3) << direction;
    EXPECT_EQ(sim.warnings().nan_resets, 0);
  }
}

// A hinged task's session with the shipped policy (stored actions, the same steps on any
// machine) that has reached its default goal, then a pull of its rim round the hinge.
class PullHeldHinge {
 public:
  explicit PullHeldHinge(const char* task) : s_(default_assets_dir(), task) {
    s_.set_refine_enabled(false);
  }
  bool has_policy() const { return s_.has_policy(); }
  double ratio() const {
    const Simulation& sim = s_.episode().sim();
    return sim.task().goal_ratio(sim.object_state(), s_.episode().goal());
  }
  // Steps until the hand holds within the tolerance, for at most `seconds`.
  bool run_until_held(double seconds) {
    const int steps = static_cast<int>(seconds / s_.episode().sim().dt());
    for (int i = 0; i < steps; ++i) {
      s_.step();
      if (s_.episode().controller().holding && ratio() <= 1) return true;
    }
    return false;
  }
  // Drags the rim `drag` metres round the hinge for `seconds` and lets go; the farthest goal
  // ratio reached, or -1 when no point of the rim is visible.
  double pull_round(double drag, double seconds) {
    if (!drag_rim_round(s_, drag)) return -1;
    double farthest = 0;
    for (int i = 0; i < static_cast<int>(seconds / s_.episode().sim().dt()); ++i) {
      s_.step();
      farthest = std::max(farthest, ratio());
    }
    s_.end_pull();
    return farthest;
  }
  int nan_resets() const { return s_.episode().sim().warnings().nan_resets; }

 private:
  Session s_;
};

// Issue 28: the dial at its reached goal is pulled 3 cm round its rim for a second, well off the
// goal, and let go: the policy brings it back within the tolerance and holds there.
TEST(PullSessionKnob, APulledDialReturnsToTheGoalItHadReached) {
  PullHeldHinge knob("knob");
  ASSERT_TRUE(knob.has_policy());
  ASSERT_TRUE(knob.run_until_held(10)) << "the default goal is not reached";
  const double farthest = knob.pull_round(0.03, 1.0);
  ASSERT_GE(farthest, 0) << "the fingers hide the whole rim";
  EXPECT_GT(farthest, 3) << "the pull did not take the dial off its goal";
  EXPECT_TRUE(knob.run_until_held(15)) << "not back at the goal after the pull";
  EXPECT_EQ(knob.nan_resets(), 0);
}

// The jar holds its lid with the fingers left on it (hold_in_place): the viewer's spring, capped
// at max_acceleration times the mass, does not turn a held lid off its goal, and the hand still
// holds when it lets go.
TEST(PullSessionJar, AHeldLidStaysAtItsGoalWhenPulled) {
  PullHeldHinge jar("jar");
  ASSERT_TRUE(jar.has_policy());
  ASSERT_TRUE(jar.run_until_held(30)) << "the default goal is not reached";
  const double farthest = jar.pull_round(0.06, 2.0);
  ASSERT_GE(farthest, 0) << "the fingers hide the whole rim";
  EXPECT_LE(farthest, 1.0);
  EXPECT_TRUE(jar.run_until_held(1));
  EXPECT_EQ(jar.nan_resets(), 0);
}

}  // namespace
}  // namespace fg::viewer
