# Unit tests of policy/ (gtest; working directory policy/).
if(FINGERGAIT_TESTS)
  fg_add_test(cmaes_test SOURCES cmaes_test.cpp LIBS fg_policy)
  fg_add_test(pose_basis_test SOURCES pose_basis_test.cpp LIBS fg_policy)
  fg_add_test(cycle_optimizer_test SOURCES cycle_optimizer_test.cpp LIBS fg_policy)
  fg_add_test(rollout_test SOURCES rollout_test.cpp LIBS fg_policy)
  fg_add_test(knn_policy_test SOURCES knn_policy_test.cpp LIBS fg_policy)
  fg_add_test(value_iteration_test SOURCES value_iteration_test.cpp LIBS fg_policy)
  fg_add_test(policy_file_test SOURCES policy_file_test.cpp LIBS fg_policy)
  fg_add_test(online_refinement_test SOURCES online_refinement_test.cpp LIBS fg_policy)
  fg_add_test(cycle_planner_test SOURCES cycle_planner_test.cpp LIBS fg_policy)
  fg_add_test(aggregation_test SOURCES aggregation_test.cpp LIBS fg_policy)
  fg_add_test(evaluation_test SOURCES evaluation_test.cpp LIBS fg_policy)
  fg_add_test(soak_test SOURCES soak_test.cpp LIBS fg_policy)
  fg_add_test(task_sections_test SOURCES task_sections_test.cpp LIBS fg_policy)
  foreach(t pose_basis_test cycle_optimizer_test rollout_test policy_file_test
            online_refinement_test cycle_planner_test aggregation_test soak_test
            task_sections_test)
    target_compile_definitions(${t} PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  endforeach()
endif()

# Benchmark (not a test): build/policy/policy_bench
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(policy_bench policy_bench.cpp)
  target_link_libraries(policy_bench PRIVATE fg_policy benchmark::benchmark)
  target_compile_definitions(policy_bench PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endif()
