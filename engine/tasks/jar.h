#pragma once
// The jar lid, the paper's own example (§1): a lid on a fixed, threaded jar, turned with the
// palm facing down. Turning it moves it along its axis by the thread's pitch, and its dry
// friction grows as it nears its seat. ODE has no screw joint, so the lid is on a hinge to a
// kinematic carrier that the lid's unwrapped angle places along the axis each step.

#include "engine/tasks/hinged_object.h"

namespace fg {

/// The thread and the jar, from the task file's "thread" section.
struct JarThread {
  /// Axial travel per turn (m); a positive angle (about the hinge axis) moves the lid along it.
  double pitch = 0.003;
  /// The angle where the lid sits on the jar (rad, below the goal range).
  double seat_angle = -14.5;
  /// Extra dry friction at the seat (N·m), fading as exp(-(phi - seat) / seat_width).
  double seat_torque = 0.5;
  double seat_width = 0.5;
  /// The jar under the lid (m): fingers touch it, the lid does not.
  double jar_radius = 0.033;
  double jar_height = 0.1;
  /// Metres of axial travel to policy-feature units (as the ball's position_scale).
  double height_feature_scale = 40;
};

/// A jar lid: an angle goal (paper §5.1) on a threaded, ever tighter hinge.
class JarTask : public AngleGoalTask {
 public:
  /// Reads the "thread" section of the task file; throws AssetError naming the field.
  explicit JarTask(TaskConfig config);
  /// The lid on its carrier, and the jar as scenery, drawn on a stand down to the floor.
  std::unique_ptr<ObjectBody> build_object(const ObjectBuildContext& c) const override;
  /// The angle still to turn (goal-relative) and, not goal-relative, the lid's axial travel
  /// from its start, scaled: where on the thread the lid is, which sets its height and its
  /// friction and which the angle still to turn does not tell.
  ObjectFeatures policy_features(const ObjectState& s, const Goal& g) const override;
  /// Axial travel of the lid at unwrapped angle `angle` (m): pitch * angle / 2 pi.
  double travel(double angle) const;
  /// Dry friction of the thread at `angle` (N·m): the hinge's own, plus the seat's as it nears.
  double friction_torque(double angle) const;
  const JarThread& thread() const { return thread_; }

 private:
  JarThread thread_;
};

}  // namespace fg
