# The installation as a user meets it (docs/extending.md, "Using ascat as a
# library"): installs the build tree BUILD into a prefix under WORK, builds the
# example plug-in examples/plugin and the outside program
# tests/data/outside_project against that prefix only (find_package(ascat)),
# runs the program (which also loads the plug-in) and compares its verdict with
# the installed binary's search of the same game, then searches the plug-in
# with the installed binary.  Run as
#   cmake -DBUILD=<build dir> -DSOURCE=<source dir> -DWORK=<scratch dir>
#         -DCXX=<compiler> [-DLAUNCHER=<ccache>] [-DPYTHON=<python3> -DPYTHON_DIR=<dir under
#         the prefix>] -P install_test.cmake
# With PYTHON it also imports the installed Python module from the prefix.
# It builds two translation units and never ascat itself (cmake --install
# copies what the build made).
foreach(var BUILD SOURCE WORK CXX)
  if(NOT ${var})
    message(FATAL_ERROR "install_test.cmake: set ${var}")
  endif()
endforeach()

# run(<what> <command...>): runs the command, fails naming <what> with its
# output unless it exits 0; its standard output is left in `out`.
macro(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${ARGN}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
endmacro()

file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")
run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")

# The outside projects see the prefix and the system, not the build tree.
set(configure -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
if(LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()

run("configuring the example plug-in" ${CMAKE_COMMAND} -S "${SOURCE}/examples/plugin" -B "${WORK}/plugin" ${configure})
run("building the example plug-in" ${CMAKE_COMMAND} --build "${WORK}/plugin")

run("configuring the outside project" ${CMAKE_COMMAND} -S "${SOURCE}/tests/data/outside_project"
    -B "${WORK}/outside" ${configure})
run("building the outside project" ${CMAKE_COMMAND} --build "${WORK}/outside")
set(plugin "${WORK}/plugin/k_points.so")
run("the outside program" "${WORK}/outside/outside" "${plugin}")
set(outside "${out}")
if(NOT outside MATCHES "^verdict ([a-z-]+), states ([0-9]+)\nplugin:([^\n]*): 1/2 at 1,0 1/2 at 1,1\n$")
  message(FATAL_ERROR "the outside program printed '${outside}'")
endif()
set(verdict "${CMAKE_MATCH_1}")
set(states "${CMAKE_MATCH_2}")
# (A variable is expanded before the if() runs: the match is read here.)
if(NOT CMAKE_MATCH_3 STREQUAL plugin)
  message(FATAL_ERROR "the outside program named the plug-in '${CMAKE_MATCH_3}', not '${plugin}'")
endif()

set(ascat "${prefix}/bin/ascat")
run("the installed ascat" "${ascat}" search --algorithm alg1 --u alternating --robots 2 --start together --symmetry none --quiet --json)
string(JSON json_verdict GET "${out}" verdict)
string(JSON json_states GET "${out}" states)
if(NOT json_verdict STREQUAL verdict OR NOT json_states STREQUAL states)
  message(FATAL_ERROR "the outside program found ${verdict} in ${states} states, "
                      "the installed ascat ${json_verdict} in ${json_states}")
endif()

# Two points, three robots: a counterexample (tests/cli/plugin_cli_test.cpp).
run("searching the plug-in" "${ascat}" search --algorithm "plugin:${plugin}" --robots 3 --quiet --json)
string(JSON plugin_verdict GET "${out}" verdict)
if(NOT plugin_verdict STREQUAL "counterexample")
  message(FATAL_ERROR "the installed ascat found ${plugin_verdict} for the plug-in with 3 robots:\n${out}")
endif()
# The installed Python module, from the prefix alone, searches the same game.
if(PYTHON)
  # (No ';' in the script: CMake would cut the argument there.)
  set(script [[
import ascat, sys
r = ascat.search(algorithm="alg1", u="alternating", robots=2, start="together", symmetry="none", quiet=True)
assert ascat.__file__.startswith(sys.argv[1]), ascat.__file__
print(r["verdict"], r["states"])
]])
  run("the installed Python module" ${CMAKE_COMMAND} -E env "PYTHONPATH=${prefix}/${PYTHON_DIR}" "${PYTHON}" -c
      "${script}" "${prefix}")
  if(NOT out STREQUAL "${verdict} ${states}\n")
    message(FATAL_ERROR "the installed Python module found '${out}', the outside program ${verdict} in ${states} states")
  endif()
endif()
message(STATUS "outside program: ${verdict}, ${states} states; the plug-in searched by the installed ascat: ${plugin_verdict}")
