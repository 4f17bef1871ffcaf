# The robot side: distributions, the algorithm interface and its registry,
# shared helpers, and one file pair per algorithm of algorithms.def.
include(registered_names)
ascat_registered_names(algorithm_names algorithms.def ASCAT_ALGORITHM)
set(algorithm_sources)
foreach(name IN LISTS algorithm_names)
  list(APPEND algorithm_sources ${name}.cpp)
endforeach()
add_library(ascat_algorithms
  distribution.cpp algorithm.cpp registry.cpp plugin_source.cpp u_sequence.cpp voronoi_choices.cpp
  ${algorithm_sources})
# dlopen, for the plug-ins (plugin_source.cpp).
target_link_libraries(ascat_algorithms PUBLIC ascat_model ${CMAKE_DL_LIBS})

# What a plug-in builds against (algorithms/plugin.hpp): the headers and
# their usage requirements (C++17, CGAL's GMP rationals), no library -- the
# program that loads a plug-in provides the symbols (cmake/ascat_plugin_host.cmake).
add_library(ascat_plugin INTERFACE)
target_include_directories(ascat_plugin INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ascat>)
target_link_libraries(ascat_plugin INTERFACE CGAL::CGAL)
target_compile_features(ascat_plugin INTERFACE cxx_std_17)
set_target_properties(ascat_plugin PROPERTIES EXPORT_NAME plugin)
add_library(ascat::plugin ALIAS ascat_plugin)
# The interface version, read from the header that defines it (the package
# and the tests' refused plug-ins use it).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugin.hpp)
file(STRINGS plugin.hpp version_line REGEX "^#define ASCAT_PLUGIN_INTERFACE_VERSION [0-9]+$")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" version "${version_line}")
set(ASCAT_PLUGIN_INTERFACE_VERSION ${version} CACHE INTERNAL "the interface version of algorithms/plugin.hpp")
