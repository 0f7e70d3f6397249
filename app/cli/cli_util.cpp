#include "app/cli/cli_util.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "engine/hand_model.h"

namespace fg::cli {

namespace {
nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

nlohmann::json to_json(const ObjectState& s) {
  return {
      {"position", vec(s.position)},
      {"orientation", {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()}},
      {"angle", s.angle},
      {"linear_velocity", vec(s.linear_velocity)},
      {"angular_velocity", vec(s.angular_velocity)}};
}

CliAssets load_cli_assets(const std::string& dir, const std::string& task) {
  Assets assets = load_assets(dir.empty() ? default_assets_dir() : dir, task);
  // Every section now, so a bad one fails every command at start.
  TaskSections sections = load_task_sections(assets.task->config());
  return {std::move(assets), std::move(sections)};
}

CLI::Option* add_threads_option(CLI::App& cmd, int& threads, const std::string& help) {
  return cmd.add_option("--threads", threads, help)->check(CLI::Range(1, kMaxThreads));
}

int resolve_threads(int requested) {
  return requested > 0 ? requested
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string format_duration(double seconds) {
  char buf[32];
  const long t = static_cast<long>(seconds + 0.5);
  std::snprintf(buf, sizeof buf, "%ldh%02ldm%02lds", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

std::string hash_hex(uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

std::string finger_name(int f) { return f == kPalm ? "palm" : kFingerNames[f]; }

nlohmann::json to_json(const Contact& c) {
  return {{"finger", finger_name(c.finger)},
          {"segment", c.segment},
          {"position", vec(c.position)},
          {"normal", vec(c.normal)},
          {"force", vec(c.force)},
          {"force_magnitude", c.force.norm()},
          {"depth", c.depth},
          {"on_back", c.on_back}};
}

}  // namespace fg::cli
