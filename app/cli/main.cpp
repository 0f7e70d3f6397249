// fingergait: the command-line front end. Subcommands run headless and never touch a display;
// with no subcommand the viewer opens (when built with it).

#include <functional>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/cli/eval_command.h"
#include "app/cli/optimize_command.h"
#include "app/cli/regress_command.h"
#include "app/cli/run_command.h"
#include "app/cli/soak_command.h"
#include "app/cli/train_command.h"
#include "engine/asset_error.h"
#include "engine/assets.h"
#include "engine/interrupt.h"
#include "policy/cluster/cluster.h"

#ifdef FINGERGAIT_HAVE_VIEWER
#include "app/viewer/gl/resource_paths.h"
#include "app/viewer/view_command.h"
#endif

#ifndef FINGERGAIT_VERSION
#define FINGERGAIT_VERSION "unknown"
#endif

namespace {

// The version and the folders the binary resolved: what an installed copy actually reads.
std::string version_text() {
  std::string text =
      std::string("fingergait ") + FINGERGAIT_VERSION + "\nassets: " + fg::default_assets_dir();
#ifdef FINGERGAIT_HAVE_VIEWER
  text += "\nshaders: " + fg::viewer::default_shaders_dir();
#endif
  return text;
}

// The command line's subcommand, run; its exit status.
int run_command_line(int argc, char** argv) {
  CLI::App app{"fingergait: a simulated hand that reaches goals by finger gaiting"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", version_text,
                       "Print the version and the assets and shaders folders in use");
  std::function<int()> action;
  fg::cli::add_run_command(app, action);
  fg::cli::add_optimize_command(app, action);
  fg::cli::add_train_command(app, action);
  fg::cli::add_eval_command(app, action);
  fg::cli::add_regress_command(app, action);
  fg::cli::add_soak_command(app, action);
#ifdef FINGERGAIT_HAVE_VIEWER
  fg::viewer::add_view_command(app, action);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help
  } catch (const CLI::ParseError& e) {
    // One line, like every other error (CLI11's own message adds a second).
    std::cerr << "fingergait: error: " << e.what() << " (see fingergait --help)\n";
    return 2;
  }
  if (!action) {
#ifdef FINGERGAIT_HAVE_VIEWER
    action = fg::viewer::default_action();
#else
    std::cerr << "fingergait: built without the viewer; use a subcommand (e.g. `fingergait run "
                 "--task "
              << fg::default_task_name() << "`), see --help\n";
    return 2;
#endif
  }
  try {
    return action();
  } catch (const std::exception& e) {
    std::cerr << "fingergait: error: " << e.what() << "\n";
    // The other ranks would wait for this one until their timeout: end the job now.
    if (fg::cluster_size() > 1) fg::cluster_abort(2);
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun every rank runs the command; rank 0 alone prints its report (the others'
  // stdout is dropped) and writes files.
  fg::cluster_init(&argc, &argv);
  if (!fg::cluster_leader()) std::cout.rdbuf(nullptr);
  // Ctrl+C or SIGTERM in any command leaves no half-written output file (FILE.tmp.PID) behind.
  fg::install_cleanup_on_signals();
  const int status = run_command_line(argc, argv);
  fg::cluster_finalize();
  return status;
}
