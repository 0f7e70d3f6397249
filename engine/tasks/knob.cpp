#include "engine/tasks/knob.h"

namespace fg {

std::unique_ptr<ObjectBody> KnobTask::build_object(const ObjectBuildContext& c) const {
  return std::make_unique<HingedCylinderBody>(c, config(), nullptr);
}

}  // namespace fg
