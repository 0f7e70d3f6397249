#pragma once
// Policy-driven episodes: at the start of every cycle the policy maps the state to an action,
// the recorded cycle its library chooses (policy/acting/cycle_library.h), a cycle that keeps the
// pose near the goal, or the k-NN's goal-relative action decoded with the basis the policy was
// trained with.

#include "engine/episode.h"
#include "policy/core/rollout.h"
#include "policy/formats/policy_file.h"

namespace fg {

/// The stored action of `policy` for the simulation's state and goal: the current targets as
/// all three poses (a cycle that stays) while the object moves faster than the library's
/// settle_speed; else the recorded cycle its library chooses; where it chooses none, the current targets as all three poses (a cycle that
/// stays) when the object is within the library's stay_ratio of the goal, else the k-NN's
/// action decoded.
GaitPoses stored_poses(const PolicyFile& policy, const HandModel& hand, const Simulation& sim,
                       const Goal& goal);

/// An action source for Episode with `policy`'s stored actions (`policy` must outlive it).
ActionSource policy_action_source(const PolicyFile& policy, const HandModel& hand);

/// V(s') for rollouts from a k-NN policy's values (0 for an empty one; it must outlive the
/// function).
ValueFunction policy_value_function(const KnnPolicy& policy);

}  // namespace fg
