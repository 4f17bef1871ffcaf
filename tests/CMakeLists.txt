# Test files compile with options of their own, after the build type's: their
# time goes into the libraries and the ascat binary, which keep the build
# type's flags, while optimising and fully describing their gtest, json and
# regex expansions took most of a clean CI build (a CLI test file: 26 s at
# -O2 -g, 14 s at -O1 -g1; 33 s at -O1 under the sanitizers, 20 s at -O0).
set(ASCAT_TEST_COMPILE_OPTIONS "-O1;-g1" CACHE STRING
    "compile options of the test files, appended to the build type's")

# One line registers a test file; the test binary is named after the file.
function(ascat_test path)
  get_filename_component(name ${path} NAME_WE)
  get_filename_component(dir ${path} DIRECTORY)
  string(REPLACE "/" "_" prefix "${dir}")
  set(target "${prefix}_${name}")
  add_executable(${target} ${path})
  target_link_libraries(${target} PRIVATE ascat_engine Boost::graph GTest::gtest_main)
  target_compile_options(${target} PRIVATE ${ASCAT_TEST_COMPILE_OPTIONS})
  target_compile_definitions(${target} PRIVATE
    ASCAT_BINARY="$<TARGET_FILE:ascat>" ASCAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ASCAT_MPI_BUILT=$<BOOL:${ASCAT_MPI}>)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()

# The layers (docs/architecture.md): no include goes up, and the check
# rejects a tree where one does.
add_test(NAME layers.IncludesGoDown
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.cmake)
add_test(NAME layers.AnUpwardIncludeFails
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/layers-upward
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.cmake)
set_tests_properties(layers.AnUpwardIncludeFails PROPERTIES WILL_FAIL TRUE)

# The installation: an outside project and the example plug-in built against
# it (install_test.cmake).  Not in the sanitized and fuzz builds, whose
# libraries need instrumentation flags that an outside project does not get.
if(NOT ASCAT_SANITIZE AND NOT ASCAT_FUZZ)
  add_test(NAME install.OutsideProject
           COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-test -DCXX=${CMAKE_CXX_COMPILER}
                   -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DPYTHON=${Python_EXECUTABLE}
                   -DPYTHON_DIR=${ASCAT_PYTHON_INSTALL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(install.OutsideProject PROPERTIES TIMEOUT 900)
endif()

# The fuzz harnesses and their seed corpora (tests fuzz.<harness>).
add_subdirectory(fuzz)

ascat_test(geometry/text_io_test.cpp)
ascat_test(geometry/similarity_test.cpp)
ascat_test(geometry/segment_test.cpp)
ascat_test(geometry/convex_hull_test.cpp)
ascat_test(geometry/rational_sqrt_test.cpp)
ascat_test(geometry/configuration_test.cpp)
ascat_test(geometry/canonical_form_test.cpp)
ascat_test(geometry/integer_configuration_test.cpp)

ascat_test(model/model_rules_test.cpp)

ascat_test(algorithms/alg1_test.cpp)
ascat_test(algorithms/table_test.cpp)
ascat_test(algorithms/alg2_test.cpp)
ascat_test(algorithms/alg3_test.cpp)
ascat_test(algorithms/dp09_test.cpp)
ascat_test(algorithms/cdpim10_test.cpp)
ascat_test(algorithms/bt17_test.cpp)
ascat_test(algorithms/nearest_test.cpp)
ascat_test(algorithms/registry_test.cpp)
ascat_test(algorithms/plugin_source_test.cpp)

ascat_test(schedulers/scheduler_test.cpp)
ascat_test(schedulers/rng_test.cpp)
ascat_test(schedulers/proposals_test.cpp)
ascat_test(schedulers/aim_at_robot_test.cpp)
ascat_test(schedulers/overshoot_routine_test.cpp)
ascat_test(schedulers/new_multiplicity_example_test.cpp)
ascat_test(schedulers/dissemination_test.cpp)
ascat_test(schedulers/two_part_line_test.cpp)

ascat_test(engine/io/json_io_test.cpp)
ascat_test(engine/io/start_test.cpp)
ascat_test(engine/io/monitor_test.cpp)
ascat_test(engine/io/checkpoint_test.cpp)
ascat_test(engine/io/file_io_test.cpp)

ascat_test(engine/simulate/simulator_test.cpp)

ascat_test(engine/analysis/end_components_test.cpp)
ascat_test(engine/analysis/symmetric_fairness_test.cpp)
ascat_test(engine/analysis/strong_components_test.cpp)
ascat_test(engine/analysis/horizon_probability_test.cpp)
ascat_test(engine/analysis/expected_cost_test.cpp)

ascat_test(engine/explore/id_table_test.cpp)
ascat_test(engine/explore/state_store_test.cpp)
ascat_test(engine/explore/explorer_test.cpp)
ascat_test(engine/explore/parallel_expansion_test.cpp)
ascat_test(engine/explore/next_state_generator_test.cpp)
ascat_test(engine/explore/integer_successors_test.cpp)

ascat_test(engine/export/fair_product_test.cpp)
ascat_test(engine/export/prism_export_test.cpp)
ascat_test(engine/export/drn_export_test.cpp)
ascat_test(engine/export/game_dot_test.cpp)

ascat_test(engine/certificate/certificate_check_test.cpp)
ascat_test(engine/certificate/certificate_test.cpp)

ascat_test(engine/search/robot_subsets_test.cpp)
ascat_test(engine/search/search_test.cpp)
ascat_test(engine/search/question_test.cpp)

ascat_test(engine/reproduce/reproduction_plan_test.cpp)
ascat_test(engine/reproduce/reproduction_report_test.cpp)
ascat_test(engine/reproduce/least_squares_fit_test.cpp)

ascat_test(engine/conjecture/trap_set_test.cpp)
ascat_test(engine/conjecture/sequence_families_test.cpp)
ascat_test(engine/conjecture/sweep_item_test.cpp)
ascat_test(engine/conjecture/sweep_report_test.cpp)

ascat_test(engine/plot/csv_table_test.cpp)
ascat_test(engine/plot/gnuplot_test.cpp)
ascat_test(engine/plot/csv_plot_test.cpp)
ascat_test(engine/render/playback_test.cpp)
ascat_test(engine/render/view_box_test.cpp)
ascat_test(engine/render/html_player_test.cpp)
ascat_test(engine/render/svg_figure_test.cpp)

ascat_test(python/python_rule_test.cpp)
target_link_libraries(python_python_rule_test PRIVATE ascat_python pybind11::embed)

ascat_test(cli/verify_cli_test.cpp)
ascat_test(cli/limits_cli_test.cpp)
ascat_test(cli/cli_test.cpp)
ascat_test(cli/search_cli_test.cpp)
ascat_test(cli/symmetry_cli_test.cpp)
ascat_test(cli/python_cli_test.cpp)
ascat_test(cli/bad_input_test.cpp)
ascat_test(cli/golden_test.cpp)
ascat_test(cli/simulate_json_cli_test.cpp)
ascat_test(cli/analyze_cli_test.cpp)
ascat_test(cli/reproduce_cli_test.cpp)
ascat_test(cli/trapset_cli_test.cpp)
ascat_test(cli/conjecture_cli_test.cpp)
ascat_test(cli/plot_cli_test.cpp)
ascat_test(cli/export_cli_test.cpp)
ascat_test(cli/render_cli_test.cpp)
ascat_test(cli/render_browser_test.cpp)
ascat_test(cli/plugin_cli_test.cpp)

# Where the browser test leaves its screenshot of the player page.
target_compile_definitions(cli_render_browser_test PRIVATE ASCAT_ARTIFACTS_DIR="${CMAKE_BINARY_DIR}/tests/artifacts")

# The plug-ins the tests load: the example (examples/plugin) and the libraries
# the loader must refuse (cli/bad_plugin.cpp: not a plug-in, another
# interface version, another ABI, another version with a missing symbol, a
# malformed distribution).
# The in-process test's binary hosts plug-ins as ascat does.
set(bad_plugins not_a_plugin other_version other_abi missing_symbol half_mass)
set(plugin_definitions ASCAT_K_POINTS="$<TARGET_FILE:k_points>")
foreach(kind IN LISTS bad_plugins)
  list(FIND bad_plugins ${kind} index)
  add_library(bad_plugin_${kind} MODULE cli/bad_plugin.cpp)
  set_target_properties(bad_plugin_${kind} PROPERTIES PREFIX "" OUTPUT_NAME ${kind})
  target_link_libraries(bad_plugin_${kind} PRIVATE ascat::plugin)
  target_compile_definitions(bad_plugin_${kind} PRIVATE ASCAT_BAD_PLUGIN=${index}
                             ASCAT_CURRENT_VERSION=${ASCAT_PLUGIN_INTERFACE_VERSION})
  string(TOUPPER ${kind} upper)
  list(APPEND plugin_definitions ASCAT_${upper}="$<TARGET_FILE:bad_plugin_${kind}>")
endforeach()
list(APPEND plugin_definitions ASCAT_PLUGIN_VERSION=${ASCAT_PLUGIN_INTERFACE_VERSION})
foreach(target algorithms_plugin_source_test cli_plugin_cli_test)
  target_compile_definitions(${target} PRIVATE ${plugin_definitions})
  foreach(kind IN LISTS bad_plugins)
    add_dependencies(${target} bad_plugin_${kind})
  endforeach()
  add_dependencies(${target} k_points)
endforeach()
ascat_plugin_host(algorithms_plugin_source_test)

# The Python module and the examples of examples/python, through pytest
# (Debian's python3-pytest), with the module of this build tree (which the
# sanitized builds do not have: CMakeLists.txt).
if(TARGET _ascat)
  add_test(NAME python.examples
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/examples/python)
  set_tests_properties(python.examples PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ASCAT_BINARY=$<TARGET_FILE:ascat>")
endif()
