#include "analysis/analyze.h"

#include "analysis/component_analysis.h"
#include "runtime/core/csl_state.h"

namespace csl::analysis {

std::string_view to_string(Precision p) {
  switch (p) {
    case Precision::Exact: return "exact";
    case Precision::Bounded: return "bounded";
    case Precision::Structural: return "structural";
  }
  return "?";
}

std::vector<std::string> AnalysisResult::elements(std::string_view code) const {
  std::vector<std::string> out;
  for (const Finding& f : findings) {
    if (f.code == code) out.push_back(f.element);
  }
  return out;
}

AnalysisResult analyze(const ir::Net& net, const Marking& marking, const AnalysisOptions& options) {
  AnalysisResult result;
  const std::vector<Component> components =
      build_components(net, marking, options.focus_missions, options.focus_transitions);
  result.components = components.size();
  for (const Component& comp : components) {
    const ComponentAnalysis analysis = analyze_component(comp, options);
    result.states += analysis.states;
    switch (analysis.precision) {
      case Precision::Exact: ++result.exact; break;
      case Precision::Bounded: ++result.bounded; break;
      case Precision::Structural: ++result.structural; break;
    }
    add_findings(net, comp, analysis, options, result.findings);
  }
  return result;
}

AnalysisResult analyze(const runtime::CslState& state, const AnalysisOptions& options) {
  return analyze(state.net(), marking_of(state), options);
}

void report(const Finding& finding, Diagnostics& diagnostics, bool strict) {
  Severity severity = finding.severity;
  if (strict && severity == Severity::Warning) severity = Severity::Error;
  Diagnostic& d = diagnostics.report(severity, finding.location, finding.message, finding.code);
  d.notes = finding.notes;
}

void report(const AnalysisResult& result, Diagnostics& diagnostics, bool strict) {
  for (const Finding& f : result.findings) report(f, diagnostics, strict);
}

}  // namespace csl::analysis
