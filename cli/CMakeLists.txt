# The subcommands are a library, so that the Python module runs them in its
# own process; the ascat binary is main.cpp over it.
add_library(ascat_cli common_options.cpp game_options.cpp algorithms_command.cpp simulate_command.cpp
  search_command.cpp
  verify_command.cpp
  reproduce_command.cpp job_runner.cpp
  analyze_command.cpp
  trapset_command.cpp
  conjecture_command.cpp conjecture_mpi.cpp
  plot_command.cpp
  render_command.cpp
  # COMMAND SOURCES
)
target_link_libraries(ascat_cli PUBLIC ascat_engine Boost::program_options)
add_executable(ascat main.cpp)
# The binary embeds the interpreter for `--algorithm python:FILE:CLASS`.
target_link_libraries(ascat PRIVATE ascat_cli ascat_python pybind11::embed)
# ascat loads plug-ins (`--algorithm plugin:FILE`), which take ascat's symbols.
ascat_plugin_host(ascat)
# The conjecture sweep across machines (mpirun) is an optional feature: the
# install script brings Boost.MPI and Open MPI, and -DASCAT_MPI=OFF builds
# without them (the sweep then runs on one machine only).
if(ASCAT_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_package(Boost 1.71 REQUIRED COMPONENTS mpi serialization)
  set_source_files_properties(conjecture_mpi.cpp PROPERTIES COMPILE_DEFINITIONS ASCAT_WITH_MPI=1)
  target_link_libraries(ascat_cli PUBLIC Boost::mpi Boost::serialization MPI::MPI_CXX)
endif()
