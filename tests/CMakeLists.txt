# Integration tests of the `fingergait` command line: malformed asset folders and bad options
# give one error line and a non-zero exit (never a crash), and `run` reports what the
# simulation did. The binary under test is passed in as a compile definition.
fg_add_test(cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test fingergait)
target_compile_definitions(cli_test PRIVATE
  FG_CLI_BINARY="$<TARGET_FILE:fingergait>"
  FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# train killed with SIGKILL and resumed equals an uninterrupted run.
fg_add_test(train_cli_test SOURCES train_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(train_cli_test fingergait)
target_compile_definitions(train_cli_test PRIVATE FG_CLI_BINARY="$<TARGET_FILE:fingergait>"
  FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_include_directories(train_cli_test PRIVATE ${PROJECT_SOURCE_DIR})

# Ctrl+C and SIGTERM: run --trace keeps a complete trace, no command leaves FILE.tmp.PID behind.
fg_add_test(interrupt_cli_test SOURCES interrupt_cli_test.cpp)
add_dependencies(interrupt_cli_test fingergait)
target_compile_definitions(interrupt_cli_test PRIVATE FG_CLI_BINARY="$<TARGET_FILE:fingergait>"
  FG_REGRESSION_SUITE="${CMAKE_CURRENT_SOURCE_DIR}/regression/suite.json")

# eval / run --policy with the shipped policies (lower bars than the measured ones).
fg_add_test(eval_cli_test SOURCES eval_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(eval_cli_test fingergait)
target_compile_definitions(eval_cli_test PRIVATE FG_CLI_BINARY="$<TARGET_FILE:fingergait>")
target_include_directories(eval_cli_test PRIVATE ${PROJECT_SOURCE_DIR})

# The installed tree works on its own: assets, policies and shaders under share/fingergait.
add_test(NAME install_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_test PROPERTIES TIMEOUT 300)

# regress (exit codes, table, JUnit, --update) and the state_hash fingerprint.
fg_add_test(regress_cli_test SOURCES regress_cli_test.cpp
            LIBS nlohmann_json::nlohmann_json PkgConfig::TINYXML2)
add_dependencies(regress_cli_test fingergait)
target_include_directories(regress_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(regress_cli_test PRIVATE
  FG_CLI_BINARY="$<TARGET_FILE:fingergait>"
  FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# The project's own regression suite (tests/regression/suite.json), as a CI job would run it.
add_test(NAME regression_suite
         COMMAND fingergait regress ${CMAKE_CURRENT_SOURCE_DIR}/regression/suite.json --threads 2
                 --junit ${CMAKE_CURRENT_BINARY_DIR}/regression-junit.xml
                 --json ${CMAKE_CURRENT_BINARY_DIR}/regression-results.json)
# 56 s on 2 idle cores; several times that in the ASan + UBSan build (scripts/sanitizers.sh),
# where 120 s ran out once the ball's sequential planner case ran 55 goals instead of 6.
set_tests_properties(regression_suite PROPERTIES TIMEOUT 900)

# scripts/report.py on a small eval: the page names only PNGs that exist and decode. Debian's
# python3-matplotlib serves the system interpreter, not one earlier on PATH.
set(FG_PYTHON3 /usr/bin/python3 CACHE FILEPATH "Python 3 with matplotlib, for scripts/report.py")
add_test(NAME report_test
         COMMAND ${FG_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py $<TARGET_FILE:fingergait>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(report_test PROPERTIES TIMEOUT 120)

# scripts/replay_spread.py reads the shipped ball library whole and refuses what is not one.
add_test(NAME replay_spread_test
         COMMAND ${FG_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/replay_spread_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(replay_spread_test PROPERTIES TIMEOUT 120)

# mpirun -np 3 on localhost: train and eval equal one process; a killed rank ends the job and
# --resume finishes it (only with MPI and its launcher).
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  fg_add_test(mpi_cli_test SOURCES mpi_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(mpi_cli_test fingergait)
  target_compile_definitions(mpi_cli_test PRIVATE FG_CLI_BINARY="$<TARGET_FILE:fingergait>"
                                                  FG_MPIRUN="${MPIEXEC_EXECUTABLE}")
  target_include_directories(mpi_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
endif()
