// Every section of a task file is read at once: the shipped files load, and a bad value in any
// section is an AssetError naming the file and the field.
#include "policy/task_sections.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "engine/asset_error.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

TaskConfig task_with(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  TaskConfig c = load_task_config(kAssets + "/tasks/" + name + ".json");
  edit(c.document);
  return c;
}

TEST(TaskSections, ShippedTasksLoad) {
  const TaskSections knob = load_task_sections(load_task_config(kAssets + "/tasks/knob.json"));
  EXPECT_FALSE(knob.aggregation.has_value());
  const TaskSections ball = load_task_sections(load_task_config(kAssets + "/tasks/ball.json"));
  ASSERT_TRUE(ball.aggregation.has_value());
  EXPECT_GE(ball.aggregation->rounds, 1);
  EXPECT_GT(ball.refine.generations, 0);
}

TEST(TaskSections, ABadValueInAnySectionNamesItsField) {
  struct Case {
    std::string task, section, field;
    nlohmann::json value;
  };
  const std::vector<Case> cases = {
      {"knob", "controller", "max_phase_time", -1}, {"knob", "objective", "force_epsilon", "x"},
      {"knob", "optimizer", "sigma", 1e308},        {"knob", "learning", "gamma", 2},
      {"knob", "perturb", "impulse", -1},           {"knob", "eval", "seconds", 0},
      {"ball", "refine", "generations", -3},        {"ball", "aggregate", "rounds", 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.section + "." + c.field);
    const TaskConfig t = task_with(c.task, [&](nlohmann::json& d) {
      ASSERT_TRUE(d[c.section].contains(c.field)) << "no such field in the shipped file";
      d[c.section][c.field] = c.value;
    });
    try {
      load_task_sections(t);
      ADD_FAILURE() << "accepted";
    } catch (const AssetError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.task + ".json"), std::string::npos) << what;
      EXPECT_NE(what.find(c.section + "." + c.field), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace fg
