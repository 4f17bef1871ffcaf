cmake_minimum_required(VERSION 3.16)
project(ascat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# The libraries go into the Python module (a shared object) as well as into
# the ascat binary, so every object is position-independent; without
# semantic interposition the compiler still inlines and optimises calls
# within a library as it does in a non-PIC build.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

# Before CGAL: CGAL's CMake files define BUILD_TESTING OFF when nobody has.
include(CTest)

# CGAL brings GMP/GMPXX and defines CGAL_USE_GMPXX, which makes
# CGAL::Exact_rational an alias of mpq_class.  Every target that includes a
# CGAL header must link CGAL::CGAL, otherwise the alias differs between files.
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS program_options graph)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# Python: Debian's interpreter and headers (python3-dev, pybind11-dev), for
# the ascat module and the rules written in Python.  A python3 earlier on
# the PATH (pyenv, a virtualenv) is not the one whose packages the install
# script brings (pytest), so Debian's is chosen unless one is named.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
find_package(pybind11 2.6 CONFIG REQUIRED)

# Reliability builds, each in its own build directory (Makefile targets
# `test-sanitize` and `fuzz`; docs/reliability.md "Fuzzing and sanitizers").
# ASCAT_SANITIZE: every target with AddressSanitizer + UndefinedBehaviorSanitizer
# (any undefined behaviour aborts).  ASCAT_FUZZ: the same with clang++, plus
# libFuzzer coverage instrumentation; the harnesses of tests/fuzz then link
# libFuzzer instead of their replay driver.
option(ASCAT_SANITIZE "build with -fsanitize=address,undefined" OFF)
option(ASCAT_MPI "the conjecture sweep under mpirun (Boost.MPI over Open MPI)" ON)
option(ASCAT_FUZZ "build the tests/fuzz harnesses with libFuzzer (clang++ only)" OFF)
if(ASCAT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ASCAT_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++), "
                        "not ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ASCAT_SANITIZE OR ASCAT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's documented false positives under -fsanitize=address (std::regex,
    # std::function in the libstdc++ headers).
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ascat_plugin_host)
include(GNUInstallDirs)

# The layers, each depending on those above it (docs/architecture.md).
add_subdirectory(geometry)
add_subdirectory(model)
add_subdirectory(algorithms)
add_subdirectory(schedulers)
add_subdirectory(engine)
add_subdirectory(python)
add_subdirectory(cli)
# A sanitized extension module cannot be loaded by Debian's uninstrumented
# interpreter (the sanitizers' runtime must come first in the process), so
# the module is left out of those builds; rules written in Python are still
# checked there, through the interpreter the ascat binary embeds.
if(NOT ASCAT_SANITIZE AND NOT ASCAT_FUZZ)
  add_subdirectory(bindings)
endif()
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The example plug-in, built against the tree as against an install; the
  # tests load it.
  add_subdirectory(examples/plugin)
  add_subdirectory(tests)
endif()
find_package(benchmark QUIET)
# Sanitized and fuzz builds measure nothing: no benchmarks there.
if(benchmark_FOUND AND NOT ASCAT_SANITIZE AND NOT ASCAT_FUZZ)
  add_subdirectory(bench)
endif()

# The installation (docs/extending.md, "Using ascat as a library"): the ascat
# binary, the static libraries, the headers of the layers under
# include/ascat (included as "geometry/point.hpp"), and the CMake package
# `ascat` with the targets ascat::geometry ... ascat::cli, ascat::plugin (the
# headers and usage requirements of a plug-in, no library) and ascat::ascat
# (the binary).
set(ascat_libraries geometry model algorithms schedulers engine cli)
foreach(name IN LISTS ascat_libraries)
  set_target_properties(ascat_${name} PROPERTIES EXPORT_NAME ${name})
  add_library(ascat::${name} ALIAS ascat_${name})
endforeach()
set(ascat_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ascat)
install(TARGETS ascat ascat_geometry ascat_model ascat_algorithms ascat_schedulers ascat_engine ascat_cli ascat_plugin
        EXPORT ascatTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY geometry model algorithms schedulers engine cli
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ascat
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.def")
install(EXPORT ascatTargets NAMESPACE ascat:: DESTINATION ${ascat_cmake_dir})
include(CMakePackageConfigHelpers)
set(ascat_boost_mpi "")
if(ASCAT_MPI)
  set(ascat_boost_mpi "mpi serialization")
endif()
configure_package_config_file(cmake/ascatConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ascatConfig.cmake
                              INSTALL_DESTINATION ${ascat_cmake_dir})
# Before 1.0 a minor version may change the library's interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ascatConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ascatConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ascatConfigVersion.cmake
              cmake/ascat_plugin_host.cmake
        DESTINATION ${ascat_cmake_dir})
