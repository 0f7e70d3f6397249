#pragma once
// A task: its object, what the object's state means, how far it is from a goal (paper §4.3,
// §5.1, §5.2), when it has been dropped, and which goals are allowed. Each task is one file pair
// in engine/tasks/, registered in engine/tasks/registry.cpp. Tasks hold no simulation state: the
// object a task builds into each Simulation (ObjectBody) keeps its own.

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "engine/json_reader.h"
#include "engine/object_body.h"
#include "engine/task_config.h"

namespace fg {

/// A goal of either kind (GoalKind): an `angle` (rad, absolute, the object starts at 0), or a
/// `rotation` from the start orientation and an `offset` from the start position, hand frame.
struct Goal {
  double angle = 0;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

/// What a task's goal is, which decides how goals are given, shown and reported: an angle
/// about the object's axis (Goal::angle) or a pose (Goal::rotation and Goal::offset).
enum class GoalKind { kAngle, kPose };

/// Object state in the hand frame, relative to where it started.
struct ObjectState {
  /// Position minus the start position (m).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Orientation; the start is the identity.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  /// A hinged object's unwrapped hinge angle (rad); 0 for a free one.
  double angle = 0;
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

/// The object part of a policy state (paper §4), in the units of the state distance (angle and
/// rotation in rad, position scaled to be commensurate with them); goal-relative where the task
/// says so (every task's angle or rotation and the ball's position; the jar's position is where
/// the lid is on its thread).
struct ObjectFeatures {
  double angle = 0;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// An angle goal (GoalKind::kAngle) and the cylinder on a hinge whose angle it is, as the task
/// file gives them: what the viewer needs to show the goal and to pull the object. The
/// cylinder's radius is TaskConfig::object_radius.
struct AngleGoalSpec {
  /// The hinge axis in the hand frame (unit; object.hinge_axis).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// The cylinder's height (m; object.height).
  double height = 0.02;
  /// Dry friction torque of the hinge (N·m; object.hinge_friction_torque), so the dial stays
  /// where it is left.
  double friction_torque = 0.0;
  /// Goal range (rad, absolute) and default (goal.angle_min, angle_max, angle_default).
  double min = -M_PI;
  double max = M_PI;
  double default_angle = 0;
  /// The controller holds when the angle is this close to the goal (rad;
  /// controller.goal_tolerance).
  double tolerance = 0.05;
};

/// A pose goal (GoalKind::kPose), as the task file gives it: what the viewer needs to show it.
struct PoseGoalSpec {
  /// Goal range: largest rotation from the start (rad; goal.max_rotation) and largest offset
  /// (m; goal.max_offset).
  double max_rotation = M_PI / 2;
  double max_offset = 0.01;
  /// The plane (through the start position) in which goal offsets lie: the object's centre
  /// rests on the palm and can move only across it (unit, hand frame; goal.palm_normal).
  Eigen::Vector3d palm_normal = Eigen::Vector3d::UnitZ();
  /// The controller holds when both are this close to the goal (rad and m;
  /// controller.goal_tolerance_rotation and goal_tolerance_position).
  double tolerance_rotation = 0.05;
  double tolerance_position = 0.0;
};

/// How the hand's contacts with the object resist rolling and spinning (a soft skin): up to
/// this length times the contact's normal force (m; 0 = a rigid contact).
struct ContactResistance {
  double rolling = 0.0;
  double spinning = 0.0;
};

/// Task behaviour shared by the CLI, the viewer and the learner.
class Task {
 public:
  /// Wraps a validated config.
  explicit Task(TaskConfig config) : config_(std::move(config)) {}
  virtual ~Task() = default;

  /// The task's name, as registered (engine/tasks/registry.cpp).
  const std::string& name() const { return config_.name; }
  /// The task's data.
  const TaskConfig& config() const { return config_; }

  /// Task error L_T >= 0 (paper §4.3); the reward is R = -L_T.
  virtual double error(const ObjectState& s, const Goal& g) const = 0;
  /// Orientation error part (rad); for an angle goal |angle error|.
  virtual double rotation_error(const ObjectState& s, const Goal& g) const = 0;
  /// Position error part (m); 0 for an angle goal.
  virtual double position_error(const ObjectState& s, const Goal& g) const = 0;
  /// Distance to the goal in units of the controller's goal tolerance: <= 1 means reached.
  virtual double goal_ratio(const ObjectState& s, const Goal& g) const = 0;
  /// True when the object has left the hand (never for a hinged object).
  virtual bool dropped(const ObjectState& s) const = 0;
  /// A goal drawn uniformly from the task's goal range.
  virtual Goal sample_goal(std::mt19937_64& rng) const = 0;
  /// Throws std::invalid_argument naming the range when `g` lies outside it.
  virtual void check_goal(const Goal& g) const = 0;
  /// The goal used when none is given.
  virtual Goal default_goal() const = 0;
  /// The goal-relative features the policy is indexed by (paper §4).
  virtual ObjectFeatures policy_features(const ObjectState& s, const Goal& g) const = 0;
  /// Builds the object into a simulation's world at its start state.
  virtual std::unique_ptr<ObjectBody> build_object(const ObjectBuildContext& c) const = 0;
  /// Whether the goal is an angle or a pose.
  virtual GoalKind goal_kind() const = 0;
  /// Whether the object can leave the hand, so that a cycle can end in a drop.
  virtual bool can_drop() const = 0;
  /// The angle goal of a GoalKind::kAngle task; nullptr for any other.
  virtual const AngleGoalSpec* angle_goal() const { return nullptr; }
  /// The pose goal of a GoalKind::kPose task; nullptr for any other.
  virtual const PoseGoalSpec* pose_goal() const { return nullptr; }
  /// What of the object's orientation a cycle's outcome depends on, for the cycle library's
  /// records: the identity for an object that rolls alike in any orientation (the default: the
  /// ball, a hinged dial), the orientation itself for one that does not (the box).
  virtual Eigen::Quaterniond library_orientation(const ObjectState& /*s*/) const {
    return Eigen::Quaterniond::Identity();
  }
  /// Edge lengths along the object's own x, y, z (m) when it is a box; nullptr for any other
  /// shape (the viewer draws and picks a sphere of TaskConfig::object_radius or the hinged
  /// cylinder of angle_goal()).
  virtual const Eigen::Vector3d* box_size() const { return nullptr; }
  /// Where a pose goal puts the object's centre (hand frame, from its start): the goal's offset
  /// in the palm plane, raised along the palm normal for an object that rests higher in some
  /// orientations than in its start's (the box; see box_goal_position).
  virtual Eigen::Vector3d goal_position(const Goal& g) const { return g.offset; }
  /// The rolling and spinning resistance of the hand's contacts with the object.
  virtual ContactResistance contact_resistance() const { return {}; }
  /// How many faces a goal can name (`--goal-face`, a goals file's "face"); 0: none.
  virtual int face_count() const { return 0; }
  /// The goal that shows `face` (1..face_count()) to the viewer, not yet checked against the
  /// goal range; throws std::invalid_argument naming the task when it has no such face.
  virtual Goal face_goal(int face) const;
  /// JSON pointers (RFC 6901) of the task file's fields that say what is asked of a policy, not
  /// what it was trained on: the goal range, the default goal, the hold tolerance. A policy's
  /// asset hash leaves them out, so a trained policy stays valid when they change (a retrain
  /// may differ).
  virtual std::vector<std::string> asked_fields() const { return {}; }
  /// The goal as JSON, as in a goals file: {"angle"} or {"quat" (w, x, y, z), "pos"} (a goals
  /// file may give {"face"} and optionally "pos" instead, for a task with faces).
  nlohmann::json goal_json(const Goal& g) const;
  /// The inverse of goal_json (not range-checked); throws AssetError naming the field.
  Goal goal_from_json(const JsonReader& r) const;

 protected:
  /// Throws AssetError naming `object.shape` unless the task file's object is `shape`.
  void require_shape(const std::string& shape) const;

 private:
  TaskConfig config_;
};

/// Angle (rad, in [0, pi]) of the rotation taking a to b: ||log(a^-1 b)|| (paper §4).
double rotation_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

/// Where a box of edge lengths `size` (m, its own x, y, z) has its centre when it rests turned by
/// the goal's rotation on the plane of `palm_normal` (unit, hand frame): the goal's offset raised
/// by h(R) - h(I), h(R) = 1/2 sum_i size_i |n . R e_i| the box's half extent along n, so a box
/// asked to stand on a narrow face is asked to be as high as it then is.
Eigen::Vector3d box_goal_position(const Eigen::Vector3d& size, const Eigen::Vector3d& palm_normal,
                                  const Goal& g);

/// A uniformly random double in [0, 1) from the 53 high bits (same on every standard library).
double uniform01(std::mt19937_64& rng);

}  // namespace fg
