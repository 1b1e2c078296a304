# csl_analysis: the abstract model of a controller, its analyses, the pre-patch check
# (also as the engine's patch reviewer) and the Promela export (docs/ANALYSIS.md).
csl_library(csl_analysis
  SOURCES
    model.cpp semantics.cpp search.cpp structural.cpp component_analysis.cpp findings.cpp
    witness.cpp codes.cpp analyze.cpp promela.cpp prepatch.cpp prepatch_render.cpp
    prepatch_reviewer.cpp
  PUBLIC_DEPS csl_runtime_engine csl_runtime_core csl_ir
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json)
