# The robot side: distributions, the algorithm interface and its registry,
# shared helpers, and one file pair per algorithm of algorithms.def.
include(registered_names)
ascat_registered_names(algorithm_names algorithms.def ASCAT_ALGORITHM)
set(algorithm_sources)
foreach(name IN LISTS algorithm_names)
  list(APPEND algorithm_sources ${name}.cpp)
endforeach()
add_library(ascat_algorithms
  distribution.cpp algorithm.cpp registry.cpp u_sequence.cpp voronoi_choices.cpp
  ${algorithm_sources})
target_link_libraries(ascat_algorithms PUBLIC ascat_model)
