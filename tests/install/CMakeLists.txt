# The installed tree: cmake --install into a temporary prefix, an external project built against it
# with find_package(sloshSPH), and the hydrostatic tutorial run from the prefix (runInstallTest).
add_test(NAME install.externalProject
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runInstallTest ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/installTest)
set_tests_properties(install.externalProject PROPERTIES
  ENVIRONMENT "OMP_NUM_THREADS=1"
  LABELS install
  TIMEOUT 600)
