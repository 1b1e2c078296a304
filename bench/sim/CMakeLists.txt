# Simulation benchmarks: one executable per benchmark file.
csl_bench(csl_bench_dubins SOURCES dubins_bench.cpp DEPS csl_sim_geometry)
# The CCS allocation (sim/ccs).
csl_bench(csl_bench_ccs SOURCES ccs_bench.cpp ccs_bound_bench.cpp DEPS csl_sim_ccs)
csl_bench(csl_bench_fleet SOURCES fleet_bench.cpp DEPS csl_sim_fleet)
