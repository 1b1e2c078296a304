# cslexp: the paper's experiment (docs/EXPERIMENTS.md), a thin main over csl_experiment.
add_executable(cslexp main.cpp)
target_link_libraries(cslexp PRIVATE csl_experiment)
csl_target_warnings(cslexp)
