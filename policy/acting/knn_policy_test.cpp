// k-NN interpolation (paper §4) on hand-made data.
#include "policy/acting/knn_policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace fg {
namespace {

PolicyState knob_state(double angle, double q0 = 0) {
  PolicyState s;
  s.angle = angle;
  s.q[0] = q0;
  return s;
}

ActionVector constant_action(double v) { return ActionVector::Constant(v); }

TEST(KnnPolicy, ExactAtAStoredState) {
  KnnPolicy p(6);
  for (int i = 0; i < 10; ++i) p.add(knob_state(0.1 * i), -i, constant_action(i));
  const PolicyState at = p.state(3);
  const Neighbours n = p.neighbours(at);
  ASSERT_EQ(n.count, 1);
  EXPECT_EQ(n.index[0], 3);
  EXPECT_DOUBLE_EQ(p.value(at), -3);
  EXPECT_EQ(p.action(at), constant_action(3));
}

TEST(KnnPolicy, WeightsAreInverseSquareDistanceAndConvex) {
  KnnPolicy p(2);
  p.add(knob_state(0.0), 0.0, constant_action(0));
  p.add(knob_state(1.0), 1.0, constant_action(1));
  p.add(knob_state(5.0), 5.0, constant_action(5));
  // Query at 0.25: distances 0.25 and 0.75; weights (1/0.0625) : (1/0.5625) = 9 : 1.
  const Neighbours n = p.neighbours(knob_state(0.25));
  ASSERT_EQ(n.count, 2);
  EXPECT_EQ(n.index[0], 0);
  EXPECT_EQ(n.index[1], 1);
  EXPECT_NEAR(n.weight[0], 0.9, 1e-12);
  EXPECT_NEAR(n.weight[1], 0.1, 1e-12);
  EXPECT_NEAR(p.value(knob_state(0.25)), 0.1, 1e-12);
  // Convex for any query: weights in [0, 1] summing to 1, interpolants inside the data range.
  KnnPolicy q(6);
  for (int i = 0; i < 30; ++i)
    q.add(knob_state(std::sin(i * 1.7) * 3, std::cos(i * 0.9)), i, constant_action(i));
  for (double x = -4; x <= 4; x += 0.37) {
    const Neighbours m = q.neighbours(knob_state(x, 0.2));
    double sum = 0;
    for (int j = 0; j < m.count; ++j) {
      EXPECT_GE(m.weight[j], 0);
      EXPECT_LE(m.weight[j], 1);
      sum += m.weight[j];
    }
    EXPECT_EQ(m.count, 6);
    EXPECT_NEAR(sum, 1, 1e-12);
    const double v = q.value(knob_state(x, 0.2));
    EXPECT_GE(v, 0);
    EXPECT_LE(v, 29);
  }
}

TEST(KnnPolicy, PicksTheKNearest) {
  KnnPolicy p(3);
  for (int i = 0; i < 20; ++i) p.add(knob_state(i), i, constant_action(i));
  const Neighbours n = p.neighbours(knob_state(7.4));
  ASSERT_EQ(n.count, 3);
  EXPECT_EQ(n.index[0], 7);
  EXPECT_EQ(n.index[1], 8);
  EXPECT_EQ(n.index[2], 6);
}

// The pruned search returns exactly what sorting every distance does, on ball-like states
// (random joints, rotations and offsets), for several k: far queries, and queries a small step
// from a stored state (where episodes go, and where the rotation bound is tightest), with
// duplicated states so ties are decided by index.
TEST(KnnPolicy, PrunedSearchEqualsASortOfEveryDistance) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0, 1);
  auto random_state = [&] {
    PolicyState s;
    for (int j = 0; j < kNumJoints; ++j) s.q[j] = 0.2 * normal(rng);
    s.rotation =
        Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    s.position = 0.3 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    return s;
  };
  for (int k : {1, 6, 16}) {
    KnnPolicy p(k);
    for (int i = 0; i < 500; ++i) p.add(random_state(), 0, constant_action(0));
    for (int i = 0; i < 20; ++i) p.add(p.state(7 * i), 0, constant_action(0));
    for (int trial = 0; trial < 100; ++trial) {
      PolicyState query = random_state();
      if (trial % 2 == 1) {
        const double step = trial % 4 == 1 ? 1e-3 : 1e-7;
        const PolicyState& near = p.state(trial % p.size());
        for (int j = 0; j < kNumJoints; ++j) query.q[j] = near.q[j] + step * normal(rng);
        query.rotation = Eigen::Quaterniond(near.rotation.coeffs() +
                                            step * Eigen::Vector4d(normal(rng), normal(rng),
                                                                   normal(rng), normal(rng)))
                             .normalized();
        query.position =
            near.position + step * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
      }
      std::vector<std::pair<double, int>> all;
      for (int i = 0; i < p.size(); ++i) all.emplace_back(state_distance(query, p.state(i)), i);
      std::sort(all.begin(), all.end());
      const Neighbours n = p.neighbours(query);
      ASSERT_EQ(n.count, k);
      for (int j = 0; j < k; ++j)
        EXPECT_EQ(n.index[j], all[j].second) << "k " << k << " rank " << j;
    }
  }
}

// States far outside the range where the single-precision bounds are sound (knob angles of
// 1e4 rad one unit apart, and offsets of 1e6) still get their exact nearest neighbours.
TEST(KnnPolicy, FarOutStatesGetTheExactNeighbours) {
  KnnPolicy knob(3);
  for (int i = 0; i < 40; ++i) knob.add(knob_state(1e4 + i), i, constant_action(i));
  const Neighbours n = knob.neighbours(knob_state(1e4 + 20.2));
  ASSERT_EQ(n.count, 3);
  EXPECT_EQ(n.index[0], 20);
  EXPECT_EQ(n.index[1], 21);
  EXPECT_EQ(n.index[2], 19);

  KnnPolicy ball(2);
  for (int i = 0; i < 40; ++i) {
    PolicyState s;
    s.position = Eigen::Vector3d(1e6 + 0.01 * i, 0, 0);
    ball.add(s, i, constant_action(i));
  }
  PolicyState query;
  query.position = Eigen::Vector3d(1e6 + 0.312, 0, 0);
  const Neighbours m = ball.neighbours(query);
  ASSERT_EQ(m.count, 2);
  EXPECT_EQ(m.index[0], 31);
  EXPECT_EQ(m.index[1], 32);

  // A query whose quaternion is not unit (the exact angle normalises it; a dot product of the
  // coefficients would overstate the angle).
  KnnPolicy turned(1);
  for (int i = 0; i < 40; ++i) {
    PolicyState s;
    s.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * i, Eigen::Vector3d::UnitZ()));
    s.q[0] = 0.02 * (i % 5);
    turned.add(s, i, constant_action(i));
  }
  PolicyState half;
  half.rotation = Eigen::Quaterniond(
      0.5 * Eigen::Quaterniond(Eigen::AngleAxisd(0.61, Eigen::Vector3d::UnitZ())).coeffs());
  std::vector<std::pair<double, int>> all;
  for (int i = 0; i < turned.size(); ++i)
    all.emplace_back(state_distance(half, turned.state(i)), i);
  EXPECT_EQ(turned.neighbours(half).index[0], std::min_element(all.begin(), all.end())->second);
}

TEST(StateDistance, QuaternionPartIsTheRotationAngle) {
  PolicyState a, b;
  b.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  EXPECT_NEAR(state_distance(a, b), 0.7, 1e-12);
  // q and -q are the same rotation.
  PolicyState c = b;
  c.rotation.coeffs() = -b.rotation.coeffs();
  EXPECT_NEAR(state_distance(b, c), 0, 1e-7);
  // Sum of the parts: ||dq|| + ||dx|| + angle.
  b.q[3] = 0.3;
  b.q[4] = 0.4;
  b.position = Eigen::Vector3d(0, 0, 2);
  EXPECT_NEAR(state_distance(a, b), 0.5 + 2 + 0.7, 1e-12);
}

TEST(StateDistance, KnobAngleIsNotWrapped) {
  // A dial one full turn from its goal is not at its goal.
  EXPECT_NEAR(state_distance(knob_state(0), knob_state(2 * M_PI)), 2 * M_PI, 1e-12);
}

}  // namespace
}  // namespace fg
