# Case checks shared by sphFlow (and its -dry-run) and sphCheckCase: the start folder a run begins from, the
# dictionaries of system/ and constant/, the function objects, the start time-step limits, the memory.
file(GLOB caseCheck_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
add_library(caseCheck STATIC ${caseCheck_SOURCES})
target_include_directories(caseCheck PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(caseCheck PUBLIC particleFields sphModels sphPostProcessing)
