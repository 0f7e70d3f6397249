#pragma once
// What the knob and the jar lid share: a cylinder on a hinge with dry friction, whose angle is
// unwrapped across turns, and goals that are angles about the hinge (paper §5.1).

#include "engine/task.h"

namespace fg {

class AngleGoalTask;

/// A cylinder on a hinge, built into one simulation. The hinge is attached to the world, or to
/// a carrier body (a jar's thread) that the subclass moves.
class HingedCylinderBody : public ObjectBody {
 public:
  /// Builds the cylinder of `task` at its start, on a hinge to `carrier` (nullptr: the world).
  HingedCylinderBody(const ObjectBuildContext& c, const AngleGoalTask& task, ::dxBody* carrier);

  ::dxBody* body() const override { return body_; }
  ::dxGeom* geom() const override { return geom_; }
  Eigen::Matrix3d start_rotation() const override { return start_rotation_; }
  /// Unwraps the hinge reading into the running angle.
  void after_step() override;
  double angle() const override { return angle_; }
  /// {unwrapped angle, last raw hinge reading}.
  ObjectSnapshot save() const override { return {angle_, raw_angle_}; }
  void restore(const ObjectSnapshot& s) override;

 protected:
  /// The hinge's rotation rate (rad/s), lid relative to carrier.
  double angle_rate() const;
  /// Sets the hinge's dry friction torque (N·m).
  void set_friction_torque(double torque);
  ::dxJoint* hinge() const { return hinge_; }

 private:
  ::dxBody* body_ = nullptr;
  ::dxGeom* geom_ = nullptr;
  ::dxJoint* hinge_ = nullptr;
  Eigen::Matrix3d start_rotation_ = Eigen::Matrix3d::Identity();
  double angle_ = 0;
  double raw_angle_ = 0;
};

/// A stand from `base` to the floor, drawn and not simulated: a rod and a foot plate, for an
/// object of radius `radius` whose far side from the hand faces `down` (world). Empty unless
/// `down` is roughly straight down and `base` is above the floor.
std::vector<SceneryCylinder> stand_to_floor(const Eigen::Vector3d& base,
                                            const Eigen::Vector3d& down, double radius,
                                            double floor_height);

/// A task whose goal is an angle about the object's hinge axis: error |phi_goal - phi| (paper
/// §5.1), goals uniform in the file's [angle_min, angle_max], nothing to drop.
class AngleGoalTask : public Task {
 public:
  /// Reads the hinge and the angle goal; throws AssetError naming `object.shape` unless the
  /// object is a hinged cylinder, or naming the field that is out of range.
  explicit AngleGoalTask(TaskConfig config);
  double error(const ObjectState& s, const Goal& g) const override;
  double rotation_error(const ObjectState& s, const Goal& g) const override;
  double position_error(const ObjectState& s, const Goal& g) const override;
  double goal_ratio(const ObjectState& s, const Goal& g) const override;
  bool dropped(const ObjectState& s) const override;
  Goal sample_goal(std::mt19937_64& rng) const override;
  void check_goal(const Goal& g) const override;
  Goal default_goal() const override;
  /// The angle still to turn, phi - phibar (not wrapped: a dial two turns away is not at its
  /// goal).
  ObjectFeatures policy_features(const ObjectState& s, const Goal& g) const override;
  GoalKind goal_kind() const override { return GoalKind::kAngle; }
  bool can_drop() const override { return false; }
  const AngleGoalSpec* angle_goal() const override { return &settings_; }
  /// The hinge and the angle goal, as the task file gives them.
  const AngleGoalSpec& settings() const { return settings_; }

 private:
  AngleGoalSpec settings_;
};

}  // namespace fg
