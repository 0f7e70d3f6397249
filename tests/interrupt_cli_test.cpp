// Ctrl+C (SIGINT) and SIGTERM end to end: `run --trace FILE` stopped mid-run leaves the rows
// recorded so far as a complete trace at FILE and no FILE.tmp.PID, and ends by the signal; a
// command without an early stop (regress --junit) leaves no temporary file either.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class InterruptCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fg_interrupt_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (pid_ > 0) {  // a failed test must not leave the child running
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    fs::remove_all(dir_);
  }

  // Starts the binary with `args`, stdout to /dev/null and stderr to dir_/stderr.txt.
  void start(const std::vector<std::string>& args) {
    const std::string err = (dir_ / "stderr.txt").string();
    pid_ = fork();
    if (pid_ == 0) {
      // As from a terminal: a test started in a background job would inherit SIGINT ignored.
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
      if (!std::freopen("/dev/null", "w", stdout) || !std::freopen(err.c_str(), "w", stderr))
        _exit(127);
      std::vector<char*> argv{const_cast<char*>(FG_CLI_BINARY)};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(FG_CLI_BINARY, argv.data());
      _exit(127);
    }
    ASSERT_GT(pid_, 0);
  }

  // The child's temporary file for `file` (FILE.tmp.PID).
  fs::path temporary(const fs::path& file) const {
    return file.string() + ".tmp." + std::to_string(pid_);
  }

  // Polls until `p` exists with at least `bytes` bytes; false after 20 s or if the child ended.
  bool wait_for_file(const fs::path& p, uintmax_t bytes) {
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    while (Clock::now() < deadline) {
      std::error_code ec;
      const uintmax_t size = fs::file_size(p, ec);
      if (!ec && size >= bytes) return true;
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  // Waits up to 60 s for the child; its raw wait status, or -1 (then it is killed).
  int wait_child() {
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (Clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return status;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }

  // Names in dir_ that look like a temporary file of an atomic writer.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename().string().find(".tmp.") != std::string::npos)
        names.push_back(e.path().filename().string());
    return names;
  }

  // Sends `sig` to a long traced run once its temporary trace holds a few chunks of rows and
  // checks the outcome: killed by `sig`, a complete trace at FILE, no temporary, one line.
  void interrupt_traced_run(int sig, const std::string& name) {
    const fs::path trace = dir_ / "trace.csv";
    start({"run", "--task", "knob", "--pose", "power", "--seconds", "100000", "--trace",
           trace.string()});
    const fs::path tmp = temporary(trace);
    ASSERT_TRUE(wait_for_file(tmp, 2u << 20)) << tmp << " never grew to 2 MB";
    ASSERT_EQ(kill(pid_, sig), 0);
    const int status = wait_child();
    ASSERT_NE(status, -1) << "still running 60 s after " << name;
    ASSERT_TRUE(WIFSIGNALED(status)) << "exited with " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), sig);  // a shell shows 128 + sig: 130 for SIGINT, 143 for SIGTERM
    EXPECT_EQ(temporaries(), std::vector<std::string>{});

    // The trace: a header and complete rows of as many fields, times increasing.
    ASSERT_TRUE(fs::exists(trace));
    const std::string text = read_text(trace);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');
    std::istringstream lines(text);
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header.rfind("time,phase,", 0), 0u) << header;
    const auto fields = [](const std::string& l) {
      return 1 + std::count(l.begin(), l.end(), ',');
    };
    long rows = 0;
    double last_time = -1;
    for (std::string l; std::getline(lines, l); ++rows) {
      ASSERT_EQ(fields(l), fields(header)) << "row " << rows + 1 << ": " << l;
      const double t = std::stod(l.substr(0, l.find(',')));
      ASSERT_GT(t, last_time) << "row " << rows + 1;
      last_time = t;
    }
    EXPECT_GT(rows, 1000);

    // One stderr line names the signal, the row count and the file.
    const std::string err = read_text(dir_ / "stderr.txt");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("run: interrupted by " + name), std::string::npos) << err;
    EXPECT_NE(err.find("(" + std::to_string(rows) + " rows)"), std::string::npos) << err;
    EXPECT_NE(err.find(trace.string()), std::string::npos) << err;
  }

  fs::path dir_;
  pid_t pid_ = -1;
};

TEST_F(InterruptCli, CtrlCKeepsTheTraceSoFarAndLeavesNoTemporary) {
  interrupt_traced_run(SIGINT, "SIGINT");
}

TEST_F(InterruptCli, SigtermKeepsTheTraceSoFarAndLeavesNoTemporary) {
  interrupt_traced_run(SIGTERM, "SIGTERM");
}

// regress opens its --junit file before the first case runs and writes it at the end.
TEST_F(InterruptCli, AnInterruptedRegressLeavesNoTemporary) {
  for (int sig : {SIGINT, SIGTERM}) {
    const fs::path junit = dir_ / "junit.xml";
    start({"regress", FG_REGRESSION_SUITE, "--threads", "1", "--junit", junit.string()});
    ASSERT_TRUE(wait_for_file(temporary(junit), 0)) << temporary(junit) << " never appeared";
    ASSERT_EQ(kill(pid_, sig), 0);
    const int status = wait_child();
    ASSERT_NE(status, -1) << "still running 60 s after signal " << sig;
    ASSERT_TRUE(WIFSIGNALED(status)) << "exited with " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_FALSE(fs::exists(junit));
    EXPECT_EQ(temporaries(), std::vector<std::string>{});
  }
}

}  // namespace
