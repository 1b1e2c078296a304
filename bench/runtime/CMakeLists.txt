csl_bench(csl_runtime_bench SOURCES runtime_bench.cpp DEPS csl_runtime_core)
