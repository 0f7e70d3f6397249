#include "engine/perturbation.h"

#include <cmath>

#include "engine/json_reader.h"
#include "engine/task.h"

namespace fg {

PerturbParams load_perturb_params(const TaskConfig& task) {
  PerturbParams p;
  const JsonReader root(task.document, task.source_file);
  if (!root.has("perturb")) return p;
  const JsonReader s = root.at("perturb");
  p.rate = s.at("rate").number_in(0, 100);
  p.impulse = s.at("impulse").number_in(0, 1);
  return p;
}

Perturber::Perturber(const PerturbParams& params, uint64_t seed, double object_radius)
    : params_(params), radius_(object_radius), rng_(seed ^ 0x5DEECE66Dull) {}

Eigen::Vector3d Perturber::unit_vector() {
  // Uniform on the sphere: z uniform in [-1, 1], azimuth uniform.
  const double z = 2 * uniform01(rng_) - 1;
  const double phi = 2 * M_PI * uniform01(rng_);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
}

bool Perturber::before_step(Simulation& sim) {
  if (params_.rate <= 0 || params_.impulse <= 0) return false;
  if (uniform01(rng_) >= params_.rate * sim.dt()) return false;
  const Eigen::Vector3d direction = unit_vector();
  const Eigen::Vector3d offset = radius_ * unit_vector();
  sim.push_object(params_.impulse * direction, offset);
  ++pushes_;
  return true;
}

}  // namespace fg
