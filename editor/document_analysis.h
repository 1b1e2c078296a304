#pragma once
// One open document as the language server sees it: parsed, checked like `cslc check`,
// analysed like `cslc analyze` (its findings as warnings), and indexed. An RPL patch is
// checked against its controller (the nearest MCL file, or the one configured), whose
// declarations the index also holds. Everything the features look up lives here, so a
// document is analysed once per change and then only read.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/symbol_index.h"
#include "ir/ast.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::editor {

struct AnalysedDocument {
  SourceManager sources;
  SourceId file;
  std::optional<SourceId> controller_file;  // RPL: the controller's source
  std::string controller_path;
  std::optional<ast::Document> document;    // nothing when it does not parse
  std::optional<ast::Document> controller;
  std::vector<Diagnostic> diagnostics;      // located in this document, sorted
  SymbolIndex index;

  AnalysedDocument() = default;
  AnalysedDocument(const AnalysedDocument&) = delete;  // the index points into it
  AnalysedDocument& operator=(const AnalysedDocument&) = delete;
};

struct AnalysisSettings {
  std::string controller;   // RPL: the controller to check against; empty: the nearest
  bool run_analysis = true; // add the `cslc analyze` findings (MCL) / pre-patch findings (RPL)
  // The analysis's state budget per component and search (`cslc analyze --budget`):
  // smaller than analyze's 20,000 so that an editor gets its warnings in about a second
  // on a 10,000-mission controller; past it the analysis is structural (still sound).
  std::size_t state_budget = 2000;
  // Controllers with more elements than this get the structural analysis only (budget 1):
  // each explored state costs time in proportion to the controller's size, and a
  // 10,000-mission chain takes 8 s for 100 states, 0.4 s structurally.
  std::size_t search_max_elements = 2000;
};

std::unique_ptr<AnalysedDocument> analyse_document(const std::string& path, std::string text,
                                                   const AnalysisSettings& settings);

// The `cslc analyze` findings of a checked MCL controller, as diagnostics (warnings and
// notes): the language server computes them after the check diagnostics, off its loop.
std::vector<Diagnostic> analysis_diagnostics(const ast::MclDocument& mcl, const AnalysisSettings& settings);

// The MCL controller an RPL patch at `patch_path` resolves against: the first (by name)
// .csl or .xml file in the patch's folder that holds an MCL document, else the same in
// the parent folders (at most `levels` up). Empty when there is none.
std::string find_controller(const std::string& patch_path, int levels = 3);

}  // namespace csl::editor
