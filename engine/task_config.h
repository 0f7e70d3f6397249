#pragma once
// What a task is made of, as data (assets/tasks/<name>.json): where the hand is, what every
// object has and the grasp-quality settings. Sections that later modules need (controller,
// objective) are read by them from `document`, with the same error rules, and so are the fields
// of one kind of object or goal (object.shape, a hinge, an angle or pose goal range, the
// controller's goal tolerance, the ball's drop distance, the jar's thread): the task's class in
// engine/tasks/ reads them.

#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace fg {

/// A direction (a hinge axis) or a quaternion, read from a file or the command line, shorter than
/// this is refused as zero: it has nothing to normalise.
constexpr double kMinDirectionNorm = 1e-9;

/// A validated task file.
struct TaskConfig {
  std::string name;
  std::string source_file;
  /// Pose of the hand frame in the world (the palm is fixed).
  Eigen::Isometry3d hand_to_world = Eigen::Isometry3d::Identity();
  /// Name of the pose in poses.json the hand starts in (and holds in `run` by default).
  std::string start_pose;

  // What every object has, whatever its shape or task, read here for every task file: the
  // simulation, the grasp, the perturbation and the viewer use them without knowing the task.
  // A shape's own dimensions (a cylinder's height and hinge), a goal's range and tolerance and
  // a contact's rolling and spinning resistance (given by the ball's file only) belong to the
  // task's class, which reads them from `document` (engine/tasks/).
  /// Object start position in the hand frame (m).
  Eigen::Vector3d object_position = Eigen::Vector3d::Zero();
  /// Radius of the object (m): the sphere's, the cylinder's.
  double object_radius = 0.03;
  double object_mass = 0.1;
  double object_friction = 1.0;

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
