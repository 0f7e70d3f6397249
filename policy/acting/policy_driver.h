#pragma once
// The one way run, eval and the viewer drive an episode with a policy: its stored actions as
// they are, or, when refinement is on, the pipelined planner (policy/acting/cycle_planner.h) that
// refines the next cycle's action on worker threads while the current cycle executes.

#include <memory>

#include "engine/episode.h"
#include "policy/acting/cycle_planner.h"
#include "policy/acting/online_refinement.h"
#include "policy/formats/policy_file.h"
#include "policy/learning/learning_setup.h"

namespace fg {

/// Owns what drives an episode with a policy.
class PolicyDriver {
 public:
  /// Stored actions when `refine` is off, else a planner with `threads` threads paced by
  /// `clock`; assets and policy must outlive the driver.
  /// The planner's setup comes from `sections`, the task's sections as loaded with the assets.
  PolicyDriver(const Assets& assets, const TaskSections& sections, const PolicyFile& policy,
               const RefineParams& refine, PlannerClock clock, int threads);
  /// As above, reading the task file's sections first (callers with only the assets).
  PolicyDriver(const Assets& assets, const PolicyFile& policy, const RefineParams& refine,
               PlannerClock clock, int threads);

  /// The action source to give the episode (valid while the driver lives).
  ActionSource source();
  /// Tells the planner that the goal changed mid-cycle (no-op without one).
  void goal_changed(const Goal& goal);
  /// The planner, or nullptr when the stored actions run.
  const CyclePlanner* planner() const { return planner_.get(); }

 private:
  const Assets& assets_;
  const PolicyFile& policy_;
  std::unique_ptr<LearningSetup> setup_;
  std::unique_ptr<CyclePlanner> planner_;
};

}  // namespace fg
