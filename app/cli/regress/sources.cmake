# app/cli/regress (fg_cli): the parts of `fingergait regress` (app/cli/regress_command.cpp), each
# tested alone. The suite format and its reader, the runner that checks each case's
# expectations, and the JUnit writer.
target_sources(fg_cli PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/junit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/suite.cpp
)

if(FINGERGAIT_TESTS)
  fg_add_test(regress_suite_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/suite_test.cpp LIBS fg_cli)
  fg_add_test(regress_junit_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/junit_test.cpp LIBS fg_cli)
endif()
