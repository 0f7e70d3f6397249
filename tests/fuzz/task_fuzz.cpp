// libFuzzer harness of the task reader (load_task_config, assets/tasks/<name>.json) and of every
// section reader that takes a loaded task: controller, objective, optimizer (with its pose
// names), eval, learning, perturb, refine and aggregate, checked the way load_assets and
// make_learning_setup check them against the shipped hand, world and poses; then the loaded
// task's default and sampled goals must pass its own goal check. A refusal is an AssetError;
// anything else is a finding.

#include <random>

#include "engine/assets.h"
#include "engine/perturbation.h"
#include "policy/acting/online_refinement.h"
#include "policy/learning/aggregation.h"
#include "policy/learning/learning_setup.h"
#include "policy/learning/value_iteration.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fg::Assets shipped = fg::load_assets(fg::fuzz::shipped_assets(), "knob");
  const std::string path = fg::fuzz::write_file("task.json", data, size);
  fg::fuzz::expect_asset_error_only([&] {
    fg::TaskConfig config = fg::load_task_config(path);
    // As load_assets: the name picks the task, and the start pose must be in poses.json.
    const fg::TaskEntry* entry = nullptr;
    for (const fg::TaskEntry& t : fg::registered_tasks()) {
      if (config.name == t.name) entry = &t;
    }
    if (!entry) return;
    fg::Assets assets;
    assets.directory = shipped.directory;
    assets.hand = shipped.hand;
    assets.world = shipped.world;
    assets.poses = shipped.poses;
    assets.task = entry->make(std::move(config));
    try {
      (void)assets.start_pose();
    } catch (const std::invalid_argument&) {
      return;  // load_assets turns this into an AssetError naming hand.start_pose
    }
    const fg::TaskConfig& c = assets.task->config();
    (void)fg::make_learning_setup(assets);  // controller, objective, optimizer, eval
    (void)fg::load_learning_params(c);
    (void)fg::load_perturb_params(c);
    (void)fg::load_refine_params(c);
    if (c.document.contains("aggregate")) (void)fg::load_aggregation_params(c);
    // A task that loads has a default goal and samples goals inside its own range: check_goal
    // throwing here (std::invalid_argument, uncaught) is a finding.
    assets.task->check_goal(assets.task->default_goal());
    std::mt19937_64 rng(size);
    for (int i = 0; i < 4; ++i) assets.task->check_goal(assets.task->sample_goal(rng));
  });
  return 0;
}
