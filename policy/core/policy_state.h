#pragma once
// The state s = (q, theta, x) a policy is indexed by (paper §4), with the object part relative
// to the goal so one policy serves every goal, and the paper's distance
// d(sa, sb) = ||qa - qb|| + ||xa - xb|| + ||log(theta_a^-1 theta_b)||.

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "engine/hand_model.h"
#include "engine/json_reader.h"
#include "engine/simulation.h"

namespace fg {

/// Goal-relative policy state. Knob: `angle` = phi - phibar (not wrapped: a dial two turns
/// away is not at its goal). Ball: `rotation` = theta thetabar^-1 (the hand-frame rotation from
/// the goal to the ball; the paper's thetabar^-1 theta turns with the goal, see BallTask) and
/// `position` = position_scale * (x - xbar), hand frame.
struct PolicyState {
  JointVector q = JointVector::Zero();
  double angle = 0;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// The policy state of a simulation for a goal.
PolicyState policy_state(const Simulation& sim, const Goal& goal);

/// {"q", "angle", "rotation" (w, x, y, z), "position"} with exact doubles.
nlohmann::json policy_state_json(const PolicyState& s);
/// The inverse of policy_state_json; throws AssetError naming the field.
PolicyState policy_state_from_json(const JsonReader& r);

/// d(a, b) of paper §4; the knob uses |angle_a - angle_b| for the object part.
double state_distance(const PolicyState& a, const PolicyState& b);

}  // namespace fg
