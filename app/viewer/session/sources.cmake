# app/viewer/session (fg_viewer_core, no GL): one loaded task as the viewer runs it, the demo
# mode's driver, the fixed-step clock, the remembered settings, the frame profile and the scene's
# draw items.
target_sources(fg_viewer_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/demo_driver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_profile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/session.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim_clock.cpp
)

if(FINGERGAIT_TESTS)
  # Clock, settings, session drivers, scene content and the profile's report: no window, no GL.
  fg_add_test(viewer_session_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/sim_clock_test.cpp ${CMAKE_CURRENT_LIST_DIR}/settings_test.cpp
            ${CMAKE_CURRENT_LIST_DIR}/session_test.cpp ${CMAKE_CURRENT_LIST_DIR}/scene_test.cpp
            ${CMAKE_CURRENT_LIST_DIR}/frame_profile_test.cpp
    LIBS fg_viewer_core)

  # The demo mode's goal changes on headless sessions (a few simulated seconds each).
  fg_add_test(viewer_demo_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/demo_driver_test.cpp
              LIBS fg_viewer_core PkgConfig::ODE)
endif()
