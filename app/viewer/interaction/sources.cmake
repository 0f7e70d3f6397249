# app/viewer/interaction (fg_viewer_core, no GL): the orbit camera and pick rays, the goal gizmo,
# the object pull's spring and the keyboard shortcuts.
target_sources(fg_viewer_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/goal_gizmo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_spring.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shortcuts.cpp
)

if(FINGERGAIT_TESTS)
  # Input mapping, gizmo math and the object pull's spring: no window, no GL.
  fg_add_test(viewer_interaction_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/camera_test.cpp ${CMAKE_CURRENT_LIST_DIR}/goal_gizmo_test.cpp
            ${CMAKE_CURRENT_LIST_DIR}/shortcuts_test.cpp
            ${CMAKE_CURRENT_LIST_DIR}/object_spring_test.cpp
    LIBS fg_viewer_core)
endif()
