# Post-processing: function objects (functionObjects/, run by the solver and by sphPostProcess over
# stored time folders), the analyses of their output (analysis/: the energy budget and its impact
# events), and VTK output of particle sets (vtk/). VTK is linked privately: only vtk/'s .C files
# include VTK headers, so no other target needs VTK to compile against this library.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

file(GLOB_RECURSE sphPostProcessing_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphPostProcessing STATIC ${sphPostProcessing_SOURCES})
target_include_directories(sphPostProcessing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/functionObjects>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/analysis>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/vtk>)
target_link_libraries(sphPostProcessing
  PUBLIC particleFields sphModels
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
set_target_properties(sphPostProcessing PROPERTIES POSITION_INDEPENDENT_CODE ON)

# For code that reads VTK files itself (the tests read the .vtp back with vtkXMLPolyDataReader and
# parse the .pvd with vtkXMLUtilities; IOXMLParser is found as a dependency of IOXML).
# VTK's imported targets are local to this directory; this target carries them to other folders.
add_library(sphPostProcessingVTK INTERFACE)
target_link_libraries(sphPostProcessingVTK INTERFACE
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOXMLParser)
