# libFuzzer targets (SLOSHSPH_FUZZ, clang only): the dictionary parser, the unit parser, the field-file
# readers. tests/fuzz/runFuzz configures a build with this on, builds them and runs each for a bounded
# time from a seed corpus.
foreach(target fuzzDictionary fuzzUnits fuzzFieldFile)
  add_executable(${target} ${target}.C)
  target_link_libraries(${target} PRIVATE particleFields)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
