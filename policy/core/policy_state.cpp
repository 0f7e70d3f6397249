#include "policy/core/policy_state.h"

namespace fg {

PolicyState policy_state(const Simulation& sim, const Goal& goal) {
  const ObjectFeatures f = sim.task().policy_features(sim.object_state(), goal);
  PolicyState s;
  s.q = sim.joint_angles();
  s.angle = f.angle;
  s.rotation = f.rotation;
  s.position = f.position;
  return s;
}

nlohmann::json policy_state_json(const PolicyState& s) {
  return {{"q", std::vector<double>(s.q.data(), s.q.data() + kNumJoints)},
          {"angle", s.angle},
          {"rotation", {s.rotation.w(), s.rotation.x(), s.rotation.y(), s.rotation.z()}},
          {"position", {s.position.x(), s.position.y(), s.position.z()}}};
}

PolicyState policy_state_from_json(const JsonReader& r) {
  PolicyState s;
  const auto q = r.at("q").numbers<kNumJoints>();
  for (int j = 0; j < kNumJoints; ++j) s.q[j] = q[j];
  s.angle = r.at("angle").number();
  const auto w = r.at("rotation").numbers<4>();
  s.rotation = Eigen::Quaterniond(w[0], w[1], w[2], w[3]);
  if (std::abs(s.rotation.norm() - 1) > 1e-6) r.at("rotation").fail("expected a unit quaternion");
  s.position = r.at("position").vector3();
  return s;
}

double state_distance(const PolicyState& a, const PolicyState& b) {
  // For the knob rotation and position are identity and zero, so only the angle term counts.
  return (a.q - b.q).norm() + std::abs(a.angle - b.angle) + (a.position - b.position).norm() +
         rotation_angle_between(a.rotation, b.rotation);
}

}  // namespace fg
