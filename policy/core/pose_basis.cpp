#include "policy/core/pose_basis.h"

#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace fg {

JointVector PoseBasis::pose(const Eigen::Matrix<double, kPoseComponents, 1>& c) const {
  return mean + components * c;
}

Eigen::Matrix<double, kPoseComponents, 1> PoseBasis::project(const JointVector& q) const {
  return components.transpose() * (q - mean);
}

PoseBasis build_pose_basis(const PoseLibrary& poses) {
  const int n = static_cast<int>(poses.poses.size());
  if (n < 2)
    throw std::invalid_argument(poses.source_file +
                                ": poses: expected at least 2 poses for the pose basis");
  PoseBasis b;
  for (const auto& p : poses.poses) b.mean += p.second;
  b.mean /= n;
  Eigen::Matrix<double, kNumJoints, kNumJoints> cov =
      Eigen::Matrix<double, kNumJoints, kNumJoints>::Zero();
  for (const auto& p : poses.poses) {
    const JointVector d = p.second - b.mean;
    cov += d * d.transpose();
  }
  cov /= (n - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kNumJoints, kNumJoints>> eig(cov);
  // Eigen sorts eigenvalues ascending; the principal components are the last ones.
  const double total = eig.eigenvalues().sum();
  double kept = 0;
  for (int k = 0; k < kPoseComponents; ++k) {
    const int src = kNumJoints - 1 - k;
    JointVector v = eig.eigenvectors().col(src);
    Eigen::Index largest = 0;
    v.cwiseAbs().maxCoeff(&largest);
    if (v[largest] < 0) v = -v;
    b.components.col(k) = v;
    const double lambda = std::max(0.0, eig.eigenvalues()[src]);
    b.stddev[k] = std::sqrt(lambda);
    kept += lambda;
  }
  b.explained_variance = total > 0 ? kept / total : 0;
  return b;
}

GaitPoses decode_action(const PoseBasis& basis, const HandModel& hand, const ActionVector& a) {
  GaitPoses g;
  for (int p = 0; p < 3; ++p)
    g.pose[p] = hand.clamp(basis.pose(a.segment<kPoseComponents>(p * kPoseComponents)));
  return g;
}

ActionVector encode_action(const PoseBasis& basis, const JointVector& approach,
                           const JointVector& actuate, const JointVector& release) {
  ActionVector a;
  a.segment<kPoseComponents>(0) = basis.project(approach);
  a.segment<kPoseComponents>(kPoseComponents) = basis.project(actuate);
  a.segment<kPoseComponents>(2 * kPoseComponents) = basis.project(release);
  return a;
}

}  // namespace fg
