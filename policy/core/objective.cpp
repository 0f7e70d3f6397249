#include "policy/core/objective.h"

#include <algorithm>
#include <cmath>

#include "engine/json_reader.h"

namespace fg {

ObjectiveParams load_objective_params(const TaskConfig& task) {
  const JsonReader root(task.document, task.source_file);
  const JsonReader o = root.at("objective");
  ObjectiveParams p;
  const JsonReader s = o.at("scales");
  p.approach = s.at("approach").number_in(0, 1e6);
  p.task = s.at("task").number_in(0, 1e6);
  p.quality = s.at("quality").number_in(0, 1e6);
  p.participation = s.at("participation").number_in(0, 1e6);
  p.release_wrench = s.at("release_wrench").number_in(0, 1e6);
  p.value = s.at("value").number_in(0, 1e6);
  p.effort = s.at("effort").number_in(0, 1e6);
  p.back_contact = s.at("back_contact").number_in(0, 1e6);
  p.drop = s.at("drop").number_in(0, 1e6);
  const JsonReader mask = o.at("participating_fingers");
  mask.expect_array_size(kNumFingers);
  for (int f = 0; f < kNumFingers; ++f) {
    if (!mask.at(f).raw().is_boolean()) mask.at(f).fail("expected true or false");
    p.participating[f] = mask.at(f).boolean();
  }
  p.force_epsilon = o.at("force_epsilon").number_in(1e-6, 100);
  return p;
}

double ObjectiveTerms::total() const {
  return approach + task + quality + participation + release_wrench + value + effort +
         back_contact + drop;
}

std::array<std::pair<const char*, double>, 9> ObjectiveTerms::named() const {
  return {{{"L0_approach", approach},
           {"LT_task", task},
           {"LQ_quality", quality},
           {"LP_participation", participation},
           {"Lw_release_wrench", release_wrench},
           {"LV_value", value},
           {"Lg_effort", effort},
           {"Lg_back_contact", back_contact},
           {"drop", drop}}};
}

ObjectiveAccumulator::ObjectiveAccumulator(const ObjectiveParams& weights, double quality_target,
                                           const Simulation& sim)
    : w_(weights),
      quality_target_(quality_target),
      stiffness_(sim.hand().stiffness()),
      characteristic_length_(sim.task().config().characteristic_length) {}

void ObjectiveAccumulator::add_step(const Simulation& sim, Phase phase, double quality) {
  const double dt = sim.dt();
  // Lg (§4.5): effort toward the current target and contacts on the back of fingers.
  effort_ += (stiffness_.cwiseProduct(sim.targets() - sim.joint_angles())).norm() * dt;
  std::array<bool, kNumFingers> back_finger{};
  for (const Contact& c : sim.contacts()) {
    if (c.on_back && c.finger >= 0) back_finger[c.finger] = true;
  }
  for (bool b : back_finger) back_ += b ? dt : 0;

  if (phase == Phase::kActuate) {
    // LQ and LP (§4.3).
    quality_shortfall_ += std::max(0.0, quality_target_ - quality);
    ++actuation_steps_;
    const auto forces = sim.finger_forces();
    for (int f = 0; f < kNumFingers; ++f) {
      if (w_.participating[f] && forces[f] < w_.force_epsilon)
        participation_ += (w_.force_epsilon - forces[f]) * dt;
      if (!w_.participating[f] && forces[f] > w_.force_epsilon)
        participation_ += (forces[f] - w_.force_epsilon) * dt;
    }
  } else if (phase == Phase::kRelease) {
    // Lw (§4.4): net contact wrench on the object, torque over the characteristic length.
    const Eigen::Vector3d center = sim.object_pose().translation();
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    for (const Contact& c : sim.contacts()) {
      force += c.force;
      torque += (c.position - center).cross(c.force) / characteristic_length_;
    }
    release_wrench_ += std::sqrt(force.squaredNorm() + torque.squaredNorm()) * dt;
  }
}

void ObjectiveAccumulator::score_approach(double quality) {
  approach_ = w_.approach * std::max(0.0, quality_target_ - quality);
}

ObjectiveTerms ObjectiveAccumulator::terms(double error_after_actuation, bool dropped,
                                           std::optional<double> end_value) const {
  ObjectiveTerms t;
  t.approach = approach_;
  t.task = w_.task * error_after_actuation;
  t.quality = actuation_steps_ > 0 ? w_.quality * quality_shortfall_ / actuation_steps_
                                   : w_.quality * quality_target_;
  t.participation = w_.participation * participation_;
  t.release_wrench = w_.release_wrench * release_wrench_;
  t.effort = w_.effort * effort_;
  t.back_contact = w_.back_contact * back_;
  if (dropped) t.drop = w_.drop;
  if (end_value && !dropped) t.value = -w_.value * *end_value;
  return t;
}

}  // namespace fg
