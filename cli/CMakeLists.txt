add_executable(ascat main.cpp common_options.cpp game_options.cpp algorithms_command.cpp simulate_command.cpp
  search_command.cpp
  verify_command.cpp
  reproduce_command.cpp job_runner.cpp
  analyze_command.cpp
  trapset_command.cpp
  # COMMAND SOURCES
)
target_link_libraries(ascat PRIVATE ascat_engine Boost::program_options)
