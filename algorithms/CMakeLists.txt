add_library(ascat_algorithms
  model.cpp view.cpp distribution.cpp algorithm.cpp registry.cpp u_sequence.cpp
  alg1.cpp table.cpp voronoi_choices.cpp
  alg2.cpp alg3.cpp dp09.cpp cdpim10.cpp bt17.cpp
  # ALGORITHM SOURCES
)
target_link_libraries(ascat_algorithms PUBLIC ascat_geometry)
