# Google Benchmark programs (option SLOSHSPH_BUILD_BENCHMARKS). One executable, sphBenchmarks, in the
# build folder's tests/benchmarks/ (not platforms/bin: it is a developer tool, not an application).
# Results and the command that made them: tests/benchmarks/README.md.
find_package(benchmark REQUIRED)

# mortonOrder.C: the particle order the Order/ benchmarks compare (measured, not used by the solver).
add_executable(sphBenchmarks ${CMAKE_CURRENT_SOURCE_DIR}/rhsBenchmark.C ${CMAKE_CURRENT_SOURCE_DIR}/mortonOrder.C)
# The solver tests' helpers (presets plus overrides, lattice particle sets) build the cases.
target_include_directories(sphBenchmarks PRIVATE ${sloshSPH_SOURCE_DIR}/tests/solver)
target_link_libraries(sphBenchmarks PRIVATE sphModels benchmark::benchmark)
target_compile_features(sphBenchmarks PRIVATE cxx_std_17)
target_compile_definitions(sphBenchmarks PRIVATE SLOSHSPH_SOURCE_DIR="${sloshSPH_SOURCE_DIR}")
set_target_properties(sphBenchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
