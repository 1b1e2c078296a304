#pragma once
// The pre-patch report as text (for people) and JSON (for tools and the web server).
#include <string>

#include "analysis/analyze.h"
#include "analysis/prepatch.h"
#include "support/source.h"

namespace csl::analysis {

// sources: to print FILE:LINE:COL of findings; may be null (then "line L").
std::string render_text(const PrePatchReport& report, const SourceManager* sources = nullptr);
std::string render_json(const PrePatchReport& report, const SourceManager* sources = nullptr);

// The analysis of a controller as JSON: summary and findings.
std::string render_json(const AnalysisResult& result, const SourceManager* sources = nullptr);

}  // namespace csl::analysis
