# policy/acting: what maps a state to a cycle at run time. The k-NN policy, the cycle library,
# the policy controller (stored actions) and driver (stored or refined), online refinement and
# the pipelined planner.
target_sources(fg_policy PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cycle_library.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cycle_planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/knn_policy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/online_refinement.cpp
  ${CMAKE_CURRENT_LIST_DIR}/policy_controller.cpp
  ${CMAKE_CURRENT_LIST_DIR}/policy_driver.cpp
)
