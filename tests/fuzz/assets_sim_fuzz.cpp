// Structured libFuzzer harness: the input picks numbers of the shipped assets (hand.json,
// world.json, poses.json and one registered task's file) and replaces them (scaled,
// negated, zero, huge, tiny, raw bit patterns, integers), the result is written to a scratch
// copy of the assets folder and loaded, and assets that load are simulated: the gait controller
// on the task's cold-start action for 20 steps with one push of the object. Whatever passes the
// loaders' ranges must simulate: an ODE error or assertion (normally one line and exit status 2,
// here an abort so libFuzzer keeps the input), a sanitizer report, or an exception other than the
// loaders' AssetError is a finding.
//
// Input: byte 0 picks the task (modulo the number of registered tasks, in their order: 0 knob,
// 1 ball, 2 jar); then up to 8 records of 11 bytes each:
// a field index (2 bytes, modulo the number of numeric fields), a kind (1 byte) and 8 payload
// bytes.

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

#include <ode/ode.h>
#include <nlohmann/json.hpp>

#include "engine/assets.h"
#include "engine/episode.h"
#include "engine/ode_runtime.h"
#include "engine/perturbation.h"
#include "policy/learning/learning_setup.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using Json = nlohmann::json;

/// One numeric leaf of one asset file.
struct Field {
  size_t file;
  Json::json_pointer pointer;
};

/// The four files of one task's assets, parsed, and every number in them.
struct Scene {
  std::string task;
  std::vector<std::string> names;  // relative to the assets folder
  std::vector<Json> files;
  std::vector<Field> fields;
};

void collect_numbers(const Json& j, const Json::json_pointer& at, size_t file,
                     std::vector<Field>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) collect_numbers(*it, at / it.key(), file, out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) collect_numbers(j[i], at / i, file, out);
  } else if (j.is_number()) {
    out.push_back({file, at});
  }
}

Scene load_scene(const std::string& task) {
  Scene s;
  s.task = task;
  s.names = {"hand.json", "world.json", "poses.json", "tasks/" + task + ".json"};
  for (size_t f = 0; f < s.names.size(); ++f) {
    std::ifstream in(fg::fuzz::shipped_assets() + "/" + s.names[f]);
    s.files.push_back(Json::parse(in));
    collect_numbers(s.files.back(), Json::json_pointer(), f, s.fields);
  }
  return s;
}

/// Reads the input front to back; past its end every byte is 0.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
  uint64_t u64() {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(u8()) << (8 * i);
    return v;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

/// The replacement for `old` chosen by `kind` and `payload` (a double, or an integer as JSON).
Json replacement(const Json& old, uint8_t kind, uint64_t payload) {
  static const double kExtremes[] = {1e308, -1e308, 1e-300, -1e-300, 5e-324, 1e20,  -1e20,
                                     1e9,   -1e9,   1e6,    -1e6,    1e-6,   -1e-6, 1,
                                     -1,    0.5,    2,      M_PI,    -M_PI,  1e-12, 1e12};
  const double v = old.get<double>();
  const auto small = static_cast<int8_t>(payload & 0xff);
  double out = v;
  switch (kind % 8) {
    case 0: {  // raw bits; JSON has no NaN or infinity, so those become the largest numbers
      std::memcpy(&out, &payload, sizeof out);
      if (!std::isfinite(out)) out = std::copysign(std::numeric_limits<double>::max(), out);
      break;
    }
    case 1:  // up to 8 decades either way
      out = v * std::pow(10.0, small / 16.0);
      break;
    case 2:
      out = -v;
      break;
    case 3:
      out = 0;
      break;
    case 4:
      out = kExtremes[payload % (sizeof kExtremes / sizeof kExtremes[0])];
      break;
    case 5:  // an integer, small or any 64-bit one
      if (payload & 0x100) return Json(static_cast<int64_t>(payload >> 9) - (1ll << 54));
      return Json(static_cast<int>(small));
    case 6:  // a relative nudge of up to 12.8 %
      out = v * (1 + small / 1000.0);
      break;
    default:  // an absolute nudge of up to 0.128
      out = v + small / 1000.0;
      break;
  }
  // An integer field stays an integer when the new value is one it can hold.
  if (old.is_number_integer() && std::abs(out) < 9e18) return Json(std::llround(out));
  return Json(out);
}

[[noreturn]] void ode_failure(int number, const char* format, va_list args) {
  std::fprintf(stderr, "ODE failure %d: ", number);
  std::vfprintf(stderr, format, args);
  std::fputs("\n(a value that passed the asset loaders made ODE fail)\n", stderr);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // ODE's handlers end the process with _Exit(2), which libFuzzer would not see as a crash.
  fg::ensure_ode_initialized();
  dSetErrorHandler(ode_failure);
  dSetDebugHandler(ode_failure);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::vector<Scene> scenes = [] {
    std::vector<Scene> out;
    for (const fg::TaskEntry& t : fg::registered_tasks()) out.push_back(load_scene(t.name));
    return out;
  }();
  Bytes in(data, size);
  const Scene& scene = scenes[in.u8() % scenes.size()];
  std::vector<Json> files = scene.files;
  for (int record = 0; record < 8 && !in.empty(); ++record) {
    const Field& f = scene.fields[in.u16() % scene.fields.size()];
    const uint8_t kind = in.u8();
    const uint64_t payload = in.u64();
    Json& slot = files[f.file][f.pointer];
    slot = replacement(slot, kind, payload);
  }
  const std::string dir = (fg::fuzz::scratch_dir() / "assets").string();
  for (size_t f = 0; f < files.size(); ++f)
    fg::fuzz::write_file("assets/" + scene.names[f], files[f].dump() + "\n");

  fg::Assets assets;
  fg::LearningSetup setup;
  fg::PerturbParams perturb;
  try {
    assets = fg::load_assets(dir, scene.task);
    setup = fg::make_learning_setup(assets);
    perturb = fg::load_perturb_params(assets.task->config());
  } catch (const fg::AssetError&) {
    return 0;
  }
  // From here on nothing may throw: the default goal is in range and the simulation runs.
  fg::Episode episode(assets, assets.task->default_goal());
  const fg::GaitPoses poses = fg::decode_action(setup.basis, assets.hand, setup.initial_action);
  episode.set_action_source([&](const fg::Simulation&, const fg::Goal&) { return poses; });
  const double radius = assets.task->config().object_radius;
  for (int i = 0; i < 20; ++i) {
    if (i == 10) {
      episode.sim().push_object(Eigen::Vector3d(0.6, 0, 0.8) * perturb.impulse,
                                Eigen::Vector3d(0, radius, 0));
    }
    episode.step();
    (void)episode.task_error();
    (void)episode.sim().grasp_quality();
    (void)episode.sim().finger_forces();
  }
  (void)fg::snapshot_hash(episode.sim().save());
  return 0;
}
