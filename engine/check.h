#pragma once
// FG_ASSERT(condition): the one invariant check of the code base (an index in range, sizes that
// must agree). Debug builds print the condition, file and line and abort; release builds
// compile it away, so it guards programming errors, never input (input gets an AssetError).

#include <cstdio>
#include <cstdlib>

namespace fg {

/// Reports a failed FG_ASSERT and aborts.
[[noreturn]] inline void assert_failed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: invariant failed: %s\n", file, line, condition);
  std::abort();
}

}  // namespace fg

#ifdef NDEBUG
#define FG_ASSERT(condition) ((void)0)
#else
#define FG_ASSERT(condition) \
  ((condition) ? (void)0 : ::fg::assert_failed(#condition, __FILE__, __LINE__))
#endif
