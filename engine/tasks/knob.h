#pragma once
// The knob (paper §5.1): a dial on a fixed hinge with dry friction; the goal is its angle.

#include "engine/tasks/hinged_object.h"

namespace fg {

/// Dial on a hinge: error |phi_goal - phi|.
class KnobTask : public AngleGoalTask {
 public:
  using AngleGoalTask::AngleGoalTask;
  /// The dial on a hinge to the world, drawn on a stand down to the floor.
  std::unique_ptr<ObjectBody> build_object(const ObjectBuildContext& c) const override;
};

}  // namespace fg
