# One GoogleTest executable per library: tests/<library>/*.C. Tests are discovered one by one.
find_package(GTest REQUIRED)
include(GoogleTest)

function(sloshsph_add_test_suite name dir)
  file(GLOB suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.C)
  if(NOT suite_sources)
    return()
  endif()
  add_executable(${name} ${suite_sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # programRunner.H
  target_compile_definitions(${name} PRIVATE
    SLOSHSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SLOSHSPH_BIN_DIR="${PROJECT_SOURCE_DIR}/platforms/bin")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # One OpenMP thread per test: ctest runs two tests at once on two cores, and OpenMP threads that spin
  # on an oversubscribed machine cost more than they give (measured: 90 % of the time in libgomp).
  # NO_PRETTY_VALUES: the parameterised tests name their values themselves; without it CMake appends
  # gtest's "# GetParam() = <bytes>" comment to the test name.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
                       PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()

sloshsph_add_test_suite(testParticleFields particleFields particleFields ZLIB::ZLIB)  # zlib: the tests write .gz files
sloshsph_add_test_suite(testModels models sphModels)
# The benchmarks' Morton order (tests/benchmarks/mortonOrder.H, not part of the solver) is tested here.
target_sources(testModels PRIVATE ${sloshSPH_SOURCE_DIR}/tests/benchmarks/mortonOrder.C)
target_include_directories(testModels PRIVATE ${sloshSPH_SOURCE_DIR}/tests/benchmarks)
sloshsph_add_test_suite(testPostProcessing postProcessing sphPostProcessing sphPostProcessingVTK)
sloshsph_add_test_suite(testApplications applications particleFields sphModels sphPostProcessing caseCheck ZLIB::ZLIB)  # zlib: particlesToPNG's test decodes PNGs
sloshsph_add_test_suite(testSolver solver sphModels sphPostProcessing)
# sphFlow -parallel's tests (testParallel.C) run mpirun, and skip where the build has no MPI.
if(SLOSHSPH_HAVE_MPI)
  target_compile_definitions(testApplications PRIVATE SLOSHSPH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
else()
  target_compile_definitions(testApplications PRIVATE SLOSHSPH_MPIEXEC="")
endif()

# The foreign corpus: sphDictionary over the system/ dictionaries of OpenFOAM's example cases. Only
# where Debian's openfoam-examples is installed (it is no build dependency); label openfoamExamples.
set(SLOSHSPH_OPENFOAM_EXAMPLES "/usr/share/doc/openfoam-examples/examples" CACHE PATH
    "OpenFOAM's example cases (Debian's openfoam-examples), read by tests/openfoamExamples/runCompatibility")
if(IS_DIRECTORY "${SLOSHSPH_OPENFOAM_EXAMPLES}")
  add_test(NAME openfoamExamplesCompatibility
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openfoamExamples/runCompatibility
                   -sphDictionary ${PROJECT_SOURCE_DIR}/platforms/bin/sphDictionary -examples ${SLOSHSPH_OPENFOAM_EXAMPLES})
  set_tests_properties(openfoamExamplesCompatibility PROPERTIES LABELS openfoamExamples TIMEOUT 1200)
else()
  message(STATUS "openfoam-examples is not installed (${SLOSHSPH_OPENFOAM_EXAMPLES}): "
                 "tests/openfoamExamples/runCompatibility is not a test (apt-get install openfoam-examples)")
endif()

# The Google Benchmark program (speed is measured there, never asserted in a test).
if(SLOSHSPH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Suites that run the applications need them built first.
foreach(pair "testPostProcessing:particlesToVTK" "testApplications:blockParticles" "testApplications:sphDictionary"
             "testApplications:sphFlow" "testApplications:sphListTimes" "testApplications:sphCheckCase" "testApplications:setParticleFields" "testApplications:settleParticles" "testSolver:sphFlow" "testApplications:energyBudget"
             "testApplications:particlesToPNG" "testApplications:sphDecompose" "testApplications:sphReconstruct")
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 suite)
  list(GET parts 1 app)
  if(TARGET ${suite} AND TARGET ${app})
    add_dependencies(${suite} ${app})
  endif()
endforeach()

# The flagship's budget residual on halving the step, with the right-hand side's switches held through
# each step and decided per stage (tests/energy/runSwitchConvergence, about 40 s on 2 threads).
add_test(NAME energy.switchesHeldThroughTheStep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/energy/runSwitchConvergence -bin ${PROJECT_SOURCE_DIR}/platforms/bin
                 -case ${PROJECT_SOURCE_DIR}/tutorials/slowdHeave)
set_tests_properties(energy.switchesHeldThroughTheStep PROPERTIES TIMEOUT 900)

# The installed tree and a project built against it (tests/install).
add_subdirectory(install)
