#pragma once
// Policy-driven episodes: at the start of every cycle the k-NN policy maps the goal-relative
// state to an action, decoded with the basis the policy was trained with.

#include "engine/episode.h"
#include "policy/policy_file.h"
#include "policy/rollout.h"

namespace fg {

/// An action source for Episode that queries `policy` (which must outlive it).
ActionSource policy_action_source(const PolicyFile& policy, const HandModel& hand);

/// V(s') for rollouts from a k-NN policy's values (0 for an empty one; it must outlive the
/// function).
ValueFunction policy_value_function(const KnnPolicy& policy);

}  // namespace fg
