add_library(ascat_schedulers rng.cpp scheduler.cpp proposal_kinds.cpp proposals.cpp)
target_link_libraries(ascat_schedulers PUBLIC ascat_algorithms)
