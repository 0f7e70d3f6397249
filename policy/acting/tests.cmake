# Unit tests of policy/acting (included from policy/tests.cmake).
foreach(t knn_policy_test online_refinement_test cycle_planner_test cycle_library_test
          policy_controller_test)
  fg_add_test(${t} SOURCES ${CMAKE_CURRENT_LIST_DIR}/${t}.cpp LIBS fg_policy)
endforeach()
foreach(t online_refinement_test cycle_planner_test policy_controller_test)
  target_compile_definitions(${t} PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endforeach()
