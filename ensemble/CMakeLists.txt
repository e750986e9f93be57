# granlab_ensemble: independent runs spread over MPI ranks (ensemble.h): the launcher check,
# the ordered gather of every task's result, the threads each rank's kernels use. Without
# MPI (GRANLAB_MPI=OFF) the same calls run every task on the one rank.
add_library(granlab_ensemble ensemble.cc)
target_include_directories(granlab_ensemble PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(granlab_ensemble PRIVATE granlab_core)
if(GRANLAB_MPI)
  target_compile_definitions(granlab_ensemble PRIVATE GRANLAB_WITH_MPI)
  target_link_libraries(granlab_ensemble PRIVATE MPI::MPI_CXX)
endif()
