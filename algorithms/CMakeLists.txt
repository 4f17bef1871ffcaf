add_library(ascat_algorithms
  model.cpp distribution.cpp algorithm.cpp registry.cpp u_sequence.cpp
  alg1.cpp table.cpp
  # ALGORITHM SOURCES
)
target_link_libraries(ascat_algorithms PUBLIC ascat_geometry)
