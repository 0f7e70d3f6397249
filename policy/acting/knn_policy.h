#pragma once
// The k-NN function approximator of the policy Pi(s) and the value V(s) (paper §4): the k = 6
// nearest stored states, weights 1/d^2 normalised to sum to 1. An exact search, linear in the
// state count (~350 states in the paper, 2865 in the shipped ball policy; measured by
// policy_bench): each state keeps a compact record (its rotation, position, angle and joints
// projected on their principal directions) that gives a cheap lower bound of d, and only the
// states whose bound beats the k-th distance so far get the exact distance. No allocation per
// query.

#include <array>
#include <vector>

#include "engine/check.h"
#include "policy/core/policy_state.h"
#include "policy/core/pose_basis.h"

namespace fg {

constexpr int kMaxNeighbours = 16;

/// Neighbours of a query: indices and convex weights, `count` <= k.
struct Neighbours {
  std::array<int, kMaxNeighbours> index{};
  std::array<double, kMaxNeighbours> weight{};
  int count = 0;
};

/// Stored states with their values and actions.
class KnnPolicy {
 public:
  /// An empty policy with k neighbours (1..kMaxNeighbours).
  explicit KnnPolicy(int k = 6);

  /// Appends a state; returns its index.
  int add(const PolicyState& s, double value, const ActionVector& action);
  /// Number of stored states.
  int size() const { return static_cast<int>(states_.size()); }
  int k() const { return k_; }

  /// The k nearest states and their weights; a query at a stored state (d = 0) gets weight 1
  /// on it alone. Empty for an empty policy.
  Neighbours neighbours(const PolicyState& s) const;
  /// Indices of the `count` nearest stored states, nearest first (ties: lower index first).
  std::vector<int> nearest(const PolicyState& s, int count) const;
  /// Interpolated action sum w_i a_i.
  ActionVector action(const PolicyState& s) const;
  /// Interpolated value sum w_i V_i (0 for an empty policy).
  double value(const PolicyState& s) const;

  /// Stored state i (0 <= i < size()).
  const PolicyState& state(int i) const {
    FG_ASSERT(i >= 0 && i < size());
    return states_[i];
  }
  /// Stored value V_i.
  double stored_value(int i) const {
    FG_ASSERT(i >= 0 && i < size());
    return values_[i];
  }
  /// Stored action a_i.
  const ActionVector& stored_action(int i) const {
    FG_ASSERT(i >= 0 && i < size());
    return actions_[i];
  }
  /// Overwrites the value and action of state i.
  void update(int i, double value, const ActionVector& action);

 private:
  /// Joint directions in a state's bound record: hand poses live near the span of a few
  /// synergies (8 directions hold 99 % of the joint variance of the shipped ball policy).
  static constexpr int kProjectedJoints = 8;
  /// Columns of the bound records: rotation coefficients (x, y, z, w), position (3), angle,
  /// projected joints.
  static constexpr int kBoundColumns = 4 + 3 + 1 + kProjectedJoints;
  using Projection = Eigen::Matrix<double, kProjectedJoints, kNumJoints>;

  /// Appends state i's bound record (single precision) to the columns.
  void append_bound_record(int i);
  /// Recomputes the projection from the stored joints and every bound record (on add, as the
  /// state count doubles).
  void rebuild_projection();

  int k_;
  std::vector<PolicyState> states_;
  // Orthonormal rows (the principal directions of the stored joints), so that
  // ||P (qa - qb)|| <= ||qa - qb||.
  Projection projection_ = Projection::Identity();
  // One array per record column, one entry per state, so that the bound of every state is one
  // vectorised pass.
  std::array<std::vector<float>, kBoundColumns> bound_columns_;
  // Whether every record entry is within the range where single-precision bounds are sound.
  bool bounds_in_range_ = true;
  std::vector<double> values_;
  std::vector<ActionVector> actions_;
};

}  // namespace fg
