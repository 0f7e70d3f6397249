# libFuzzer harnesses (FINGERGAIT_FUZZ=ON, clang): one per file reader and one that loads mutated
# assets and steps the simulation. `scripts/fuzz.sh` builds the `fuzz` target and runs each
# binary on a copy of its seed corpus, corpus/<name>/ beside this file.
set(FG_FUZZ_TARGETS hand world poses task policy cycles checkpoint aggregation_checkpoint action
                    goals assets_sim)
add_custom_target(fuzz)
foreach(name ${FG_FUZZ_TARGETS})
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE fg_policy)
  # The libraries are built with fuzzer-no-link (top-level CMakeLists.txt); this adds main().
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  add_dependencies(fuzz fuzz_${name})
endforeach()
