# Every tutorial is a ctest test: a fresh copy in <build>/tutorialsTest/<name> runs "./Allrun -test"
# and its outputs are checked (tutorials/runTutorialTest). Needs the applications built first.
set(sloshsph_tutorials
  hydrostaticTank
)

# The tree holding etc/RunFunctions and platforms/bin, which the copied cases cannot find by path.
get_filename_component(sloshsph_tree ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)

foreach(tutorial IN LISTS sloshsph_tutorials)
  add_test(NAME tutorial.${tutorial}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorialTest ${tutorial} ${CMAKE_BINARY_DIR}/tutorialsTest
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(tutorial.${tutorial} PROPERTIES
    ENVIRONMENT "SLOSHSPH_DIR=${sloshsph_tree}"
    LABELS tutorial
    TIMEOUT 1200)
endforeach()
