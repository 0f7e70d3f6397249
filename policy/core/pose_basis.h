#pragma once
// The natural-pose space (paper §4.6): PCA of 10–20 natural hand poses, keeping the first 8
// components, so one phase's target pose is 8 numbers instead of 20 and an action is 24.

#include <Eigen/Core>

#include "engine/gait_controller.h"
#include "engine/hand_model.h"
#include "engine/pose_library.h"

namespace fg {

constexpr int kPoseComponents = 8;
constexpr int kActionSize = 3 * kPoseComponents;

/// Action vector: approach, actuate and release pose coefficients, 8 each.
using ActionVector = Eigen::Matrix<double, kActionSize, 1>;

/// Mean pose and principal directions of the natural poses.
struct PoseBasis {
  JointVector mean = JointVector::Zero();
  /// Unit principal directions (columns), largest variance first.
  Eigen::Matrix<double, kNumJoints, kPoseComponents> components =
      Eigen::Matrix<double, kNumJoints, kPoseComponents>::Zero();
  /// Standard deviation of the poses along each component (rad).
  Eigen::Matrix<double, kPoseComponents, 1> stddev =
      Eigen::Matrix<double, kPoseComponents, 1>::Zero();
  /// Fraction of the poses' variance the kept components explain.
  double explained_variance = 0;

  /// mean + B c (not clamped).
  JointVector pose(const Eigen::Matrix<double, kPoseComponents, 1>& c) const;
  /// Coefficients of the closest pose in the basis: B^T (q - mean).
  Eigen::Matrix<double, kPoseComponents, 1> project(const JointVector& q) const;
};

/// PCA of every pose in the library; directions signed so their largest entry is positive,
/// which makes the basis (and files that store it) reproducible. Needs at least 2 poses.
PoseBasis build_pose_basis(const PoseLibrary& poses);

/// Decodes an action into its three poses, each clamped to the hand's joint limits.
GaitPoses decode_action(const PoseBasis& basis, const HandModel& hand, const ActionVector& a);

/// The action whose three poses are the projections of the given poses.
ActionVector encode_action(const PoseBasis& basis, const JointVector& approach,
                           const JointVector& actuate, const JointVector& release);

}  // namespace fg
