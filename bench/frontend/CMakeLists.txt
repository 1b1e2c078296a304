csl_bench(csl_bench_frontend SOURCES frontend_bench.cpp DEPS csl_frontend csl_ir)
