csl_bench(csl_bench_editor SOURCES editor_bench.cpp DEPS csl_editor nlohmann_json::nlohmann_json)
