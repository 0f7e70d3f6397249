#include "policy/formats/policy_file.h"

#include <zlib.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/asset_error.h"
#include "engine/file_util.h"
#include "engine/json_reader.h"
#include "engine/snapshot.h"
#include "policy/formats/cycle_codec.h"
#include "policy/task_sections.h"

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
    h *= kFnv1aPrime;
  }
  // Separate files so moving bytes between them changes the hash.
  h ^= 0xff;
  h *= kFnv1aPrime;
}

std::string read_bytes(const std::filesystem::path& f, const std::string& why = "") {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw AssetError(f.string(), "", "cannot open file" + why);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

uint32_t checksum(const std::string& bytes) {
  return static_cast<uint32_t>(
      crc32_z(crc32_z(0, nullptr, 0), reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

// The "cycles" section names the cycles file beside the policy, with its size, checksum and
// record count, so that a cycles file of another policy (one of the pair copied or checked out
// alone) is refused rather than read.
void load_cycles(const JsonReader& c, const std::string& policy_path, CycleLibrary& library) {
  if (!c.raw().is_object() || !c.has("file"))
    c.fail(
        "expected {\"file\", \"bytes\", \"crc32\", \"records\"} naming the policy's cycles "
        "file (records written inline are an older format: retrain with `fingergait train "
        "--library`)");
  const std::string name = c.at("file").string();
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    c.at("file").fail("expected the name of a file in the policy's folder, got \"" + name + "\"");
  const std::filesystem::path file = std::filesystem::path(policy_path).parent_path() / name;
  const std::string bytes = read_bytes(file, " (named by " + policy_path + " cycles.file)");
  const auto written_with_another = [&](const char* what) {
    return "the cycles file " + file.string() + " has another " + what +
           ": it was written with another policy file";
  };
  if (static_cast<long>(bytes.size()) !=
      c.at("bytes").integer_in(0, std::numeric_limits<long>::max()))
    c.at("bytes").fail(written_with_another("size"));
  if (checksum(bytes) != c.at("crc32").integer_in(0, 0xffffffffL))
    c.at("crc32").fail(written_with_another("checksum"));
  std::vector<CycleRecord> records = decode_cycle_records(bytes, file.string());
  if (static_cast<long>(records.size()) !=
      c.at("records").integer_in(1, std::numeric_limits<long>::max()))
    c.at("records").fail(written_with_another("number of records"));
  for (CycleRecord& r : records) library.add(std::move(r));
}

}  // namespace

uint64_t asset_hash(const Assets& assets) {
  namespace fs = std::filesystem;
  const fs::path dir(assets.directory);
  uint64_t h = kFnv1aOffsetBasis;
  for (const fs::path& f : {dir / "hand.json", dir / "world.json", dir / "poses.json"})
    hash_bytes(h, read_bytes(f));
  // The task file as canonical JSON without the usage-only sections.
  nlohmann::json task = assets.task->config().document;
  for (const char* section : kUnhashedTaskSections) task.erase(section);
  // When a hold at the goal ends and how the hand holds do not change what a policy maps states
  // to: value iteration's rollouts end as soon as a hold begins (policy/core/rollout.cpp).
  // Aggregation and library episodes do hold and resume, so a retrain after changing them may
  // differ; a trained policy stays valid.
  if (task.contains("controller")) {
    task["controller"].erase("resume_ratio");
    task["controller"].erase("hold_in_place");
  }
  // What the task asks (its goal range and tolerances) is a question put to the policy, not part
  // of what it learned.
  for (const std::string& field : assets.task->asked_fields()) {
    const nlohmann::json::json_pointer pointer(field);
    if (task.contains(pointer)) task[pointer.parent_pointer()].erase(pointer.back());
  }
  hash_bytes(h, task.dump());
  return h;
}

std::string shipped_policy_path(const Assets& assets) {
  return (std::filesystem::path(assets.directory) / "policies" / (assets.task->name() + ".json"))
      .string();
}

namespace {

// The file load_policy_or_shipped reads: `path`, or the shipped policy (which must exist).
std::string policy_or_shipped_path(const std::string& path, const Assets& assets) {
  const std::string file = path.empty() ? shipped_policy_path(assets) : path;
  if (path.empty() && !std::filesystem::exists(file)) {
    throw AssetError(file, "",
                     "no shipped policy for task " + assets.task->name() +
                         "; train one with `fingergait train --task " + assets.task->name() +
                         " --out " + file + "`");
  }
  return file;
}

}  // namespace

PolicyFile load_policy_or_shipped(const std::string& path, const Assets& assets,
                                  const TaskSections& sections) {
  return load_policy_file(policy_or_shipped_path(path, assets), assets, sections);
}

PolicyFile load_policy_or_shipped(const std::string& path, const Assets& assets) {
  return load_policy_file(policy_or_shipped_path(path, assets), assets);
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
  // Both files are complete before either is put in place.
  std::optional<AtomicFileWriter> cycles;
  if (!p.library.empty()) {
    const std::string bytes = encode_cycle_records(p.library.records());
    const std::string cycles_path = cycles_file_path(path);
    doc["cycles"] = {{"file", std::filesystem::path(cycles_path).filename().string()},
                     {"bytes", bytes.size()},
                     {"crc32", checksum(bytes)},
                     {"records", p.library.size()}};
    cycles.emplace(cycles_path);
    cycles->append(bytes);
  }
  AtomicFileWriter json(path);
  json.append(doc.dump() + "\n");
  if (cycles) cycles->commit();
  json.commit();
}

std::string cycles_file_path(const std::string& policy_path) {
  std::filesystem::path p(policy_path);
  if (p.extension() == ".json") return p.replace_extension(".cycles").string();
  return policy_path + ".cycles";
}

void remove_policy_file(const std::string& path) {
  std::filesystem::remove(path);
  std::filesystem::remove(cycles_file_path(path));
}

PolicyFile load_policy_file(const std::string& path, const Assets& assets,
                            const TaskSections& sections) {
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
    if (!sections.library)
      root.at("cycles").fail("recorded cycles need a \"library\" section in " +
                             assets.task->config().source_file);
    p.library.set_params(*sections.library);
    load_cycles(root.at("cycles"), path, p.library);
  }
  return p;
}

PolicyFile load_policy_file(const std::string& path, const Assets& assets) {
  return load_policy_file(path, assets, load_task_sections(assets.task->config()));
}

}  // namespace fg
