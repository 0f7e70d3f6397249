#include "engine/hand_model.h"

#include <cmath>

#include "engine/json_reader.h"

namespace fg {

const std::array<const char*, kNumFingers> kFingerNames = {"index", "middle", "ring", "little",
                                                           "thumb"};

namespace {

const std::array<const char*, kJointsPerFinger> kFingerJointSuffix = {"mcp_flex", "mcp_abd", "pip",
                                                                      "dip"};
const std::array<const char*, kJointsPerFinger> kThumbJointSuffix = {"cmc_flex", "cmc_abd", "mcp",
                                                                     "ip"};

// Joint stops carry the PD controller (docs/engine-notes.md §2), and ODE needs them inside (-pi,
// pi).
constexpr double kLimitBound = 3.1;

SegmentSpec read_segment(const JsonReader& r) {
  SegmentSpec s;
  s.length = r.at("length").number_in(0.005, 0.2);
  s.radius = r.at("radius").number_in(0.002, 0.05);
  s.mass = r.at("mass").number_in(1e-4, 1);
  if (2 * s.radius >= s.length) r.at("radius").fail("expected radius < length / 2");
  return s;
}

JointSpec read_joint(const JsonReader& r, const std::string& expected_name) {
  JointSpec j;
  j.name = r.at("name").string();
  if (j.name != expected_name)
    r.at("name").fail("expected \"" + expected_name + "\" (joint order is fixed)");
  j.lower = r.at("lower").number_in(-kLimitBound, kLimitBound);
  j.upper = r.at("upper").number_in(-kLimitBound, kLimitBound);
  if (!(j.lower < j.upper)) r.at("upper").fail("expected upper > lower");
  j.stiffness = r.at("stiffness").number_in(0.01, 100);
  j.damping = r.at("damping").number_in(1e-4, 10);
  return j;
}

}  // namespace

std::string joint_name(int i) {
  FG_ASSERT(i >= 0 && i < kNumJoints);
  const int f = i / kJointsPerFinger;
  const int j = i % kJointsPerFinger;
  return std::string(kFingerNames[f]) + "_" +
         (f == kThumb ? kThumbJointSuffix[j] : kFingerJointSuffix[j]);
}

JointVector HandModel::lower_limits() const {
  JointVector v;
  for (int i = 0; i < kNumJoints; ++i) v[i] = joint(i).lower;
  return v;
}

JointVector HandModel::upper_limits() const {
  JointVector v;
  for (int i = 0; i < kNumJoints; ++i) v[i] = joint(i).upper;
  return v;
}

JointVector HandModel::stiffness() const {
  JointVector v;
  for (int i = 0; i < kNumJoints; ++i) v[i] = joint(i).stiffness;
  return v;
}

JointVector HandModel::damping() const {
  JointVector v;
  for (int i = 0; i < kNumJoints; ++i) v[i] = joint(i).damping;
  return v;
}

JointVector HandModel::clamp(const JointVector& q) const {
  return q.cwiseMax(lower_limits()).cwiseMin(upper_limits());
}

HandModel load_hand_model(const std::string& file) {
  const nlohmann::json doc = JsonReader::parse_file(file);
  const JsonReader root(doc, file);
  HandModel h;
  h.source_file = file;
  if (root.at("format").string() != "fingergait-hand/1") {
    root.at("format").fail("expected \"fingergait-hand/1\"");
  }
  h.palm_half_extents = root.at("palm").at("half_extents").vector3_in(0.005, 0.2);
  h.friction = root.at("friction").number_in(0, 10);
  h.back_contact_cos = root.at("back_contact_cos").number_in(-1, 1);
  h.self_collision = root.at("self_collision").boolean();

  const JsonReader fingers = root.at("fingers");
  if (fingers.array_size() != kNumFingers) {
    fingers.fail("expected " + std::to_string(kNumFingers) +
                 " fingers (index, middle, ring, little, thumb), got " +
                 std::to_string(fingers.array_size()));
  }
  for (int f = 0; f < kNumFingers; ++f) {
    const JsonReader fr = fingers.at(f);
    FingerSpec& spec = h.fingers[f];
    spec.name = fr.at("name").string();
    if (spec.name != kFingerNames[f])
      fr.at("name").fail(std::string("expected \"") + kFingerNames[f] +
                         "\" (finger order is fixed)");
    spec.base_position = fr.at("base_position").vector3_in(-0.2, 0.2);
    spec.base_ypr = fr.at("base_ypr_deg").vector3_in(-360, 360) * (M_PI / 180.0);
    const JsonReader segs = fr.at("segments");
    if (segs.array_size() != kSegmentsPerFinger)
      segs.fail("expected 3 segments, got " + std::to_string(segs.array_size()));
    for (int s = 0; s < kSegmentsPerFinger; ++s) spec.segments[s] = read_segment(segs.at(s));
    const JsonReader joints = fr.at("joints");
    if (joints.array_size() != kJointsPerFinger)
      joints.fail("expected 4 joints, got " + std::to_string(joints.array_size()));
    for (int j = 0; j < kJointsPerFinger; ++j) {
      spec.joints[j] = read_joint(joints.at(j), joint_name(f * kJointsPerFinger + j));
    }
  }
  return h;
}

}  // namespace fg
