#pragma once
// Test helpers: controllers and patches from XML text, small generated nets.
#include <optional>
#include <random>
#include <string>

#include "analysis/analyze.h"
#include "ir/ast.h"
#include "runtime/core/csl_state.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace csl::analysis::testing {

// Wraps MCL/RPL elements in a document and parses it.
std::optional<ast::Document> parse_xml(SourceManager& sources, const std::string& xml, Diagnostics& diagnostics);
// A state from MCL elements (the body of <MCL>); fails the test on errors.
runtime::CslState state_from(const std::string& mcl_body);
ast::RplProgram rpl_from(const std::string& rpl_body);

// A primitive mission element: TRAVEL 0 (visit point) or TRACK 0 (loiter point).
std::string mission(const std::string& mid, bool track = false);
std::string iarc(const std::string& id, const std::string& m, const std::string& t, const std::string& status,
                 const std::string& scope = "task", const std::string& remove = "one");
std::string timer_arc(const std::string& id, const std::string& m, const std::string& t, double seconds,
                      const std::string& remove = "one");
std::string oarc(const std::string& id, const std::string& t, const std::string& m);

// The file of an example under examples/.
std::string example_body(const std::string& name);

// A random small controller (the body of <MCL>): 2..max_missions missions,
// 1..max_transitions transitions, random arcs, conditions, actions and tokens.
std::string random_net(std::mt19937& rng, int max_missions = 4, int max_transitions = 3);

// Findings of a code, as element ids, sorted.
std::vector<std::string> ids(const AnalysisResult& result, std::string_view code);

}  // namespace csl::analysis::testing
