#include "policy/knn_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fg {

KnnPolicy::KnnPolicy(int k) : k_(k) {
  if (k < 1 || k > kMaxNeighbours) throw std::invalid_argument("k-NN: k must be in [1, 16]");
}

int KnnPolicy::add(const PolicyState& s, double value, const ActionVector& action) {
  states_.push_back(s);
  values_.push_back(value);
  actions_.push_back(action);
  return size() - 1;
}

void KnnPolicy::update(int i, double value, const ActionVector& action) {
  FG_ASSERT(i >= 0 && i < size());
  values_[i] = value;
  actions_[i] = action;
}

Neighbours KnnPolicy::neighbours(const PolicyState& s) const {
  Neighbours n;
  std::array<double, kMaxNeighbours> dist{};
  // Insertion into a sorted list of at most k: ties keep the lower index (deterministic).
  // Every term of d is >= 0, so a state whose rotation or joint term alone reaches the k-th
  // distance cannot enter, and skipping it changes nothing. The rotation angle 2 acos|q_a . q_b|
  // reaches kth exactly when |q_a . q_b| <= cos(kth / 2): one dot product instead of the acos
  // (with a 1e-12 margin, so rounding never skips a state that would enter).
  double min_rotation_dot = -1;
  for (int i = 0; i < size(); ++i) {
    if (n.count == k_) {
      if (std::abs(s.rotation.dot(states_[i].rotation)) < min_rotation_dot) continue;
      if ((s.q - states_[i].q).norm() >= dist[n.count - 1]) continue;
    }
    const double d = state_distance(s, states_[i]);
    if (n.count == k_ && d >= dist[n.count - 1]) continue;
    int pos = n.count < k_ ? n.count++ : n.count - 1;
    while (pos > 0 && dist[pos - 1] > d) {
      dist[pos] = dist[pos - 1];
      n.index[pos] = n.index[pos - 1];
      --pos;
    }
    dist[pos] = d;
    n.index[pos] = i;
    if (n.count == k_) {
      const double kth = dist[n.count - 1];
      min_rotation_dot = kth < M_PI ? std::cos(kth / 2) - 1e-12 : -1;
    }
  }
  if (n.count == 0) return n;
  if (dist[0] == 0) {
    n.count = 1;
    n.weight[0] = 1;
    return n;
  }
  double total = 0;
  for (int j = 0; j < n.count; ++j) total += n.weight[j] = 1.0 / (dist[j] * dist[j]);
  for (int j = 0; j < n.count; ++j) n.weight[j] /= total;
  return n;
}

std::vector<int> KnnPolicy::nearest(const PolicyState& s, int count) const {
  std::vector<std::pair<double, int>> d;
  d.reserve(states_.size());
  for (int i = 0; i < size(); ++i) d.emplace_back(state_distance(s, states_[i]), i);
  const int n = std::min(count, size());
  std::partial_sort(d.begin(), d.begin() + n, d.end());
  std::vector<int> out;
  for (int i = 0; i < n; ++i) out.push_back(d[i].second);
  return out;
}

ActionVector KnnPolicy::action(const PolicyState& s) const {
  const Neighbours n = neighbours(s);
  ActionVector a = ActionVector::Zero();
  for (int j = 0; j < n.count; ++j) a += n.weight[j] * actions_[n.index[j]];
  return a;
}

double KnnPolicy::value(const PolicyState& s) const {
  const Neighbours n = neighbours(s);
  double v = 0;
  for (int j = 0; j < n.count; ++j) v += n.weight[j] * values_[n.index[j]];
  return v;
}

}  // namespace fg
