#pragma once
// Policy files (`assets/policies/<task>.json`): format version, task name, a hash of the
// assets the policy was trained with, the pose basis, and the states with their values and
// actions; a cycle library's records go to a binary cycles file beside it (`<task>.cycles`),
// which the policy file names with its size and checksum. Loading validates everything;
// writing is atomic.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/assets.h"
#include "policy/acting/cycle_library.h"
#include "policy/acting/knn_policy.h"
#include "policy/core/pose_basis.h"

namespace fg {

/// A trained policy as stored on disk.
struct PolicyFile {
  std::string task;
  uint64_t asset_hash = 0;
  PoseBasis basis;
  KnnPolicy policy;
  /// Recorded cycles (`train --library`); when not empty the stored actions come from here
  /// instead of the k-NN (scored by the task's "library" section).
  CycleLibrary library;
  /// How it was trained (command, seed, sweeps, wall time), kept as given.
  nlohmann::json training = nlohmann::json::object();
};

/// FNV-1a hash of the bytes of hand.json, world.json, poses.json and tasks/<task>.json (without
/// its usage-only sections and the task's asked_fields()): a policy is only valid for the assets
/// it was trained with.
uint64_t asset_hash(const Assets& assets);

/// Writes the file atomically, and a policy with recorded cycles also its cycles file
/// (cycles_file_path); throws std::runtime_error naming the path.
void save_policy_file(const std::string& path, const PolicyFile& p);

/// The cycles file written beside a policy file: `<name>.cycles` for `<name>.json`, else
/// `<path>.cycles` (policy/formats/cycle_codec.h).
std::string cycles_file_path(const std::string& policy_path);

/// Removes a policy file and its cycles file, where they exist.
void remove_policy_file(const std::string& path);

struct TaskSections;

/// Reads and validates a policy for `assets`: format, task, asset hash, sizes, finite numbers;
/// a policy with recorded cycles needs the task file's "library" section (scored by
/// `sections.library`, the task's sections as loaded with the assets: policy/task_sections.h).
/// Throws AssetError naming the file and what is wrong.
PolicyFile load_policy_file(const std::string& path, const Assets& assets,
                            const TaskSections& sections);
/// As above, reading the task file's sections first (for callers that hold only the assets).
PolicyFile load_policy_file(const std::string& path, const Assets& assets);

/// The shipped policy of the task: <assets>/policies/<task>.json.
std::string shipped_policy_path(const Assets& assets);

/// Loads `path`, or the task's shipped policy when `path` is empty; a missing shipped policy is
/// an AssetError that says how to train one.
PolicyFile load_policy_or_shipped(const std::string& path, const Assets& assets,
                                  const TaskSections& sections);
PolicyFile load_policy_or_shipped(const std::string& path, const Assets& assets);

}  // namespace fg
