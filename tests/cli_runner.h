#pragma once
// Runs the `fingergait` binary under test (the FG_CLI_BINARY compile definition) through the
// shell and captures what it prints: shared by the command-line integration tests.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace fg::test {

/// Exit status (-1 when it did not exit normally) and captured output of one command.
struct Outcome {
  int status = -1;
  std::string out;
};

/// Runs `FG_CLI_BINARY args streams`; `streams` picks what is captured ("2>&1", "2>/dev/null").
inline Outcome run_fingergait(const std::string& args, const std::string& streams) {
  Outcome o;
  FILE* p = popen((std::string(FG_CLI_BINARY) + " " + args + " " + streams).c_str(), "r");
  if (!p) return o;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) o.out.append(buf, n);
  const int status = pclose(p);
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

}  // namespace fg::test
