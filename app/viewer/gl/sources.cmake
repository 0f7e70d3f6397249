# app/viewer/gl (fg_viewer): the GLFW window with its GL context and ImGui backends, the renderer,
# shader programs, meshes, screenshots and videos, and where the shaders are found.
target_sources(fg_viewer PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/frame_capture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/resource_paths.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/window.cpp
)
# Fallback for the shaders when the binary runs outside the source or build tree.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/resource_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "FINGERGAIT_SOURCE_SHADERS=\"${PROJECT_SOURCE_DIR}/shaders\"")
