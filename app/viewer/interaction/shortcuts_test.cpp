#include "app/viewer/interaction/shortcuts.h"

#include <set>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace fg::viewer {
namespace {

TEST(Shortcuts, GuideConventions) {
  EXPECT_EQ(key_action(GLFW_KEY_SPACE, 0, false), Action::kTogglePause);
  EXPECT_EQ(key_action(GLFW_KEY_RIGHT, 0, false), Action::kStep);
  EXPECT_EQ(key_action(GLFW_KEY_BACKSPACE, 0, false), Action::kReset);
  EXPECT_EQ(key_action(GLFW_KEY_MINUS, 0, false), Action::kSlower);
  EXPECT_EQ(key_action(GLFW_KEY_EQUAL, 0, false), Action::kFaster);
  EXPECT_EQ(key_action(GLFW_KEY_KP_ADD, 0, false), Action::kFaster);
  EXPECT_EQ(key_action(GLFW_KEY_F1, 0, false), Action::kToggleHelp);
  EXPECT_EQ(key_action(GLFW_KEY_P, GLFW_MOD_CONTROL, false), Action::kScreenshot);
  EXPECT_EQ(key_action(GLFW_KEY_P, 0, false), Action::kNone);
  EXPECT_EQ(key_action(GLFW_KEY_Q, GLFW_MOD_CONTROL, false), Action::kQuit);
  EXPECT_EQ(key_action(GLFW_KEY_C, GLFW_MOD_CONTROL, false), Action::kNone);
}

TEST(Shortcuts, OnlyStepAndSpeedRepeat) {
  EXPECT_EQ(key_action(GLFW_KEY_RIGHT, 0, true), Action::kStep);
  EXPECT_EQ(key_action(GLFW_KEY_MINUS, 0, true), Action::kSlower);
  EXPECT_EQ(key_action(GLFW_KEY_SPACE, 0, true), Action::kNone);
  EXPECT_EQ(key_action(GLFW_KEY_BACKSPACE, 0, true), Action::kNone);
  EXPECT_EQ(key_action(GLFW_KEY_P, GLFW_MOD_CONTROL, true), Action::kNone);
}

TEST(Shortcuts, EveryActionHasAKeyAndTheHelpListsThem) {
  std::set<Action> reached;
  for (int key = 0; key <= GLFW_KEY_LAST; ++key) {
    for (int mods : {0, GLFW_MOD_CONTROL}) reached.insert(key_action(key, mods, false));
  }
  reached.erase(Action::kNone);
  EXPECT_EQ(reached.size(), static_cast<size_t>(Action::kQuit));  // kNone is 0, kQuit the last
  EXPECT_GE(shortcuts().size(), reached.size());
}

TEST(Shortcuts, TheHelpListsTheMouse) {
  std::set<std::string> keys;
  for (const Shortcut& s : shortcuts()) keys.insert(s.keys);
  for (const char* k : {"Left drag", "Right drag", "Ctrl+right-drag", "Scroll", "Double-click"})
    EXPECT_EQ(keys.count(k), 1u) << k;
}

}  // namespace
}  // namespace fg::viewer
