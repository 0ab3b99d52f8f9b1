# Models: kernels/, the SPH terms (terms/: each term's dictionary reader and its pair contributions),
# the source providers (boundaries/: periodic images, mirror ghosts, fixed wall particles), the solver (solver/: the pair loop, RK4, sphSchemes, the view function objects see), and the energy
# channels (energy/).
file(GLOB_RECURSE sphModels_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
list(FILTER sphModels_SOURCES EXCLUDE REGEX "/parallel/")  # sphParallel's, below
add_library(sphModels STATIC ${sphModels_SOURCES})
# BUILD_INTERFACE: an installed sloshSPH has every header in include/sloshSPH (CMakeLists.txt's install).
target_include_directories(sphModels PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/kernels>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/terms>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/boundaries>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/solver>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/energy>)
target_link_libraries(sphModels PUBLIC particleFields OpenMP::OpenMP_CXX)
target_compile_options(sphModels PRIVATE $<$<BOOL:${SLOSHSPH_MARCH}>:-march=${SLOSHSPH_MARCH}>)

# sphFlow -parallel (parallel/, doc/parallel.md): the MPI communicator, the halo exchange and the
# parallel run's reductions, a library of its own so that only it links MPI and only it includes
# mpi.h; built where the build has MPI (SLOSHSPH_MPI), not installed.
if(SLOSHSPH_HAVE_MPI)
  file(GLOB sphParallel_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallel/*.C)
  add_library(sphParallel STATIC ${sphParallel_SOURCES})
  target_include_directories(sphParallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/parallel)
  target_link_libraries(sphParallel PUBLIC particleFields sphModels PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sphParallel PUBLIC SLOSHSPH_HAVE_MPI)
endif()
