#pragma once
// Runs the `fingergait` binary under test (the FG_CLI_BINARY compile definition) through the
// shell and captures what it prints: shared by the command-line integration tests.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

namespace fg::test {

/// Exit status (-1 when it did not exit normally) and captured output of one command.
struct Outcome {
  int status = -1;
  std::string out;
};

/// Runs the shell command `command streams`; `streams` picks what is captured ("2>&1",
/// "2>/dev/null").
inline Outcome run_shell(const std::string& command, const std::string& streams) {
  Outcome o;
  FILE* p = popen((command + " " + streams).c_str(), "r");
  if (!p) return o;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) o.out.append(buf, n);
  const int status = pclose(p);
  o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

/// Runs `FG_CLI_BINARY args streams`; `streams` picks what is captured ("2>&1", "2>/dev/null").
inline Outcome run_fingergait(const std::string& args, const std::string& streams) {
  return run_shell(std::string(FG_CLI_BINARY) + " " + args, streams);
}

/// Starts `args` (args[0] is the program's path) with stdout to /dev/null; its pid.
inline pid_t spawn(std::vector<std::string> args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!freopen("/dev/null", "w", stdout)) _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

/// Waits for `pid`: its exit status, or 128 + the signal that ended it.
inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace fg::test
