#pragma once
// One physical world: the hand (static palm, 15 capsule phalanges on universal and hinge
// joints), the task's object, a floor, and ODE's dWorldStep. Joints track PD targets with the
// implicit spring-damper of paper Eq. 1 (docs/engine-notes.md §2: both joint stops at the target
// with the ERP/CFM of a spring-damper). Each Simulation owns its ODE world and threading object, so
// any number can run in parallel, one per thread.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "engine/contact.h"
#include "engine/hand_model.h"
#include "engine/snapshot.h"
#include "engine/task.h"
#include "engine/world_config.h"

// ODE's opaque handle types (ode/common.h), so this header need not include ODE.
struct dxWorld;
struct dxSpace;
struct dxJointGroup;

namespace fg {

/// Counters of things that went wrong, kept instead of crashing (MuJoCo-style warnings).
struct SimWarnings {
  /// Steps that produced a non-finite body state and were reset to the initial state.
  int nan_resets = 0;
  /// Messages from ODE's solver ("LCP internal error") during this simulation's steps.
  int solver_messages = 0;
};

/// Outcome of one step.
enum class StepStatus { kOk, kResetAfterNaN };

/// Hand + object world that steps at a fixed dt.
class Simulation {
 public:
  /// Builds the world with the hand at `start_pose` (clamped to limits), targets equal to it,
  /// and the object at its start. The task must outlive the simulation.
  Simulation(const HandModel& hand, const WorldConfig& world, const Task& task,
             const JointVector& start_pose);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Sets the PD targets, clamped to the joint limits.
  void set_targets(const JointVector& q);
  /// The clamped PD targets being tracked.
  const JointVector& targets() const { return targets_; }

  /// Advances one dt; on a blown-up state (non-finite, or beyond 1 km / 100 m/s) restores the
  /// initial snapshot and says so.
  StepStatus step();

  /// Puts the hand bodies at pose q (kinematically, zero velocity) and sets the targets to q.
  void set_hand_pose(const JointVector& q);

  /// Joint angles (rad), documented order.
  JointVector joint_angles() const;
  /// Joint angle rates (rad/s).
  JointVector joint_velocities() const;
  /// Object state in the hand frame relative to its start.
  ObjectState object_state() const;
  /// Pushes the object during the next step: `impulse` (N·s, hand frame) at `offset` (m, hand
  /// frame) from its centre, as a force of impulse / dt for that one step.
  void push_object(const Eigen::Vector3d& impulse, const Eigen::Vector3d& offset);
  /// Hand–object contacts of the last step, sorted by finger, segment, then point.
  const std::vector<Contact>& contacts() const { return contacts_; }
  /// Grasp quality Q (paper §4.2.1) of the last step's hand–object contacts.
  double grasp_quality() const;
  /// Summed contact force magnitude per finger (index..thumb) in the last step (paper §4.3, F_j).
  std::array<double, kNumFingers> finger_forces() const;
  /// True when the last step had the object touching the floor.
  bool object_on_floor() const { return object_on_floor_; }

  /// Simulated time (s) and steps since construction or the restored snapshot.
  double time() const { return time_; }
  int64_t steps() const { return steps_; }
  double dt() const { return world_config_.dt; }

  /// Saves the full state.
  SimSnapshot save() const;
  /// Restores a state saved from any Simulation of the same hand and task; throws
  /// std::invalid_argument (and changes nothing) when the snapshot holds a non-finite value.
  void restore(const SimSnapshot& s);
  /// The state right after construction (what a NaN reset returns to).
  const SimSnapshot& initial_snapshot() const { return initial_; }

  /// World frame of segment s of finger f: origin at its base joint, +x along it, +z palmar.
  Eigen::Isometry3d segment_pose(int f, int s) const;
  /// World pose of the object (cylinder: local z is the hinge axis).
  Eigen::Isometry3d object_pose() const;
  /// The task's static scenery cylinders, world frame.
  std::vector<SceneryCylinder> scenery_cylinders() const;
  /// The cylinders the task's object is drawn with that are not simulated, world frame.
  std::vector<SceneryCylinder> decoration_cylinders() const;
  /// Hand frame in the world.
  const Eigen::Isometry3d& hand_to_world() const { return task_.config().hand_to_world; }
  /// What went wrong so far.
  const SimWarnings& warnings() const { return warnings_; }

  const HandModel& hand() const { return hand_; }
  const Task& task() const { return task_; }

  /// Raw ODE handles, for benchmarks that step the same scene with bare ODE calls.
  struct OdeHandles {
    ::dxWorld* world;
    ::dxSpace* space;
    ::dxJointGroup* contact_group;
  };
  /// The world, space and contact group this simulation steps.
  OdeHandles ode_handles() const;

  /// Opaque ODE handles (defined in simulation.cpp).
  struct Impl;

 private:
  void build();
  void apply_targets();
  void collide();
  void read_contacts();
  bool state_is_finite() const;

  const HandModel& hand_;
  WorldConfig world_config_;
  const Task& task_;
  std::unique_ptr<Impl> impl_;
  JointVector targets_ = JointVector::Zero();
  std::vector<Contact> contacts_;
  bool object_on_floor_ = false;
  double time_ = 0;
  int64_t steps_ = 0;
  SimSnapshot initial_;
  SimWarnings warnings_;
};

}  // namespace fg
