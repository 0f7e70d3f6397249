#include "engine/snapshot.h"

#include <algorithm>
#include <cstring>
#include <tuple>
#include <vector>

namespace fg {

uint64_t snapshot_hash(const SimSnapshot& s) {
  // Hash field by field so padding bytes (unspecified) never enter the value.
  uint64_t h = kFnv1aOffsetBasis;
  auto mix = [&h](const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= kFnv1aPrime;
    }
  };
  for (const BodyState& b : s.bodies) {
    mix(b.position.data(), sizeof(b.position));
    mix(b.quaternion.data(), sizeof(b.quaternion));
    mix(b.linear_velocity.data(), sizeof(b.linear_velocity));
    mix(b.angular_velocity.data(), sizeof(b.angular_velocity));
  }
  mix(s.targets.data(), sizeof(s.targets));
  mix(&s.time, sizeof(s.time));
  mix(&s.steps, sizeof(s.steps));
  mix(s.object.data(), sizeof(s.object));
  return h;
}

nlohmann::json snapshot_json(const SimSnapshot& s) {
  std::vector<double> bodies;
  for (const BodyState& b : s.bodies) {
    bodies.insert(bodies.end(), b.position.begin(), b.position.end());
    bodies.insert(bodies.end(), b.quaternion.begin(), b.quaternion.end());
    bodies.insert(bodies.end(), b.linear_velocity.begin(), b.linear_velocity.end());
    bodies.insert(bodies.end(), b.angular_velocity.begin(), b.angular_velocity.end());
  }
  return {{"bodies", bodies},
          {"targets", std::vector<double>(s.targets.begin(), s.targets.end())},
          {"object", std::vector<double>(s.object.begin(), s.object.end())}};
}

SimSnapshot snapshot_from_json(const JsonReader& r) {
  SimSnapshot s;
  const auto bodies = r.at("bodies").numbers<SimSnapshot::kMaxBodies * 13>();
  size_t k = 0;
  for (BodyState& b : s.bodies) {
    for (double& v : b.position) v = bodies[k++];
    for (double& v : b.quaternion) v = bodies[k++];
    for (double& v : b.linear_velocity) v = bodies[k++];
    for (double& v : b.angular_velocity) v = bodies[k++];
  }
  const auto targets = r.at("targets").numbers<kNumJoints>();
  std::copy(targets.begin(), targets.end(), s.targets.begin());
  // Checkpoints written before tasks owned their part call it "knob".
  const char* object_key = r.has("object") || !r.has("knob") ? "object" : "knob";
  const auto object = r.at(object_key).numbers<std::tuple_size<ObjectSnapshot>::value>();
  std::copy(object.begin(), object.end(), s.object.begin());
  return s;
}

}  // namespace fg
