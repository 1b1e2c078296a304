#include "tools/cslrun/cslrun_app.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <ostream>

#include "runtime/engine/engine.h"
#include "support/numbers.h"

namespace csl::tools {
namespace {

struct Options {
  runtime::EngineConfig engine;
  std::string initial;
  std::optional<double> until;
  std::string clock_name = "wall";
  bool quiet = false;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--initial", o.initial,
                 "The initial controller (MCL, .xml or .csl); default: the Null controller")
      ->check(CLI::ExistingFile);
  app.add_option("--rpl-dir", o.engine.rpl_dir,
                 "The RPL folder: patches 1.xml, 2.xml, ... (write N.xml.tmp, then rename)")
      ->required();
  app.add_option("--out", o.engine.out_dir,
                 "Output folder: controller.xml tasks.xml resources.xml tokens.xml and the "
                 "journal (journal.sqlite); a restart on the same folder resumes the run")
      ->required();
  app.add_option("--period", o.engine.period, "Cycle period in seconds")
      ->default_val(runtime::kDefaultPeriod)
      ->check(CLI::PositiveNumber);
  app.add_option("--until", o.until, "Run every cycle whose time is <= S seconds, then stop")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--clock", o.clock_name,
                 "wall: live, one cycle per period; simulated: as fast as the machine goes "
                 "(needs --until)")
      ->check(CLI::IsMember({"wall", "simulated"}))
      ->default_val("wall");
  app.add_option("--max-firings", o.engine.max_firings, "Transitions fired per cycle at most")
      ->default_val(1)
      ->check(CLI::PositiveNumber);
  app.add_flag("--quiet,-q", o.quiet, "No progress lines");
  app.add_flag_function(
      "--no-sync", [&o](std::int64_t) { o.engine.sync = false; },
      "Do not fsync the journal and outputs: a run survives kill -9 but not power loss "
      "(for tests and benchmarks)");
}

// Picks the CCS port: the one plugin selected, or NullCcs.
std::unique_ptr<runtime::CcsPort> make_port(std::vector<std::unique_ptr<CcsPlugin>>& plugins,
                                            const CcsContext& context, std::ostream& err,
                                            int& code) {
  CcsPlugin* chosen = nullptr;
  for (auto& plugin : plugins) {
    if (!plugin->selected()) continue;
    if (chosen != nullptr) {
      err << "cslrun: " << chosen->name() << " and " << plugin->name()
          << " cannot be used together\n";
      code = kExitUsage;
      return nullptr;
    }
    chosen = plugin.get();
  }
  if (chosen == nullptr) return std::make_unique<NullCcs>();
  std::string error;
  auto port = chosen->make(context, error);
  if (!port) {
    err << error << '\n';
    code = kExitRuntime;
  }
  return port;
}

}  // namespace

int run_cslrun(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
               std::vector<std::unique_ptr<CcsPlugin>> plugins, const std::atomic<bool>* stop) {
  CLI::App app{"cslrun: run a CSL controller (the Publisher): read RPL patches from a folder, "
               "fire transitions, exchange the Task_State with a CCS, journal everything"};
  Options o;
  add_options(app, o);
  for (auto& plugin : plugins) plugin->add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e, out, err);
    return code == 0 ? kExitOk : kExitUsage;
  }
  const runtime::ClockKind clock_kind =
      o.clock_name == "simulated" ? runtime::ClockKind::Simulated : runtime::ClockKind::Wall;
  if (clock_kind == runtime::ClockKind::Simulated && !o.until) {
    err << "cslrun: --clock simulated needs --until (a simulated run has no natural end)\n";
    return kExitUsage;
  }
  if (!o.initial.empty()) o.engine.initial_path = o.initial;

  int code = kExitOk;
  auto port = make_port(plugins, CcsContext{o.engine.period, o.engine.out_dir}, err, code);
  if (!port) return code;

  runtime::PosixFileWriter writer(o.engine.sync ? runtime::SyncMode::Full
                                                : runtime::SyncMode::None);
  auto opened = runtime::Engine::open(o.engine, *port, writer);
  if (!opened.engine) {
    err << "cslrun: " << opened.error << '\n';
    return kExitRuntime;
  }
  runtime::Engine& engine = *opened.engine;
  if (!o.quiet) {
    if (engine.recovered()) {
      const auto& r = engine.recovery_stats();
      err << fmt::format(
          "cslrun: resumed from the journal: replayed {} patches, {} firings, {} CCS reports; "
          "next cycle {}, next file {}.xml\n",
          r.patches, r.firings, r.reports, engine.next_cycle(), engine.next_rpl());
    } else {
      err << fmt::format("cslrun: started with {} ({} tasks); waiting for {}.xml in {}\n",
                         o.initial.empty() ? "the Null controller" : o.initial,
                         engine.state().task_count(), engine.next_rpl(), o.engine.rpl_dir);
    }
  }

  std::optional<std::int64_t> last_cycle;
  if (o.until) last_cycle = runtime::last_cycle_until(*o.until, o.engine.period);
  auto clock = runtime::make_clock(clock_kind, o.engine.period, engine.next_cycle());
  runtime::ProgressPolicy policy(o.engine.period);
  auto on_status = [&](const runtime::EngineStatus& status) {
    if (!o.quiet && policy.due(status)) err << runtime::format_status(status) << '\n';
  };
  std::string error;
  if (!engine.run(*clock, last_cycle, stop, on_status, error)) {
    err << "cslrun: " << error << '\n';
    return kExitRuntime;
  }
  if (!o.quiet) err << "cslrun: stopped: " << runtime::format_status(engine.status()) << '\n';
  return kExitOk;
}

}  // namespace csl::tools
