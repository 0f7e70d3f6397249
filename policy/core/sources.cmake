# policy/core: what every room shares. The state s a policy is indexed by (policy_state), the
# natural-pose action basis (pose_basis), the cycle objective (objective), one cycle simulated
# from a saved state (rollout) and a population of them on worker threads (rollout_pool).
target_sources(fg_policy PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/objective.cpp
  ${CMAKE_CURRENT_LIST_DIR}/policy_state.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pose_basis.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rollout.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rollout_pool.cpp
)
