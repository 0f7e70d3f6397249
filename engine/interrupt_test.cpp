// SIGINT and SIGTERM (engine/interrupt.cpp): a StopRequest records the first signal and lets the
// process go on; the cleanup handler and a second signal remove pending temporaries and end the
// process by the signal; an ignored signal stays ignored. Each ending runs in a death test.
#include "engine/interrupt.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "engine/file_util.h"

namespace fg {
namespace {

namespace fs = std::filesystem;

class InterruptDeathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // As from a terminal: a test started in a background job would inherit SIGINT ignored.
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    dir_ = fs::temp_directory_path() /
           ("fg_interrupt_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int entries() { return static_cast<int>(std::distance(fs::directory_iterator(dir_), {})); }
  static void (*handler(int sig))(int) {
    struct sigaction sa {};
    sigaction(sig, nullptr, &sa);
    return sa.sa_handler;
  }
  fs::path dir_;
};

TEST_F(InterruptDeathTest, AStopRequestRecordsTheFirstSignalAndRestoresTheHandler) {
  void (*const before)(int) = handler(SIGTERM);
  {
    StopRequest stop;
    EXPECT_EQ(stop.requested(), 0);
    std::raise(SIGTERM);
    EXPECT_EQ(stop.requested(), SIGTERM);
  }
  EXPECT_EQ(handler(SIGTERM), before);
  StopRequest again;  // a new one starts with nothing recorded
  EXPECT_EQ(again.requested(), 0);
}

TEST_F(InterruptDeathTest, ASecondSignalRemovesTemporariesAndEndsTheProcess) {
  const std::string p = (dir_ / "trace.csv").string();
  EXPECT_EXIT(
      {
        AtomicFileWriter out(p);
        out.append("time\n");
        StopRequest stop;
        std::raise(SIGINT);
        std::raise(SIGINT);
        std::_Exit(0);  // not reached
      },
      ::testing::KilledBySignal(SIGINT), "");
  EXPECT_EQ(entries(), 0);
}

TEST_F(InterruptDeathTest, TheCleanupHandlerRemovesTemporariesAndEndsByTheSignal) {
  const std::string done = (dir_ / "done.json").string(), p = (dir_ / "policy.json").string();
  EXPECT_EXIT(
      {
        install_cleanup_on_signals();
        write_file_atomically(done, "{}\n");
        AtomicFileWriter out(p);
        out.append("{\"half\":");
        std::raise(SIGTERM);
        std::_Exit(0);  // not reached
      },
      ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_TRUE(fs::exists(done));
  EXPECT_EQ(entries(), 1);
}

TEST_F(InterruptDeathTest, AnIgnoredSignalStaysIgnored) {
  EXPECT_EXIT(
      {
        std::signal(SIGINT, SIG_IGN);
        install_cleanup_on_signals();
        std::raise(SIGINT);
        StopRequest stop;
        std::raise(SIGINT);
        std::_Exit(stop.requested() == 0 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_F(InterruptDeathTest, DieBySignalEndsTheProcessByIt) {
  EXPECT_EXIT(die_by_signal(SIGTERM), ::testing::KilledBySignal(SIGTERM), "");
}

}  // namespace
}  // namespace fg
