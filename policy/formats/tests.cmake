# Unit tests of policy/formats (included from policy/tests.cmake).
fg_add_test(policy_file_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/policy_file_test.cpp LIBS fg_policy)
fg_add_test(cycle_codec_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/cycle_codec_test.cpp LIBS fg_policy)
target_compile_definitions(policy_file_test PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
