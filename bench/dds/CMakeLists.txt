csl_bench(csl_bench_dds SOURCES dds_round_trip_bench.cpp DEPS csl_dds)
