# Unit tests of policy/core (included from policy/tests.cmake).
fg_add_test(pose_basis_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/pose_basis_test.cpp LIBS fg_policy)
fg_add_test(rollout_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/rollout_test.cpp LIBS fg_policy)
foreach(t pose_basis_test rollout_test)
  target_compile_definitions(${t} PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endforeach()
