# policy/learning: CMA-ES, the cycle optimiser over it, what learning needs for one task
# (learning_setup), value iteration, dataset aggregation and the cycle library's training.
target_sources(fg_policy PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/aggregation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cmaes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cycle_optimizer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/learning_setup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/library_training.cpp
  ${CMAKE_CURRENT_LIST_DIR}/value_iteration.cpp
)
