# policy/measuring: evaluation (goals reached, drops, times) and the soak (one long run).
target_sources(fg_policy PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/evaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/soak.cpp
)
