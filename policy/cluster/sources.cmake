# policy/cluster: the MPI job train and eval spread over (one rank without MPI; FG_HAVE_MPI).
target_sources(fg_policy PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/cluster.cpp
)
