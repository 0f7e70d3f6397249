# Unit tests of the engine (one gtest binary per source file), then the step benchmark.
# Included from engine/CMakeLists.txt; fg_add_test comes from the top-level CMakeLists.txt.

if(FINGERGAIT_TESTS)
  # One gtest binary per <source>_test.cpp beside its source, so a new test file is picked up
  # without editing this list.
  file(GLOB FG_ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/tasks/*_test.cpp)
  foreach(source ${FG_ENGINE_TEST_SOURCES})
    get_filename_component(test ${source} NAME_WE)
    fg_add_test(${test} SOURCES ${source} LIBS fg_engine)
    # Tests read the shipped assets from the source tree, wherever the build tree is.
    target_compile_definitions(${test} PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  endforeach()
  # The determinism test steps two simulations in two threads.
  if(TARGET snapshot_test)
    target_link_libraries(snapshot_test PRIVATE Threads::Threads)
  endif()
endif()

# The step benchmark (not a test): bench/bench.cmake.
include(bench/bench.cmake)
