# A program outside ascat's tree, built against an installed ascat (the test
# install.OutsideProject, tests/install_test.cmake; docs/extending.md, "Using
# ascat as a library"):
#   cmake -S tests/data/outside_project -B build-outside -DCMAKE_PREFIX_PATH=<ascat's prefix>
cmake_minimum_required(VERSION 3.16)
project(ascat_outside LANGUAGES CXX)

find_package(ascat 0.1 REQUIRED)
add_executable(outside main.cpp)
target_link_libraries(outside PRIVATE ascat::engine)
# It loads plug-ins (its optional argument): it exports ascat's symbols.
ascat_plugin_host(outside)
