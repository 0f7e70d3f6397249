#include "engine/task_config.h"

#include "engine/json_reader.h"

namespace fg {

namespace {

Eigen::Vector3d unit_vec3(const JsonReader& r) {
  const Eigen::Vector3d v = r.vector3_in(-10, 10);
  if (v.norm() < kMinDirectionNorm) r.fail("expected a non-zero vector");
  return v.normalized();
}

}  // namespace

TaskConfig load_task_config(const std::string& file) {
  TaskConfig c;
  c.document = JsonReader::parse_file(file);
  const JsonReader root(c.document, file);
  c.source_file = file;
  if (root.at("format").string() != "fingergait-task/1")
    root.at("format").fail("expected \"fingergait-task/1\"");
  c.name = root.at("task").string();

  const JsonReader hand = root.at("hand");
  const Eigen::Vector3d ypr = hand.at("ypr_deg").vector3_in(-360, 360) * (M_PI / 180.0);
  c.hand_to_world.linear() = (Eigen::AngleAxisd(ypr[0], Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(ypr[1], Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(ypr[2], Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
  c.hand_to_world.translation() = hand.at("position").vector3_in(-10, 10);
  c.start_pose = hand.at("start_pose").string();

  const JsonReader object = root.at("object");
  const std::string shape = object.at("shape").string();
  c.object_position = object.at("position").vector3_in(-0.3, 0.3);
  c.object_radius = object.at("radius").number_in(0.005, 0.2);
  c.object_mass = object.at("mass").number_in(1e-3, 10);
  c.object_friction = object.at("friction").number_in(0, 10);
  if (shape == "hinged_cylinder") {
    c.object_kind = ObjectKind::kHingedCylinder;
    c.object_height = object.at("height").number_in(0.002, 0.3);
    c.hinge_axis = unit_vec3(object.at("hinge_axis"));
    c.hinge_friction_torque = object.at("hinge_friction_torque").number_in(0, 10);
    const JsonReader goal = root.at("goal");
    c.goal_angle_min = goal.at("angle_min").number_in(-100, 100);
    c.goal_angle_max = goal.at("angle_max").number_in(-100, 100);
    if (!(c.goal_angle_min < c.goal_angle_max))
      goal.at("angle_max").fail("expected angle_max > angle_min");
    c.goal_angle_default = goal.at("angle_default").number_in(c.goal_angle_min, c.goal_angle_max);
    c.goal_tolerance_rotation = root.at("controller").at("goal_tolerance").number_in(1e-6, M_PI);
  } else if (shape == "free_sphere") {
    c.object_kind = ObjectKind::kFreeSphere;
    c.rolling_resistance = object.at("rolling_resistance").number_in(0, 0.05);
    c.spinning_resistance = object.at("spinning_resistance").number_in(0, 0.05);
    const JsonReader goal = root.at("goal");
    c.goal_max_rotation = goal.at("max_rotation").number_in(0, M_PI);
    c.goal_max_offset = goal.at("max_offset").number_in(0, 0.1);
    c.position_scale = goal.at("position_scale").number_in(0.1, 1000);
    const JsonReader controller = root.at("controller");
    c.goal_tolerance_rotation = controller.at("goal_tolerance_rotation").number_in(1e-6, M_PI);
    c.goal_tolerance_position = controller.at("goal_tolerance_position").number_in(1e-6, 0.1);
  } else {
    object.at("shape").fail("expected \"hinged_cylinder\" or \"free_sphere\", got \"" + shape +
                            "\"");
  }

  const JsonReader grasp = root.at("grasp");
  c.quality_target = grasp.at("quality_target").number_in(1e-3, 10);
  c.friction_cone_edges = static_cast<int>(grasp.at("friction_cone_edges").integer_in(3, 64));
  c.characteristic_length = grasp.at("characteristic_length").number_in(1e-3, 1);
  return c;
}

}  // namespace fg
