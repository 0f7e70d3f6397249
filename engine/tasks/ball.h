#pragma once
// The ball (paper §5.2): a free sphere in the palm; the goal is an orientation and a position.

#include "engine/tasks/free_body.h"

namespace fg {

/// Free ball in the hand (paper §4.3, §5.2), its pose goal that of every free object.
class BallTask : public FreeBodyTask {
 public:
  /// Reads the ball's fields; throws AssetError naming `object.shape` unless the object is a
  /// free sphere, or naming the field that is out of range.
  explicit BallTask(TaskConfig config);
  /// A free sphere at its start position.
  std::unique_ptr<ObjectBody> build_object(const ObjectBuildContext& c) const override;
};

}  // namespace fg
