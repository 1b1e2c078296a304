#pragma once
// The pre-patch report as text (for people) and JSON (for tools and the web server).
#include <optional>
#include <string>
#include <string_view>

#include "analysis/analyze.h"
#include "analysis/prepatch.h"
#include "support/source.h"

namespace csl::analysis {

// sources: to print FILE:LINE:COL of findings; may be null (then "line L").
std::string render_text(const PrePatchReport& report, const SourceManager* sources = nullptr);
std::string render_json(const PrePatchReport& report, const SourceManager* sources = nullptr);
// The text form of a report given as its JSON form (what render_json wrote, e.g. the
// operator server's dry run); render_text is this over render_json, so both print the
// same. nullopt with `error` for a document that is not such a report.
std::optional<std::string> render_text_from_json(std::string_view report, std::string& error);

// The analysis of a controller as JSON: summary and findings.
std::string render_json(const AnalysisResult& result, const SourceManager* sources = nullptr);

}  // namespace csl::analysis
