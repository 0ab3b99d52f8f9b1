# One folder per application, grouped as in OpenFOAM (solvers/, preProcessing/, postProcessing/,
# utilities/); each folder's CMakeLists.txt calls sloshsph_add_application().
function(sloshsph_add_application name)
  cmake_parse_arguments(APP "" "" "LIBS" ${ARGN})
  file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
  add_executable(${name} ${app_sources})
  target_link_libraries(${name} PRIVATE particleFields ${APP_LIBS})
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

# Code two applications share (sphFlow's start and sphCheckCase's checks): a helper library of the
# applications, not a fourth library of libsrc/ (particle fields, models, post-processing).
add_subdirectory(caseCheck)

file(GLOB_RECURSE app_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*/CMakeLists.txt)
foreach(list ${app_lists})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
