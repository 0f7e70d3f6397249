# Cost of one step with the hand in contact, and engine vs bare ODE. Not a ctest test: run
# build/engine/simulation_bench by hand (a Release build).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(simulation_bench ${CMAKE_CURRENT_LIST_DIR}/simulation_bench.cpp)
  target_link_libraries(simulation_bench PRIVATE fg_engine benchmark::benchmark)
  target_compile_definitions(simulation_bench PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endif()
