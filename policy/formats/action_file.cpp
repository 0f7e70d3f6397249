#include "policy/formats/action_file.h"

#include <sstream>

#include "engine/file_util.h"
#include "engine/json_reader.h"

namespace fg {

namespace {
constexpr const char* kFormat = "fingergait-action/1";
}

void save_action_file(const std::string& path, const ActionFile& a) {
  nlohmann::json poses = nlohmann::json::array();
  for (const JointVector& q : a.poses.pose)
    poses.push_back(std::vector<double>(q.data(), q.data() + kNumJoints));
  const nlohmann::json doc = {
      {"format", kFormat},
      {"task", a.task},
      {"coefficients",
       std::vector<double>(a.coefficients.data(), a.coefficients.data() + kActionSize)},
      {"poses", poses},
      {"provenance", a.provenance},
  };
  write_file_atomically(path, doc.dump(1) + "\n");
}

ActionFile load_action_file(const std::string& path, const HandModel& hand,
                            const std::string& expected_task) {
  const nlohmann::json doc = JsonReader::parse_file(path);
  const JsonReader root(doc, path);
  if (root.at("format").string() != kFormat)
    root.at("format").fail(std::string("expected \"") + kFormat + "\"");
  ActionFile a;
  a.task = root.at("task").string();
  if (a.task != expected_task)
    root.at("task").fail("expected \"" + expected_task + "\" (the action is for " + a.task + ")");
  const JsonReader coeffs = root.at("coefficients");
  const auto c = coeffs.numbers<kActionSize>();
  for (int i = 0; i < kActionSize; ++i) a.coefficients[i] = c[i];
  const JsonReader poses = root.at("poses");
  if (poses.array_size() != 3) poses.fail("expected 3 poses (approach, actuate, release)");
  for (int p = 0; p < 3; ++p) {
    const auto q = poses.at(p).numbers<kNumJoints>();
    for (int j = 0; j < kNumJoints; ++j) {
      const JointSpec& spec = hand.joint(j);
      if (q[j] < spec.lower - 1e-9 || q[j] > spec.upper + 1e-9) {
        std::ostringstream os;
        os << "expected " << spec.name << " within [" << spec.lower << ", " << spec.upper
           << "], got " << q[j];
        poses.at(p).at(j).fail(os.str());
      }
      a.poses.pose[p][j] = q[j];
    }
  }
  if (root.has("provenance")) a.provenance = root.at("provenance").raw();
  return a;
}

}  // namespace fg
