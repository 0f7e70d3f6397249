// PCA of natural poses (paper §4.6) checked on poses with a known structure.
#include "policy/core/pose_basis.h"

#include <gtest/gtest.h>

namespace fg {
namespace {

// Poses that vary along two known directions with standard deviations 2 and 0.5 around a mean.
PoseLibrary synthetic_library() {
  JointVector mean = JointVector::Constant(0.3);
  JointVector u = JointVector::Zero(), v = JointVector::Zero();
  u[0] = u[4] = u[8] = u[12] = 0.5;  // unit: four flexions together
  v[1] = 1.0 / std::sqrt(2.0);
  v[5] = -1.0 / std::sqrt(2.0);
  PoseLibrary lib;
  lib.source_file = "synthetic";
  const double a[4] = {1, -1, 1, -1}, b[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    // Sample std of {±s} over four poses with n-1 = 3: s * sqrt(4/3).
    lib.poses.emplace_back("p" + std::to_string(i), mean + a[i] * 2.0 / std::sqrt(4.0 / 3) * u +
                                                        b[i] * 0.5 / std::sqrt(4.0 / 3) * v);
  }
  return lib;
}

TEST(PoseBasis, RecoversKnownDirectionsAndSpreads) {
  const PoseBasis b = build_pose_basis(synthetic_library());
  EXPECT_NEAR(b.stddev[0], 2.0, 1e-9);
  EXPECT_NEAR(b.stddev[1], 0.5, 1e-9);
  EXPECT_NEAR(b.explained_variance, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(b.components.col(0)[0]), 0.5, 1e-9);
  EXPECT_NEAR(std::abs(b.components.col(1)[1]), 1.0 / std::sqrt(2.0), 1e-9);
  // Signed so the largest entry is positive (reproducible files).
  Eigen::Index i;
  b.components.col(1).cwiseAbs().maxCoeff(&i);
  EXPECT_GT(b.components.col(1)[i], 0);
  // Orthonormal.
  const auto gram = b.components.transpose() * b.components;
  EXPECT_NEAR((gram - Eigen::Matrix<double, kPoseComponents, kPoseComponents>::Identity()).norm(),
              0, 1e-9);
}

TEST(PoseBasis, PosesInTheSpanRoundTrip) {
  const PoseLibrary lib = synthetic_library();
  const PoseBasis b = build_pose_basis(lib);
  for (const auto& p : lib.poses)
    EXPECT_NEAR((b.pose(b.project(p.second)) - p.second).norm(), 0, 1e-9);
}

TEST(PoseBasis, ShippedPosesAreWellRepresented) {
  const HandModel hand = load_hand_model(FG_ASSETS_DIR "/hand.json");
  const PoseLibrary lib = load_pose_library(FG_ASSETS_DIR "/poses.json", hand);
  ASSERT_GE(lib.poses.size(), 10u);
  ASSERT_LE(lib.poses.size(), 20u);
  const PoseBasis b = build_pose_basis(lib);
  EXPECT_GT(b.explained_variance, 0.95);
  // 8 components of 16 poses: each pose is rebuilt within 0.2 rad (20-D norm; measured max 0.17).
  for (const auto& p : lib.poses)
    EXPECT_LT((b.pose(b.project(p.second)) - p.second).norm(), 0.2) << p.first;
}

TEST(PoseBasis, ActionDecodesToClampedPoses) {
  const HandModel hand = load_hand_model(FG_ASSETS_DIR "/hand.json");
  const PoseLibrary lib = load_pose_library(FG_ASSETS_DIR "/poses.json", hand);
  const PoseBasis b = build_pose_basis(lib);
  ActionVector a = ActionVector::Constant(50.0);  // far outside the joint limits
  const GaitPoses g = decode_action(b, hand, a);
  for (const JointVector& q : g.pose) {
    EXPECT_TRUE((q.array() <= hand.upper_limits().array()).all());
    EXPECT_TRUE((q.array() >= hand.lower_limits().array()).all());
  }
  const JointVector power = lib.get("power"), open = lib.get("open");
  const ActionVector enc = encode_action(b, open, power, open);
  const GaitPoses d = decode_action(b, hand, enc);
  EXPECT_LT((d.pose[1] - power).norm(), 0.15);
}

}  // namespace
}  // namespace fg
