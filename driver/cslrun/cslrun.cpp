#include "driver/cslrun/cslrun.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <malloc.h>

#include <filesystem>
#include <ostream>

#include "analysis/prepatch_reviewer.h"
#include "driver/cslrun/serve.h"
#include "frontend/read_limit_options.h"
#include "runtime/engine/engine.h"
#include "runtime/engine/signal_folder.h"
#include "runtime/engine/signal_queue.h"
#include "support/numbers.h"

namespace csl::driver {
namespace {

namespace fs = std::filesystem;

struct Options {
  runtime::EngineConfig engine;
  std::string mission;  // the positional argument
  std::string initial;
  std::string until;  // seconds, "done", or empty (no end)
  std::string clock_name = "wall";
  bool quiet = false;
  bool pre_patch_check = true;
  analysis::PrePatchReviewerOptions review;
  ServeOptions serve;
  std::string signals_dir;
  std::size_t max_signal_bytes = 64 * 1024;
};

void add_options(CLI::App& app, Options& o) {
  auto* mission = app.add_option("mission", o.mission,
                                 "The initial controller, as --initial; without --out the "
                                 "outputs go into a new folder runs/NAME")
                      ->check(CLI::ExistingFile);
  app.add_option("--initial", o.initial,
                 "The initial controller (MCL, .xml or .csl); default: the Null controller")
      ->check(CLI::ExistingFile)
      ->excludes(mission);
  app.add_option("--rpl-dir", o.engine.rpl_dir,
                 "The RPL folder: patches 1.xml, 2.xml, ... (write N.xml.tmp, then rename); "
                 "default: OUT/rpl");
  app.add_option("--signals-dir", o.signals_dir,
                 "The signals folder: NAME.json or NAME.xml per signal, written like a patch "
                 "(docs/ENGINE.md, \"Signals\"); default: the RPL folder's sibling RPL.signals");
  app.add_option("--max-signal-bytes", o.max_signal_bytes,
                 "A signal file larger than this is refused unread")
      ->default_val(64 * 1024)
      ->check(CLI::Range(std::size_t{16}, std::size_t{16} << 20));
  app.add_option("--max-patch-bytes", o.engine.rpl_limits.max_patch_bytes,
                 "A patch file in the RPL folder larger than this is rejected unread (and not journaled)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1} << 10, std::size_t{256} << 20));
  app.add_option("--max-rejection-bytes", o.engine.rpl_limits.max_rejection_bytes,
                 "A rejection file N.xml.rejected.txt is cut at this size (the journal keeps it whole)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1} << 10, std::size_t{64} << 20));
  app.add_option("--max-signals", o.engine.max_signals,
                 "At most this many distinct signals: an update naming a new one past it is refused")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  app.add_option("--out", o.engine.out_dir,
                 "Output folder: controller.xml tasks.xml resources.xml tokens.xml and the "
                 "journal (journal.sqlite); a restart on the same folder resumes the run. "
                 "Needed unless the mission is given as the argument");
  frontend::add_read_limit_options(app, o.engine.input);
  app.add_option("--period", o.engine.period, "Cycle period in seconds")
      ->default_val(runtime::kDefaultPeriod)
      ->check(number_in(kMinPeriod, kMaxPeriod));
  app.add_option("--until", o.until,
                 fmt::format("S: run every cycle whose time is <= S seconds (0 to {:g}), then "
                             "stop; done: stop when nothing more can happen by itself (with a "
                             "CCS that can tell, e.g. --sim)",
                             kMaxSeconds));
  app.add_option("--clock", o.clock_name,
                 "wall: live, one cycle per period; simulated: as fast as the machine goes "
                 "(needs --until)")
      ->check(CLI::IsMember({"wall", "simulated"}))
      ->default_val("wall");
  app.add_option("--max-firings", o.engine.max_firings, "Transitions fired per cycle at most")
      ->default_val(1)
      ->check(CLI::Range(1, kMaxFiringsPerCycle));
  app.add_flag("--reject-patches-with-warnings", o.review.reject_on_warnings,
               "Reject a patch whose pre-patch check (cslc analyze --patch) finds new warnings");
  app.add_flag_function(
      "--no-pre-patch-check", [&o](std::int64_t) { o.pre_patch_check = false; },
      "Apply patches without running the pre-patch analysis first");
  add_serve_options(app, o.serve);
  app.add_flag("--quiet,-q", o.quiet, "No progress lines");
  app.add_flag_function(
      "--no-sync", [&o](std::int64_t) { o.engine.sync = false; },
      "Do not fsync the journal and outputs: a run survives kill -9 but not power loss "
      "(for tests and benchmarks)");
}

// Picks the CCS port: the one plugin selected, or NullCcs.
CcsPlugin* chosen_plugin(std::vector<std::unique_ptr<CcsPlugin>>& plugins, std::ostream& err,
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
  return chosen;
}

std::unique_ptr<runtime::CcsPort> make_port(CcsPlugin* chosen, const CcsContext& context,
                                            std::ostream& err, int& code) {
  if (chosen == nullptr) return std::make_unique<runtime::NullCcs>();
  std::string error;
  auto port = chosen->make(context, error);
  if (!port) {
    err << error << '\n';
    code = kExitErrors;
  }
  return port;
}

// runs/NAME, or NAME-2, NAME-3, ...: the first that does not exist, created now.
std::optional<std::string> new_run_folder(const std::string& mission, std::string& error) {
  const fs::path runs = "runs";
  const std::string name = fs::path(mission).stem().string();
  std::error_code ec;
  fs::create_directories(runs, ec);
  constexpr int kMaxTries = 10000;
  for (int i = 1; !ec && i <= kMaxTries; ++i) {
    const fs::path dir = runs / (i == 1 ? name : fmt::format("{}-{}", name, i));
    if (fs::create_directory(dir, ec)) return dir.string();
  }
  error = ec ? fmt::format("cannot create a folder in '{}': {}", runs.string(), ec.message())
             : fmt::format("'{}' already holds {} runs of {}: give --out", runs.string(),
                           kMaxTries, name);
  return std::nullopt;
}

}  // namespace

int run_cslrun(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
               std::vector<std::unique_ptr<CcsPlugin>> plugins, const std::atomic<bool>* stop) {
  if (argc > 1 && std::string_view(argv[1]) == "users") {
    return run_users_command(argc - 1, argv + 1, out, err);
  }
  CLI::App app{"cslrun: run a CSL controller (the Publisher): read RPL patches from a folder, "
               "fire transitions, exchange the Task_State with a CCS, journal everything"};
  Options o;
  add_options(app, o);
  for (auto& plugin : plugins) plugin->add_options(app);
  if (auto code = parse_command_line(app, argc, argv, out, err)) return *code;
  if (o.engine.out_dir.empty() && o.mission.empty()) {
    err << "cslrun: --out DIR is required (or give the mission as the one argument: "
           "cslrun --sim MISSION)\n";
    return kExitUsage;
  }
  int code = kExitOk;
  CcsPlugin* plugin = chosen_plugin(plugins, err, code);
  if (code != kExitOk) return code;
  std::optional<double> until;
  const bool until_done = o.until == "done";
  if (until_done) {
    if (plugin == nullptr || !plugin->can_end_run()) {
      err << "cslrun: --until done needs a CCS that can tell when nothing more can happen "
             "(--sim); give --until SECONDS\n";
      return kExitUsage;
    }
  } else if (!o.until.empty()) {
    until = parse_number(o.until);
    if (!until || *until < 0 || *until > kMaxSeconds) {
      err << fmt::format("cslrun: --until {}: expected seconds (0 to {:g}) or 'done'\n",
                         o.until, kMaxSeconds);
      return kExitUsage;
    }
  }
  runtime::ClockKind clock_kind =
      o.clock_name == "simulated" ? runtime::ClockKind::Simulated : runtime::ClockKind::Wall;
  if (app.count("--clock") == 0 && plugin != nullptr && plugin->clock_kind()) {
    clock_kind = *plugin->clock_kind();
  }
  const bool serving = o.serve.enabled();
  const bool paced = serving || app.count("--speed") > 0;
  if (paced && app.count("--clock") == 0) clock_kind = runtime::ClockKind::Wall;
  if (clock_kind == runtime::ClockKind::Simulated && !until && !until_done) {
    err << "cslrun: --clock simulated needs --until (a simulated run has no natural end)\n";
    return kExitUsage;
  }
  if (!o.mission.empty()) o.initial = o.mission;
  if (!o.initial.empty()) o.engine.initial_path = o.initial;
  const bool new_folder = o.engine.out_dir.empty();
  if (new_folder) {
    std::string error;
    auto dir = new_run_folder(o.mission, error);
    if (!dir) {
      err << "cslrun: " << error << '\n';
      return kExitErrors;
    }
    o.engine.out_dir = *dir;
  }
  if (o.engine.rpl_dir.empty()) {
    o.engine.rpl_dir = (fs::path(o.engine.out_dir) / "rpl").string();
    err << "cslrun: the RPL folder is " << o.engine.rpl_dir << " (patches 1.xml, 2.xml, ...)\n";
  }

  // A new folder that a failed start left empty goes again (a non-empty one stays).
  const auto drop_if_empty = [&] {
    std::error_code ec;
    if (new_folder) fs::remove(o.engine.out_dir, ec);
  };
  auto port = make_port(
      plugin, CcsContext{o.engine.period, o.engine.out_dir, o.engine.rpl_dir, o.engine.initial_path},
      err, code);
  if (!port) {
    drop_if_empty();
    return code;
  }
  if (plugin != nullptr) plugin->configure(o.engine);

  if (serving && !check_serve_options(o.serve, err)) {
    drop_if_empty();
    return kExitUsage;
  }
  server::SnapshotStore store(o.serve.store);
  if (serving) {
    std::string error;
    if (!store.keep_authors_in((fs::path(o.engine.out_dir) / "authors.jsonl").string(), error)) {
      err << "cslrun: " << error << '\n';
      drop_if_empty();
      return kExitErrors;
    }
    o.engine.observer = &store;
    o.engine.patch_author = [&store](std::int64_t number, std::string_view text) {
      return store.author_of(number, text);
    };
  }

  o.review.period = o.engine.period;
  analysis::PrePatchReviewer reviewer(o.review);
  if (o.pre_patch_check) o.engine.reviewer = &reviewer;
  runtime::PosixFileWriter writer(o.engine.sync ? runtime::SyncMode::Full
                                                : runtime::SyncMode::None);
  // Signals: the folder, the plugin's (configure() added them), the server's queue.
  if (o.signals_dir.empty()) o.signals_dir = runtime::default_signals_dir(o.engine.rpl_dir);
  runtime::SignalFolder signal_folder(o.signals_dir, writer, o.max_signal_bytes, &err);
  runtime::SignalQueue server_signals("server");
  o.engine.signal_sources.insert(o.engine.signal_sources.begin(), &signal_folder);
  if (serving) {
    o.engine.signal_sources.push_back(&server_signals);
    o.serve.signals = &server_signals;
  }
  // The outputs are written off the cycle (docs/ENGINE.md, "Outputs"); run_while's end
  // waits for them, so they are complete before anything below reports or serves.
  o.engine.output_writes = runtime::OutputWrites::Background;
  auto opened = runtime::Engine::open(o.engine, *port, writer);
  if (!opened.engine) {
    err << "cslrun: " << opened.error << '\n';
    drop_if_empty();
    return kExitErrors;
  }
  runtime::Engine& engine = *opened.engine;
  // What start-up freed goes back to the system (the main of cslrun keeps large blocks in
  // the heap, tools/cslrun/main.cpp).
  malloc_trim(0);
  if (!o.quiet) {
    if (engine.recovered()) {
      const auto& r = engine.recovery_stats();
      err << fmt::format(
          "cslrun: resumed from the journal: replayed {} patches, {} firings, {} CCS reports{}; "
          "next cycle {}, next file {}.xml\n",
          r.patches, r.firings, r.reports,
          r.port_cycles > 0 ? fmt::format(", {} cycles of the CCS", r.port_cycles) : "",
          engine.next_cycle(), engine.next_rpl());
    } else {
      err << fmt::format("cslrun: started with {} ({} tasks); waiting for {}.xml in {}\n",
                         o.initial.empty() ? "the Null controller" : o.initial,
                         engine.state().task_count(), engine.next_rpl(), o.engine.rpl_dir);
    }
  }

  std::optional<std::int64_t> last_cycle;
  if (until) last_cycle = runtime::last_cycle_until(*until, o.engine.period);
  // A resumed run that had already come to its end (--until done) runs no more cycles:
  // the same command run again ends where it ended.
  if (until_done && engine.recovered() && engine.next_cycle() > 0 && plugin->done(engine)) {
    last_cycle = engine.next_cycle() - 1;
  }
  std::optional<RunningServer> served;
  if (serving) {
    served = start_server(o.serve, store, o.engine, out, err);
    if (!served->server) return kExitErrors;
  }
  // --speed X: X simulated seconds per wall second (the cycle times stay k x period).
  std::unique_ptr<runtime::Clock> clock;
  if (clock_kind == runtime::ClockKind::Wall) {
    clock = std::make_unique<runtime::WallClock>(o.engine.period / o.serve.speed,
                                                 engine.next_cycle());
  } else {
    clock = runtime::make_clock(clock_kind, o.engine.period, engine.next_cycle());
  }
  runtime::ProgressPolicy policy(o.engine.period);
  bool plugin_failed = false;
  auto on_status = [&](const runtime::EngineStatus& status) {
    if (!o.quiet && policy.due(status)) err << runtime::format_status(status) << '\n';
    if (plugin == nullptr) return true;
    if (plugin->failed()) {
      plugin_failed = true;
      return false;
    }
    return !(until_done && plugin->done(engine));
  };
  std::string error;
  if (!engine.run_while(*clock, last_cycle, stop, on_status, error)) {
    err << "cslrun: " << error << '\n';
    return kExitErrors;
  }
  if (!o.quiet) {
    err << "cslrun: stopped: " << runtime::format_status(engine.status()) << '\n'
        << "cslrun: " << runtime::format_cycle_times(engine.cycle_times()) << '\n';
  }
  if (served) serve_until_stopped(*served, stop, err);
  if (plugin != nullptr && !plugin->after_run(engine, out, error)) {
    err << "cslrun: " << error << '\n';
    return kExitErrors;
  }
  if (new_folder) err << "cslrun: the outputs are in " << o.engine.out_dir << '\n';
  return plugin_failed ? kExitErrors : kExitOk;
}

}  // namespace csl::driver
