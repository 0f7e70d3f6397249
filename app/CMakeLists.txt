# Front ends: the `fingergait` CLI (headless subcommands) and, optionally, the viewer.
add_library(fg_cli
  cli/cli_util.cpp
  cli/eval_command.cpp
  cli/goal_options.cpp
  cli/optimize_command.cpp
  cli/policy_option.cpp
  cli/regress_command.cpp
  cli/run_command.cpp
  cli/soak_command.cpp
  cli/train_command.cpp
)
target_include_directories(fg_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fg_cli PUBLIC fg_engine fg_policy CLI11::CLI11 nlohmann_json::nlohmann_json)
# regress --junit writes its XML with tinyxml2.
target_link_libraries(fg_cli PRIVATE PkgConfig::TINYXML2)
# The parts of `regress` (suite reader, runner, JUnit writer) and their unit tests.
include(cli/regress/sources.cmake)

add_executable(fingergait cli/main.cpp)
target_link_libraries(fingergait PRIVATE fg_cli)

if(FINGERGAIT_VIEWER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/CMakeLists.txt)
  add_subdirectory(viewer)
  target_link_libraries(fingergait PRIVATE fg_viewer)
  target_compile_definitions(fingergait PRIVATE FINGERGAIT_HAVE_VIEWER)
endif()
target_compile_definitions(fingergait PRIVATE FINGERGAIT_VERSION="${PROJECT_VERSION}")

# `cmake --install build --prefix P`: P/bin/fingergait finds P/share/fingergait/{assets,shaders}
# from any working directory (engine/assets.cpp and viewer/gl/resource_paths.cpp look there).
include(GNUInstallDirs)
install(TARGETS fingergait RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/fingergait/assets)
if(TARGET fg_viewer)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/
          DESTINATION ${CMAKE_INSTALL_DATADIR}/fingergait/shaders)
endif()
