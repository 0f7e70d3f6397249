#pragma once
// `fingergait eval`: a policy's success rate and time to goal over many goals.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace fg::cli {

/// Adds the `eval` subcommand; when chosen, `action` is set to the function that runs it.
void add_eval_command(CLI::App& app, std::function<int()>& action);

/// Parses `args` (what follows `fingergait eval`) as `eval` does, throwing CLI::ParseError on a
/// bad one; the returned function runs that evaluation and returns its `--json` report.
std::function<nlohmann::json()> parse_eval_arguments(const std::vector<std::string>& args);

}  // namespace fg::cli
