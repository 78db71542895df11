# Fuzzing. Every target is a libFuzzer-style entry point
#   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
# in fuzz/targets/<name>.cpp, with seed inputs in fuzz/corpus/<name>/ (and any further folders).
# pdamp_add_fuzz_target(NAME SOURCE CORPUS DIR...) always builds
#   fuzz_<name>            the target linked with fuzz/mutation_driver.cpp (any compiler), and
#                          registers the ctest fuzz.<name> (label unit): a short fixed-seed run;
# and, configured with clang and -DPDAMP_FUZZ=ON,
#   fuzz_<name>_libfuzzer  a libFuzzer binary (-fsanitize=fuzzer,address,undefined).
# docs/fuzzing.md says how to run either for long.
set(PDAMP_FUZZ_UNIT_RUNS 3000 CACHE STRING "Executions of each fuzz target in its unit test")

# Every fuzz program, to build them in one go (.ci/sanitize).
add_custom_target(pdamp_fuzz_all)

add_library(pdamp_fuzz_driver OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/mutation_driver.cpp)
target_link_libraries(pdamp_fuzz_driver PRIVATE pdamp_warnings Threads::Threads)

function(pdamp_add_fuzz_target name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "DICT" "CORPUS")
  # The dictionary: DICT, else fuzz/dict/<name>.dict when there is one, else none.
  if(NOT arg_DICT AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
    set(arg_DICT ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
  endif()
  set(dict_args)
  if(arg_DICT)
    set(dict_args --dict ${arg_DICT})
  endif()
  add_executable(fuzz_${name} ${source} $<TARGET_OBJECTS:pdamp_fuzz_driver>)
  target_link_libraries(fuzz_${name} PRIVATE pdamp pdamp_warnings Threads::Threads)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(pdamp_fuzz_all fuzz_${name})
  if(PDAMP_BUILD_TESTS)
    set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
    add_test(NAME fuzz.${name}
             COMMAND fuzz_${name} --runs ${PDAMP_FUZZ_UNIT_RUNS} --seed 1 --timeout-ms 10000 --quiet
                     ${dict_args} --artifacts ${artifacts} ${arg_CORPUS})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS unit TIMEOUT 300)
  endif()
  if(PDAMP_FUZZ)
    add_executable(fuzz_${name}_libfuzzer ${source})
    target_link_libraries(fuzz_${name}_libfuzzer PRIVATE pdamp pdamp_warnings)
    target_link_options(fuzz_${name}_libfuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(fuzz_${name}_libfuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    add_dependencies(pdamp_fuzz_all fuzz_${name}_libfuzzer)
  endif()
endfunction()

set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# The case-file reader: seeds are the examples, the bad-input cases and a few of its own.
pdamp_add_fuzz_target(case_file targets/case_file.cpp
                      DICT ${CMAKE_CURRENT_SOURCE_DIR}/dict/toml.dict
                      CORPUS ${corpus}/case_file ${CMAKE_SOURCE_DIR}/examples ${CMAKE_SOURCE_DIR}/tests/smoke/bad)
# The mesh readers: one line each; they are built once their sources are there.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/targets/nastran.cpp)
  pdamp_add_fuzz_target(nastran targets/nastran.cpp CORPUS ${corpus}/nastran)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/targets/gmsh.cpp)
  pdamp_add_fuzz_target(gmsh targets/gmsh.cpp CORPUS ${corpus}/gmsh)
endif()
