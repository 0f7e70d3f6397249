#include "engine/task_config.h"

#include "engine/json_reader.h"

namespace fg {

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

  // The object's shape and the fields of one kind of object or goal are the task's to read
  // (task_config.h).
  const JsonReader object = root.at("object");
  c.object_position = object.at("position").vector3_in(-0.3, 0.3);
  c.object_radius = object.at("radius").number_in(0.005, 0.2);
  c.object_mass = object.at("mass").number_in(1e-3, 10);
  c.object_friction = object.at("friction").number_in(0, 10);

  const JsonReader grasp = root.at("grasp");
  c.quality_target = grasp.at("quality_target").number_in(1e-3, 10);
  c.friction_cone_edges = static_cast<int>(grasp.at("friction_cone_edges").integer_in(3, 64));
  c.characteristic_length = grasp.at("characteristic_length").number_in(1e-3, 1);
  return c;
}

}  // namespace fg
