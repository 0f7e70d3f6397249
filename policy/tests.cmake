# Unit tests of policy/ (gtest; working directory policy/): task_sections here, then each room's
# own tests.cmake, then the benchmark.
if(FINGERGAIT_TESTS)
  fg_add_test(task_sections_test SOURCES task_sections_test.cpp LIBS fg_policy)
  target_compile_definitions(task_sections_test PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  foreach(room core learning acting measuring formats cluster)
    include(${room}/tests.cmake OPTIONAL)
  endforeach()
endif()

include(bench/bench.cmake)
