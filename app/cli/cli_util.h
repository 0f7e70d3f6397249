#pragma once
// Small helpers shared by the CLI subcommands: turning engine values into JSON, loading
// assets, thread counts.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/assets.h"
#include "engine/contact.h"
#include "engine/task.h"

namespace fg::cli {

/// JSON of an object state (hand frame, relative to the start).
nlohmann::json to_json(const ObjectState& s);
/// JSON of a goal for the given task kind.
nlohmann::json to_json(const Goal& g, bool knob);
/// JSON of one contact.
nlohmann::json to_json(const Contact& c);

/// Assets of `task` from `dir`, or from the default assets folder when `dir` is empty.
Assets load_cli_assets(const std::string& dir, const std::string& task);

/// `requested` worker threads, or every core when it is 0.
int resolve_threads(int requested);

/// Name of finger f or "palm".
std::string finger_name(int f);

}  // namespace fg::cli
