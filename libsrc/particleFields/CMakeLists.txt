# Particle fields and case I/O: dictionaries, units, time folders, field files, application frame.
file(GLOB particleFields_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(particleFields STATIC ${particleFields_SOURCES})
target_include_directories(particleFields PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(particleFields PUBLIC Eigen3::Eigen Boost::program_options OpenMP::OpenMP_CXX)
target_link_libraries(particleFields PRIVATE ZLIB::ZLIB)
target_compile_definitions(particleFields PRIVATE
  SLOSHSPH_SOURCE_ETC="${PROJECT_SOURCE_DIR}/etc"
  SLOSHSPH_BUILD="${PROJECT_VERSION}-${SLOSHSPH_GIT}")
set_target_properties(particleFields PROPERTIES POSITION_INDEPENDENT_CODE ON)
