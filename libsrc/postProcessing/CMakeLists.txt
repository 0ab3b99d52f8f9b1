# Post-processing: VTK output of particle sets (.vtp) and their time collections (.pvd).
# VTK is linked privately: only this library's .C files include VTK headers, so no other target
# needs VTK to compile against it.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

file(GLOB sphPostProcessing_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(sphPostProcessing STATIC ${sphPostProcessing_SOURCES})
target_include_directories(sphPostProcessing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphPostProcessing
  PUBLIC particleFields
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
set_target_properties(sphPostProcessing PROPERTIES POSITION_INDEPENDENT_CODE ON)

# For code that reads VTK files itself (the tests read the .vtp back with vtkXMLPolyDataReader and
# parse the .pvd with vtkXMLUtilities; IOXMLParser is found as a dependency of IOXML).
# VTK's imported targets are local to this directory; this target carries them to other folders.
add_library(sphPostProcessingVTK INTERFACE)
target_link_libraries(sphPostProcessingVTK INTERFACE
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOXMLParser)
