# Learning: CMA-ES, the natural-pose basis, the cycle objective, parallel rollouts. No GUI.
add_library(fg_policy
  action_file.cpp
  aggregation.cpp
  cluster.cpp
  cmaes.cpp
  cycle_codec.cpp
  cycle_library.cpp
  cycle_optimizer.cpp
  cycle_planner.cpp
  evaluation.cpp
  knn_policy.cpp
  learning_setup.cpp
  library_training.cpp
  objective.cpp
  online_refinement.cpp
  policy_controller.cpp
  policy_driver.cpp
  policy_file.cpp
  policy_state.cpp
  pose_basis.cpp
  rollout.cpp
  rollout_pool.cpp
  soak.cpp
  task_sections.cpp
  value_iteration.cpp
)
target_include_directories(fg_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(fg_policy SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_link_libraries(fg_policy PUBLIC fg_engine Eigen3::Eigen Threads::Threads PRIVATE ZLIB::ZLIB)
if(MPI_CXX_FOUND)
  target_link_libraries(fg_policy PRIVATE MPI::MPI_CXX)
  target_compile_definitions(fg_policy PRIVATE FG_HAVE_MPI)
endif()

# Unit tests of this folder.
include(tests.cmake OPTIONAL)
