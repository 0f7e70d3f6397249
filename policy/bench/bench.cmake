# Benchmark (not a test): build/policy/policy_bench
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(policy_bench ${CMAKE_CURRENT_LIST_DIR}/policy_bench.cpp)
  target_link_libraries(policy_bench PRIVATE fg_policy benchmark::benchmark)
  target_compile_definitions(policy_bench PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endif()
