# One line registers a test file; the test binary is named after the file.
function(ascat_test path)
  get_filename_component(name ${path} NAME_WE)
  get_filename_component(dir ${path} DIRECTORY)
  string(REPLACE "/" "_" prefix "${dir}")
  set(target "${prefix}_${name}")
  add_executable(${target} ${path})
  target_link_libraries(${target} PRIVATE ascat_engine GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    ASCAT_BINARY="$<TARGET_FILE:ascat>" ASCAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()

ascat_test(geometry/text_io_test.cpp)
ascat_test(geometry/similarity_test.cpp)
ascat_test(geometry/segment_test.cpp)
ascat_test(algorithms/alg1_test.cpp)
ascat_test(algorithms/table_test.cpp)
# ALGORITHM TESTS
