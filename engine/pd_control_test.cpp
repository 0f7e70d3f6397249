// The implicit PD of paper Eq. 1 as ODE realises it: one body on a hinge to the world, both
// joint stops at the target with the spring-damper ERP/CFM of fg::implicit_pd_stop, set up
// exactly as Simulation::apply_targets does. Its angle must follow the implicit recurrence
// fg::implicit_pd_step step for step, and the continuous damped oscillator at small h.

#include "engine/pd_control.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <ode/ode.h>

#include "engine/ode_runtime.h"

namespace fg {
namespace {

// A single rigid body on a hinge about world z through its centre, no gravity.
class HingeScene {
 public:
  HingeScene(double inertia, double kp, double kd, double h, double target, double start_angle,
             bool finite_rotation)
      : h_(h) {
    ensure_ode_initialized();
    ensure_ode_thread_data();
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, 0, 0);
    body_ = dBodyCreate(world_);
    dMass mass;
    // Phalanx-like mass; the inertia is isotropic, so the axis is a principal axis.
    dMassSetParameters(&mass, 0.01, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
    dBodySetMass(body_, &mass);
    dBodySetFiniteRotationMode(body_, finite_rotation ? 1 : 0);
    hinge_ = dJointCreateHinge(world_, nullptr);
    dJointAttach(hinge_, body_, nullptr);
    dJointSetHingeAnchor(hinge_, 0, 0, 0);
    dJointSetHingeAxis(hinge_, 0, 0, 1);
    // The hinge angle is measured from the attachment pose; turn the body to the start angle.
    dQuaternion q;
    dQFromAxisAndAngle(q, 0, 0, 1, start_angle);
    dBodySetQuaternion(body_, q);
    // Both stops at the target, in the order Simulation uses (lo first to -inf so that hi can
    // be set below the old lo), with the spring-damper ERP/CFM.
    const StopParams p = implicit_pd_stop(kp, kd, h);
    dJointSetHingeParam(hinge_, dParamLoStop, -dInfinity);
    dJointSetHingeParam(hinge_, dParamHiStop, target);
    dJointSetHingeParam(hinge_, dParamLoStop, target);
    dJointSetHingeParam(hinge_, dParamStopERP, p.erp);
    dJointSetHingeParam(hinge_, dParamStopCFM, p.cfm);
  }
  ~HingeScene() { dWorldDestroy(world_); }
  HingeScene(const HingeScene&) = delete;
  HingeScene& operator=(const HingeScene&) = delete;

  void step() { dWorldStep(world_, h_); }
  double angle() const { return dJointGetHingeAngle(hinge_); }
  double rate() const { return dJointGetHingeAngleRate(hinge_); }

 private:
  double h_;
  dWorldID world_ = nullptr;
  dBodyID body_ = nullptr;
  dJointID hinge_ = nullptr;
};

// Error e = q - target of I e'' + kd e' + kp e = 0 with e(0) = e0, e'(0) = 0.
double damped_oscillator(double inertia, double kp, double kd, double e0, double t) {
  const double alpha = kd / (2 * inertia);
  const double w0_sq = kp / inertia;
  const double disc = alpha * alpha - w0_sq;
  if (disc < 0) {
    const double wd = std::sqrt(-disc);
    return std::exp(-alpha * t) * (e0 * std::cos(wd * t) + alpha * e0 / wd * std::sin(wd * t));
  }
  const double s = std::sqrt(disc);
  const double r1 = -alpha + s, r2 = -alpha - s;
  const double a = -e0 * r2 / (r1 - r2), b = e0 * r1 / (r1 - r2);
  return a * std::exp(r1 * t) + b * std::exp(r2 * t);
}

struct PdCase {
  const char* name;
  double inertia;
  double kp;
  double kd;
  // Largest gap (rad) to the continuous solution at h = 1e-4 over 0.5 s, for a 0.7 rad step:
  // backward Euler's numerical damping (measured 3.9e-3 and 2.3e-4).
  double continuous_tolerance;
};

// Under-damped (zeta ~ 0.18, ~4 periods in 0.5 s), over-damped (zeta ~ 1.8) and a phalanx
// (zeta ~ 40, far too stiff to resolve at small h in a short test).
const PdCase kCases[] = {
    {"underdamped", 1e-4, 0.3, 0.002, 6e-3},
    {"overdamped", 1e-4, 0.3, 0.02, 5e-4},
    {"phalanx", 1e-7, 0.3, 0.015, 0},
};

constexpr double kTarget = 0.8;
constexpr double kStart = 0.1;

// The recurrence with the angle advanced as ODE's default (infinitesimal) quaternion update
// does: q + h/2 w q, renormalised, turns by 2 atan(h w / 2) instead of h w.
void implicit_pd_step_ode_rotation(double inertia, double kp, double kd, double h, double target,
                                   double& q, double& v) {
  double q_linear = q;
  implicit_pd_step(inertia, kp, kd, h, target, q_linear, v);
  q += 2 * std::atan(h * v / 2);
}

// Largest |ODE angle - recurrence angle| over `steps` steps at step h.
double max_recurrence_gap(const PdCase& c, double h, int steps, bool finite_rotation,
                          bool ode_rotation) {
  HingeScene scene(c.inertia, c.kp, c.kd, h, kTarget, kStart, finite_rotation);
  double q = kStart, v = 0, worst = 0;
  for (int i = 0; i < steps; ++i) {
    scene.step();
    if (ode_rotation) {
      implicit_pd_step_ode_rotation(c.inertia, c.kp, c.kd, h, kTarget, q, v);
    } else {
      implicit_pd_step(c.inertia, c.kp, c.kd, h, kTarget, q, v);
    }
    worst = std::max(worst, std::abs(scene.angle() - q));
  }
  return worst;
}

TEST(ImplicitPdStop, MatchesTheSpringDamperFormulas) {
  const StopParams p = implicit_pd_stop(0.4, 0.02, 0.017);
  EXPECT_DOUBLE_EQ(p.erp, 0.017 * 0.4 / (0.017 * 0.4 + 0.02));
  EXPECT_DOUBLE_EQ(p.cfm, 1.0 / (0.017 * 0.4 + 0.02));
  EXPECT_GT(p.erp, 0);
  EXPECT_LT(p.erp, 1);
}

TEST(ImplicitPdStep, IsTheBackwardEulerSolution) {
  // Residual of I (v' - v)/h = -kp (q + h v' - target) - kd v' must vanish.
  const double inertia = 2e-5, kp = 0.5, kd = 0.01, h = 0.017, target = 0.3;
  double q = -0.2, v = 1.5;
  const double q0 = q, v0 = v;
  implicit_pd_step(inertia, kp, kd, h, target, q, v);
  EXPECT_NEAR(inertia * (v - v0) / h, -kp * (q0 + h * v - target) - kd * v, 1e-12);
  EXPECT_DOUBLE_EQ(q, q0 + h * v);
}

TEST(ImplicitPdStep, ConvergesToTheTargetAtTheLargeStep) {
  double q = 0, v = 0;
  for (int i = 0; i < 1000; ++i) implicit_pd_step(1e-7, 30, 0.01, 0.017, 1.0, q, v);
  EXPECT_NEAR(q, 1.0, 1e-9);
  EXPECT_NEAR(v, 0.0, 1e-9);
}

// With exact (finite) rotation updates ODE's stop row is the implicit recurrence itself.
TEST(HingePd, FollowsTheRecurrenceAtDt17msWithFiniteRotation) {
  for (const PdCase& c : kCases) {
    SCOPED_TRACE(c.name);
    EXPECT_LT(max_recurrence_gap(c, 0.017, 120, true, false), 1e-12);
  }
}

// Simulation leaves ODE's default first-order quaternion update on, which advances the angle
// by 2 atan(h w / 2) instead of h w. With that update the stop row is still the recurrence
// exactly; against the plain recurrence the gap stays below 5e-3 rad (0.7 % of the 0.7 rad
// step; measured 3.1e-3 under-damped, 5.4e-4 for the phalanx).
TEST(HingePd, FollowsTheRecurrenceAtDt17msAsSimulationSteps) {
  for (const PdCase& c : kCases) {
    SCOPED_TRACE(c.name);
    EXPECT_LT(max_recurrence_gap(c, 0.017, 120, false, true), 1e-12);
    EXPECT_LT(max_recurrence_gap(c, 0.017, 120, false, false), 5e-3);
  }
}

// At a small step the discrete system approaches the continuous damped oscillator.
TEST(HingePd, MatchesTheContinuousOscillatorAtSmallStep) {
  const double h = 1e-4;
  for (const PdCase& c : {kCases[0], kCases[1]}) {
    SCOPED_TRACE(c.name);
    HingeScene scene(c.inertia, c.kp, c.kd, h, kTarget, kStart, false);
    double worst = 0;
    const int steps = static_cast<int>(0.5 / h);
    for (int i = 1; i <= steps; ++i) {
      scene.step();
      const double expected =
          kTarget + damped_oscillator(c.inertia, c.kp, c.kd, kStart - kTarget, i * h);
      worst = std::max(worst, std::abs(scene.angle() - expected));
    }
    // 2 % of the 0.7 rad step: backward Euler's numerical damping over ~4 periods.
    EXPECT_LT(worst, c.continuous_tolerance);
  }
}

// The under-damped case really oscillates (overshoots) and the over-damped one never does.
TEST(HingePd, OvershootsOnlyWhenUnderdamped) {
  const double h = 1e-4;
  auto max_angle = [&](const PdCase& c) {
    HingeScene scene(c.inertia, c.kp, c.kd, h, kTarget, kStart, false);
    double m = -1e9;
    for (int i = 0; i < 5000; ++i) {
      scene.step();
      m = std::max(m, scene.angle());
    }
    return m;
  };
  EXPECT_GT(max_angle(kCases[0]), kTarget + 0.3);
  EXPECT_LT(max_angle(kCases[1]), kTarget + 1e-9);
}

// docs/engine-notes.md §2: stable at h = 17 ms for kp in [0.01, 30] N·m/rad with phalanx inertia
// 1e-7 kg·m², for damping ratios from the hand file's (kd = kp / 20) to a fixed small kd.
TEST(HingePd, StableAtDt17msWithPhalanxInertia) {
  const double h = 0.017, inertia = 1e-7;
  for (int k = 0; k <= 12; ++k) {
    const double kp = 0.01 * std::pow(3000.0, k / 12.0);  // 0.01 ... 30, log-spaced
    for (double kd : {kp / 20, 0.001, 0.05}) {
      SCOPED_TRACE("kp=" + std::to_string(kp) + " kd=" + std::to_string(kd));
      HingeScene scene(inertia, kp, kd, h, kTarget, kStart, false);
      double q = kStart, v = 0, worst = 0;
      for (int i = 0; i < 600; ++i) {
        scene.step();
        implicit_pd_step_ode_rotation(inertia, kp, kd, h, kTarget, q, v);
        ASSERT_TRUE(std::isfinite(scene.angle()));
        worst = std::max(worst, std::abs(scene.angle() - kTarget));
        ASSERT_NEAR(scene.angle(), q, 1e-9) << "step " << i;
      }
      // Never overshoots past the start error; settled after 10 s unless the time constant
      // kd / kp is long (up to 5 s here).
      EXPECT_LE(worst, std::abs(kStart - kTarget) + 1e-9);
      if (kd / kp < 0.7) {
        EXPECT_NEAR(scene.angle(), kTarget, 1e-6);
      }
    }
  }
}

}  // namespace
}  // namespace fg
