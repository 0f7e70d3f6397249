#include "engine/interrupt.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include "engine/file_util.h"

namespace fg {

namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM};

// The signal a StopRequest recorded (0: none yet), and whether one exists.
std::atomic<int> requested_signal{0};
std::atomic<bool> stop_request_alive{false};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<bool>::is_always_lock_free,
              "signal handlers use these");

// Only async-signal-safe calls from here on: this runs inside a handler.
[[noreturn]] void remove_temporaries_and_die(int sig) noexcept {
  remove_pending_temporaries();
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(sig);
  ::_exit(128 + sig);  // not reached: the default action of SIGINT and SIGTERM ends the process
}

extern "C" void cleanup_handler(int sig) { remove_temporaries_and_die(sig); }

extern "C" void record_handler(int sig) {
  int none = 0;
  if (!requested_signal.compare_exchange_strong(none, sig)) remove_temporaries_and_die(sig);
}

// Installs `handler` for `sig` unless the signal is ignored; the previous action in `old`.
// Both signals are blocked while either handler runs, so one handler never interrupts another
// in the same thread.
bool install(int sig, void (*handler)(int), struct sigaction* old) {
  if (::sigaction(sig, nullptr, old) != 0 || old->sa_handler == SIG_IGN) return false;
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  for (int s : kSignals) sigaddset(&sa.sa_mask, s);
  sa.sa_flags = SA_RESTART;  // a write or a wait in progress goes on instead of failing
  return ::sigaction(sig, &sa, nullptr) == 0;
}

struct sigaction saved[sizeof kSignals / sizeof kSignals[0]];
bool replaced[sizeof kSignals / sizeof kSignals[0]];

}  // namespace

void install_cleanup_on_signals() {
  for (int sig : kSignals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
    install(sig, cleanup_handler, &old);
  }
}

StopRequest::StopRequest() {
  if (stop_request_alive.exchange(true))
    throw std::logic_error("StopRequest: only one may exist at a time");
  requested_signal.store(0);
  for (size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i)
    replaced[i] = install(kSignals[i], record_handler, &saved[i]);
}

StopRequest::~StopRequest() {
  for (size_t i = 0; i < sizeof kSignals / sizeof kSignals[0]; ++i)
    if (replaced[i]) ::sigaction(kSignals[i], &saved[i], nullptr);
  stop_request_alive.store(false);
}

int StopRequest::requested() const noexcept { return requested_signal.load(); }

void die_by_signal(int sig) {
  std::cout.flush();
  std::fflush(nullptr);
  remove_temporaries_and_die(sig);
}

const char* signal_name(int sig) noexcept {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

}  // namespace fg
