#pragma once
// Ctrl+C (SIGINT) and SIGTERM: a command told to stop leaves no temporary file behind, and a
// command that can stop early (run --trace) finishes what it wrote instead.

namespace fg {

/// From now on a SIGINT or SIGTERM removes every pending AtomicFileWriter temporary, then ends
/// the process by that signal as if it were unhandled. A signal already ignored (nohup, a
/// background job) stays ignored; one that already has a handler keeps it.
void install_cleanup_on_signals();

/// While it exists, a first SIGINT or SIGTERM is only recorded, for a loop that then stops
/// early and finishes its output; a second one removes the pending temporaries and ends the
/// process at once. One at a time; the previous handlers come back when it is destroyed.
class StopRequest {
 public:
  /// Installs the recording handlers (not for a signal that is ignored).
  StopRequest();
  ~StopRequest();
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;

  /// The first signal received since construction (SIGINT or SIGTERM), or 0.
  int requested() const noexcept;
};

/// Ends the process by `sig` with that signal's default action, so a parent (a shell loop, a
/// test) sees it killed by `sig` (status 128 + sig in a shell). Flushes std::cout first.
[[noreturn]] void die_by_signal(int sig);

/// "SIGINT" or "SIGTERM" (the signals handled here); "a signal" for any other.
const char* signal_name(int sig) noexcept;

}  // namespace fg
