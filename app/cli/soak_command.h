#pragma once
// `fingergait soak`: random goals one after another with random pushes for a long span of
// simulated time, sampling the process's resident memory (scripts/soak.sh runs it per task).

#include <functional>

#include <CLI/CLI.hpp>

namespace fg::cli {

/// Adds the `soak` subcommand; when chosen, `action` is set to the function that runs it.
void add_soak_command(CLI::App& app, std::function<int()>& action);

/// Resident memory of this process in KiB (/proc/self/statm), or -1 when it cannot be read.
long resident_kib();

}  // namespace fg::cli
