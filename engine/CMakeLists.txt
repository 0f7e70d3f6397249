# The simulation engine: hand model, ODE world, tasks, contacts, grasp quality. No GUI.
# Every source in tasks/ is a task's own (engine/tasks/registry.cpp): a new task's file pair is
# picked up without editing this list.
file(GLOB FG_TASK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tasks/*.cpp)
list(FILTER FG_TASK_SOURCES EXCLUDE REGEX "_(test|bench|fuzz)\\.cpp$")
add_library(fg_engine
  asset_error.h
  assets.cpp
  cycle_runner.cpp
  episode.cpp
  file_util.cpp
  goal_text.cpp
  gait_controller.cpp
  grasp_quality.cpp
  hand_kinematics.cpp
  hand_model.cpp
  interrupt.cpp
  json_reader.cpp
  ode_runtime.cpp
  perturbation.cpp
  pd_control.cpp
  pose_library.cpp
  simulation.cpp
  snapshot.cpp
  task.cpp
  task_config.cpp
  ${FG_TASK_SOURCES}
  world_config.cpp
)
target_include_directories(fg_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fg_engine PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::ODE Threads::Threads)
target_compile_definitions(fg_engine PRIVATE FINGERGAIT_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")

# Unit tests and the step benchmark of this folder.
include(tests.cmake OPTIONAL)
