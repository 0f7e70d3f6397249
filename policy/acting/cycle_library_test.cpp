// The cycle library (policy/acting/cycle_library.cpp): the choice is the recorded outcome nearest
// the goal (looking further ahead when asked), a drop costs, and an episode's records chain end to
// start.
#include "policy/acting/cycle_library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <thread>
#include <vector>

#include "engine/task.h"

namespace fg {
namespace {

Eigen::Vector3d about_z(double angle) { return Eigen::Vector3d(0, 0, angle); }

Goal rotation_goal(double angle) {
  Goal g;
  g.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
  return g;
}

CycleRecord record_at(const JointVector& q, const Eigen::Vector3d& rotation, double pose) {
  CycleRecord r;
  r.q = q;
  r.q_end = q;
  r.rotation = rotation;
  for (JointVector& p : r.poses.pose) p.setConstant(pose);
  return r;
}

CycleLibraryParams one_step(int k) {
  CycleLibraryParams p;
  p.k = k;
  p.depth = 1;
  return p;
}

TEST(CycleLibrary, EmptyLibraryChoosesNothing) {
  const CycleLibrary library;
  EXPECT_FALSE(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.5)));
}

TEST(CycleLibrary, ChoosesTheRecordedRotationThatReachesTheGoal) {
  CycleLibrary library(one_step(8));
  library.add(record_at(JointVector::Zero(), about_z(0.3), 1));
  library.add(record_at(JointVector::Zero(), Eigen::Vector3d(0.6, 0, 0), 2));
  library.add(record_at(JointVector::Zero(), about_z(0.6), 3));
  library.add(record_at(JointVector::Zero(), about_z(-0.6), 4));
  EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.6)), 2u);
  EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(-0.5)), 3u);
  // From a ball already turned by 0.3, the 0.3 turn finishes the job.
  ObjectState turned;
  turned.orientation = rotation_goal(0.3).rotation;
  EXPECT_EQ(library.choose(JointVector::Zero(), turned, rotation_goal(0.6)), 0u);
}

TEST(CycleLibrary, ACycleThatDroppedTheBallCostsItsDropCost) {
  CycleLibrary library(one_step(8));
  CycleRecord exact = record_at(JointVector::Zero(), about_z(0.6), 1);
  exact.dropped = true;
  library.add(exact);
  library.add(record_at(JointVector::Zero(), about_z(0.4), 2));
  EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.6)), 1u);
}

TEST(CycleLibrary, AFarStartCostsDistance) {
  CycleLibraryParams p = one_step(8);
  p.distance_cost = 0.3;
  CycleLibrary library(p);
  JointVector far = JointVector::Zero();
  far[3] = 1.0;  // 0.3 of cost, more than the 0.1 of error the near record leaves
  library.add(record_at(far, about_z(0.6), 1));
  library.add(record_at(JointVector::Zero(), about_z(0.5), 2));
  EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.6)), 1u);
}

// A turn away from the goal that ends in a grasp whose recorded cycle turns the ball all the
// way beats the best single turn, but only when the library looks one cycle further.
TEST(CycleLibrary, LookaheadFindsTheTwoCyclePath) {
  JointVector other = JointVector::Zero();
  other[5] = 1.0;
  CycleRecord away = record_at(JointVector::Zero(), about_z(-0.1), 1);
  away.q_end = other;
  const CycleRecord partial = record_at(JointVector::Zero(), about_z(0.2), 2);
  const CycleRecord big = record_at(other, about_z(0.6), 3);
  for (int depth : {1, 2}) {
    CycleLibraryParams p = one_step(2);
    p.depth = depth;
    CycleLibrary library(p);
    library.add(away);
    library.add(partial);
    library.add(big);
    EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.5)),
              depth == 1 ? 1u : 0u)
        << "depth " << depth;
  }
}

// Two turns away lead to the grasp that turns the ball all the way: only a search three cycles
// deep finds it, and only when its beam is wide enough to keep the sequence that first turns
// away.
TEST(CycleLibrary, ADeeperSearchFindsTheThreeCyclePath) {
  JointVector a = JointVector::Zero(), b = JointVector::Zero();
  a[5] = 1.0;
  b[6] = 1.0;
  CycleRecord away = record_at(JointVector::Zero(), about_z(-0.1), 1);
  away.q_end = a;
  CycleRecord further = record_at(a, about_z(-0.1), 2);
  further.q_end = b;
  const CycleRecord partial = record_at(JointVector::Zero(), about_z(0.2), 3);
  const CycleRecord big = record_at(b, about_z(0.7), 4);
  struct Case {
    int depth, beam;
    size_t chosen;
  };
  for (const Case c : {Case{2, 8, 2}, Case{3, 8, 0}, Case{3, 1, 2}}) {
    CycleLibraryParams p = one_step(2);
    p.depth = c.depth;
    p.beam = c.beam;
    CycleLibrary library(p);
    for (const CycleRecord& r : {away, further, partial, big}) library.add(r);
    EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.5)), c.chosen)
        << "depth " << c.depth << " beam " << c.beam;
  }
}

// Where every recorded cycle nearby is predicted to leave the ball farther from its goal, the
// library gives no choice (the policy's k-NN runs), unless told never to.
TEST(CycleLibrary, NoChoiceWhenNoRecordIsPredictedToMakeProgress) {
  CycleLibraryParams p = one_step(4);
  p.fallback_margin = 0;
  CycleLibrary library(p);
  library.add(record_at(JointVector::Zero(), about_z(-0.2), 1));
  library.add(record_at(JointVector::Zero(), Eigen::Vector3d(0.3, 0, 0), 2));
  EXPECT_FALSE(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.5)));
  // A record that helps, but by less than the margin asked, is no choice either.
  library.add(record_at(JointVector::Zero(), about_z(0.05), 3));
  EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.5)), 2u);
  p.fallback_margin = 0.1;
  library.set_params(p);
  EXPECT_FALSE(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.5)));
  p.fallback_margin = -1e6;
  library.set_params(p);
  EXPECT_TRUE(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.5)));
}

// A record farther than max_distance is not replayed, however good its outcome, unless it is
// the nearest the library has.
TEST(CycleLibrary, ARecordBeyondTheMaxDistanceIsNotReplayed) {
  CycleLibraryParams p = one_step(8);
  p.distance_cost = 0;
  JointVector far = JointVector::Zero();
  far[3] = 1.0;
  for (double max_distance : {2.0, 0.5}) {
    p.max_distance = max_distance;
    CycleLibrary library(p);
    library.add(record_at(far, about_z(0.6), 1));
    library.add(record_at(JointVector::Zero(), about_z(0.3), 2));
    EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.6)),
              max_distance > 1 ? 0u : 1u)
        << "max_distance " << max_distance;
  }
  CycleLibrary only_far(p);
  only_far.add(record_at(far, about_z(0.6), 1));
  EXPECT_EQ(only_far.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.6)), 0u);
}

// Nor does a sequence go on through a successor that far from where its cycle ended.
TEST(CycleLibrary, ASuccessorBeyondTheMaxDistanceEndsTheSequence) {
  JointVector other = JointVector::Zero(), beyond = JointVector::Zero();
  other[5] = 1.0;
  beyond[5] = 1.0;
  beyond[6] = 1.0;
  CycleRecord away = record_at(JointVector::Zero(), about_z(-0.1), 1);
  away.q_end = other;
  const CycleRecord partial = record_at(JointVector::Zero(), about_z(0.2), 2);
  const CycleRecord big = record_at(beyond, about_z(0.6), 3);
  for (double max_distance : {2.0, 0.5}) {
    CycleLibraryParams p = one_step(3);
    p.depth = 2;
    p.distance_cost = 0;
    p.max_distance = max_distance;
    CycleLibrary library(p);
    for (const CycleRecord& r : {away, partial, big}) library.add(r);
    EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.5)),
              max_distance > 1 ? 0u : 1u)
        << "max_distance " << max_distance;
  }
}

TEST(CycleLibrary, PositionBeyondTheSlackCosts) {
  CycleLibraryParams p = one_step(8);
  p.position_slack = 0.005;
  p.position_cost = 100;
  CycleLibrary library(p);
  CycleRecord exact = record_at(JointVector::Zero(), about_z(0.6), 1);
  exact.shift = Eigen::Vector3d(0.01, 0, 0);  // 0.5 of cost beyond the slack
  library.add(exact);
  CycleRecord short_turn = record_at(JointVector::Zero(), about_z(0.4), 2);
  short_turn.shift = Eigen::Vector3d(0.004, 0, 0);
  library.add(short_turn);
  EXPECT_EQ(library.choose(JointVector::Zero(), ObjectState{}, rotation_goal(0.6)), 1u);
}

// The k-d tree's neighbours are the scan's, in the same order, with duplicated starts (ties)
// and starts that differ only in the ball's position.
TEST(CycleLibrary, TreeNeighboursAreExactlyTheScans) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  CycleLibraryParams p = one_step(16);
  CycleLibrary library(p);
  for (int n = 0; n < 600; ++n) {
    CycleRecord r;
    for (int j = 0; j < kNumJoints; ++j) r.q[j] = n % 7 == 0 ? 0.5 : u(rng);
    r.position = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.01;
    library.add(r);
  }
  for (int n = 0; n < 50; ++n) {
    JointVector q;
    for (int j = 0; j < kNumJoints; ++j) q[j] = n % 5 == 0 ? 0.5 : u(rng);
    const Eigen::Vector3d x = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.01;
    EXPECT_EQ(library.nearest(q, x), library.nearest_brute_force(q, x)) << n;
  }
  // Records added after a query are found by the next one.
  CycleRecord late;
  late.q.setConstant(0.123);
  library.add(late);
  EXPECT_EQ(library.nearest(late.q, late.position).front().second, library.size() - 1);
}

// With an orientation weight the tree's neighbours are still the scan's, the distance taking the
// nearest of each record's symmetric orientations.
TEST(CycleLibrary, OrientedTreeNeighboursAreExactlyTheScans) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  CycleLibraryParams p = one_step(16);
  p.orientation_weight = 1.0;
  p.symmetries = {Eigen::Quaterniond::Identity(), Eigen::Quaterniond(0, 1, 0, 0),
                  Eigen::Quaterniond(0, 0, 1, 0), Eigen::Quaterniond(0, 0, 0, 1)};
  CycleLibrary library(p);
  const auto random_rotation = [&] {
    return Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  };
  for (int n = 0; n < 600; ++n) {
    CycleRecord r;
    for (int j = 0; j < kNumJoints; ++j) r.q[j] = 0.3 * u(rng);
    r.position = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.005;
    const Eigen::AngleAxisd a(random_rotation());
    r.orientation = a.angle() * a.axis();
    library.add(r);
  }
  for (int n = 0; n < 50; ++n) {
    JointVector q;
    for (int j = 0; j < kNumJoints; ++j) q[j] = 0.3 * u(rng);
    const Eigen::Vector3d x = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.005;
    const Eigen::Quaterniond o = random_rotation();
    EXPECT_EQ(library.nearest(q, x, o), library.nearest_brute_force(q, x, o)) << n;
  }
  // A record is as near to its start turned half about a symmetry axis as to its start.
  const CycleRecord& r = library.record(17);
  const Eigen::Quaterniond start(
      Eigen::AngleAxisd(r.orientation.norm(), r.orientation.normalized()));
  const Eigen::Quaterniond turned = start * Eigen::Quaterniond(0, 0, 1, 0);
  EXPECT_NEAR(library.distance(17, r.q, r.position, turned), 0, 1e-9);
  EXPECT_EQ(library.nearest(r.q, r.position, turned).front().second, 17u);
  // Without the symmetries, the half-turned box is pi from the record.
  p.symmetries = {Eigen::Quaterniond::Identity()};
  library.set_params(p);
  EXPECT_NEAR(library.distance(17, r.q, r.position, turned), M_PI, 1e-6);
}

// Successors are found on first use and kept in the index's arena: a choice from a fresh copy
// (every successor found by a search), the same choices again (every one read back), and two
// threads choosing at once from another fresh copy (racing to fill the arena, under TSan in
// scripts/tsan.sh) all choose alike.
TEST(CycleLibrary, TwoThreadsChooseAsOneColdOrWarm) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  CycleLibraryParams p;
  p.k = 8;
  p.depth = 2;
  p.beam = 8;
  // Only the predicted rotation counts, so that a wrong successor changes the choice.
  p.distance_cost = 0;
  CycleLibrary library(p);
  for (int n = 0; n < 400; ++n) {
    JointVector q, q_end;
    for (int j = 0; j < kNumJoints; ++j) q[j] = u(rng), q_end[j] = u(rng);
    CycleRecord r = record_at(q, Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.5, u(rng));
    r.q_end = q_end;
    library.add(r);
  }
  std::vector<JointVector> starts(200);
  for (JointVector& q : starts)
    for (int j = 0; j < kNumJoints; ++j) q[j] = u(rng);
  const Goal goal = rotation_goal(1.0);
  const auto choose_all = [&](const CycleLibrary& from) {
    std::vector<std::optional<size_t>> chosen;
    for (const JointVector& q : starts) chosen.push_back(from.choose(q, ObjectState{}, goal));
    return chosen;
  };
  const CycleLibrary cold = library;
  const std::vector<std::optional<size_t>> first = choose_all(cold);
  EXPECT_EQ(choose_all(cold), first);
  const CycleLibrary shared = library;
  std::vector<std::optional<size_t>> a, b;
  std::thread one([&] { a = choose_all(shared); });
  std::thread two([&] { b = choose_all(shared); });
  one.join();
  two.join();
  EXPECT_EQ(a, first);
  EXPECT_EQ(b, first);
  int chosen = 0;
  for (const std::optional<size_t>& c : first) chosen += c.has_value();
  EXPECT_GT(chosen, 0);
}

}  // namespace
}  // namespace fg
