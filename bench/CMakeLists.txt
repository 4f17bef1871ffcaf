add_executable(ascat_bench simulate_bench.cpp explorer_bench.cpp trap_set_bench.cpp parallel_bench.cpp memory_bench.cpp vision_bench.cpp
  symmetry_bench.cpp)
target_link_libraries(ascat_bench PRIVATE ascat_engine benchmark::benchmark)
