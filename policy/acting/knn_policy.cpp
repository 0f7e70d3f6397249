#include "policy/acting/knn_policy.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fg {

namespace {

// See KnnPolicy::neighbours: single-precision bounds are sound for record entries within
// kBoundRange (the ball's scaled offsets and the knob's angles are tens at most, joints a few
// radians) and unit rotations, with these margins.
constexpr double kBoundRange = 1e3;
constexpr float kDotMargin = 1e-5f;
constexpr double kBoundMargin = 1e-3;
constexpr double kBoundRelativeMargin = 1e-5;

/// Whether the bounds are sound for a record: every entry within kBoundRange and the rotation
/// a unit quaternion to 2e-6 (policy files hold them to 1e-6), so that the coefficients' dot
/// product is within kDotMargin of the normalised product's w.
template <size_t N>
bool in_bound_range(const std::array<double, N>& record) {
  for (double v : record)
    if (!(std::abs(v) <= kBoundRange)) return false;
  const double norm_sq =
      record[0] * record[0] + record[1] * record[1] + record[2] * record[2] + record[3] * record[3];
  return std::abs(norm_sq - 1) <= 2e-6;
}

/// The bound record of a state: the columns of KnnPolicy::bound_columns_, in their order.
template <typename Projection>
std::array<double, 16> bound_record(const PolicyState& s, const Projection& projection) {
  std::array<double, 16> r{};
  const Eigen::Matrix<double, Projection::RowsAtCompileTime, 1> joints = projection * s.q;
  for (int c = 0; c < 4; ++c) r[c] = s.rotation.coeffs()[c];
  for (int c = 0; c < 3; ++c) r[4 + c] = s.position[c];
  r[7] = s.angle;
  for (int c = 0; c < joints.size(); ++c) r[8 + c] = joints[c];
  return r;
}

/// Inserts (key, index) into the first `size` entries of keys/indices, sorted by key, which
/// hold at most `capacity`: when full, the last entry drops out. Equal keys keep the earlier
/// insertion first. The caller inserts only keys below the last one of a full list.
template <typename Key>
void insert_sorted(std::array<Key, kMaxNeighbours>& keys, std::array<int, kMaxNeighbours>& indices,
                   int& size, int capacity, Key key, int index) {
  int pos = size < capacity ? size++ : capacity - 1;
  while (pos > 0 && keys[pos - 1] > key) {
    keys[pos] = keys[pos - 1];
    indices[pos] = indices[pos - 1];
    --pos;
  }
  keys[pos] = key;
  indices[pos] = index;
}

/// The single-precision bound above which a state cannot enter, for a k-th distance `limit`
/// (infinite when the limit is beyond single precision: then nothing is skipped).
float skip_threshold(double limit) {
  const double threshold = limit * (1 + kBoundRelativeMargin) + kBoundMargin;
  return threshold < std::numeric_limits<float>::max() ? static_cast<float>(threshold)
                                                       : std::numeric_limits<float>::infinity();
}

}  // namespace

KnnPolicy::KnnPolicy(int k) : k_(k) {
  if (k < 1 || k > kMaxNeighbours) throw std::invalid_argument("k-NN: k must be in [1, 16]");
}

int KnnPolicy::add(const PolicyState& s, double value, const ActionVector& action) {
  states_.push_back(s);
  values_.push_back(value);
  actions_.push_back(action);
  const int n = size();
  append_bound_record(n - 1);
  if (n >= 16 && (n & (n - 1)) == 0) rebuild_projection();
  return n - 1;
}

void KnnPolicy::update(int i, double value, const ActionVector& action) {
  FG_ASSERT(i >= 0 && i < size());
  values_[i] = value;
  actions_[i] = action;
}

void KnnPolicy::append_bound_record(int i) {
  static_assert(kBoundColumns == 16, "bound_record fills 16 columns");
  const std::array<double, 16> r = bound_record(states_[i], projection_);
  bounds_in_range_ = bounds_in_range_ && in_bound_range(r);
  for (int c = 0; c < kBoundColumns; ++c) bound_columns_[c].push_back(static_cast<float>(r[c]));
}

void KnnPolicy::rebuild_projection() {
  JointVector mean = JointVector::Zero();
  for (const PolicyState& s : states_) mean += s.q;
  mean /= size();
  Eigen::Matrix<double, kNumJoints, kNumJoints> covariance;
  covariance.setZero();
  for (const PolicyState& s : states_) covariance += (s.q - mean) * (s.q - mean).transpose();
  // Eigenvalues ascending: the last columns are the principal directions.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kNumJoints, kNumJoints>> eigen(
      covariance);
  projection_ = eigen.eigenvectors().rightCols<kProjectedJoints>().transpose();
  for (auto& column : bound_columns_) column.clear();
  bounds_in_range_ = true;
  for (int i = 0; i < size(); ++i) append_bound_record(i);
}

Neighbours KnnPolicy::neighbours(const PolicyState& s) const {
  Neighbours n;
  const int count = size();
  if (count == 0) return n;

  // A lower bound of d for every state, in one vectorised single-precision pass: the angle
  // and position terms, ||P (qa - qb)|| <= ||qa - qb|| for the joints, and
  // 2 sqrt(2 (1 - |q_a . q_b|)) <= 2 acos|q_a . q_b| for the rotation (acos c =
  // 2 asin sqrt((1 - c) / 2) >= sqrt(2 (1 - c))), with the dot product of the coefficients for
  // the normalised quaternion product of the exact angle. With every record entry within
  // kBoundRange, single precision (inputs and arithmetic) and P's rows being orthonormal only
  // to rounding put the bound off by less than 5e-4 + 1e-6 bound: kDotMargin taken off the dot
  // and kBoundMargin / kBoundRelativeMargin on the comparison cover that with room to spare.
  // Out of range (never so in the shipped tasks) every bound is 0 and nothing is skipped.
  thread_local std::vector<float> bound_storage;
  if (static_cast<int>(bound_storage.size()) < count) bound_storage.resize(count);
  Eigen::Map<Eigen::ArrayXf> bound(bound_storage.data(), count);
  const std::array<double, 16> query = bound_record(s, projection_);
  if (!bounds_in_range_ || !in_bound_range(query)) {
    bound.setZero();
  } else {
    auto column = [&](int c) {
      return Eigen::Map<const Eigen::ArrayXf>(bound_columns_[c].data(), count);
    };
    auto q = [&](int c) { return static_cast<float>(query[c]); };
    const auto dot =
        (column(0) * q(0) + column(1) * q(1) + column(2) * q(2) + column(3) * q(3)).abs();
    const auto position =
        ((column(4) - q(4)).square() + (column(5) - q(5)).square() + (column(6) - q(6)).square())
            .sqrt();
    const auto joints = ((column(8) - q(8)).square() + (column(9) - q(9)).square() +
                         (column(10) - q(10)).square() + (column(11) - q(11)).square() +
                         (column(12) - q(12)).square() + (column(13) - q(13)).square() +
                         (column(14) - q(14)).square() + (column(15) - q(15)).square())
                            .sqrt();
    bound = joints + (column(7) - q(7)).abs() + position +
            2 * (2 * (1 - kDotMargin - dot).max(0.0f)).sqrt();
  }

  // Insertion into a sorted list of at most k: ties keep the lower index (deterministic).
  // Seeded first: the exact distances of the k states with the smallest bounds give `limit`,
  // which no k-th distance exceeds, so a state whose bound passes it cannot enter. The scan
  // in index order then skips every state whose bound passes the limit or the k-th distance
  // so far; the others get state_distance itself, so the result is exactly that of sorting
  // every distance.
  const int k = std::min(k_, count);
  std::array<int, kMaxNeighbours> seeds{};
  std::array<float, kMaxNeighbours> seed_bound{};
  int seeded = 0;
  float worst_seed = std::numeric_limits<float>::infinity();
  for (int i = 0; i < count; ++i) {
    if (bound[i] >= worst_seed) continue;
    insert_sorted(seed_bound, seeds, seeded, k, bound[i], i);
    if (seeded == k) worst_seed = seed_bound[k - 1];
  }
  double limit = 0;
  for (int j = 0; j < k; ++j) limit = std::max(limit, state_distance(s, states_[seeds[j]]));

  float skip_from = skip_threshold(limit);
  std::array<double, kMaxNeighbours> dist{};
  for (int i = 0; i < count; ++i) {
    if (bound[i] > skip_from) continue;
    const double d = state_distance(s, states_[i]);
    if (n.count == k && d >= dist[k - 1]) continue;
    insert_sorted(dist, n.index, n.count, k, d, i);
    if (n.count == k && dist[k - 1] < limit) {
      limit = dist[k - 1];
      skip_from = skip_threshold(limit);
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
