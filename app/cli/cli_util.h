#pragma once
// Small helpers shared by the CLI subcommands: turning engine values into JSON, loading
// assets, thread counts.

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "engine/assets.h"
#include "engine/contact.h"
#include "engine/task.h"
#include "policy/task_sections.h"

namespace fg::cli {

/// JSON of an object state (hand frame, relative to the start).
nlohmann::json to_json(const ObjectState& s);
/// JSON of one contact.
nlohmann::json to_json(const Contact& c);

/// A task's assets and the typed sections of its task file, read once as they load: what a
/// subcommand takes its settings from (it never reads the task file's document again).
struct CliAssets {
  Assets assets;
  TaskSections sections;
};

/// Assets of `task` from `dir`, or from the default assets folder when `dir` is empty, with
/// every section of the task file read and checked (AssetError for the first bad one).
CliAssets load_cli_assets(const std::string& dir, const std::string& task);

/// Most worker threads a command accepts: far above any core count we run on, and a bound on
/// the memory (one simulation per thread) a mistyped value can claim.
constexpr int kMaxThreads = 256;

/// Adds `--threads` (1..kMaxThreads) writing to `threads`.
CLI::Option* add_threads_option(CLI::App& cmd, int& threads, const std::string& help);

/// `requested` worker threads, or every core when it is 0.
int resolve_threads(int requested);

/// A wall-clock duration as "1h02m03s".
std::string format_duration(double seconds);

/// A 64-bit hash as 16 lowercase hex digits (how JSON reports give state_hash).
std::string hash_hex(uint64_t hash);

/// Name of finger f or "palm".
std::string finger_name(int f);

}  // namespace fg::cli
