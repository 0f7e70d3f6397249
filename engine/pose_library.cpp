#include "engine/pose_library.h"

#include <sstream>
#include <stdexcept>

#include "engine/json_reader.h"

namespace fg {

namespace {

// A pose angle this far past its joint's limit (rad) is still at the limit: the rounding of an
// angle written as decimal text.
constexpr double kLimitSlack = 1e-9;

}  // namespace

const JointVector& PoseLibrary::get(const std::string& name) const {
  for (const auto& [pose_name, q] : poses) {
    if (pose_name == name) return q;
  }
  throw std::invalid_argument("unknown pose \"" + name + "\" (" + source_file + " has: " + names() +
                              ")");
}

std::string PoseLibrary::names() const {
  std::string out;
  for (const auto& p : poses) out += (out.empty() ? "" : ", ") + p.first;
  return out;
}

PoseLibrary load_pose_library(const std::string& file, const HandModel& hand) {
  const nlohmann::json doc = JsonReader::parse_file(file);
  const JsonReader root(doc, file);
  if (root.at("format").string() != "fingergait-poses/1")
    root.at("format").fail("expected \"fingergait-poses/1\"");
  const JsonReader list = root.at("poses");
  PoseLibrary lib;
  lib.source_file = file;
  const size_t n = list.array_size();
  if (n == 0) list.fail("expected at least one pose");
  for (size_t i = 0; i < n; ++i) {
    const JsonReader entry = list.at(i);
    const std::string name = entry.at("name").string();
    const JsonReader angles = entry.at("angles");
    angles.expect_array_size(kNumJoints);
    JointVector q;
    for (int j = 0; j < kNumJoints; ++j) {
      const JointSpec& spec = hand.joint(j);
      q[j] = angles.at(j).number();
      if (q[j] < spec.lower - kLimitSlack || q[j] > spec.upper + kLimitSlack) {
        std::ostringstream os;
        os << "expected " << spec.name << " within [" << spec.lower << ", " << spec.upper
           << "], got " << q[j];
        angles.at(j).fail(os.str());
      }
    }
    for (const auto& p : lib.poses) {
      if (p.first == name) entry.at("name").fail("duplicate pose name \"" + name + "\"");
    }
    lib.poses.emplace_back(name, q);
  }
  return lib;
}

}  // namespace fg
