# The policy library, no GUI, in rooms by role (each room's sources.cmake lists its own files):
#   core/       what every room shares: the state s, the natural-pose action basis, the cycle
#               objective, one cycle's rollout and the parallel rollout pool
#   learning/   CMA-ES, the cycle optimiser, value iteration, dataset aggregation, library training
#   acting/     the k-NN policy, the cycle library, the policy controller and driver, online
#               refinement, the pipelined planner
#   measuring/  evaluation and the soak
#   formats/    the policy file, the cycles file codec, the action file
#   cluster/    the MPI job (a cluster of one rank without MPI)
#   bench/      the benchmark (not a test)
# task_sections stays at the top: it reads every section of a task file for the front ends, so it
# sits above all the rooms.
add_library(fg_policy
  task_sections.cpp
)
foreach(room core learning acting measuring formats cluster)
  include(${room}/sources.cmake)
endforeach()
target_include_directories(fg_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(fg_policy SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_link_libraries(fg_policy PUBLIC fg_engine Eigen3::Eigen Threads::Threads PRIVATE ZLIB::ZLIB)
if(MPI_CXX_FOUND)
  target_link_libraries(fg_policy PRIVATE MPI::MPI_CXX)
  target_compile_definitions(fg_policy PRIVATE FG_HAVE_MPI)
endif()

# Unit tests of every room (each room's tests.cmake) and the benchmark (bench/bench.cmake).
include(tests.cmake OPTIONAL)
