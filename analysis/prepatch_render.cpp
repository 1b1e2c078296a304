#include "analysis/prepatch_render.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace csl::analysis {
namespace {

std::string where(const Location& l, const SourceManager* sources) {
  if (!l.known()) return {};
  if (sources != nullptr && l.file.index < static_cast<std::int32_t>(sources->size())) {
    return fmt::format("{}:{}:{}", sources->file(l.file).path(), l.line, l.column);
  }
  return fmt::format("line {}", l.line);
}

nlohmann::json finding_json(const Finding& f, const SourceManager* sources) {
  nlohmann::json notes = nlohmann::json::array();
  for (const DiagnosticNote& n : f.notes) notes.push_back({{"location", where(n.location, sources)}, {"message", n.message}});
  return {{"code", f.code},       {"severity", severity_name(f.severity)}, {"element", f.element},
          {"message", f.message}, {"location", where(f.location, sources)}, {"approximate", f.approximate},
          {"notes", notes}};
}

void text_findings(std::string& out, std::string_view title, const std::vector<Finding>& findings,
                   const SourceManager* sources) {
  if (findings.empty()) return;
  out += fmt::format("{}:\n", title);
  for (const Finding& f : findings) {
    std::string at = where(f.location, sources);
    out += fmt::format("  {}[{}] {}{}{}\n", severity_name(f.severity), f.code, f.message,
                       f.approximate ? " (approximate)" : "", at.empty() ? "" : " at " + at);
    for (const DiagnosticNote& n : f.notes) out += fmt::format("    note: {}\n", n.message);
  }
}

std::string list(const std::vector<std::string>& items) {
  return items.empty() ? "none" : fmt::format("{}", fmt::join(items, ", "));
}

std::string timing(const PrePatchReport& r) {
  if (!r.seconds_after) return r.timing_note;
  if (!r.seconds_before) return fmt::format("{:.1f} s to finish after the patch", *r.seconds_after);
  return fmt::format("{:.1f} s to finish after the patch ({:.1f} s before)", *r.seconds_after, *r.seconds_before);
}

}  // namespace

std::string render_text(const PrePatchReport& r, const SourceManager* sources) {
  std::string out;
  if (!r.applies) {
    out += "the patch does not apply: the state would stay exactly as it is\n";
    for (const Diagnostic& d : r.patch_diagnostics.all()) out += fmt::format("  {}: {}\n", severity_name(d.severity), d.message);
    return out;
  }
  out += "changes:\n";
  for (const ElementChange& c : r.changes) {
    out += fmt::format("  command {}: {} {} {}{}\n", c.command, to_string(c.kind), ir::to_string(c.element), c.id,
                       c.cascade ? " (cascade)" : "");
  }
  if (r.changes.empty()) out += "  none\n";
  out += fmt::format("cancelled tasks: {}\n", list(r.cancelled_tasks));
  std::vector<std::string> released;
  for (const ReleasedVehicle& v : r.released) released.push_back(fmt::format("{} (task {})", v.agent, v.task));
  out += fmt::format("vehicles released: {}\n", list(released));
  out += fmt::format("arcs deleted by cascade: {}\n", list(r.cascade_arcs));
  out += fmt::format("transitions that become dead: {}\n", list(r.became_dead));
  out += fmt::format("transitions no longer dead: {}\n", list(r.no_longer_dead));
  out += fmt::format("transitions enabled at once: {}\n", list(r.enabled_now));
  text_findings(out, "new findings", r.new_findings, sources);
  text_findings(out, "resolved findings", r.resolved_findings, sources);
  out += fmt::format("analysis: {} component(s) touched, {}\n", r.components_analysed,
                     r.approximate ? "approximate in part (see the approximate notes)" : "exact");
  out += fmt::format("timing: {}\n", timing(r));
  for (const Diagnostic& d : r.patch_diagnostics.all()) out += fmt::format("apply {}: {}\n", severity_name(d.severity), d.message);
  return out;
}

std::string render_json(const PrePatchReport& r, const SourceManager* sources) {
  nlohmann::json j;
  j["applies"] = r.applies;
  nlohmann::json diags = nlohmann::json::array();
  for (const Diagnostic& d : r.patch_diagnostics.all()) {
    diags.push_back({{"severity", severity_name(d.severity)}, {"message", d.message}, {"location", where(d.location, sources)}});
  }
  j["apply_diagnostics"] = diags;
  nlohmann::json changes = nlohmann::json::array();
  for (const ElementChange& c : r.changes) {
    changes.push_back({{"command", c.command}, {"change", to_string(c.kind)}, {"kind", ir::to_string(c.element)},
                       {"id", c.id}, {"cascade", c.cascade}});
  }
  j["changes"] = changes;
  j["cancelled_tasks"] = r.cancelled_tasks;
  nlohmann::json released = nlohmann::json::array();
  for (const ReleasedVehicle& v : r.released) released.push_back({{"task", v.task}, {"agent", v.agent}});
  j["released"] = released;
  j["cascade_arcs"] = r.cascade_arcs;
  j["became_dead"] = r.became_dead;
  j["no_longer_dead"] = r.no_longer_dead;
  j["enabled_now"] = r.enabled_now;
  j["new_findings"] = nlohmann::json::array();
  for (const Finding& f : r.new_findings) j["new_findings"].push_back(finding_json(f, sources));
  j["resolved_findings"] = nlohmann::json::array();
  for (const Finding& f : r.resolved_findings) j["resolved_findings"].push_back(finding_json(f, sources));
  j["approximate"] = r.approximate;
  j["components_analysed"] = r.components_analysed;
  j["seconds_before"] = r.seconds_before ? nlohmann::json(*r.seconds_before) : nlohmann::json(nullptr);
  j["seconds_after"] = r.seconds_after ? nlohmann::json(*r.seconds_after) : nlohmann::json(nullptr);
  j["timing"] = timing(r);
  j["warnings"] = r.warning_count();
  return j.dump(2) + "\n";
}

std::string render_json(const AnalysisResult& result, const SourceManager* sources) {
  nlohmann::json j;
  j["components"] = result.components;
  j["exact"] = result.exact;
  j["bounded"] = result.bounded;
  j["structural"] = result.structural;
  j["states"] = result.states;
  j["findings"] = nlohmann::json::array();
  for (const Finding& f : result.findings) j["findings"].push_back(finding_json(f, sources));
  return j.dump(2) + "\n";
}

}  // namespace csl::analysis
