# The interactive viewer (GLFW + OpenGL 3.3 core + Dear ImGui 1.86), in rooms by role (each
# room's sources.cmake lists its own files and tests):
#   session/      one loaded task as the viewer runs it, the demo driver, the fixed-step clock,
#                 the remembered settings, the frame profile and the scene's draw items
#   interaction/  the camera and picking, the goal gizmo, the object pull, the shortcuts
#   gl/           the window and GL context, the renderer, shaders, meshes, screenshots and videos
#   panel/        the ImGui panel
# Here: the app that ties them together (viewer_app, view_command) and the smoke tests.
# Two libraries so the input, session and scene logic is tested without GL: fg_viewer_core
# (session/, interaction/) links no graphics library; fg_viewer (gl/, panel/, the app) does.
pkg_check_modules(VIEWER_GFX REQUIRED IMPORTED_TARGET glfw3 epoxy imgui)
pkg_check_modules(VIEWER_STB REQUIRED IMPORTED_TARGET stb)

add_library(fg_viewer_core)
target_include_directories(fg_viewer_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fg_viewer_core PUBLIC fg_engine fg_policy nlohmann_json::nlohmann_json)

add_library(fg_viewer
  view_command.cpp
  viewer_app.cpp
)
# Not fg_cli: what the viewer shares with the CLI (goal text, policy loading) is in engine/ and
# policy/.
target_link_libraries(fg_viewer PUBLIC fg_viewer_core CLI11::CLI11 PRIVATE PkgConfig::VIEWER_GFX)

foreach(room session interaction gl panel)
  include(${room}/sources.cmake)
endforeach()

if(FINGERGAIT_TESTS)
  # PNG checker for the screenshot smoke test (stb_image from libstb).
  add_executable(fg_png_check png_check.cpp)
  target_link_libraries(fg_png_check PRIVATE PkgConfig::VIEWER_STB)

  # The real viewer under Xvfb: a screenshot of each task; skipped (77) without xvfb-run.
  foreach(task knob ball jar box)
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
