# The example plug-in k-points (k_points.cpp), a shared library that ascat
# loads with `--algorithm plugin:FILE`.  This file works in two places:
#  - from outside, against an installed ascat:
#      cmake -S examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=<ascat's prefix>
#      cmake --build build-plugin    # -> build-plugin/k_points.so
#  - inside ascat's build (the top-level CMakeLists.txt adds it when testing),
#    where ascat::plugin is the tree's own target.
cmake_minimum_required(VERSION 3.16)
project(ascat_k_points LANGUAGES CXX)

if(NOT TARGET ascat::plugin)
  find_package(ascat REQUIRED)
endif()

# MODULE: a library to dlopen, never linked.  ascat::plugin brings the headers
# and their usage requirements, and no library: the symbols the plug-in uses
# are the loading program's.
add_library(k_points MODULE k_points.cpp)
target_link_libraries(k_points PRIVATE ascat::plugin)
# k_points.so rather than libk_points.so: it is a file to name, not a
# library to find.
set_target_properties(k_points PROPERTIES PREFIX "")
