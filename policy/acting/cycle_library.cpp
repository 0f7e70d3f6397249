#include "policy/acting/cycle_library.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <nanoflann.hpp>

#include "engine/json_reader.h"
#include "engine/task.h"

namespace fg {

namespace {

double on_grid(double x) { return std::round(x * kCycleGrid) / kCycleGrid; }

template <class Vec>
void put_on_grid(Vec& v) {
  for (int i = 0; i < v.size(); ++i) v[i] = on_grid(v[i]);
}

Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  // The shorter way round, so the vector's length is the rotation angle in [0, pi].
  const Eigen::AngleAxisd a(q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return a.angle() * a.axis();
}

}  // namespace

bool operator==(const CycleRecord& a, const CycleRecord& b) {
  return a.poses == b.poses && a.q == b.q && a.q_end == b.q_end && a.position == b.position &&
         a.rotation == b.rotation && a.shift == b.shift && a.dropped == b.dropped &&
         a.orientation == b.orientation;
}

CycleLibraryParams load_cycle_library_params(const TaskConfig& task) {
  const JsonReader l = JsonReader(task.document, task.source_file).at("library");
  CycleLibraryParams p;
  p.k = static_cast<int>(l.at("k").integer_in(1, 1024));
  p.position_weight = l.at("position_weight").number_in(0, 1e5);
  if (l.has("orientation_weight"))
    p.orientation_weight = l.at("orientation_weight").number_in(0, 1e3);
  if (l.has("symmetries")) {
    const JsonReader list = l.at("symmetries");
    p.symmetries.assign(1, Eigen::Quaterniond::Identity());
    for (size_t i = 0; i < list.array_size(); ++i) {
      const JsonReader quat = list.at(i);
      quat.expect_array_size(4);
      const auto w = quat.numbers<4>();
      const Eigen::Quaterniond g(w[0], w[1], w[2], w[3]);
      if (std::abs(g.norm() - 1) > 1e-6) quat.fail("expected a unit quaternion w, x, y, z");
      p.symmetries.push_back(g.normalized());
    }
  }
  p.distance_cost = l.at("distance_cost").number_in(0, 1e3);
  p.max_distance = l.at("max_distance").number_in(0, 1e6);
  p.drop_cost = l.at("drop_cost").number_in(0, 1e6);
  p.position_slack = l.at("position_slack").number_in(0, 1);
  p.position_cost = l.at("position_cost").number_in(0, 1e6);
  p.depth = static_cast<int>(l.at("depth").integer_in(1, 16));
  p.beam = static_cast<int>(l.at("beam").integer_in(1, 1024));
  p.fallback_margin = l.at("fallback_margin").number_in(-1e6, 10);
  p.stay_ratio = l.at("stay_ratio").number_in(0, 100);
  p.settle_speed = l.at("settle_speed").number_in(0, 10);
  return p;
}

LibraryTrainingParams load_library_training_params(const TaskConfig& task) {
  const JsonReader l = JsonReader(task.document, task.source_file).at("library");
  LibraryTrainingParams p;
  p.base_goals = static_cast<int>(l.at("base_goals").integer_in(0, 100000));
  p.planner_goals = static_cast<int>(l.at("planner_goals").integer_in(0, 100000));
  p.rounds = static_cast<int>(l.at("rounds").integer_in(0, 1000));
  p.goals_per_round = static_cast<int>(l.at("goals_per_round").integer_in(1, 100000));
  p.sequential_rounds = static_cast<int>(l.at("sequential_rounds").integer_in(0, 1000));
  p.goals_per_sequence = static_cast<int>(l.at("goals_per_sequence").integer_in(1, 100000));
  p.tight_rounds = static_cast<int>(l.at("tight_rounds").integer_in(0, 1000));
  p.tight_hold = l.at("tight_hold").number_in(1e-6, M_PI);
  p.pushed_rounds = static_cast<int>(l.at("pushed_rounds").integer_in(0, 1000));
  p.push_rate = l.at("push_rate").number_in(0, 100);
  p.push_impulse = l.at("push_impulse").number_in(0, 1);
  p.fallback_margin = l.at("training_fallback_margin").number_in(-1e6, 10);
  p.max_distance = l.at("training_max_distance").number_in(0, 1e6);
  return p;
}

void CycleLibrary::add(CycleRecord r) {
  put_on_grid(r.q);
  put_on_grid(r.q_end);
  put_on_grid(r.position);
  put_on_grid(r.rotation);
  put_on_grid(r.shift);
  put_on_grid(r.orientation);
  for (JointVector& pose : r.poses.pose) put_on_grid(pose);
  rotations_.push_back(from_rotation_vector(r.rotation));
  orientations_.push_back(from_rotation_vector(r.orientation));
  records_.push_back(std::move(r));
}

// The records' starts as points [P (q - mean), position_weight x, 2 orientation_weight o], P the
// 8 principal directions of the records' joints (orthonormal rows), o the start orientation's
// quaternion, searched in L2 by a k-d tree (nanoflann; 15 dimensions prune far better than 27).
// With an orientation weight each record is a point for every symmetry g and sign of o g (a
// quaternion and its negative are one rotation), else one point with o's part zero. Two unit
// quaternions an angle t apart are 2 sin(t / 4) <= t / 2 apart, so the library's distance
// ||dq|| + w ||dx|| + w_o t is at least the L2 distance of the nearest of a record's points:
// the k records of the k x (points per record) nearest points bound the k-th distance D, and a
// radius-D search holds every record within D, so ranking those by the library's distance gives
// exactly the brute-force result. The index also keeps each record's successors (the k records
// nearest to where it ended), found when the search first needs them, in an arena allocated
// and zeroed with the index: a long run's memory stays flat as the search reaches new records
// (a lazily grown cache took a ball soak from 163 to 214 MB in an hour).
struct CycleLibrary::Index {
  static constexpr int kJointDirections = 8;
  static constexpr int kOrientation = kJointDirections + 3;
  static constexpr int kDim = kOrientation + 4;
  using Point = std::array<double, kDim>;
  struct Points {
    std::vector<Point> p;
    size_t kdtree_get_point_count() const { return p.size(); }
    double kdtree_get_pt(size_t i, size_t d) const { return p[i][d]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  // A tree over the first `Dim` coordinates of the points: all of them with an orientation
  // weight, the joints and position only without (the ball's: 11 dimensions search faster).
  template <int Dim>
  using TreeOf = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>,
                                                     Points, Dim, size_t>;
  using OrientedTree = TreeOf<kDim>;
  using Tree = TreeOf<kOrientation>;

  // The states of a record's block in the successor arena (its first word).
  static constexpr uint64_t kUnknown = 0;
  static constexpr uint64_t kWriting = 1;
  static constexpr uint64_t kKnown = 2;

  Index(const std::vector<CycleRecord>& records, const std::vector<Eigen::Quaterniond>& starts,
        const CycleLibraryParams& params)
      : position_weight(params.position_weight),
        orientation_weight(params.orientation_weight),
        symmetries(params.symmetries),
        points_per_record(params.orientation_weight > 0 ? 2 * params.symmetries.size() : 1),
        k(params.k),
        successor_count(std::min<size_t>(static_cast<size_t>(params.k), records.size())),
        successor_stride(1 + successor_count + (successor_count + 1) / 2),
        // Zeroed (kUnknown everywhere) and so resident from the start.
        successor_arena(new std::atomic<uint64_t>[records.size() * successor_stride]()),
        tree(kOrientation, points, nanoflann::KDTreeSingleIndexAdaptorParams(16)),
        oriented_tree(kDim, points, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    if (records.size() > std::numeric_limits<uint32_t>::max())
      throw std::length_error("cycle library: more than 2^32 records");
    mean.setZero();
    for (const CycleRecord& r : records) mean += r.q;
    if (!records.empty()) mean /= static_cast<double>(records.size());
    Eigen::Matrix<double, kNumJoints, kNumJoints> covariance;
    covariance.setZero();
    for (const CycleRecord& r : records) covariance += (r.q - mean) * (r.q - mean).transpose();
    // Eigenvalues ascending: the last columns are the principal directions.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kNumJoints, kNumJoints>> eigen(
        covariance);
    directions = eigen.eigenvectors().rightCols<kJointDirections>().transpose();
    points.p.reserve(records.size() * points_per_record);
    for (size_t i = 0; i < records.size(); ++i) {
      const Point base = point(records[i].q, records[i].position, Eigen::Quaterniond::Identity());
      if (points_per_record == 1) {
        points.p.push_back(base);
        continue;
      }
      for (const Eigen::Quaterniond& g : symmetries) {
        const Eigen::Quaterniond o = (starts[i] * g).normalized();
        for (const double sign : {1.0, -1.0}) {
          Point p = base;
          for (int c = 0; c < 4; ++c) p[kOrientation + c] = sign * orientation_part(o, c);
          points.p.push_back(p);
        }
      }
    }
    if (points_per_record == 1)
      tree.buildIndex();
    else
      oriented_tree.buildIndex();
  }
  /// The `count` points nearest `query` (their numbers), nearest first.
  size_t knn(const Point& query, size_t count, size_t* found, double* l2) const {
    return points_per_record == 1 ? tree.knnSearch(query.data(), count, found, l2)
                                  : oriented_tree.knnSearch(query.data(), count, found, l2);
  }
  /// Every point within `radius` of `query`.
  void within(const Point& query, double radius,
              std::vector<std::pair<size_t, double>>& out) const {
    const nanoflann::SearchParams params(32, 0, false);
    if (points_per_record == 1)
      tree.radiusSearch(query.data(), radius * radius, out, params);
    else
      oriented_tree.radiusSearch(query.data(), radius * radius, out, params);
  }
  Index(const Index&) = delete;
  Index& operator=(const Index&) = delete;
  // Component c (w, x, y, z) of the orientation part of a point at orientation o.
  double orientation_part(const Eigen::Quaterniond& o, int c) const {
    return 2 * orientation_weight * (c == 0 ? o.w() : o.vec()[c - 1]);
  }
  Point point(const JointVector& q, const Eigen::Vector3d& x, const Eigen::Quaterniond& o) const {
    const Eigen::Matrix<double, kJointDirections, 1> c = directions * (q - mean);
    Point p{};
    for (int j = 0; j < kJointDirections; ++j) p[j] = c[j];
    for (int i = 0; i < 3; ++i) p[kJointDirections + i] = position_weight * x[i];
    if (points_per_record > 1)
      for (int i = 0; i < 4; ++i) p[kOrientation + i] = orientation_part(o, i);
    return p;
  }
  size_t size() const { return points.p.size() / points_per_record; }

  double position_weight;
  double orientation_weight;
  std::vector<Eigen::Quaterniond> symmetries;
  size_t points_per_record;
  int k;
  // Record i's successors are the block of successor_stride words at i * successor_stride,
  // valid once its first word is kKnown: then successor_count distances (the bits of doubles)
  // and the record numbers, two 32-bit numbers a word. One block is a few cache lines, read
  // with plain loads (relaxed atomics). Written by whichever thread claims the block first (the
  // same list whoever does); a thread that finds it being written uses its own.
  size_t successor_count;
  size_t successor_stride;
  std::unique_ptr<std::atomic<uint64_t>[]> successor_arena;
  JointVector mean;
  Eigen::Matrix<double, kJointDirections, kNumJoints> directions;
  Points points;
  // The one of the two trees that is built (the other stays empty).
  Tree tree;
  OrientedTree oriented_tree;
};

CycleLibrary::CycleLibrary(const CycleLibrary& other)
    : params_(other.params_),
      records_(other.records_),
      rotations_(other.rotations_),
      orientations_(other.orientations_) {}

CycleLibrary& CycleLibrary::operator=(const CycleLibrary& other) {
  if (this == &other) return *this;
  params_ = other.params_;
  records_ = other.records_;
  rotations_ = other.rotations_;
  orientations_ = other.orientations_;
  index_.reset();
  return *this;
}

CycleLibrary::CycleLibrary(CycleLibrary&& other) noexcept
    : params_(other.params_),
      records_(std::move(other.records_)),
      rotations_(std::move(other.rotations_)),
      orientations_(std::move(other.orientations_)) {}

CycleLibrary& CycleLibrary::operator=(CycleLibrary&& other) noexcept {
  // Like any assignment, not while another thread uses this library: no lock needed.
  if (this == &other) return *this;
  params_ = other.params_;
  records_ = std::move(other.records_);
  rotations_ = std::move(other.rotations_);
  orientations_ = std::move(other.orientations_);
  index_.reset();
  return *this;
}

std::shared_ptr<const CycleLibrary::Index> CycleLibrary::index() const {
  const std::lock_guard<std::mutex> lock(index_mutex_);
  if (!index_ || index_->size() != records_.size() ||
      index_->position_weight != params_.position_weight ||
      index_->orientation_weight != params_.orientation_weight ||
      index_->symmetries.size() != params_.symmetries.size() || index_->k != params_.k)
    index_ = std::make_shared<const Index>(records_, orientations_, params_);
  return index_;
}

std::vector<std::pair<double, size_t>> CycleLibrary::nearest(const JointVector& q,
                                                             const Eigen::Vector3d& x,
                                                             const Eigen::Quaterniond& o) const {
  return nearest(*index(), q, x, o);
}

double CycleLibrary::distance(size_t i, const JointVector& q, const Eigen::Vector3d& x,
                              const Eigen::Quaterniond& o) const {
  const CycleRecord& r = records_[i];
  double d = (r.q - q).norm() + params_.position_weight * (r.position - x).norm();
  if (params_.orientation_weight > 0) {
    double angle = M_PI;
    for (const Eigen::Quaterniond& g : params_.symmetries)
      angle = std::min(angle, rotation_angle_between(orientations_[i] * g, o));
    d += params_.orientation_weight * angle;
  }
  return d;
}

void CycleLibrary::successors(const Index& index, size_t i,
                              std::vector<std::pair<double, size_t>>& out) const {
  const size_t n = index.successor_count;
  std::atomic<uint64_t>* block = &index.successor_arena[i * index.successor_stride];
  std::atomic<uint64_t>* distances = block + 1;
  std::atomic<uint64_t>* numbers = block + 1 + n;
  out.clear();
  if (block->load(std::memory_order_acquire) == Index::kKnown) {
    for (size_t j = 0; j < n; ++j) {
      const uint64_t bits = distances[j].load(std::memory_order_relaxed);
      double distance;
      std::memcpy(&distance, &bits, sizeof distance);
      const uint64_t pair = numbers[j / 2].load(std::memory_order_relaxed);
      out.emplace_back(distance, static_cast<uint32_t>(j % 2 == 0 ? pair : pair >> 32));
    }
    return;
  }
  const CycleRecord& r = records_[i];
  out = nearest(index, r.q_end, r.position + r.shift,
                (rotations_[i] * orientations_[i]).normalized());
  uint64_t expected = Index::kUnknown;
  if (out.size() != n ||
      !block->compare_exchange_strong(expected, Index::kWriting, std::memory_order_acquire))
    return;
  for (size_t j = 0; j < n; ++j) {
    uint64_t bits;
    std::memcpy(&bits, &out[j].first, sizeof bits);
    distances[j].store(bits, std::memory_order_relaxed);
  }
  for (size_t j = 0; j < n; j += 2) {
    const uint64_t low = out[j].second;
    const uint64_t high = j + 1 < n ? out[j + 1].second : 0;
    numbers[j / 2].store(low | high << 32, std::memory_order_relaxed);
  }
  block->store(Index::kKnown, std::memory_order_release);
}

std::vector<std::pair<double, size_t>> CycleLibrary::nearest(const Index& tree,
                                                             const JointVector& q,
                                                             const Eigen::Vector3d& x,
                                                             const Eigen::Quaterniond& o) const {
  const size_t k = std::min<size_t>(static_cast<size_t>(params_.k), records_.size());
  const size_t per = tree.points_per_record;
  const Index::Point query = tree.point(q, x, o);
  // Enough points to hold k records, however many of a record's points come first.
  const size_t first_points = std::min(k * per, tree.points.p.size());
  std::vector<size_t> first(first_points);
  std::vector<double> first_l2(first_points);
  first.resize(tree.knn(query, first_points, first.data(), first_l2.data()));
  double bound = 0;
  for (size_t p : first) bound = std::max(bound, distance(p / per, q, x, o));
  // A hair wider than D, for the rounding of the two distances.
  const double radius = bound * (1 + 1e-9) + 1e-12;
  std::vector<std::pair<size_t, double>> within;
  tree.within(query, radius, within);
  std::vector<std::pair<double, size_t>> near;
  near.reserve(within.size());
  if (per == 1) {
    for (const auto& [i, l2] : within) near.emplace_back(distance(i, q, x, o), i);
  } else {
    std::vector<size_t> records;
    records.reserve(within.size());
    for (const auto& [p, l2] : within) records.push_back(p / per);
    std::sort(records.begin(), records.end());
    records.erase(std::unique(records.begin(), records.end()), records.end());
    for (size_t i : records) near.emplace_back(distance(i, q, x, o), i);
  }
  const size_t keep = std::min(k, near.size());
  std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end());
  near.resize(keep);
  return near;
}

std::vector<std::pair<double, size_t>> CycleLibrary::nearest_brute_force(
    const JointVector& q, const Eigen::Vector3d& x, const Eigen::Quaterniond& o) const {
  std::vector<std::pair<double, size_t>> near(records_.size());
  for (size_t i = 0; i < records_.size(); ++i) near[i] = {distance(i, q, x, o), i};
  const size_t k = std::min<size_t>(static_cast<size_t>(params_.k), near.size());
  std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(k), near.end());
  near.resize(k);
  return near;
}

double CycleLibrary::outcome_cost(const Eigen::Quaterniond& o, const Eigen::Vector3d& x,
                                  const Goal& goal) const {
  const double position_error = (x - goal.offset).norm();
  return rotation_angle_between(o, goal.rotation) +
         params_.position_cost * std::max(0.0, position_error - params_.position_slack);
}

std::optional<size_t> CycleLibrary::choose(const JointVector& q, const ObjectState& s,
                                           const Goal& goal) const {
  if (records_.empty()) return std::nullopt;
  const CycleLibraryParams& p = params_;
  const std::shared_ptr<const Index> tree = index();
  const auto risk = [&p](const CycleRecord& r, double distance) {
    return (r.dropped ? p.drop_cost : 0.0) + p.distance_cost * distance;
  };
  // A sequence of recorded cycles: its first cycle (`root`, an index into `roots`), its last
  // record, the risk summed along it and where it is predicted to leave the object.
  struct Node {
    size_t root;
    size_t record;
    double risk;
    double cost;
    Eigen::Quaterniond orientation;
    Eigen::Vector3d position;
  };
  const auto extend = [&](size_t root, size_t i, double distance, double risk_before,
                          const Eigen::Quaterniond& orientation, const Eigen::Vector3d& position) {
    const CycleRecord& r = records_[i];
    Node n{root,
           i,
           risk_before + risk(r, distance),
           0,
           (rotations_[i] * orientation).normalized(),
           position + r.shift};
    n.cost = n.risk + outcome_cost(n.orientation, n.position, goal);
    return n;
  };
  std::vector<size_t> roots;
  // The best cost of any sequence that starts with each root: turning the ball away from its
  // goal may be the way to a grasp that turns it the right way.
  std::vector<double> best;
  std::vector<Node> level;
  for (const auto& [distance, i] : nearest(*tree, q, s.position, s.orientation)) {
    if (distance > p.max_distance && !level.empty()) break;
    level.push_back(extend(roots.size(), i, distance, 0, s.orientation, s.position));
    roots.push_back(i);
    best.push_back(level.back().cost);
  }
  std::vector<std::pair<double, size_t>> after;
  for (int d = 1; d < p.depth; ++d) {
    // The lowest-cost sequences that still hold the ball go one recorded cycle further.
    std::stable_sort(level.begin(), level.end(),
                     [](const Node& a, const Node& b) { return a.cost < b.cost; });
    std::vector<Node> next;
    int expanded = 0;
    for (const Node& n : level) {
      if (expanded == p.beam) break;
      if (records_[n.record].dropped) continue;
      ++expanded;
      successors(*tree, n.record, after);
      for (const auto& [distance, i] : after) {
        if (distance > p.max_distance) break;
        next.push_back(extend(n.root, i, distance, n.risk, n.orientation, n.position));
        best[n.root] = std::min(best[n.root], next.back().cost);
      }
    }
    level = std::move(next);
  }
  const size_t pick =
      static_cast<size_t>(std::min_element(best.begin(), best.end()) - best.begin());
  // No recorded sequence is predicted to bring the object nearer its goal than it is: the
  // hand is where the library knows nothing better (it would repeat cycles that did nothing),
  // and the caller's other policy runs instead.
  if (best[pick] > outcome_cost(s.orientation, s.position, goal) - p.fallback_margin)
    return std::nullopt;
  return roots[pick];
}

std::optional<size_t> CycleLibrary::choose(const Simulation& sim, const Goal& goal) const {
  return choose(sim.joint_angles(), sim.object_state(), goal);
}

void CycleRecorder::begin(const Simulation& sim, const GaitPoses& poses) {
  const ObjectState s = sim.object_state();
  pending_ = CycleRecord{};
  pending_.q = sim.joint_angles();
  pending_.position = s.position;
  pending_.orientation = rotation_vector(sim.task().library_orientation(s));
  pending_.poses = poses;
  start_orientation_ = s.orientation;
  active_ = true;
}

void CycleRecorder::end(const Simulation& sim, bool dropped) {
  if (!active_) return;
  const ObjectState s = sim.object_state();
  pending_.q_end = sim.joint_angles();
  pending_.rotation =
      rotation_vector((s.orientation * start_orientation_.conjugate()).normalized());
  pending_.shift = s.position - pending_.position;
  pending_.dropped = dropped;
  records_.push_back(pending_);
  active_ = false;
}

ActionSource CycleRecorder::tap(ActionSource inner) {
  return [this, inner = std::move(inner)](const Simulation& sim, const Goal& goal) {
    end(sim, false);
    const GaitPoses poses = inner(sim, goal);
    begin(sim, poses);
    return poses;
  };
}

void CycleRecorder::after_step(const Episode& episode) {
  const bool holding = episode.controller().holding;
  if (holding && !was_holding_) end(episode.sim(), false);
  was_holding_ = holding;
}

void CycleRecorder::finish(const Episode& episode) {
  if (episode.stats().dropped)
    end(episode.sim(), true);
  else
    abandon();
  was_holding_ = false;
}

}  // namespace fg
