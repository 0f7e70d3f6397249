# The interactive viewer (GLFW + OpenGL 3.3 core + Dear ImGui 1.86). Two libraries so the
# input, session and scene logic is tested without GL: fg_viewer_core links no graphics library.
pkg_check_modules(VIEWER_GFX REQUIRED IMPORTED_TARGET glfw3 epoxy imgui)
pkg_check_modules(VIEWER_STB REQUIRED IMPORTED_TARGET stb)

add_library(fg_viewer_core
  camera.cpp
  demo_driver.cpp
  frame_profile.cpp
  goal_gizmo.cpp
  object_spring.cpp
  scene.cpp
  session.cpp
  settings.cpp
  shortcuts.cpp
  sim_clock.cpp
)
target_include_directories(fg_viewer_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fg_viewer_core PUBLIC fg_engine fg_policy nlohmann_json::nlohmann_json)

add_library(fg_viewer
  frame_capture.cpp
  mesh.cpp
  panel.cpp
  renderer.cpp
  resource_paths.cpp
  shader.cpp
  view_command.cpp
  viewer_app.cpp
  window.cpp
)
# Not fg_cli: what the viewer shares with the CLI (goal text, policy loading) is in engine/ and
# policy/.
target_link_libraries(fg_viewer PUBLIC fg_viewer_core CLI11::CLI11 PRIVATE PkgConfig::VIEWER_GFX)
# Fallback for the shaders when the binary runs outside the source or build tree.
set_source_files_properties(resource_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "FINGERGAIT_SOURCE_SHADERS=\"${PROJECT_SOURCE_DIR}/shaders\"")

if(FINGERGAIT_TESTS)
  # Input mapping, gizmo math, clock, settings, session drivers, scene content, the object
  # pull's spring and the profile's report: no window, no GL.
  fg_add_test(viewer_unit_test
    SOURCES camera_test.cpp goal_gizmo_test.cpp sim_clock_test.cpp settings_test.cpp
            session_test.cpp scene_test.cpp shortcuts_test.cpp object_spring_test.cpp
            frame_profile_test.cpp
    LIBS fg_viewer_core)

  # The demo mode's goal changes on headless sessions (a few simulated seconds each).
  fg_add_test(viewer_demo_test SOURCES demo_driver_test.cpp LIBS fg_viewer_core PkgConfig::ODE)

  # PNG checker for the screenshot smoke test (stb_image from libstb).
  add_executable(fg_png_check png_check.cpp)
  target_link_libraries(fg_png_check PRIVATE PkgConfig::VIEWER_STB)

  # The real viewer under Xvfb: a screenshot of each task; skipped (77) without xvfb-run.
  foreach(task knob ball jar)
    add_test(NAME viewer_smoke_${task}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer_smoke_test.sh $<TARGET_FILE:fingergait>
                     $<TARGET_FILE:fg_png_check> ${task} ${CMAKE_CURRENT_BINARY_DIR}/smoke)
    set_tests_properties(viewer_smoke_${task} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()

  # Without a display: one line pointing at `fingergait run`, exit 2; --policy files that do
  # not load: one line, exit 2; a good one gets as far as the display check.
  add_test(NAME viewer_headless_cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer_cli_test.sh $<TARGET_FILE:fingergait>
                   ${PROJECT_SOURCE_DIR}/assets)
endif()
