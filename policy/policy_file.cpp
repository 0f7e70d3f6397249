#include "policy/policy_file.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "engine/asset_error.h"
#include "engine/file_util.h"
#include "engine/json_reader.h"

namespace fg {

namespace {

constexpr const char* kFormat = "fingergait-policy/2";

std::string hex(uint64_t v) {
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << v;
  return os.str();
}

template <class Vec>
std::vector<double> to_list(const Vec& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

namespace {

// Sections of a task file that say how a trained policy is used, measured or extended, not
// what it was trained on: editing them must not invalidate the policy.
constexpr std::array<const char*, 6> kUnhashedTaskSections = {"refine",    "planner", "eval",
                                                              "aggregate", "perturb", "library"};

void hash_bytes(uint64_t& h, const std::string& bytes) {
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  // Separate files so moving bytes between them changes the hash.
  h ^= 0xff;
  h *= 1099511628211ull;
}

std::string read_bytes(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw AssetError(f.string(), "", "cannot open file");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

uint64_t asset_hash(const Assets& assets) {
  namespace fs = std::filesystem;
  const fs::path dir(assets.directory);
  uint64_t h = 1469598103934665603ull;
  for (const fs::path& f : {dir / "hand.json", dir / "world.json", dir / "poses.json"})
    hash_bytes(h, read_bytes(f));
  // The task file as canonical JSON without the usage-only sections.
  nlohmann::json task = assets.task->config().document;
  for (const char* section : kUnhashedTaskSections) task.erase(section);
  // When a hold at the goal ends does not change what a policy maps states to: value
  // iteration's rollouts end as soon as a hold begins (policy/rollout.cpp). Aggregation and
  // library episodes do hold and resume, so a retrain after changing it may differ; a trained
  // policy stays valid.
  if (task.contains("controller")) task["controller"].erase("resume_ratio");
  hash_bytes(h, task.dump());
  return h;
}

std::string shipped_policy_path(const Assets& assets) {
  return (std::filesystem::path(assets.directory) / "policies" / (assets.task->name() + ".json"))
      .string();
}

PolicyFile load_policy_or_shipped(const std::string& path, const Assets& assets) {
  const std::string file = path.empty() ? shipped_policy_path(assets) : path;
  if (path.empty() && !std::filesystem::exists(file)) {
    throw AssetError(file, "",
                     "no shipped policy for task " + assets.task->name() +
                         "; train one with `fingergait train --task " + assets.task->name() +
                         " --out " + file + "`");
  }
  return load_policy_file(file, assets);
}

void save_policy_file(const std::string& path, const PolicyFile& p) {
  nlohmann::json components = nlohmann::json::array();
  for (int k = 0; k < kPoseComponents; ++k)
    components.push_back(to_list(JointVector(p.basis.components.col(k))));
  nlohmann::json states = nlohmann::json::array();
  for (int i = 0; i < p.policy.size(); ++i) {
    nlohmann::json entry = policy_state_json(p.policy.state(i));
    entry["value"] = p.policy.stored_value(i);
    entry["action"] = to_list(p.policy.stored_action(i));
    states.push_back(entry);
  }
  nlohmann::json doc = {
      {"format", kFormat},
      {"task", p.task},
      {"asset_hash", hex(p.asset_hash)},
      {"k", p.policy.k()},
      {"basis",
       {{"mean", to_list(p.basis.mean)},
        {"components", components},
        {"stddev", to_list(p.basis.stddev)}}},
      {"training", p.training},
      {"states", states},
  };
  if (!p.library.empty()) doc["cycles"] = cycle_library_json(p.library);
  write_file_atomically(path, doc.dump() + "\n");
}

PolicyFile load_policy_file(const std::string& path, const Assets& assets) {
  const nlohmann::json doc = JsonReader::parse_file(path);
  const JsonReader root(doc, path);
  if (!root.raw().is_object()) root.fail("expected a JSON object");
  const std::string format = root.at("format").string();
  // Format 1 stored the ball's rotation in the goal's frame (see BallTask::relative_to_goal).
  if (format != kFormat)
    root.at("format").fail(std::string("expected \"") + kFormat + "\", got \"" + format +
                           "\" (retrain with `fingergait train`)");
  PolicyFile p;
  p.task = root.at("task").string();
  if (p.task != assets.task->name())
    root.at("task").fail("expected \"" + assets.task->name() + "\", the policy is for \"" + p.task +
                         "\"");
  const std::string stored_hash = root.at("asset_hash").string();
  const std::string current = hex(asset_hash(assets));
  if (stored_hash != current) {
    root.at("asset_hash")
        .fail("trained with other assets (" + stored_hash + ", these are " + current +
              "); retrain with `fingergait train --task " + p.task + "`");
  }
  p.asset_hash = asset_hash(assets);
  p.policy = KnnPolicy(static_cast<int>(root.at("k").integer_in(1, kMaxNeighbours)));

  const JsonReader basis = root.at("basis");
  const auto mean = basis.at("mean").numbers<kNumJoints>();
  for (int j = 0; j < kNumJoints; ++j) p.basis.mean[j] = mean[j];
  const JsonReader comps = basis.at("components");
  if (comps.array_size() != kPoseComponents)
    comps.fail("expected " + std::to_string(kPoseComponents) + " components");
  for (int k = 0; k < kPoseComponents; ++k) {
    const auto c = comps.at(k).numbers<kNumJoints>();
    for (int j = 0; j < kNumJoints; ++j) p.basis.components(j, k) = c[j];
  }
  const auto sd = basis.at("stddev").numbers<kPoseComponents>();
  for (int k = 0; k < kPoseComponents; ++k) p.basis.stddev[k] = sd[k];

  const JsonReader states = root.at("states");
  const size_t n = states.array_size();
  if (n == 0) states.fail("expected at least one state");
  for (size_t i = 0; i < n; ++i) {
    const JsonReader e = states.at(i);
    const PolicyState s = policy_state_from_json(e);
    const double value = e.at("value").number();
    const auto a = e.at("action").numbers<kActionSize>();
    ActionVector action;
    for (int j = 0; j < kActionSize; ++j) action[j] = a[j];
    p.policy.add(s, value, action);
  }
  if (root.has("training")) p.training = root.at("training").raw();
  if (root.has("cycles")) {
    if (!assets.task->config().document.contains("library"))
      root.at("cycles").fail("recorded cycles need a \"library\" section in " +
                             assets.task->config().source_file);
    p.library.set_params(load_cycle_library_params(assets.task->config()));
    add_cycle_library_json(root.at("cycles"), p.library);
  }
  return p;
}

}  // namespace fg
