#pragma once
// Random pushes on the object, to measure how a policy recovers (`eval --perturb`): a Poisson
// stream of impulses at random points of the object's surface, in random directions.

#include <cstdint>
#include <random>

#include "engine/simulation.h"
#include "engine/task_config.h"

namespace fg {

/// How often and how hard the object is pushed (task file "perturb" section).
struct PerturbParams {
  /// Mean pushes per simulated second (1/s); 0 = none.
  double rate = 0;
  /// Size of each push (N·s).
  double impulse = 0;
};

/// Reads the task's optional "perturb" section (absent: no pushes); throws AssetError naming
/// the file and field.
PerturbParams load_perturb_params(const TaskConfig& task);

/// One episode's pushes, drawn from its own seed so they do not depend on the thread count.
class Perturber {
 public:
  /// Pushes at points `object_radius` (m) from the object's centre.
  Perturber(const PerturbParams& params, uint64_t seed, double object_radius);

  /// Call before each step: pushes the object with probability rate * dt; true when it did.
  bool before_step(Simulation& sim);
  /// Pushes so far.
  int pushes() const { return pushes_; }

 private:
  Eigen::Vector3d unit_vector();
  PerturbParams params_;
  double radius_;
  std::mt19937_64 rng_;
  int pushes_ = 0;
};

}  // namespace fg
