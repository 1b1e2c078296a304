#include "sim/runner/sim_driver.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <charconv>
#include <ostream>

#include "runtime/engine/engine.h"
#include "sim/runner/sim_plugin.h"

namespace csl::sim_runner {
namespace {

struct DriverOptions {
  runtime::EngineConfig engine;
  std::string initial;
  std::string until;  // seconds or "done"
  bool quiet = false;
};

void add_engine_options(CLI::App& app, DriverOptions& o) {
  app.add_option("--initial", o.initial, "The initial controller (MCL, .xml or .csl)")
      ->check(CLI::ExistingFile);
  app.add_option("--rpl-dir", o.engine.rpl_dir, "The RPL folder (patches 1.xml, 2.xml, ...)")
      ->required();
  app.add_option("--out", o.engine.out_dir,
                 "Output folder: the engine's documents and journal, tracks.kml, summary.txt")
      ->required();
  app.add_option("--period", o.engine.period, "Cycle period in seconds")
      ->default_val(runtime::kDefaultPeriod)
      ->check(CLI::PositiveNumber);
  app.add_option("--until", o.until,
                 "S: run every cycle whose time is <= S seconds; done: until nothing more "
                 "can happen by itself")
      ->required();
  app.add_option("--max-firings", o.engine.max_firings, "Transitions fired per cycle at most")
      ->default_val(1)
      ->check(CLI::PositiveNumber);
  app.add_flag("--quiet,-q", o.quiet, "No progress lines");
  app.add_flag_function(
      "--no-sync", [&o](std::int64_t) { o.engine.sync = false; },
      "Do not fsync the journal and outputs (for tests and benchmarks)");
}

std::optional<double> parse_seconds(const std::string& text) {
  double value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || value < 0) return std::nullopt;
  return value;
}

}  // namespace

int run_sim(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
            const std::atomic<bool>* stop) {
  CLI::App app{"cslrun --sim: run a CSL controller against the simulated fleet"};
  DriverOptions o;
  add_engine_options(app, o);
  SimPlugin plugin;
  plugin.add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e, out, err) == 0 ? 0 : 2;
  }
  std::optional<double> until;
  if (o.until != "done") {
    until = parse_seconds(o.until);
    if (!until) {
      err << "cslrun: --until " << o.until << ": expected seconds (>= 0) or 'done'\n";
      return 2;
    }
  }
  if (!o.initial.empty()) o.engine.initial_path = o.initial;
  plugin.set_rpl_dir(o.engine.rpl_dir);
  std::string error;
  auto port = plugin.make(tools::CcsContext{o.engine.period, o.engine.out_dir}, error);
  if (!port) {
    err << error << '\n';
    return 1;
  }
  runtime::PosixFileWriter writer(o.engine.sync ? runtime::SyncMode::Full
                                                : runtime::SyncMode::None);
  auto opened = runtime::Engine::open(o.engine, *port, writer);
  if (!opened.engine) {
    err << "cslrun: " << opened.error << '\n';
    return 1;
  }
  runtime::Engine& engine = *opened.engine;
  std::optional<std::int64_t> last_cycle;
  if (until) last_cycle = runtime::last_cycle_until(*until, o.engine.period);
  auto clock = runtime::make_clock(plugin.clock_kind().value_or(runtime::ClockKind::Simulated),
                                   o.engine.period, engine.next_cycle());
  // The run ends at --until S, on a signal, or (--until done, or a plugin error) when the
  // plugin says so after a cycle.
  std::atomic<bool> finished{false};
  runtime::ProgressPolicy policy(o.engine.period);
  auto on_status = [&](const runtime::EngineStatus& status) {
    if (!o.quiet && policy.due(status)) err << runtime::format_status(status) << '\n';
    const bool signalled = stop != nullptr && stop->load();
    if (signalled || plugin.failed() || (!until && plugin.done(engine))) {
      finished.store(true);
    }
  };
  if (!engine.run(*clock, last_cycle, &finished, on_status, error)) {
    err << "cslrun: " << error << '\n';
    return 1;
  }
  if (!o.quiet) err << "cslrun: stopped: " << runtime::format_status(engine.status()) << '\n';
  if (!plugin.after_run(engine, out, error)) {
    err << "cslrun: " << error << '\n';
    return 1;
  }
  return 0;
}

}  // namespace csl::sim_runner
