cmake_minimum_required(VERSION 3.16)
project(fingergait VERSION 0.1 LANGUAGES CXX)

option(FINGERGAIT_VIEWER "Build the OpenGL/ImGui viewer (app/viewer)" ON)
option(FINGERGAIT_TESTS "Build the unit and integration tests" ON)
option(FINGERGAIT_MPI "Use MPI when CMake finds it (mpirun -np N fingergait train|eval)" ON)
option(FINGERGAIT_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; instruments everything)"
       OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra -Wpedantic)

# Fuzzing (scripts/fuzz.sh): every library gets libFuzzer's coverage instrumentation and ASan +
# UBSan (any UB report aborts, so libFuzzer keeps the input); tests/fuzz links the fuzzer's main.
if(FINGERGAIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FINGERGAIT_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
# policy/cluster/cluster.cpp: without MPI a run is a cluster of one rank, and everything else is the same.
if(FINGERGAIT_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "MPI: ${MPI_CXX_LIBRARIES} (mpirun -np N fingergait train|eval)")
else()
  message(STATUS "MPI: not found, or FINGERGAIT_MPI=OFF; one process only")
endif()
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# JUnit XML of `fingergait regress` (written by app/, read back by tests/).
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET GLOBAL tinyxml2)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# The compressed cycles file beside a policy with a cycle library (policy/formats/cycle_codec.h).
find_package(ZLIB REQUIRED)
# k-d tree of the cycle library (policy/acting/cycle_library.cpp); header only, no CMake package.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)

# Where the binaries look for assets/ and shaders/ when run from the build tree.
set(FINGERGAIT_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

if(FINGERGAIT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # fg_add_test(NAME SOURCES... LIBS ...): one gtest binary registered with ctest.
  function(fg_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                         DISCOVERY_TIMEOUT 60)
  endfunction()
endif()

add_subdirectory(engine)
add_subdirectory(policy)
add_subdirectory(app)
if(FINGERGAIT_TESTS)
  add_subdirectory(tests)
endif()
if(FINGERGAIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
