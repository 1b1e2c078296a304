#include "runtime/engine/journal.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "runtime/engine/atomic_file.h"
#include "runtime/engine/report_codec.h"
#include "runtime/engine/rpl_folder.h"
#include "support/numbers.h"

namespace csl::runtime {
namespace {

// The signals table (docs/ENGINE.md, "Signals"). Journals of version 2 written before
// signals existed get it when they are opened (created empty); nothing else differs, so
// the schema version stays 2.
constexpr const char* kSignalsTable = R"sql(
CREATE TABLE IF NOT EXISTS signals(
  seq     INTEGER PRIMARY KEY AUTOINCREMENT,
  cycle   INTEGER NOT NULL,
  time    REAL NOT NULL,
  name    TEXT NOT NULL,
  value   INTEGER NOT NULL CHECK (value IN (0, 1)),
  lat     REAL,
  lon     REAL,
  source  TEXT NOT NULL,
  key     TEXT NOT NULL DEFAULT '',
  cause   TEXT NOT NULL CHECK (cause IN ('input', 'firing')),
  changed INTEGER NOT NULL DEFAULT 1 CHECK (changed IN (0, 1)));
CREATE INDEX IF NOT EXISTS signals_cycle ON signals(cycle);
)sql";

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS progress(
  id         INTEGER PRIMARY KEY CHECK (id = 1),
  next_cycle INTEGER NOT NULL,
  next_rpl   INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS patches(
  number         INTEGER PRIMARY KEY,
  file           TEXT NOT NULL,
  hash           TEXT NOT NULL,
  outcome        TEXT NOT NULL CHECK (outcome IN ('applied', 'rejected')),
  failed_command INTEGER,
  diagnostics    TEXT NOT NULL,
  cycle          INTEGER NOT NULL,
  time           REAL NOT NULL,
  text           TEXT,
  author         TEXT NOT NULL DEFAULT '');
CREATE TABLE IF NOT EXISTS firings(
  seq            INTEGER PRIMARY KEY AUTOINCREMENT,
  cycle          INTEGER NOT NULL,
  time           REAL NOT NULL,
  transition     TEXT NOT NULL,
  tokens_removed TEXT NOT NULL,
  tasks_created  TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS firings_cycle ON firings(cycle);
CREATE TABLE IF NOT EXISTS ccs_reports(
  cycle  INTEGER PRIMARY KEY,
  time   REAL NOT NULL,
  report TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS task_events(
  seq         INTEGER PRIMARY KEY AUTOINCREMENT,
  cycle       INTEGER NOT NULL,
  time        REAL NOT NULL,
  task        TEXT NOT NULL,
  mission     TEXT NOT NULL,
  from_status TEXT,
  to_status   TEXT NOT NULL,
  agent       TEXT NOT NULL,
  cause       TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS task_events_task ON task_events(task);
CREATE TABLE IF NOT EXISTS submissions(
  idx    INTEGER PRIMARY KEY,
  number INTEGER NOT NULL UNIQUE,
  source TEXT NOT NULL,
  cycle  INTEGER NOT NULL,
  time   REAL NOT NULL);
)sql";

// Journals of version 2 written before patches had an author get the column (empty for
// every patch they hold); the column is all that differs.
bool add_author_column(sql::Database& db) {
  auto stmt = sql::Statement::prepare(
      db, "SELECT COUNT(*) FROM pragma_table_info('patches') WHERE name = 'author'");
  if (!stmt || stmt->step() != sql::Statement::Step::Row) return false;
  if (stmt->column_int(0) != 0) return true;
  return db.exec("ALTER TABLE patches ADD COLUMN author TEXT NOT NULL DEFAULT ''");
}

std::string refs_json(const std::vector<TaskRef>& refs) {
  nlohmann::json j = nlohmann::json::array();
  for (const TaskRef& r : refs) {
    nlohmann::json ref{{"task", r.task}, {"mission", r.mission}};
    if (r.point) {
      ref["lat"] = r.point->lat;
      ref["lon"] = r.point->lon;
    }
    j.push_back(std::move(ref));
  }
  return j.dump();
}

bool fail(sql::Database& db, std::string& error, const std::string& what) {
  error = "journal: " + what + ": " + db.error();
  return false;
}

std::optional<std::string> meta_value(sql::Database& db, const char* key) {
  auto stmt = sql::Statement::prepare(db, "SELECT value FROM meta WHERE key = ?");
  if (!stmt) return std::nullopt;
  stmt->bind(1, std::string_view(key));
  if (stmt->step() != sql::Statement::Step::Row) return std::nullopt;
  return stmt->column_text(0);
}

// The value of a column as text, for messages about it.
std::string shown(const sql::Statement& s, int col) {
  return s.column_type(col) == sql::Statement::Type::Null ? std::string("NULL")
                                                          : "'" + s.column_text(col) + "'";
}

// Reads an integer column that must be >= `min`; `what` names it ("progress.next_cycle").
bool read_int(const sql::Statement& s, int col, std::int64_t min, const std::string& what,
              std::int64_t& out, std::string& error) {
  if (s.column_type(col) != sql::Statement::Type::Integer || s.column_int(col) < min) {
    error = fmt::format("journal: {} is {}, not an integer >= {} (the journal is damaged)", what,
                        shown(s, col), min);
    return false;
  }
  out = s.column_int(col);
  return true;
}

// Reads a time column: a finite number >= 0.
bool read_time(const sql::Statement& s, int col, const std::string& what, double& out,
               std::string& error) {
  const auto type = s.column_type(col);
  const double value = s.column_double(col);
  if ((type != sql::Statement::Type::Real && type != sql::Statement::Type::Integer) ||
      !std::isfinite(value) || value < 0) {
    error = fmt::format("journal: {} is {}, not a finite time in seconds (the journal is damaged)",
                        what, shown(s, col));
    return false;
  }
  out = value;
  return true;
}

// The first number of a cycle record that is not finite, named for the message.
std::optional<std::string> non_finite(const CycleRecord& c) {
  if (!std::isfinite(c.time)) return fmt::format("the cycle time = {}", c.time);
  if (c.patch && !std::isfinite(c.patch->time)) {
    return fmt::format("{} time = {}", c.patch->file, c.patch->time);
  }
  for (const TaskEventRecord& e : c.task_events) {
    if (!std::isfinite(e.time)) return fmt::format("task {} event time = {}", e.task, e.time);
  }
  for (const SubmissionRecord& s : c.submissions) {
    if (!std::isfinite(s.time)) return fmt::format("timed patch {} time = {}", s.source, s.time);
  }
  if (c.report) {
    if (auto field = non_finite_field(*c.report)) return "CCS report: " + *field;
  }
  for (const SignalChange& s : c.signals) {
    if (!std::isfinite(s.time) || (s.point && (!std::isfinite(s.point->lat) ||
                                               !std::isfinite(s.point->lon)))) {
      return fmt::format("signal {}", s.name);
    }
  }
  return std::nullopt;
}

// Creates an empty journal of this version at `path`: built under a temporary name in the
// same folder and linked into place, so `path` is either absent or a whole journal.
// Messages name the file `shown`.
bool create_journal(const std::string& path, const std::string& shown, std::string& error) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  std::string tmp = write_temporary(dir.empty() ? "." : dir,
                                    std::filesystem::path(path).filename().string(), "",
                                    SyncMode::None, kPublicFileMode, error);
  if (tmp.empty()) return false;
  {
    auto db = sql::Database::open(tmp, error, sql::Database::Mode::Existing);
    const std::string setup =
        fmt::format("PRAGMA application_id={}; PRAGMA journal_mode=WAL; BEGIN; {} "
                    "INSERT INTO meta(key, value) VALUES('schema_version', '{}'); COMMIT;",
                    Journal::kApplicationId, kSchema, Journal::kSchemaVersion);
    if (!db || !db->exec(setup)) {
      if (db) error = db->error();
      error = shown + ": cannot create journal: " + error;
      ::unlink(tmp.c_str());
      return false;
    }
  }  // closed: the WAL is checkpointed into the file and removed
  const int rc = ::link(tmp.c_str(), path.c_str());
  const int err = errno;
  ::unlink(tmp.c_str());
  if (rc != 0) {
    error = fmt::format("{}: cannot create journal: {}", shown, std::strerror(err));
    return false;
  }
  sync_directory(dir.empty() ? "." : dir);
  return true;
}

// Refuses a file at `path` that is not a journal of this version (docs/ENGINE.md).
bool check_existing(const std::string& path, sql::Database& db, std::string& error) {
  auto id = sql::Statement::prepare(db, "PRAGMA application_id");
  if (!id || id->step() != sql::Statement::Step::Row) {
    error = fmt::format("{}: not a cslrun journal ({}); refusing to adopt it: move it away or "
                        "use a fresh --out",
                        path, db.error());
    return false;
  }
  if (id->column_int(0) != Journal::kApplicationId) {
    error = fmt::format("{}: not a cslrun journal (an SQLite database of another program or "
                        "version); refusing to adopt it: move it away or use a fresh --out",
                        path);
    return false;
  }
  auto version = meta_value(db, "schema_version");
  if (!version || *version != std::to_string(Journal::kSchemaVersion)) {
    error = fmt::format("{}: journal schema version {} is not {} (written by another version of "
                        "cslrun)",
                        path, version ? *version : "(none)", Journal::kSchemaVersion);
    return false;
  }
  return true;
}

// `path` with its folder resolved: SQLite is told not to follow links (the journal itself
// must be a regular file), which it applies to every component of the name, and a --out
// reached through a linked folder is fine.
std::string resolved(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p(path);
  const std::filesystem::path dir = p.parent_path().empty() ? "." : p.parent_path();
  const std::filesystem::path real = std::filesystem::canonical(dir, ec);
  return ec ? path : (real / p.filename()).string();
}

}  // namespace

std::optional<Journal> Journal::open(const std::string& path, bool sync, std::string& error) {
  const std::string real = resolved(path);
  struct stat st {};
  // SQLite's own files beside it (it would refuse a link there, with a vaguer message).
  for (const char* suffix : {"-wal", "-shm"}) {
    if (::lstat((real + suffix).c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      error = fmt::format("{}{}: not a regular file (a symbolic link, a directory or a device); "
                          "refusing to use it: remove it",
                          path, suffix);
      return std::nullopt;
    }
  }
  if (::lstat(real.c_str(), &st) != 0) {
    if (errno != ENOENT) {
      error = fmt::format("{}: cannot examine journal: {}", path, std::strerror(errno));
      return std::nullopt;
    }
    if (!create_journal(real, path, error)) return std::nullopt;
  } else if (!S_ISREG(st.st_mode)) {
    error = fmt::format("{}: not a cslrun journal (not a regular file: a symbolic link, a "
                        "directory or a device); refusing to adopt it",
                        path);
    return std::nullopt;
  } else if (st.st_size == 0) {
    error = fmt::format("{}: not a cslrun journal (the file is empty); refusing to adopt it: "
                        "move it away or use a fresh --out",
                        path);
    return std::nullopt;
  }
  auto db = sql::Database::open(real, error, sql::Database::Mode::Existing);
  if (!db) {
    error = path + ": cannot open journal: " + error;
    return std::nullopt;
  }
  if (!check_existing(path, *db, error)) return std::nullopt;
  // WAL: a commit is one append to the log; synchronous=FULL: it is on disk when COMMIT
  // returns, so a committed cycle survives kill -9 and power loss.
  if (!db->exec("PRAGMA journal_mode=WAL") ||
      !db->exec(sync ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=OFF")) {
    error = path + ": cannot set up journal: " + db->error();
    return std::nullopt;
  }
  if (!add_author_column(*db)) {
    error = path + ": cannot add the patches.author column: " + db->error();
    return std::nullopt;
  }
  if (!db->exec(kSignalsTable)) {
    error = path + ": cannot add the signals table: " + db->error();
    return std::nullopt;
  }
  return Journal(std::move(*db));
}

std::optional<JournalSetup> Journal::setup(std::string& error) {
  error.clear();
  auto period = meta_value(db_, "period");
  if (!period) return std::nullopt;
  JournalSetup s;
  auto parsed = parse_number(*period);
  if (!parsed || !(*parsed > 0)) {
    error = fmt::format("journal: meta.period is '{}', not a positive finite number of seconds "
                        "(the journal is damaged)",
                        *period);
    return std::nullopt;
  }
  s.period = *parsed;
  auto initial_name = meta_value(db_, "initial_name");
  auto initial_text = meta_value(db_, "initial_text");
  auto rpl_dir = meta_value(db_, "rpl_dir");
  if (!initial_name || !initial_text || !rpl_dir || rpl_dir->empty()) {
    error = "journal: meta lacks initial_name, initial_text or rpl_dir (the journal is damaged)";
    return std::nullopt;
  }
  s.initial_name = std::move(*initial_name);
  s.initial_text = std::move(*initial_text);
  s.rpl_dir = std::move(*rpl_dir);
  if (auto ccs_setup = meta_value(db_, "ccs_setup")) s.ccs_setup = std::move(*ccs_setup);
  return s;
}

bool Journal::initialize(const JournalSetup& setup,
                         const std::vector<TaskEventRecord>& initial_tasks, std::string& error) {
  if (!std::isfinite(setup.period) || !(setup.period > 0)) {
    error = fmt::format("journal: refusing to record the period {} (not a positive finite number)",
                        setup.period);
    return false;
  }
  sql::Transaction tx(db_);
  if (!tx.began()) return fail(db_, error, "cannot begin");
  auto stmt = sql::Statement::prepare(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  if (!stmt) return fail(db_, error, "prepare");
  auto put = [&](std::string_view key, const std::string& value) {
    return stmt->bind(1, key).bind(2, std::string_view(value)).run();
  };
  if (!put("period", format_number(setup.period)) || !put("initial_name", setup.initial_name) ||
      !put("initial_text", setup.initial_text) || !put("rpl_dir", setup.rpl_dir) ||
      !put("ccs_setup", setup.ccs_setup)) {
    return fail(db_, error, "cannot record setup");
  }
  if (!db_.exec("INSERT OR REPLACE INTO progress(id, next_cycle, next_rpl) VALUES(1, 0, 1)")) {
    return fail(db_, error, "cannot record progress");
  }
  if (!insert_task_events(initial_tasks, 0, error)) return false;
  if (!tx.commit()) return fail(db_, error, "cannot commit");
  return true;
}

std::optional<JournalProgress> Journal::progress(std::string& error) {
  JournalProgress p;
  auto stmt = sql::Statement::prepare(db_, "SELECT next_cycle, next_rpl FROM progress WHERE id = 1");
  if (!stmt || stmt->step() != sql::Statement::Step::Row) {
    error = "journal: the progress row is missing (the journal is damaged)";
    return std::nullopt;
  }
  if (!read_int(*stmt, 0, 0, "progress.next_cycle", p.next_cycle, error) ||
      !read_int(*stmt, 1, 1, "progress.next_rpl", p.next_rpl, error)) {
    return std::nullopt;
  }
  return p;
}

std::optional<std::vector<SubmissionRecord>> Journal::submissions(std::string& error) {
  std::vector<SubmissionRecord> out;
  auto stmt = sql::Statement::prepare(
      db_, "SELECT idx, number, source, time FROM submissions ORDER BY idx");
  if (!stmt) {
    fail(db_, error, "prepare submissions");
    return std::nullopt;
  }
  while (true) {
    auto s = stmt->step();
    if (s == sql::Statement::Step::Done) return out;
    if (s == sql::Statement::Step::Error) {
      fail(db_, error, "submissions");
      return std::nullopt;
    }
    SubmissionRecord r;
    const std::string row = fmt::format("submissions row {}", out.size() + 1);
    if (!read_int(*stmt, 0, 0, row + " idx", r.index, error) ||
        !read_int(*stmt, 1, 1, row + " number", r.number, error) ||
        !read_time(*stmt, 3, row + " time", r.time, error)) {
      return std::nullopt;
    }
    r.source = stmt->column_text(2);
    out.push_back(std::move(r));
  }
}

bool Journal::insert_task_events(const std::vector<TaskEventRecord>& events, std::int64_t cycle,
                                 std::string& error) {
  if (events.empty()) return true;
  auto stmt = sql::Statement::prepare(
      db_,
      "INSERT INTO task_events(cycle, time, task, mission, from_status, to_status, agent, cause)"
      " VALUES(?, ?, ?, ?, ?, ?, ?, ?)");
  if (!stmt) return fail(db_, error, "prepare task_events");
  for (const TaskEventRecord& e : events) {
    stmt->bind(1, cycle).bind(2, e.time).bind(3, std::string_view(e.task));
    stmt->bind(4, std::string_view(e.mission));
    if (e.from) {
      stmt->bind(5, ir::to_string(*e.from));
    } else {
      stmt->bind_null(5);
    }
    stmt->bind(6, ir::to_string(e.to)).bind(7, std::string_view(e.agent));
    stmt->bind(8, std::string_view(e.cause));
    if (!stmt->run()) return fail(db_, error, "cannot record task event");
  }
  return true;
}

bool Journal::commit_cycle(const CycleRecord& c, std::string& error) {
  if (auto bad = non_finite(c)) {
    error = fmt::format("journal: refusing to record a number that is not finite in cycle {} "
                        "({}); nothing of the cycle was committed",
                        c.cycle, *bad);
    return false;
  }
  sql::Transaction tx(db_);
  if (!tx.began()) return fail(db_, error, "cannot begin");
  if (c.patch) {
    const PatchRecord& p = *c.patch;
    auto stmt = sql::Statement::prepare(
        db_,
        "INSERT INTO patches(number, file, hash, outcome, failed_command, diagnostics, cycle,"
        " time, text, author) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    if (!stmt) return fail(db_, error, "prepare patches");
    stmt->bind(1, p.number).bind(2, std::string_view(p.file)).bind(3, std::string_view(p.hash));
    stmt->bind(4, std::string_view(p.applied ? "applied" : "rejected"));
    if (p.failed_command) {
      stmt->bind(5, *p.failed_command);
    } else {
      stmt->bind_null(5);
    }
    stmt->bind(6, std::string_view(p.diagnostics)).bind(7, c.cycle).bind(8, c.time);
    if (!p.hash.empty()) {  // the file was read (unreadable files have no text)
      stmt->bind(9, std::string_view(p.text));
    } else {
      stmt->bind_null(9);
    }
    stmt->bind(10, std::string_view(p.author));
    if (!stmt->run()) return fail(db_, error, "cannot record patch " + p.file);
  }
  if (!c.firings.empty()) {
    auto stmt = sql::Statement::prepare(
        db_,
        "INSERT INTO firings(cycle, time, transition, tokens_removed, tasks_created)"
        " VALUES(?, ?, ?, ?, ?)");
    if (!stmt) return fail(db_, error, "prepare firings");
    for (const FiringRecord& f : c.firings) {
      stmt->bind(1, c.cycle).bind(2, c.time).bind(3, std::string_view(f.transition));
      stmt->bind(4, std::string_view(refs_json(f.removed)));
      stmt->bind(5, std::string_view(refs_json(f.created)));
      if (!stmt->run()) return fail(db_, error, "cannot record firing");
    }
  }
  if (c.report) {
    auto stmt = sql::Statement::prepare(
        db_, "INSERT INTO ccs_reports(cycle, time, report) VALUES(?, ?, ?)");
    if (!stmt) return fail(db_, error, "prepare ccs_reports");
    stmt->bind(1, c.cycle).bind(2, c.time).bind(3, std::string_view(encode_report(*c.report)));
    if (!stmt->run()) return fail(db_, error, "cannot record CCS report");
  }
  if (!c.submissions.empty()) {
    auto stmt = sql::Statement::prepare(
        db_, "INSERT INTO submissions(idx, number, source, cycle, time) VALUES(?, ?, ?, ?, ?)");
    if (!stmt) return fail(db_, error, "prepare submissions");
    for (const SubmissionRecord& s : c.submissions) {
      stmt->bind(1, s.index).bind(2, s.number).bind(3, std::string_view(s.source));
      stmt->bind(4, c.cycle).bind(5, s.time);
      if (!stmt->run()) return fail(db_, error, "cannot record timed patch " + s.source);
    }
  }
  if (!c.signals.empty()) {
    auto stmt = sql::Statement::prepare(
        db_,
        "INSERT INTO signals(cycle, time, name, value, lat, lon, source, key, cause, changed)"
        " VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    if (!stmt) return fail(db_, error, "prepare signals");
    for (const SignalChange& s : c.signals) {
      stmt->bind(1, c.cycle).bind(2, s.time).bind(3, std::string_view(s.name));
      stmt->bind(4, std::int64_t{s.value ? 1 : 0});
      if (s.point) {
        stmt->bind(5, s.point->lat).bind(6, s.point->lon);
      } else {
        stmt->bind_null(5);
        stmt->bind_null(6);
      }
      stmt->bind(7, std::string_view(s.source)).bind(8, std::string_view(s.key));
      stmt->bind(9, std::string_view(s.by_firing ? "firing" : "input"));
      stmt->bind(10, std::int64_t{s.changed ? 1 : 0});
      if (!stmt->run()) return fail(db_, error, "cannot record signal " + s.name);
    }
  }
  if (!insert_task_events(c.task_events, c.cycle, error)) return false;
  auto stmt = sql::Statement::prepare(
      db_, "UPDATE progress SET next_cycle = ?, next_rpl = ? WHERE id = 1");
  if (!stmt || !stmt->bind(1, c.cycle + 1).bind(2, c.next_rpl).run()) {
    return fail(db_, error, "cannot record progress");
  }
  if (!tx.commit()) return fail(db_, error, "cannot commit cycle " + std::to_string(c.cycle));
  return true;
}

bool Journal::replay(const std::function<bool(const ReplayStep&)>& step, std::string& error) {
  // The three inputs merged in cycle order; within a cycle: patch, firings, report (the
  // order of the Publisher cycle).
  // Signal updates come first in a cycle (the cycle's start, docs/ENGINE.md "Signals"),
  // one step each in journal order; the clears made by firings are made again by them.
  auto stmt = sql::Statement::prepare(db_, R"sql(
      SELECT cycle, 0 AS phase, time, name, source, value, NULL, lat, lon, seq
        FROM signals WHERE cause = 'input'
      UNION ALL
      SELECT cycle, 1, time, file, text, outcome, number, NULL, NULL, 0 FROM patches
      UNION ALL
      SELECT cycle, 2, MIN(time), NULL, NULL, json_group_array(transition), NULL, NULL, NULL, 0
        FROM (SELECT * FROM firings ORDER BY seq) GROUP BY cycle
      UNION ALL
      SELECT cycle, 3, time, NULL, report, NULL, NULL, NULL, NULL, 0 FROM ccs_reports
      ORDER BY 1, 2, 10)sql");
  if (!stmt) return fail(db_, error, "prepare replay");
  while (true) {
    auto s = stmt->step();
    if (s == sql::Statement::Step::Done) return true;
    if (s == sql::Statement::Step::Error) return fail(db_, error, "replay");
    ReplayStep r;
    std::int64_t phase = 0;
    if (!read_int(*stmt, 1, 0, "replay phase", phase, error) ||
        !read_int(*stmt, 0, 0, "a cycle number", r.cycle, error) ||
        !read_time(*stmt, 2, fmt::format("the time of cycle {}", r.cycle), r.time, error)) {
      return false;
    }
    switch (phase) {
      case 0: {
        r.kind = ReplayStep::Kind::Signal;
        r.signal.name = stmt->column_text(3);
        r.signal.source = stmt->column_text(4);
        r.signal.value = stmt->column_int(5) != 0;
        if (!stmt->column_is_null(7) || !stmt->column_is_null(8)) {
          r.signal.point = GeoPoint{stmt->column_double(7), stmt->column_double(8)};
        }
        if (auto bad = signal_update_error(r.signal)) {
          error = fmt::format("journal: a signal of cycle {}: {} (the journal is damaged)", r.cycle,
                              *bad);
          return false;
        }
        break;
      }
      case 1: {
        r.kind = ReplayStep::Kind::Patch;
        if (!read_int(*stmt, 6, 1, "patches.number", r.number, error)) return false;
        r.file = stmt->column_text(3);
        if (r.file != RplFolder::file_name(r.number)) {
          error = fmt::format("journal: patches.file of patch {} is {}, not '{}' (the journal is "
                              "damaged)",
                              r.number, shown(*stmt, 3), RplFolder::file_name(r.number));
          return false;
        }
        // An unreadable file (no text) changed nothing and is not replayed; its row is
        // checked all the same.
        if (stmt->column_is_null(4)) continue;
        r.text = stmt->column_text(4);
        r.applied = stmt->column_text(5) == "applied";
        break;
      }
      case 2: {
        r.kind = ReplayStep::Kind::Firings;
        auto list = nlohmann::json::parse(stmt->column_text(5), nullptr, false);
        if (list.is_discarded() || !list.is_array()) {
          error = "journal: malformed firing list in cycle " + std::to_string(r.cycle);
          return false;
        }
        for (const auto& t : list) {
          if (!t.is_string()) {
            error = "journal: malformed firing list in cycle " + std::to_string(r.cycle);
            return false;
          }
          r.transitions.push_back(t.get<std::string>());
        }
        break;
      }
      default: {
        r.kind = ReplayStep::Kind::Report;
        auto report = decode_report(stmt->column_text(4), error);
        if (!report) {
          error = fmt::format("journal: the CCS report of cycle {}: {}", r.cycle, error);
          return false;
        }
        r.report = std::move(*report);
        break;
      }
    }
    if (!step(r)) return false;
  }
}

Journal::Totals Journal::totals() {
  Totals t;
  auto stmt = sql::Statement::prepare(db_, R"sql(
      SELECT (SELECT COUNT(*) FROM patches WHERE outcome = 'applied'),
             (SELECT COUNT(*) FROM patches WHERE outcome = 'rejected'),
             (SELECT COUNT(*) FROM firings))sql");
  if (stmt && stmt->step() == sql::Statement::Step::Row) {
    t.applied = stmt->column_int(0);
    t.rejected = stmt->column_int(1);
    t.firings = stmt->column_int(2);
  }
  return t;
}

std::optional<std::map<std::string, std::string>> Journal::last_signal_keys(
    const std::string& source, std::string& error) {
  auto stmt = sql::Statement::prepare(
      db_, "SELECT name, key FROM signals WHERE seq IN (SELECT MAX(seq) FROM signals WHERE "
           "cause = 'input' AND (source = ?1 OR source LIKE ?1 || ':%') GROUP BY name)");
  if (!stmt) {
    fail(db_, error, "prepare signal keys");
    return std::nullopt;
  }
  stmt->bind(1, std::string_view(source));
  std::map<std::string, std::string> out;
  while (true) {
    auto s = stmt->step();
    if (s == sql::Statement::Step::Done) return out;
    if (s == sql::Statement::Step::Error) {
      fail(db_, error, "signal keys");
      return std::nullopt;
    }
    out[stmt->column_text(0)] = stmt->column_text(1);
  }
}

}  // namespace csl::runtime
