#pragma once
// What every free object in the palm shares (the ball, the box): a pose goal (paper §4.3, §5.2),
// its range, sampler and checks, the drop test and the soft skin of the hand's contacts. Each
// object's class adds its shape and the features its policy is indexed by.

#include "engine/task.h"

namespace fg {

/// A free object's own fields of the task file.
struct FreeBodySettings {
  /// The goal range and the controller's tolerances (goal.max_rotation, goal.max_offset,
  /// goal.palm_normal, controller.goal_tolerance_rotation and goal_tolerance_position).
  PoseGoalSpec goal;
  /// Metres to task-error units, so 1 cm weighs like a comparable angle (paper §4.3;
  /// goal.position_scale).
  double position_scale = 10.0;
  /// The soft skin of the hand's contacts with the object (object.rolling_resistance and
  /// spinning_resistance).
  ContactResistance contact;
  /// An object farther than this from its start (m, hand frame) has left the hand
  /// (object.drop_distance).
  double drop_distance = 0.1;
  /// The default goal: rotation from the start and offset (hand frame; goal.default_quat and
  /// goal.default_pos).
  Eigen::Quaterniond default_rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d default_offset = Eigen::Vector3d::Zero();
};

/// A free object with a pose goal: error scale*||x - xbar|| + ||log(thetabar^-1 theta)||
/// (paper §4.3, §5.2).
class FreeBodyTask : public Task {
 public:
  /// Reads the pose goal's fields; throws AssetError naming `object.shape` unless the object is
  /// `shape`, or naming the field that is out of range (the default goal: of the goal range).
  FreeBodyTask(TaskConfig config, const std::string& shape);
  double error(const ObjectState& s, const Goal& g) const override;
  double rotation_error(const ObjectState& s, const Goal& g) const override;
  double position_error(const ObjectState& s, const Goal& g) const override;
  double goal_ratio(const ObjectState& s, const Goal& g) const override;
  bool dropped(const ObjectState& s) const override;
  Goal sample_goal(std::mt19937_64& rng) const override;
  void check_goal(const Goal& g) const override;
  Goal default_goal() const override;
  /// Rotation theta thetabar^-1 from the goal to the object in the hand frame, and the offset
  /// from the goal times position_scale.
  ObjectFeatures policy_features(const ObjectState& s, const Goal& g) const override;
  /// The goal range, the palm plane, the default goal and the controller's goal tolerances.
  std::vector<std::string> asked_fields() const override;
  GoalKind goal_kind() const override { return GoalKind::kPose; }
  bool can_drop() const override { return true; }
  const PoseGoalSpec* pose_goal() const override { return &settings_.goal; }
  ContactResistance contact_resistance() const override { return settings_.contact; }
  /// The free object's own fields of the task file.
  const FreeBodySettings& settings() const { return settings_; }

 private:
  FreeBodySettings settings_;
};

}  // namespace fg
