#include "analysis/prepatch_render.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace csl::analysis {
namespace {

std::string where(const Location& l, const SourceManager* sources) {
  if (!l.known()) return {};
  // An unnamed source (the server's stand-ins for the engine's files) has no FILE.
  if (sources != nullptr && l.file.index < static_cast<std::int32_t>(sources->size()) &&
      !sources->file(l.file).path().empty()) {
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

// The text form is rendered from the JSON form, so that a client holding only the JSON
// (cslc submit --dry-run, from the server) prints exactly what cslc analyze --patch prints.
void text_findings(std::string& out, std::string_view title, const nlohmann::json& findings) {
  if (findings.empty()) return;
  out += fmt::format("{}:\n", title);
  for (const nlohmann::json& f : findings) {
    const std::string at = f.at("location").get<std::string>();
    out += fmt::format("  {}[{}] {}{}{}\n", f.at("severity").get<std::string>(),
                       f.at("code").get<std::string>(), f.at("message").get<std::string>(),
                       f.at("approximate").get<bool>() ? " (approximate)" : "",
                       at.empty() ? "" : " at " + at);
    for (const nlohmann::json& n : f.at("notes")) {
      out += fmt::format("    note: {}\n", n.at("message").get<std::string>());
    }
  }
}

std::string list(const nlohmann::json& items) {
  const auto strings = items.get<std::vector<std::string>>();
  return strings.empty() ? "none" : fmt::format("{}", fmt::join(strings, ", "));
}

std::string text_from_json(const nlohmann::json& r) {
  std::string out;
  const nlohmann::json& diagnostics = r.at("apply_diagnostics");
  const auto diagnostic_line = [](std::string_view prefix, const nlohmann::json& d) {
    return fmt::format("{}{}: {}\n", prefix, d.at("severity").get<std::string>(),
                       d.at("message").get<std::string>());
  };
  if (!r.at("applies").get<bool>()) {
    out += "the patch does not apply: the state would stay exactly as it is\n";
    for (const nlohmann::json& d : diagnostics) out += diagnostic_line("  ", d);
    return out;
  }
  out += "changes:\n";
  for (const nlohmann::json& c : r.at("changes")) {
    out += fmt::format("  command {}: {} {} {}{}\n", c.at("command").get<std::size_t>(),
                       c.at("change").get<std::string>(), c.at("kind").get<std::string>(),
                       c.at("id").get<std::string>(), c.at("cascade").get<bool>() ? " (cascade)" : "");
  }
  if (r.at("changes").empty()) out += "  none\n";
  out += fmt::format("cancelled tasks: {}\n", list(r.at("cancelled_tasks")));
  std::vector<std::string> released;
  for (const nlohmann::json& v : r.at("released")) {
    released.push_back(fmt::format("{} (task {})", v.at("agent").get<std::string>(), v.at("task").get<std::string>()));
  }
  out += fmt::format("vehicles released: {}\n", list(nlohmann::json(released)));
  out += fmt::format("arcs deleted by cascade: {}\n", list(r.at("cascade_arcs")));
  out += fmt::format("transitions that become dead: {}\n", list(r.at("became_dead")));
  out += fmt::format("transitions no longer dead: {}\n", list(r.at("no_longer_dead")));
  out += fmt::format("transitions enabled at once: {}\n", list(r.at("enabled_now")));
  text_findings(out, "new findings", r.at("new_findings"));
  text_findings(out, "resolved findings", r.at("resolved_findings"));
  out += fmt::format("analysis: {} component(s) touched, {}\n", r.at("components_analysed").get<std::size_t>(),
                     r.at("approximate").get<bool>() ? "approximate in part (see the approximate notes)" : "exact");
  out += fmt::format("timing: {}\n", r.at("timing").get<std::string>());
  for (const nlohmann::json& d : diagnostics) out += diagnostic_line("apply ", d);
  return out;
}

std::string timing(const PrePatchReport& r) {
  if (!r.seconds_after) return r.timing_note;
  if (!r.seconds_before) return fmt::format("{:.1f} s to finish after the patch", *r.seconds_after);
  return fmt::format("{:.1f} s to finish after the patch ({:.1f} s before)", *r.seconds_after, *r.seconds_before);
}

}  // namespace

std::string render_text(const PrePatchReport& r, const SourceManager* sources) {
  return text_from_json(nlohmann::json::parse(render_json(r, sources)));
}

std::optional<std::string> render_text_from_json(std::string_view report, std::string& error) {
  const nlohmann::json j = nlohmann::json::parse(report, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    error = "the pre-patch report is not a JSON object";
    return std::nullopt;
  }
  try {
    return text_from_json(j);
  } catch (const nlohmann::json::exception& e) {
    error = std::string("the pre-patch report lacks a field or has the wrong type: ") + e.what();
    return std::nullopt;
  }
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
