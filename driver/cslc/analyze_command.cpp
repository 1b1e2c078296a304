// cslc analyze FILE [--state DIR] [--patch RPL] [--strict] [--format text|json] [--period S]:
// the analysis of a controller (docs/ANALYSIS.md), or the pre-patch check of an RPL
// program against it.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <ostream>

#include "analysis/analyze.h"
#include "analysis/prepatch.h"
#include "analysis/prepatch_render.h"
#include "driver/cslc/commands.h"
#include "driver/cslc/session.h"
#include "frontend/load.h"
#include "frontend/xml/state_xml.h"
#include "runtime/core/ccs.h"
#include "runtime/core/patch.h"
#include "runtime/core/csl_state.h"
#include "sim/runner/fleet_timing.h"

namespace csl::driver {
namespace {

struct AnalyzeOptions {
  std::string file;
  std::string state_dir;
  std::string patch;
  bool strict = false;
  std::string format = "text";
  double period = 0.25;
  std::uint32_t bound = 3;
  std::size_t budget = 20000;
  std::string fleet;  // a fleet file (Resource_State): gives the timing estimate
};

// The timing estimator for --fleet, or nothing (then the report says there is none).
std::optional<sim_runner::FleetTimingEstimator> fleet_estimator(Session& session,
                                                                const std::string& path,
                                                                bool& failed) {
  if (path.empty()) return std::nullopt;
  std::string error;
  auto vehicles = sim_runner::read_fleet_file(path, std::nullopt, error);
  if (!vehicles) {
    session.err << error << '\n';
    failed = true;
    return std::nullopt;
  }
  return sim_runner::FleetTimingEstimator(std::move(*vehicles));
}

std::optional<ast::MclDocument> load_mcl(Session& session, const std::string& path) {
  std::optional<ast::Document> document = session.load_checked(path);
  if (!document) return std::nullopt;
  if (!document->is_mcl()) {
    session.diagnostics.error(document->location(), "expected an MCL controller; this is an RPL program");
    return std::nullopt;
  }
  return std::get<ast::MclDocument>(std::move(document->body));
}

// The engine's state files: controller.xml (the live controller with its TOKEN/TASK
// elements) replaces FILE; tasks.xml gives the task statuses (done/assigned through the
// CCS intake, cancelled through an RPL DELETE of the TASK, which keeps its token).
std::optional<runtime::CslState> load_state(Session& session, const AnalyzeOptions& options) {
  namespace fs = std::filesystem;
  // The non-throwing forms: a path the system refuses (too long, no permission) reads as absent.
  const auto exists = [](const fs::path& p) {
    std::error_code ec;
    return fs::exists(p, ec);
  };
  const fs::path dir(options.state_dir);
  std::string controller = options.file;
  if (!options.state_dir.empty()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      session.diagnostics.error(Location{}, fmt::format("--state: '{}' is not a directory", options.state_dir));
      return std::nullopt;
    }
    if (exists(dir / "controller.xml")) {
      controller = (dir / "controller.xml").string();
      session.diagnostics.report(Severity::Note, Location{},
                                 fmt::format("analysing the live controller {} instead of {}", controller, options.file));
    }
  }
  std::optional<ast::MclDocument> mcl = load_mcl(session, controller);
  if (!mcl) return std::nullopt;
  // load_checked has reported what the checker says; loading checks again, silently.
  Diagnostics again;
  std::optional<runtime::CslState> state = runtime::CslState::load(*mcl, 0, again, session.read.max_depth);
  if (!state) session.diagnostics.append(again);
  if (!state || options.state_dir.empty()) return state;

  if (!exists(dir / "tasks.xml")) {
    session.diagnostics.report(Severity::Note, Location{},
                               fmt::format("no {}: every tokened task is taken as todo", (dir / "tasks.xml").string()));
  } else if (std::optional<SourceId> id = frontend::read_source(session.sources, (dir / "tasks.xml").string(),
                                                                 session.diagnostics, session.read)) {
    if (std::optional<ir::TaskState> tasks = frontend::read_task_state(session.sources, *id, session.diagnostics)) {
      runtime::CcsReport report;
      ast::RplProgram cancels;
      for (const ir::TaskRecord& record : tasks->tasks) {
        if (record.status == ir::TaskStatus::Cancelled) {
          if (state->find_task(record.id).valid()) {
            cancels.commands.push_back({ast::DeleteCommand{{record.id, {}}, ir::ElementKind::Task, {}}});
          }
        } else {
          report.task_updates.push_back(record);
        }
      }
      runtime::apply_ccs_report(*state, report, tasks->send_time);
      if (!cancels.commands.empty()) {
        runtime::PatchResult result = runtime::apply_patch(*state, cancels, tasks->send_time);
        if (!result.applied) session.diagnostics.append(result.diagnostics);
      }
    }
  }
  if (!exists(dir / "controller.xml") && exists(dir / "tokens.xml")) {
    session.diagnostics.report(Severity::Note, Location{},
                               fmt::format("{} is not used without controller.xml: the tokens are those of {}",
                                           (dir / "tokens.xml").string(), options.file));
  }
  return state;
}

int run(Session& session, const AnalyzeOptions& options) {
  std::optional<runtime::CslState> state = load_state(session, options);
  if (!state) return session.finish();
  analysis::AnalysisOptions analysis_options;
  analysis_options.period = options.period;
  analysis_options.bound = options.bound;
  analysis_options.state_budget = options.budget;
  const bool json = options.format == "json";
  std::size_t warnings = 0;
  bool fleet_failed = false;
  std::optional<sim_runner::FleetTimingEstimator> timing =
      fleet_estimator(session, options.fleet, fleet_failed);
  if (fleet_failed) return kExitErrors;

  if (!options.patch.empty()) {
    std::optional<ast::Document> patch = session.load_checked(options.patch);
    if (!patch) return session.finish();
    if (patch->is_mcl()) {
      session.diagnostics.error(patch->location(), "--patch expects an RPL program; this is an MCL controller");
      return session.finish();
    }
    analysis::PrePatchOptions patch_options;
    patch_options.analysis = analysis_options;
    if (timing) patch_options.timing = &*timing;
    const analysis::PrePatchReport report =
        analysis::check_patch(*state, std::get<ast::RplProgram>(patch->body), patch_options);
    session.out << (json ? analysis::render_json(report, &session.sources)
                         : analysis::render_text(report, &session.sources));
    warnings = report.warning_count();
    if (!report.applies) session.diagnostics.append(report.patch_diagnostics);
    if (!json && report.applies) {
      for (const analysis::Finding& f : report.new_findings) analysis::report(f, session.diagnostics, options.strict);
    }
  } else {
    const analysis::AnalysisResult result = analysis::analyze(*state, analysis_options);
    for (const analysis::Finding& f : result.findings) warnings += f.severity == Severity::Warning ? 1 : 0;
    if (json) {
      session.out << analysis::render_json(result, &session.sources);
    } else {
      analysis::report(result, session.diagnostics, options.strict);
      session.out << fmt::format("{}: {} finding(s), {} warning(s); {} component(s): {} exact, {} bounded, {} "
                                 "structural; {} states explored\n",
                                 options.file, result.findings.size(), warnings, result.components, result.exact,
                                 result.bounded, result.structural, result.states);
      if (timing) {
        std::optional<double> seconds = timing->seconds_to_finish(*state);
        session.out << (seconds ? fmt::format("timing: the open travel tasks are done in {:.0f} s "
                                              "with the fleet (multi-step greedy, Dubins)\n",
                                              *seconds)
                                : std::string("timing: no estimate (the fleet has no vehicles)\n"));
      }
    }
  }
  int code = session.finish();
  if (options.strict && warnings > 0) code = kExitErrors;
  return code;
}

}  // namespace

Command add_analyze_command(CLI::App& parent) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* app = parent.add_subcommand(
      "analyze", "Analyse an MCL controller (dead transitions, deadlocks, unbounded growth, ...) or "
                 "check an RPL patch against it before it is applied");
  app->add_option("file", options->file, "MCL controller (.xml or .csl)")->required();
  app->add_option("--state", options->state_dir,
                  "Directory with the engine's state files (controller.xml, tasks.xml, tokens.xml)");
  app->add_option("--patch", options->patch, "RPL program to check before it is applied");
  app->add_option("--fleet", options->fleet,
                  "Fleet file (a Resource_State, as for cslrun --sim): estimate how long the "
                  "open travel tasks take, before and after the patch");
  app->add_flag("--strict", options->strict, "Treat warnings as errors (exit 1)");
  app->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  app->add_option("--period", options->period, "Publisher period in seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--bound", options->bound, "Bounded search: token counts above this are merged")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  app->add_option("--budget", options->budget, "State budget per component and search")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return {app, [options](Session& session) { return run(session, *options); }};
}

}  // namespace csl::driver
