#pragma once
// The generated controller of the front-end benchmarks: a chain of visit-point missions
// joined by transitions, with a token in each mission, so every kind of element is
// present. One definition for the benchmark and for csl_generate_controller (the big
// files of docs/PERFORMANCE.md).
#include <string>

#include "frontend/load.h"
#include "ir/ast.h"

namespace csl::bench {

ast::Document generate(int missions);

// The generated controller written in one syntax.
std::string generated_text(int missions, frontend::Syntax syntax);

}  // namespace csl::bench
