// Engine start-up: folders, locks, the journal, and the first state (loaded or recovered).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "runtime/engine/content_hash.h"
#include "runtime/engine/core_records.h"
#include "runtime/engine/document_source.h"
#include "runtime/engine/engine.h"
#include "support/diagnostic_printer.h"
#include "support/numbers.h"

namespace csl::runtime {
namespace {

namespace fs = std::filesystem;

bool ensure_directory(const std::string& dir, const char* what, std::string& error) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return true;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    error = fmt::format("{} '{}': cannot create directory: {}", what, dir,
                        ec ? ec.message() : "not a directory");
    return false;
  }
  return true;
}

std::string absolute_dir(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  return ec ? dir : p.string();
}

// The port's setup as the journal keeps it: a JSON object, option -> value.
std::string encode_port_setup(const std::map<std::string, std::string>& setup) {
  if (setup.empty()) return {};
  return nlohmann::json(setup).dump();
}

// What differs between the journaled setup and the given one ("--seed differs": the first
// option whose value differs), or nullopt when they agree. A journal from before the
// setup was kept has none: every option differs.
std::optional<std::string> first_difference(const std::string& journaled,
                                            const std::map<std::string, std::string>& given) {
  std::map<std::string, std::string> was;
  if (!journaled.empty()) {
    auto parsed = nlohmann::json::parse(journaled, nullptr, false);
    if (!parsed.is_object()) return std::string("the journal's record of it is damaged");
    for (const auto& [key, value] : parsed.items()) {
      if (!value.is_string()) return std::string("the journal's record of it is damaged");
      was[key] = value.get<std::string>();
    }
  }
  for (const auto& [key, value] : given) {
    const auto it = was.find(key);
    if (it == was.end() || it->second != value) return key + " differs";
  }
  for (const auto& [key, value] : was) {
    if (given.find(key) == given.end()) return key + " differs";
  }
  return std::nullopt;
}

}  // namespace

Engine::Engine(const EngineConfig& config, CcsPort& port, FileWriter& writer)
    : config_(config),
      port_(port),
      writer_(writer),
      folder_(config.rpl_dir, config.rpl_limits),
      timed_(config.timed_patches),
      outputs_(config.out_dir, writer, config.output_writes) {}

Engine::~Engine() = default;

Engine::OpenResult Engine::open(const EngineConfig& config, CcsPort& port, FileWriter& writer) {
  OpenResult result;
  std::unique_ptr<Engine> engine(new Engine(config, port, writer));
  if (!engine->start(result.error)) return result;
  result.engine = std::move(engine);
  return result;
}

bool Engine::start(std::string& error) {
  if (!(config_.period > 0) || !std::isfinite(config_.period)) {
    error = "the period must be a positive number of seconds";
    return false;
  }
  if (!ensure_directory(config_.out_dir, "--out", error) ||
      !ensure_directory(config_.rpl_dir, "--rpl-dir", error)) {
    return false;
  }
  // Each folder is locked by a descriptor of the folder itself (file_lock.h); once when
  // --out and --rpl-dir are the same folder.
  out_lock_ = FolderLock::acquire(config_.out_dir, error);
  if (!out_lock_) return false;
  if (!out_lock_->holds(config_.rpl_dir)) {
    rpl_lock_ = FolderLock::acquire(config_.rpl_dir, error);
    if (!rpl_lock_) return false;
  }
  const std::string journal_path = (fs::path(config_.out_dir) / "journal.sqlite").string();
  journal_ = Journal::open(journal_path, config_.sync, error);
  if (!journal_) return false;

  // The initial controller as given now (checked against the journal on a restart).
  JournalSetup given;
  given.period = config_.period;
  given.rpl_dir = absolute_dir(config_.rpl_dir);
  given.ccs_setup = encode_port_setup(config_.port_setup);
  if (config_.initial_path) {
    // Only read here: the text is parsed and checked once, by load_initial below (a
    // fresh run), or compared with the journaled one (a restart).
    SourceManager scratch;
    Diagnostics diags;
    std::optional<SourceId> read =
        frontend::read_source(scratch, *config_.initial_path, diags, config_.input);
    if (!read) {
      error = diagnostics_text(scratch, diags) + "cslrun: the initial controller cannot be read";
      return false;
    }
    given.initial_name = *config_.initial_path;
    given.initial_text = std::string(scratch.file(*read).text());
  }

  std::optional<JournalSetup> journaled = journal_->setup(error);
  if (!error.empty()) {
    error = journal_path + ": " + error;
    return false;
  }
  const JournalSetup& setup = journaled ? *journaled : given;
  std::optional<JournalProgress> progress;
  if (journaled) {
    const std::string& where = journal_path;
    progress = journal_->progress(error);
    if (!progress) {
      error = where + ": " + error;
      return false;
    }
    if (!config_.port_cannot_resume.empty() && progress->next_cycle > 0) {
      const std::int64_t last = progress->next_cycle - 1;
      error = fmt::format("{}: this run already ran to {} s (cycle {}), and its CCS cannot resume "
                          "from the journal ({}); use a fresh --out",
                          where, format_number(cycle_time(last, journaled->period)), last,
                          config_.port_cannot_resume);
      return false;
    }
    if (auto differs = first_difference(journaled->ccs_setup, config_.port_setup)) {
      error = fmt::format("{}: this run's CCS was set up otherwise ({}); restart it with "
                          "the options it was started with, or use a fresh --out",
                          where, *differs);
      return false;
    }
    if (std::abs(journaled->period - given.period) > 1e-12 * given.period) {
      error = fmt::format("{}: this run was started with --period {}; restart it with the same "
                          "period, or use a fresh --out",
                          where, journaled->period);
      return false;
    }
    if (journaled->rpl_dir != given.rpl_dir) {
      error = fmt::format("{}: this run reads the RPL folder '{}', not '{}'; use a fresh --out",
                          where, journaled->rpl_dir, given.rpl_dir);
      return false;
    }
    if (config_.initial_path && content_hash(journaled->initial_text) !=
                                    content_hash(given.initial_text)) {
      error = fmt::format("{}: this run was started with another initial controller ('{}'); "
                          "restart without --initial or with the same file, or use a fresh --out",
                          where, journaled->initial_name.empty() ? "none" : journaled->initial_name);
      return false;
    }
  }

  Diagnostics diags;
  auto initial = load_initial(sources_, setup, diags, config_.input);
  if (!initial) {
    error = diagnostics_text(sources_, diags) + "cslrun: the initial controller is not valid";
    return false;
  }
  state_ = std::move(*initial);

  if (journaled) {
    // A port that resumes by replay is driven through the journaled run too (recovery.h).
    std::optional<PortReplay> port_replay;
    if (port_.resumes_by_replay()) {
      port_replay.emplace(PortReplay{port_, progress->next_cycle, config_.period, {}});
    }
    if (!replay_journal(*journal_, state_, sources_, folder_, recovery_, error,
                        port_replay ? &*port_replay : nullptr)) {
      error = journal_path + ": " + error;
      return false;
    }
    if (port_replay && progress->next_cycle > 0) {
      // The port has seen every committed cycle: publishing goes on from the last one.
      mark_ = port_replay->mark;
      first_publish_ = false;
    }
    next_cycle_ = progress->next_cycle;
    next_rpl_ = progress->next_rpl;
    recovered_ = true;
    // Timed patches already submitted are not submitted again; one numbered in the last
    // commit but not written before a crash is written now.
    auto submitted = journal_->submissions(error);
    if (!submitted || !timed_.resume(*submitted, error)) {
      error = journal_path + ": " + error;
      return false;
    }
    std::vector<SubmissionRecord> unread;
    for (const SubmissionRecord& s : timed_.submitted()) {
      if (s.number >= next_rpl_) unread.push_back(s);
    }
    if (!timed_.write(unread, folder_, config_.sync ? SyncMode::Full : SyncMode::None, error)) {
      return false;
    }
    // Each signal source learns what it delivered before, so it does not deliver it again.
    for (SignalSource* source : config_.signal_sources) {
      auto keys = journal_->last_signal_keys(source->name(), error);
      if (!keys) {
        error = journal_path + ": " + error;
        return false;
      }
      source->resume(*keys);
    }
    Journal::Totals totals = journal_->totals();
    status_.applied = totals.applied;
    status_.rejected = totals.rejected;
    status_.firings = totals.firings;
  } else if (!journal_->initialize(given, initial_task_events(state_), error)) {
    return false;
  }
  committed_cycles_ = next_cycle_;
  last_commit_ = std::chrono::steady_clock::now();
  recount_tasks();
  status_.cycle = next_cycle_ - 1;
  status_.time = cycle_time(std::max<std::int64_t>(next_cycle_ - 1, 0), config_.period);
  status_.next_rpl = next_rpl_;
  if (!outputs_.write_all(state_, status_.time, error)) return false;
  notify(nullptr, {true, true});
  return true;
}

void Engine::recount_tasks() {
  status_.tasks = {};
  for (std::size_t i = 0; i < state_.task_count(); ++i) {
    const TaskEntry& task = state_.task(TaskId(static_cast<std::int32_t>(i)));
    ++status_.tasks[static_cast<std::size_t>(task.status)];
  }
}

}  // namespace csl::runtime
