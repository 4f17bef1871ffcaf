# Fuzz harnesses, one per input surface; each defines LLVMFuzzerTestOneInput
# in fuzz_<name>.cpp and has its seed corpus in corpus/<name>/.
#
# Normal builds (g++): each harness links replay_main.cpp, and the test
# fuzz.<name> feeds it every seed file plus a fixed set of deterministic
# mutations (no libFuzzer needed; under ASCAT_SANITIZE the same runs are
# checked by ASan and UBSan).
# ASCAT_FUZZ builds (clang++, `make fuzz`): each harness links libFuzzer; the
# test fuzz.<name> runs libFuzzer over the seed corpus once (-runs=0), and
# run-fuzzers.sh does the timed, coverage-guided runs.
set(ASCAT_FUZZ_HARNESSES rational certificate start_file config)
set(ASCAT_FUZZ_MUTATIONS 400 CACHE STRING "mutations per harness in the fuzz.<name> tests of the replay driver")

foreach(name IN LISTS ASCAT_FUZZ_HARNESSES)
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cpp)
  target_link_libraries(${target} PRIVATE ascat_engine)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(ASCAT_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz.${name} COMMAND ${target} -runs=0 -timeout=60 ${corpus})
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    set(findings ${CMAKE_CURRENT_BINARY_DIR}/findings)
    file(MAKE_DIRECTORY ${findings})
    add_test(NAME fuzz.${name} COMMAND ${target} --mutations ${ASCAT_FUZZ_MUTATIONS} --seed 1
                                       --crash-dir ${findings} ${corpus})
  endif()
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 300)
  list(APPEND ascat_fuzz_targets ${target})
endforeach()

# The INI --config reader is part of the ascat command, not of a library.
target_sources(fuzz_config PRIVATE ${PROJECT_SOURCE_DIR}/cli/common_options.cpp)
target_link_libraries(fuzz_config PRIVATE Boost::program_options)

add_custom_target(fuzz_harnesses DEPENDS ${ascat_fuzz_targets})
