# Every tutorial is a ctest test: a fresh copy in <build>/tutorialsTest/<name> runs "./Allrun -test"
# and its outputs are checked (tutorials/runTutorialTest). Needs the applications built first.
set(sloshsph_tutorials
  hydrostaticTank
  slowdHeave
  damBreak
  standingWave
  circularTankSloshing
)

# The tree holding etc/RunFunctions and platforms/bin, which the copied cases cannot find by path.
get_filename_component(sloshsph_tree ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)

# A tutorial's test: its Allrun -test, with extra Allrun options after the name.
function(sloshsph_add_tutorial_test testName tutorial)
  add_test(NAME ${testName}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorialTest ${tutorial} ${CMAKE_BINARY_DIR}/tutorialsTest ${ARGN}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(${testName} PROPERTIES
    ENVIRONMENT "SLOSHSPH_DIR=${sloshsph_tree};OMP_NUM_THREADS=1"
    LABELS tutorial
    TIMEOUT 1200)
endfunction()

foreach(tutorial IN LISTS sloshsph_tutorials)
  sloshsph_add_tutorial_test(tutorial.${tutorial} ${tutorial})
endforeach()

# The flagship on two processes (decomposed, mpirun, reconstructed), where the build has MPI; its
# particles and budget equal the serial run's (tests/applications/testParallel.C compares them).
if(SLOSHSPH_HAVE_MPI)
  sloshsph_add_tutorial_test(tutorial.slowdHeave.parallel2 slowdHeave -parallel 2)
endif()

# Every preset runs the hydrostatic tank (the default run above is deltaSPH).
foreach(preset standardSPH deltaLESSPH deltaALESPH)
  sloshsph_add_tutorial_test(tutorial.hydrostaticTank.${preset} hydrostaticTank -scheme ${preset})
endforeach()

# tutorials/Allvalidate -quick: every validation case at its two or three coarsest resolutions, each run's
# error against its reference and its cost in summary.csv; -check fails when an error is not finite or
# does not fall from the coarsest to the next resolution where theory says it must.
add_test(NAME validation.quick
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/Allvalidate -quick -check -root ${CMAKE_BINARY_DIR}/validationQuick
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(validation.quick PROPERTIES
  ENVIRONMENT "SLOSHSPH_DIR=${sloshsph_tree};OMP_NUM_THREADS=1"
  LABELS "tutorial;validation"
  TIMEOUT 1800)
