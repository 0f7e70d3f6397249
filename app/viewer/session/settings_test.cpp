#include "app/viewer/session/settings.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace fg::viewer {
namespace {

namespace fs = std::filesystem;

class SettingsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fg_settings_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    file_ = (dir_ / "fingergait" / "viewer.json").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& text) {
    fs::create_directories(fs::path(file_).parent_path());
    std::ofstream(file_) << text;
  }
  fs::path dir_;
  std::string file_;
};

TEST_F(SettingsTest, RoundTrip) {
  ViewerSettings s;
  s.window_width = 1600;
  s.window_height = 900;
  s.camera.target = Eigen::Vector3d(0.1, 0.2, 0.3);
  s.camera.yaw = -1.2;
  s.camera.distance = 0.8;
  s.has_camera = true;
  s.toggles.forces = false;
  s.toggles.transparent_hand = true;
  s.toggles.force_scale = 0.01;
  s.speed = 0.25;
  s.last_task = "ball";
  std::stringstream warn;
  ASSERT_TRUE(save_settings(s, file_, warn));
  const ViewerSettings r = load_settings(file_, warn);
  EXPECT_EQ(warn.str(), "");
  EXPECT_EQ(r.window_width, 1600);
  EXPECT_EQ(r.window_height, 900);
  EXPECT_TRUE(r.has_camera);
  EXPECT_EQ(r.camera.target, s.camera.target);
  EXPECT_DOUBLE_EQ(r.camera.yaw, -1.2);
  EXPECT_DOUBLE_EQ(r.camera.distance, 0.8);
  EXPECT_FALSE(r.toggles.forces);
  EXPECT_TRUE(r.toggles.transparent_hand);
  EXPECT_DOUBLE_EQ(r.toggles.force_scale, 0.01);
  EXPECT_DOUBLE_EQ(r.speed, 0.25);
  EXPECT_EQ(r.last_task, "ball");
}

TEST_F(SettingsTest, MissingFileGivesDefaultsSilently) {
  std::stringstream warn;
  const ViewerSettings r = load_settings(file_, warn);
  EXPECT_EQ(warn.str(), "");
  EXPECT_EQ(r.window_width, 1280);
  EXPECT_FALSE(r.has_camera);
  EXPECT_EQ(r.last_task, "knob");
}

TEST_F(SettingsTest, CorruptFileWarnsOneLineAndUsesDefaults) {
  write("{\"window\": {\"width\": 1400,, }");
  std::stringstream warn;
  const ViewerSettings r = load_settings(file_, warn);
  const std::string w = warn.str();
  EXPECT_NE(w.find("corrupt settings file"), std::string::npos);
  EXPECT_EQ(std::count(w.begin(), w.end(), '\n'), 1);
  EXPECT_EQ(r.window_width, 1280);
}

TEST_F(SettingsTest, WrongTypesAreSkippedWithOneWarning) {
  write(
      R"({"window": {"width": "wide", "height": 800}, "speed": 2, "view": {"forces": 3}, "task": "ball"})");
  std::stringstream warn;
  const ViewerSettings r = load_settings(file_, warn);
  const std::string w = warn.str();
  EXPECT_EQ(std::count(w.begin(), w.end(), '\n'), 1);
  EXPECT_NE(w.find("\"width\""), std::string::npos);
  EXPECT_EQ(r.window_width, 1280);
  EXPECT_EQ(r.window_height, 800);
  EXPECT_DOUBLE_EQ(r.speed, 2);
  EXPECT_EQ(r.last_task, "ball");
}

TEST_F(SettingsTest, PathFollowsXdgConfigHome) {
  const char* old = std::getenv("XDG_CONFIG_HOME");
  const std::string saved = old ? old : "";
  ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(settings_path(), "/tmp/xdg-test/fingergait/viewer.json");
  ::unsetenv("XDG_CONFIG_HOME");
  ::setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(settings_path(), "/home/someone/.config/fingergait/viewer.json");
  if (old) ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
}

}  // namespace
}  // namespace fg::viewer
