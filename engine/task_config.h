#pragma once
// What a task is made of, as data (assets/tasks/<name>.json): where the hand is, what the
// object is, the goal range and the grasp-quality settings. Sections that later modules need
// (controller, objective) are read by them from `document`, with the same error rules, and so
// are the fields only one task uses (the ball's drop distance and default goal, the jar's
// thread): its class in engine/tasks/ reads them.

#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace fg {

/// The manipulated object: a dial on a hinge (knob) or a free ball.
enum class ObjectKind { kHingedCylinder, kFreeSphere };

/// A direction (a hinge axis) or a quaternion, read from a file or the command line, shorter than
/// this is refused as zero: it has nothing to normalise.
constexpr double kMinDirectionNorm = 1e-9;
/// How far a ball goal may lie past its range and still be in it: the rounding of a goal that was
/// written as text and read back (rad of rotation, m of offset; tasks/ball.cpp).
constexpr double kGoalRotationSlack = 1e-9;
constexpr double kGoalOffsetSlack = 1e-12;

/// A validated task file.
struct TaskConfig {
  std::string name;
  std::string source_file;
  /// Pose of the hand frame in the world (the palm is fixed).
  Eigen::Isometry3d hand_to_world = Eigen::Isometry3d::Identity();
  /// Name of the pose in poses.json the hand starts in (and holds in `run` by default).
  std::string start_pose;

  ObjectKind object_kind = ObjectKind::kFreeSphere;
  /// Object start position in the hand frame (m).
  Eigen::Vector3d object_position = Eigen::Vector3d::Zero();
  /// Knob: the hinge axis in the hand frame (unit).
  Eigen::Vector3d hinge_axis = Eigen::Vector3d::UnitZ();
  double object_radius = 0.03;
  /// Knob: cylinder height (m).
  double object_height = 0.02;
  double object_mass = 0.1;
  double object_friction = 1.0;
  /// Knob: dry friction torque of the hinge (N·m), so the dial stays where it is left.
  double hinge_friction_torque = 0.0;
  /// Ball: rolling and spinning resistance of a soft skin contact (m): the contact resists a
  /// rolling or spinning torque up to this length times its normal force (0 = rigid contact).
  double rolling_resistance = 0.0;
  double spinning_resistance = 0.0;

  /// Knob goal range (rad, absolute) and default.
  double goal_angle_min = -M_PI;
  double goal_angle_max = M_PI;
  double goal_angle_default = 0;
  /// Ball goal range: largest rotation from the start (rad) and largest offset (m).
  double goal_max_rotation = M_PI / 2;
  double goal_max_offset = 0.01;
  /// Ball: metres to task-error units, so 1 cm weighs like a comparable angle (paper §4.3).
  double position_scale = 10.0;
  /// The controller holds when the object is this close to the goal ("controller" section):
  /// knob `goal_tolerance` (rad); ball `goal_tolerance_rotation` (rad) and
  /// `goal_tolerance_position` (m), both at once.
  double goal_tolerance_rotation = 0.05;
  double goal_tolerance_position = 0.0;

  /// Desired grasp quality Qbar (paper §3.1, §4.2).
  double quality_target = 0.5;
  /// Edges of the discretised friction cone (paper §4.2.1).
  int friction_cone_edges = 8;
  /// Length that makes torque rows of the grasp matrix commensurate with force rows (m).
  double characteristic_length = 0.03;

  /// The whole parsed file, for sections read by other modules.
  nlohmann::json document;
};

/// Reads and validates a task file; throws AssetError naming file and field.
TaskConfig load_task_config(const std::string& file);

}  // namespace fg
