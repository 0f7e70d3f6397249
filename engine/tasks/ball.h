#pragma once
// The ball (paper §5.2): a free sphere in the palm; the goal is an orientation and a position.

#include "engine/task.h"

namespace fg {

/// The ball's own fields of the task file.
struct BallSettings {
  /// The goal range and the controller's tolerances (goal.max_rotation, goal.max_offset,
  /// controller.goal_tolerance_rotation and goal_tolerance_position).
  PoseGoalSpec goal;
  /// Metres to task-error units, so 1 cm weighs like a comparable angle (paper §4.3;
  /// goal.position_scale).
  double position_scale = 10.0;
  /// The soft skin of the hand's contacts with the ball (object.rolling_resistance and
  /// spinning_resistance).
  ContactResistance contact;
  /// A ball farther than this from its start (m, hand frame) has left the hand
  /// (object.drop_distance).
  double drop_distance = 0.1;
  /// The default goal: rotation from the start and offset (hand frame; goal.default_quat and
  /// goal.default_pos).
  Eigen::Quaterniond default_rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d default_offset = Eigen::Vector3d::Zero();
};

/// Free ball in the hand: error scale*||x - xbar|| + ||log(thetabar^-1 theta)|| (paper §4.3, §5.2).
class BallTask : public Task {
 public:
  /// Reads the ball's own fields; throws AssetError naming `object.shape` unless the object is
  /// a free sphere, or naming the field that is out of range (the default goal: of the goal
  /// range).
  explicit BallTask(TaskConfig config);
  double error(const ObjectState& s, const Goal& g) const override;
  double rotation_error(const ObjectState& s, const Goal& g) const override;
  double position_error(const ObjectState& s, const Goal& g) const override;
  double goal_ratio(const ObjectState& s, const Goal& g) const override;
  bool dropped(const ObjectState& s) const override;
  Goal sample_goal(std::mt19937_64& rng) const override;
  void check_goal(const Goal& g) const override;
  Goal default_goal() const override;
  /// Rotation theta thetabar^-1 from the goal to the ball in the hand frame, and the offset from
  /// the goal times position_scale.
  ObjectFeatures policy_features(const ObjectState& s, const Goal& g) const override;
  /// A free sphere at its start position.
  std::unique_ptr<ObjectBody> build_object(const ObjectBuildContext& c) const override;
  /// The goal range, the palm plane, the default goal and the controller's goal tolerances.
  std::vector<std::string> asked_fields() const override;
  GoalKind goal_kind() const override { return GoalKind::kPose; }
  bool can_drop() const override { return true; }
  const PoseGoalSpec* pose_goal() const override { return &settings_.goal; }
  ContactResistance contact_resistance() const override { return settings_.contact; }
  /// The ball's own fields of the task file.
  const BallSettings& settings() const { return settings_; }

 private:
  BallSettings settings_;
};

}  // namespace fg
