#pragma once
// A library of executed gait cycles and what each did to the object (beyond the paper). A
// sphere rolls the same whatever its orientation, so what a cycle does depends on the hand and
// on where the ball sits in it, not on the goal: a cycle recorded in one episode predicts its
// rotation from any state with a similar grasp. What a cycle does to a box depends on how the
// box lies in the hand too, so a record also keeps the object's start orientation and the
// distance weighs it (orientation_weight), up to the object's symmetries (a box turned half
// about a face axis is the same box to the hand). The policy picks, among the recorded cycles
// whose start is nearest the current hand state, the one whose recorded rotation and shift
// (followed by the best recorded cycle from where it ends) land the object nearest its goal:
// a choice among real outcomes rather than an average of actions from different grasps, and
// no simulation at query time. Every cycle any episode runs is a valid record, so the library
// grows from the policy's own episodes (policy/learning/library_training.h).
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "engine/episode.h"
#include "engine/gait_controller.h"
#include "engine/simulation.h"
#include "engine/task_config.h"

namespace fg {

/// Records keep their numbers on a grid of 1 / kCycleGrid (rad, m): fine next to the physics (a
/// micron, a microradian), and a saved library reads back exactly.
constexpr double kCycleGrid = 1e6;

/// One executed cycle: where it started and ended, what it did, the poses it ran. Numbers are
/// kept on the kCycleGrid grid.
struct CycleRecord {
  /// Joint angles and object position (hand frame, from the start) when the cycle began.
  JointVector q = JointVector::Zero();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Joint angles when the cycle ended (where the next cycle starts).
  JointVector q_end = JointVector::Zero();
  /// Object rotation over the cycle as a rotation vector, hand frame: log(theta_end
  /// theta_start^-1).
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
  /// Object displacement over the cycle (hand frame, m).
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  /// The object left the hand during the cycle.
  bool dropped = false;
  GaitPoses poses;
  /// Object orientation when the cycle began as a rotation vector, hand frame: log(theta_start)
  /// (Task::library_orientation; zero for the ball, which rolls alike in any orientation).
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();
};

/// Every number of two records equal (exact, as a saved record reads back).
bool operator==(const CycleRecord& a, const CycleRecord& b);

/// How the library scores recorded cycles for the current state ("library" section of a task
/// file; read at query time, not hashed with the policy).
struct CycleLibraryParams {
  /// Recorded cycles (nearest by start state) considered as the next cycle, and as each one
  /// after it in the search.
  int k = 32;
  /// Start-state distance: ||dq|| (rad) + position_weight ||dx|| (m) + orientation_weight
  /// times the angle (rad) between the start orientations, the least over `symmetries`.
  double position_weight = 100;
  double orientation_weight = 0;
  /// Rotations g of the object's own frame that leave it the same to the hand (the identity
  /// first): a record that started at orientation o applies at o g as well.
  std::vector<Eigen::Quaterniond> symmetries = {Eigen::Quaterniond::Identity()};
  /// Cost per unit of start-state distance: a record predicts less well the farther its start
  /// (measured: the rotation of the same poses differs by about 0.2 rad per unit).
  double distance_cost = 0.3;
  /// Start-state distance beyond which a record is not replayed (the nearest record always
  /// may be): far from its start a recorded cycle predicts nothing, and a sequence chosen for a
  /// far record's good outcome is where drops came from.
  double max_distance = 1e6;
  /// Cost of a cycle that dropped the object.
  double drop_cost = 10;
  /// Position error allowed before it costs, and its cost per metre beyond.
  double position_slack = 0.007;
  double position_cost = 100;
  /// Cycles searched ahead (1: the next cycle only). Beyond the first, a recorded cycle is
  /// followed by the k records nearest to where it ended (its successors in the library).
  int depth = 2;
  /// Search nodes, the lowest-cost first, whose successors are scored at each depth.
  int beam = 8;
  /// The predicted progress (cost now minus the best sequence's) below which choose() gives
  /// no record, so that the policy's k-NN action runs instead (-1e6: never).
  double fallback_margin = -1e6;
  /// Where choose() gives no record and the object is within this many goal tolerances
  /// (Task::goal_ratio), the hand keeps its pose for a cycle instead of running the k-NN's
  /// action (policy/acting/policy_controller.h; 0: never).
  double stay_ratio = 0;
  /// While the object moves faster than this (m/s) at the start of a cycle, the hand keeps its
  /// targets for a cycle instead of replaying a record: a record replayed from a rolling start
  /// departs from what it recorded (0: never).
  double settle_speed = 0;
};

/// How `train --library` grows a library ("library" section).
struct LibraryTrainingParams {
  /// Goals run with the base policy's stored actions, then with the pipelined planner.
  int base_goals = 300;
  int planner_goals = 200;
  /// Rounds of goals run with the library itself, each adding its cycles.
  int rounds = 6;
  int goals_per_round = 300;
  /// Then rounds whose goals run in sequences of goals_per_sequence, each goal from where the
  /// last one ended (as `eval --sequential`, going on after a miss), so the library also
  /// learns to start from a hand holding the ball at an earlier goal.
  int sequential_rounds = 0;
  int goals_per_sequence = 10;
  /// Then rounds of sequences as those, with the hand holding only within tight_hold (rad, the
  /// controller's rotation or angle tolerance replaced): it goes on gaiting where the task's
  /// hold stops it, so the library records cycles from states close to the goal, where a
  /// tighter hold than the one trained for needs them.
  int tight_rounds = 0;
  double tight_hold = 0.05;
  /// Then rounds of sequences as the sequential ones, with the object pushed at random (push_rate
  /// per simulated second, push_impulse N s each, as `eval --perturb`): the library records
  /// cycles from where a push, or a cycle gone wrong, leaves the object, off the paths its own
  /// choices take. A cycle during which a push landed is not recorded.
  int pushed_rounds = 0;
  double push_rate = 1.0;
  double push_impulse = 0.005;
  /// The rounds' fallback_margin and max_distance (CycleLibraryParams), in place of the
  /// scoring ones: with a margin of 0 a round explores, running the k-NN's untried action where
  /// no record is predicted to help, and its cycle becomes a record.
  double fallback_margin = -1e6;
  double max_distance = 1e6;
};

/// Reads the "library" section's scoring numbers; throws AssetError naming the field.
CycleLibraryParams load_cycle_library_params(const TaskConfig& task);
/// Reads the "library" section's training numbers; throws AssetError naming the field.
LibraryTrainingParams load_library_training_params(const TaskConfig& task);

/// Recorded cycles and the choice among them.
class CycleLibrary {
 public:
  CycleLibrary() = default;
  explicit CycleLibrary(CycleLibraryParams params) : params_(params) {}
  /// Copies and moves take the records; the k-d tree is rebuilt on first use.
  CycleLibrary(const CycleLibrary& other);
  CycleLibrary& operator=(const CycleLibrary& other);
  CycleLibrary(CycleLibrary&& other) noexcept;
  CycleLibrary& operator=(CycleLibrary&& other) noexcept;
  /// Adds one record.
  void add(CycleRecord r);
  /// The first record of the best sequence of up to `depth` recorded cycles from joint angles
  /// `q` and object state `s` for `goal` (a beam search over recorded outcomes), or none when
  /// the library is empty or no sequence is predicted to make fallback_margin of progress.
  /// `goal.offset` is where the object's centre is wanted (Task::goal_position).
  std::optional<size_t> choose(const JointVector& q, const ObjectState& s, const Goal& goal) const;
  /// choose() from the simulation's current state.
  std::optional<size_t> choose(const Simulation& sim, const Goal& goal) const;
  bool empty() const { return records_.empty(); }
  size_t size() const { return records_.size(); }
  const CycleRecord& record(size_t i) const { return records_[i]; }
  const std::vector<CycleRecord>& records() const { return records_; }
  const CycleLibraryParams& params() const { return params_; }
  void set_params(const CycleLibraryParams& p) { params_ = p; }
  /// The k records nearest (by start state) to joints q, object position x and orientation o,
  /// nearest first (ties: the earlier record), with their distances; found with a k-d tree.
  std::vector<std::pair<double, size_t>> nearest(
      const JointVector& q, const Eigen::Vector3d& x,
      const Eigen::Quaterniond& o = Eigen::Quaterniond::Identity()) const;
  /// nearest() by a scan of every record: the same list (for tests and benchmarks).
  std::vector<std::pair<double, size_t>> nearest_brute_force(
      const JointVector& q, const Eigen::Vector3d& x,
      const Eigen::Quaterniond& o = Eigen::Quaterniond::Identity()) const;
  /// The start-state distance of record i from (q, x, o).
  double distance(size_t i, const JointVector& q, const Eigen::Vector3d& x,
                  const Eigen::Quaterniond& o) const;

 private:
  struct Index;
  /// The k-d tree over the records' starts, built on first use after records were added.
  std::shared_ptr<const Index> index() const;
  /// nearest() through a given index.
  std::vector<std::pair<double, size_t>> nearest(const Index& index, const JointVector& q,
                                                 const Eigen::Vector3d& x,
                                                 const Eigen::Quaterniond& o) const;
  /// Sets `out` to the k records nearest to where record i ended (nearest() from there),
  /// computed once per index and kept in its arena.
  void successors(const Index& index, size_t i, std::vector<std::pair<double, size_t>>& out) const;
  /// Predicted cost of ending at orientation `o` and position `x`: the task error and the
  /// position beyond its slack.
  double outcome_cost(const Eigen::Quaterniond& o, const Eigen::Vector3d& x,
                      const Goal& goal) const;

  CycleLibraryParams params_;
  std::vector<CycleRecord> records_;
  /// Each record's rotation and start orientation as quaternions (derived from
  /// CycleRecord::rotation and orientation).
  std::vector<Eigen::Quaterniond> rotations_;
  std::vector<Eigen::Quaterniond> orientations_;
  mutable std::mutex index_mutex_;
  mutable std::shared_ptr<const Index> index_;
};

/// Builds records from an episode: begin() when a cycle starts, end() when it ends; or tap()
/// the episode's action source and call after_step() and finish().
class CycleRecorder {
 public:
  /// `inner` wrapped so that each cycle it starts begins a record (and ends the one before).
  /// The recorder must outlive the returned source.
  ActionSource tap(ActionSource inner);
  /// After each step of the episode whose source is tapped: a hold at the goal ends the cycle.
  void after_step(const Episode& episode);
  /// The episode ended (or is about to be reset): a drop ends the cycle as dropped, otherwise
  /// the unfinished cycle is forgotten.
  void finish(const Episode& episode);
  /// A cycle with `poses` starts from the simulation's current state.
  void begin(const Simulation& sim, const GaitPoses& poses);
  /// The cycle in progress (if any) ends here; `dropped` marks a lost object.
  void end(const Simulation& sim, bool dropped);
  /// Forgets the cycle in progress (an episode cut short mid-cycle).
  void abandon() { active_ = false; }
  /// The finished records, in the order their cycles ran.
  std::vector<CycleRecord>& records() { return records_; }

 private:
  bool active_ = false;
  bool was_holding_ = false;
  CycleRecord pending_;
  Eigen::Quaterniond start_orientation_ = Eigen::Quaterniond::Identity();
  std::vector<CycleRecord> records_;
};

}  // namespace fg
