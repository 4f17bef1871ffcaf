add_library(ascat_engine
  model_rules.cpp json_io.cpp start.cpp sample_outcome.cpp simulator.cpp
  state_store.cpp successor_generator.cpp integer_successors.cpp next_state_generator.cpp explorer.cpp end_components.cpp good_end_component.cpp
  witness_writer.cpp concrete_path.cpp robot_subsets.cpp
  monitor.cpp checkpoint.cpp
  certificate_check.cpp certificate.cpp strong_components.cpp
  file_io.cpp
  search.cpp question.cpp question_registry.cpp question_scatter.cpp question_safe_zone.cpp question_new_multiplicity.cpp
  # ENGINE SOURCES
)
target_link_libraries(ascat_engine PUBLIC ascat_schedulers nlohmann_json::nlohmann_json Boost::graph Threads::Threads)
