// Snapshot -> restore -> step is bitwise identical: in the same world, in a fresh one, and
// with two simulations stepping at the same time in two threads. Plus a golden hash.

#include "engine/snapshot.h"

#include <atomic>
#include <cstdio>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "engine/asset_error.h"
#include "engine/assets.h"
#include "engine/simulation.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

constexpr int kWarmupSteps = 45;  // N: into contact
constexpr int kReplaySteps = 60;  // M

// Hash of the state after each of `steps` steps.
std::vector<uint64_t> record(Simulation& sim, int steps) {
  std::vector<uint64_t> out;
  out.reserve(steps);
  for (int i = 0; i < steps; ++i) {
    sim.step();
    out.push_back(snapshot_hash(sim.save()));
  }
  return out;
}

class SnapshotTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    assets_ = std::make_unique<Assets>(load_assets(kAssets, GetParam()));
    // Close the hand on the object so the replay runs through many contacts: the palm faces
    // down onto a dial or a lid, and up under the ball.
    targets_ = assets_->poses.get(assets_->task->goal_kind() == GoalKind::kAngle ? "power" : "cup");
  }
  std::unique_ptr<Simulation> make_sim() const {
    return std::make_unique<Simulation>(assets_->hand, assets_->world, *assets_->task,
                                        assets_->start_pose());
  }
  std::unique_ptr<Assets> assets_;
  JointVector targets_;
};

// Steps N, saves, and returns the hashes of M steps replayed from a restore of that snapshot
// (the reference every other replay must match).
std::vector<uint64_t> reference_replay(Simulation& sim, const JointVector& targets,
                                       SimSnapshot& saved) {
  sim.set_targets(targets);
  for (int i = 0; i < kWarmupSteps; ++i) sim.step();
  saved = sim.save();
  sim.restore(saved);
  return record(sim, kReplaySteps);
}

TEST_P(SnapshotTest, RestoreThenStepRepeatsInTheSameWorld) {
  auto sim = make_sim();
  SimSnapshot saved;
  const std::vector<uint64_t> first = reference_replay(*sim, targets_, saved);
  ASSERT_FALSE(sim->contacts().empty());
  sim->restore(saved);
  EXPECT_EQ(sim->steps(), kWarmupSteps);
  EXPECT_EQ(sim->targets(), targets_);
  const std::vector<uint64_t> second = record(*sim, kReplaySteps);
  EXPECT_EQ(first, second);
  // The state really changes along the way (the test would pass trivially otherwise).
  EXPECT_NE(first.front(), first.back());
}

TEST_P(SnapshotTest, RestoreIntoAFreshSimulationRepeats) {
  auto sim = make_sim();
  SimSnapshot saved;
  const std::vector<uint64_t> first = reference_replay(*sim, targets_, saved);
  // A fresh world built at a different pose, with other targets, stepped, then restored.
  Simulation fresh(assets_->hand, assets_->world, *assets_->task, assets_->poses.get("open"));
  fresh.set_targets(assets_->poses.get("relaxed"));
  fresh.step();
  fresh.restore(saved);
  EXPECT_EQ(fresh.targets(), targets_);
  EXPECT_EQ(record(fresh, kReplaySteps), first);
}

TEST_P(SnapshotTest, TwoThreadsSteppingAtOnceRepeat) {
  auto sim = make_sim();
  SimSnapshot saved;
  const std::vector<uint64_t> reference = reference_replay(*sim, targets_, saved);
  // Each thread builds and owns its simulation; both start stepping together and overlap for
  // several rounds.
  std::atomic<int> ready{0};
  std::vector<uint64_t> results[2];
  auto worker = [&](int k) {
    Simulation own(assets_->hand, assets_->world, *assets_->task, assets_->start_pose());
    ready.fetch_add(1);
    while (ready.load() < 2) std::this_thread::yield();
    for (int round = 0; round < 5; ++round) {
      own.restore(saved);
      results[k] = record(own, kReplaySteps);
      if (results[k] != reference) return;
    }
  };
  std::thread a(worker, 0), b(worker, 1);
  a.join();
  b.join();
  EXPECT_EQ(results[0], reference);
  EXPECT_EQ(results[1], reference);
}

TEST_P(SnapshotTest, ResetToTheInitialSnapshotRepeats) {
  auto sim = make_sim();
  sim->restore(sim->initial_snapshot());
  sim->set_targets(targets_);
  const std::vector<uint64_t> first = record(*sim, kReplaySteps);
  sim->restore(sim->initial_snapshot());
  EXPECT_EQ(sim->steps(), 0);
  EXPECT_EQ(sim->time(), 0);
  sim->set_targets(targets_);
  EXPECT_EQ(record(*sim, kReplaySteps), first);
}

// The stronger form: the run that continues from `save()` without a restore equals the
// replay after `restore()`. Fails today: Simulation::restore goes through dBodySetQuaternion,
// which renormalises the (already unit) quaternions and changes their last bits, so
// restore(save()) is not the identity and the trajectories part after a few steps. Enable
// once restore reproduces the saved quaternions exactly.
TEST_P(SnapshotTest, RestoreIsExactAndReproducesTheUnrestoredRun) {
  auto sim = make_sim();
  sim->set_targets(targets_);
  for (int i = 0; i < kWarmupSteps; ++i) sim->step();
  const SimSnapshot saved = sim->save();
  const std::vector<uint64_t> first = record(*sim, kReplaySteps);
  sim->restore(saved);
  EXPECT_EQ(snapshot_hash(sim->save()), snapshot_hash(saved));
  EXPECT_EQ(record(*sim, kReplaySteps), first);
  // Likewise Episode::reset: a fresh simulation's first run equals the run after a reset.
  auto fresh = make_sim();
  fresh->set_targets(targets_);
  const std::vector<uint64_t> from_start = record(*fresh, kReplaySteps);
  fresh->restore(fresh->initial_snapshot());
  fresh->set_targets(targets_);
  EXPECT_EQ(record(*fresh, kReplaySteps), from_start);
}

INSTANTIATE_TEST_SUITE_P(Tasks, SnapshotTest, ::testing::Values("knob", "ball", "jar"));

// Golden value: the shipped knob task from its start with targets "power", 60 steps. Pinned to
// Debian 12, g++ 12.2, libode 0.16.2 (double precision), Eigen 3.4, Release (-O3) build on x86-64;
// another compiler, flag set or ODE build may legitimately change it. When it changes on purpose,
// run this test and paste the value its failure message prints.
constexpr uint64_t kGoldenKnobPower60 = 0x3f5730fd0b0895a6ull;

TEST(SnapshotGolden, KnobPower60Steps) {
  const Assets a = load_assets(kAssets, "knob");
  Simulation sim(a.hand, a.world, *a.task, a.start_pose());
  sim.set_targets(a.poses.get("power"));
  for (int i = 0; i < 60; ++i) sim.step();
  const uint64_t h = snapshot_hash(sim.save());
  char hex[32];
  std::snprintf(hex, sizeof(hex), "0x%016llxull", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, kGoldenKnobPower60) << "snapshot_hash after 60 steps is " << hex;
}

TEST(SnapshotHash, SeesEveryField) {
  SimSnapshot s;
  const uint64_t base = snapshot_hash(s);
  EXPECT_EQ(snapshot_hash(s), base);
  auto changed = [&](auto edit) {
    SimSnapshot t = s;
    edit(t);
    return snapshot_hash(t) != base;
  };
  EXPECT_TRUE(changed([](SimSnapshot& t) { t.bodies[0].position[0] = 1e-300; }));
  EXPECT_TRUE(changed([](SimSnapshot& t) { t.bodies[kNumSegments].quaternion[3] = 1e-300; }));
  EXPECT_TRUE(changed([](SimSnapshot& t) { t.bodies[7].linear_velocity[1] = -0.0; }));
  EXPECT_TRUE(changed([](SimSnapshot& t) { t.bodies[3].angular_velocity[2] = 1; }));
  EXPECT_TRUE(changed([](SimSnapshot& t) { t.targets[19] = 0.1; }));
  EXPECT_TRUE(changed([](SimSnapshot& t) { t.time = 0.017; }));
  EXPECT_TRUE(changed([](SimSnapshot& t) { t.steps = 1; }));
  EXPECT_TRUE(changed([](SimSnapshot& t) { t.object[0] = 1; }));
  EXPECT_TRUE(changed([](SimSnapshot& t) { t.object[1] = 1; }));
}

// The JSON codec keeps every body, target and object number exactly; time and step count are
// not part of it. Checkpoints written before the object's part was the task's call it "knob".
TEST(SnapshotJson, RoundTripsExactlyAndReadsTheOldObjectKey) {
  SimSnapshot s;
  for (int k = 0; k < SimSnapshot::kMaxBodies; ++k) {
    s.bodies[k].position = {0.1 * k, -1.0 / 3, 1e-17};
    s.bodies[k].quaternion = {0.5, -0.5, 0.5, 0.5};
    s.bodies[k].linear_velocity = {k * 1e-3, 2.0 / 7, -0.0};
    s.bodies[k].angular_velocity = {3, -k * 0.25, 1.0 / 9};
  }
  for (int i = 0; i < kNumJoints; ++i) s.targets[i] = 0.05 * i - 0.3;
  s.object = {12.566370614359172, -0.12345678901234567};
  const nlohmann::json j = snapshot_json(s);
  const SimSnapshot back = snapshot_from_json(JsonReader(j, "checkpoint.json"));
  for (int k = 0; k < SimSnapshot::kMaxBodies; ++k) {
    EXPECT_EQ(back.bodies[k].position, s.bodies[k].position);
    EXPECT_EQ(back.bodies[k].quaternion, s.bodies[k].quaternion);
    EXPECT_EQ(back.bodies[k].linear_velocity, s.bodies[k].linear_velocity);
    EXPECT_EQ(back.bodies[k].angular_velocity, s.bodies[k].angular_velocity);
  }
  EXPECT_EQ(back.targets, s.targets);
  EXPECT_EQ(back.object, s.object);

  nlohmann::json old = j;
  old["knob"] = old["object"];
  old.erase("object");
  EXPECT_EQ(snapshot_from_json(JsonReader(old, "old.json")).object, s.object);
  nlohmann::json broken = j;
  broken["object"] = {1.0};
  EXPECT_THROW(snapshot_from_json(JsonReader(broken, "broken.json")), AssetError);
}

}  // namespace
}  // namespace fg
