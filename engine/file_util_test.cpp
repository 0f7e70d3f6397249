// Atomic output files (engine/file_util.cpp): the file appears whole or not at all, pieces are
// written as they come, and a write error is an exception naming the path.
#include "engine/file_util.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

}  // namespace
}  // namespace fg
