cmake_minimum_required(VERSION 3.16)
project(ascat LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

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

add_subdirectory(geometry)
add_subdirectory(algorithms)
add_subdirectory(schedulers)
add_subdirectory(engine)
add_subdirectory(cli)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
