#pragma once
// The box (issue 27; the paper's §1 "rotating a small package to read its labels"): a free
// rectangular box in the palm whose six faces are numbered as on a die; the goal is an
// orientation and a position, or a face to show.

#include <array>

#include "engine/tasks/free_body.h"

namespace fg {

/// Face 1..6 of the box: its outward normal in the box's own frame (the hand frame at the
/// start), numbered as on a die (opposite faces add up to 7). Face 1 is up (+z) at the start.
Eigen::Vector3d box_face_normal(int face);

/// Free box in the hand (paper §4.3, §5.2), its pose goal that of every free object.
class BoxTask : public FreeBodyTask {
 public:
  /// Reads the box's fields (object.size, goal.view_direction); throws AssetError naming
  /// `object.shape` unless the object is a free box, or naming the field that is out of range
  /// (object.radius unless it is half the box's diagonal).
  explicit BoxTask(TaskConfig config);
  /// A free box at its start position, in the hand frame's orientation.
  std::unique_ptr<ObjectBody> build_object(const ObjectBuildContext& c) const override;
  int face_count() const override { return 6; }
  /// The goal that turns `face` (1..6) toward the viewer (goal.view_direction) by the shortest
  /// rotation from the start, with no offset in the palm plane (goal_position raises it to where
  /// the box rests on that face; callers check it against the goal range,
  /// as any goal); throws std::invalid_argument for another face.
  Goal face_goal(int face) const override;
  /// Edge lengths along the box's own x, y, z (m; object.size).
  const Eigen::Vector3d& size() const { return size_; }
  const Eigen::Vector3d* box_size() const override { return &size_; }
  /// The goal's offset raised to where the box rests in the goal's orientation (box_goal_position
  /// with goal.palm_normal).
  Eigen::Vector3d goal_position(const Goal& g) const override;
  /// The box's orientation: a cycle tips a box lying on one face differently from another.
  Eigen::Quaterniond library_orientation(const ObjectState& s) const override {
    return s.orientation;
  }
  /// Unit direction from the box toward whoever looks at it, hand frame (goal.view_direction).
  const Eigen::Vector3d& view_direction() const { return view_direction_; }

 private:
  Eigen::Vector3d size_;
  Eigen::Vector3d view_direction_;
};

}  // namespace fg
