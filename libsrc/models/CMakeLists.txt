# Models: kernels and the SPH terms, each term a small class with its own file and energy channel.
file(GLOB sphModels_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphModels STATIC ${sphModels_SOURCES})
target_include_directories(sphModels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphModels PUBLIC particleFields OpenMP::OpenMP_CXX)
target_compile_options(sphModels PUBLIC $<$<CONFIG:Release>:-march=x86-64-v2>)
