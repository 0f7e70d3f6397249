// Atomic output files (engine/file_util.cpp): the file appears whole or not at all, pieces are
// written as they come, a write error is an exception naming the path, and the temporary files
// of live writers are listed for a signal handler to remove.
#include "engine/file_util.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace fg {
namespace {

namespace fs = std::filesystem;

class FileUtilTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fg_file_util_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  int entries() { return static_cast<int>(std::distance(fs::directory_iterator(dir_), {})); }
  fs::path dir_;
};

TEST_F(FileUtilTest, PiecesAppearOnlyOnCommit) {
  const fs::path p = dir_ / "trace.csv";
  {
    AtomicFileWriter out(p.string());
    out.append("a,b\n");
    out.append("1,2\n");
    EXPECT_FALSE(fs::exists(p));
    out.commit();
  }
  EXPECT_EQ(read(p), "a,b\n1,2\n");
  EXPECT_EQ(entries(), 1);  // no temporary left
}

TEST_F(FileUtilTest, AnUncommittedWriterLeavesNothingAndKeepsTheOldFile) {
  const fs::path p = dir_ / "policy.json";
  write_file_atomically(p.string(), "old\n");
  {
    AtomicFileWriter out(p.string());
    out.append("half of a new");
  }
  EXPECT_EQ(read(p), "old\n");
  EXPECT_EQ(entries(), 1);
}

TEST_F(FileUtilTest, AMissingFolderFailsAtOnceNamingThePath) {
  const std::string p = (dir_ / "no" / "such" / "out.csv").string();
  try {
    AtomicFileWriter out(p);
    FAIL() << "opened " << p;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot write"), std::string::npos) << e.what();
  }
}

TEST_F(FileUtilTest, AFullDeviceIsAWriteError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  AtomicFileWriter out("/dev/full");
  try {
    out.append(std::string(1 << 16, 'x'));
    out.commit();
    FAIL() << "wrote to /dev/full";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full: write failed"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_F(FileUtilTest, ASpecialFileIsWrittenInPlaceNotReplaced) {
  write_file_atomically("/dev/null", "discarded\n");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_FALSE(fs::exists("/dev/null.tmp." + std::to_string(::getpid())));
}

TEST_F(FileUtilTest, ATemporaryIsListedUntilCommittedOrDestroyed) {
  const int before = pending_temporary_count();
  {
    AtomicFileWriter out((dir_ / "a.csv").string());
    EXPECT_EQ(pending_temporary_count(), before + 1);
    out.commit();
    EXPECT_EQ(pending_temporary_count(), before);
  }
  {
    AtomicFileWriter out((dir_ / "b.csv").string());
    EXPECT_EQ(pending_temporary_count(), before + 1);
  }
  EXPECT_EQ(pending_temporary_count(), before);
  AtomicFileWriter special("/dev/null");  // no temporary to list
  EXPECT_EQ(pending_temporary_count(), before);
}

TEST_F(FileUtilTest, RemovingPendingTemporariesSparesCommittedFiles) {
  write_file_atomically((dir_ / "done.json").string(), "done\n");
  {
    AtomicFileWriter a((dir_ / "a.csv").string()), b((dir_ / "b.csv").string());
    a.append("half");
    EXPECT_EQ(entries(), 3);
    remove_pending_temporaries();
    EXPECT_EQ(entries(), 1);
    EXPECT_EQ(pending_temporary_count(), 0);
    // What a handler removed cannot be committed; the writer still says so cleanly.
    EXPECT_THROW(a.commit(), std::runtime_error);
  }
  EXPECT_EQ(read(dir_ / "done.json"), "done\n");
  EXPECT_EQ(entries(), 1);
  // The slots are free again for new writers.
  AtomicFileWriter c((dir_ / "c.csv").string());
  EXPECT_EQ(pending_temporary_count(), 1);
  remove_pending_temporaries();
  EXPECT_EQ(entries(), 1);
}

TEST_F(FileUtilTest, MoreWritersThanListSlotsStillWork) {
  std::vector<std::unique_ptr<AtomicFileWriter>> writers;
  for (int i = 0; i < 100; ++i)
    writers.push_back(std::make_unique<AtomicFileWriter>((dir_ / std::to_string(i)).string()));
  EXPECT_EQ(pending_temporary_count(), 64);  // the rest are unlisted, not refused
  for (auto& w : writers) {
    w->append("x\n");
    w->commit();
  }
  writers.clear();
  EXPECT_EQ(pending_temporary_count(), 0);
  EXPECT_EQ(entries(), 100);
}

TEST_F(FileUtilTest, WritersInManyThreadsKeepTheListConsistent) {
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([this, t] {
      for (int i = 0; i < 200; ++i) {
        const std::string p = (dir_ / (std::to_string(t) + "_" + std::to_string(i % 4))).string();
        AtomicFileWriter out(p);
        out.append("row\n");
        if (i % 2 == 0) out.commit();
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(pending_temporary_count(), 0);
  EXPECT_EQ(entries(), 8 * 2);  // files 0 and 2 of each thread were committed, nothing else left
}

}  // namespace
}  // namespace fg
