#include "engine/ode_runtime.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include <ode/ode.h>

namespace fg {

namespace {

thread_local int t_messages = 0;

// dWorldStep reports degenerate contact sets ("LCP internal error") as messages; they are
// recoverable, so count them instead of printing one line per step.
void count_message(int, const char*, va_list) { ++t_messages; }

// dError and dDebug call exit(1) and abort() (a SIGABRT) once the handler returns. Throwing
// instead was tried: the unwinding runs ODE destructors that fail their own assertions, which
// ends in std::terminate. So the handler reports and ends the process itself, with the status
// of every other error. Values that make ODE fail are meant to be refused when assets load.
[[noreturn]] void exit_on_failure(const char* kind, int number, const char* format, va_list args) {
  std::fprintf(stderr, "fingergait: error: ODE %s %d: ", kind, number);
  std::vfprintf(stderr, format, args);
  std::fputs(" (the simulation cannot continue; check the asset values)\n", stderr);
  std::fflush(stderr);
  std::_Exit(2);
}

void on_error(int number, const char* format, va_list args) {
  exit_on_failure("error", number, format, args);
}

void on_debug(int number, const char* format, va_list args) {
  exit_on_failure("internal error", number, format, args);
}

}  // namespace

void ensure_ode_initialized() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(count_message);
    dSetErrorHandler(on_error);
    dSetDebugHandler(on_debug);
  });
}

void ensure_ode_thread_data() {
  thread_local bool allocated = false;
  if (!allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    allocated = true;
  }
}

int ode_messages_on_this_thread() { return t_messages; }

}  // namespace fg
