# Unit tests of policy/learning (included from policy/tests.cmake).
foreach(t cmaes_test cycle_optimizer_test value_iteration_test aggregation_test
          library_training_test)
  fg_add_test(${t} SOURCES ${CMAKE_CURRENT_LIST_DIR}/${t}.cpp LIBS fg_policy)
endforeach()
foreach(t cycle_optimizer_test aggregation_test library_training_test)
  target_compile_definitions(${t} PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endforeach()
