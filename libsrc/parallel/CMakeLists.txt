# sphFlow -parallel's library (doc/parallel.md): the MPI communicator, the halo exchange and the
# parallel run's reductions. Built only with MPI (SLOSHSPH_MPI); the only code that includes mpi.h.
file(GLOB sphParallel_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphParallel STATIC ${sphParallel_SOURCES})
target_include_directories(sphParallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphParallel PUBLIC particleFields sphModels PRIVATE MPI::MPI_CXX)
target_compile_definitions(sphParallel PUBLIC SLOSHSPH_HAVE_MPI)
