#pragma once
// `fingergait regress SUITE.json`: runs each case of a suite through `eval` and checks fields of
// its summary against the case's expectations, for a CI job to gate on. Prints a table and
// exits 0 (all pass), 1 (an expectation failed) or 2 (a bad suite: one line naming the file, the
// case and the field). --junit writes JUnit XML, --json the results, --update rewrites the
// expectations from the measured figures. The suite format is in the README.

#include <functional>

#include <CLI/CLI.hpp>

namespace fg::cli {

/// Adds the `regress` subcommand; when chosen, `action` is set to the function that runs it.
void add_regress_command(CLI::App& app, std::function<int()>& action);

}  // namespace fg::cli
