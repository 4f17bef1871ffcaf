add_library(ascat_engine
  model_rules.cpp json_io.cpp start.cpp sample_outcome.cpp simulator.cpp
  # ENGINE SOURCES
)
target_link_libraries(ascat_engine PUBLIC ascat_schedulers nlohmann_json::nlohmann_json Boost::graph)
