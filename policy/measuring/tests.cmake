# Unit tests of policy/measuring (included from policy/tests.cmake).
fg_add_test(evaluation_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/evaluation_test.cpp LIBS fg_policy)
fg_add_test(soak_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/soak_test.cpp LIBS fg_policy)
target_compile_definitions(soak_test PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
