#include "engine/tasks/knob.h"

namespace fg {

namespace {

// The dial on a hinge to the world, drawn on a stand from its face away from the hand down to
// the floor.
class KnobBody : public HingedCylinderBody {
 public:
  KnobBody(const ObjectBuildContext& c, const KnobTask& task)
      : HingedCylinderBody(c, task, nullptr) {
    const TaskConfig& config = task.config();
    const Eigen::Vector3d position = c.hand_to_world * config.object_position;
    const Eigen::Vector3d axis = (c.hand_to_world.linear() * task.settings().axis).normalized();
    const Eigen::Vector3d away =
        (c.hand_to_world.translation() - position).dot(axis) > 0 ? -axis : axis;
    stand_ = stand_to_floor(position + away * (task.settings().height / 2), away,
                            config.object_radius, c.floor_height);
  }

  std::vector<SceneryCylinder> decoration() const override { return stand_; }

 private:
  std::vector<SceneryCylinder> stand_;
};

}  // namespace

std::unique_ptr<ObjectBody> KnobTask::build_object(const ObjectBuildContext& c) const {
  return std::make_unique<KnobBody>(c, *this);
}

}  // namespace fg
