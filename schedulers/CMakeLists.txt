# The adversary side: the schedulers of a simulation and the proposals the
# explorer's scheduler may make (in one order, proposal_kinds.hpp).
add_library(ascat_schedulers rng.cpp scheduler.cpp proposal_kinds.cpp proposals.cpp
            # The schedulers of the paper's adversaries (docs/simulation.md).
            theorem_support.cpp
            aim_at_robot.cpp
            overshoot_routine.cpp
            new_multiplicity_example.cpp
            dissemination.cpp
            two_part_line.cpp)
target_link_libraries(ascat_schedulers PUBLIC ascat_algorithms)
