# app/viewer/panel (fg_viewer): the live Dear ImGui panel docked to the right edge.
target_sources(fg_viewer PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/panel.cpp
)
