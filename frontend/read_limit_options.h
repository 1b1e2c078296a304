#pragma once
// The command-line options of the input size limits (frontend::ReadOptions), one
// definition for every tool (cslc and cslrun), so they are spelled and explained alike.
// A template over the CLI11 app, so the frontend library does not depend on CLI11.
#include <CLI/CLI.hpp>

#include "frontend/load.h"

namespace csl::frontend {

template <class App>
void add_read_limit_options(App& app, ReadOptions& read) {
  app.add_option("--max-bytes", read.max_bytes,
                 "Refuse input files larger than this many bytes (a bound for hostile input, "
                 "not for big controllers)")
      ->capture_default_str();
  app.add_option("--max-elements", read.max_elements,
                 "Refuse XML documents with more elements than this")
      ->capture_default_str();
  app.add_option("--max-tokens", read.max_tokens,
                 "Refuse text (.csl) documents with more tokens than this (full reader)")
      ->capture_default_str();
  app.add_option("--max-depth", read.max_depth,
                 "How deep missions may nest (a top-level mission is at depth 1); the readers' "
                 "nesting limits follow it")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, ir::kMaxMissionDepthOption));
}

}  // namespace csl::frontend
