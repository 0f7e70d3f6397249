# policy/formats: the files policies live in. The policy file, the compressed cycles file beside
# it (cycle_codec) and the single-cycle action file.
target_sources(fg_policy PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/action_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cycle_codec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/policy_file.cpp
)
