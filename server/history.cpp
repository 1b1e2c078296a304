#include "server/history.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace csl::server {
namespace {

using nlohmann::json;
using runtime::sql::Statement;

json text_or_null(const Statement& s, int column) {
  return s.column_is_null(column) ? json() : json(s.column_text(column));
}

}  // namespace

bool History::open(std::string& error) {
  if (!db_) db_ = runtime::sql::Database::open(path_, error, runtime::sql::Database::Mode::Existing);
  return db_.has_value();
}

std::optional<std::vector<PatchEntry>> History::patches(std::string& error) {
  std::lock_guard lock(mutex_);
  if (!open(error)) return std::nullopt;
  auto stmt = Statement::prepare(
      *db_, "SELECT number, author, outcome, cycle, time, diagnostics FROM patches "
            "ORDER BY number DESC LIMIT ?");
  if (!stmt) {
    error = db_->error();
    return std::nullopt;
  }
  stmt->bind(1, static_cast<std::int64_t>(max_rows_));
  std::vector<PatchEntry> out;
  for (auto step = stmt->step(); step == Statement::Step::Row; step = stmt->step()) {
    PatchEntry e;
    e.number = stmt->column_int(0);
    e.author = stmt->column_text(1);
    e.status = stmt->column_text(2);
    e.cycle = stmt->column_int(3);
    e.time = stmt->column_double(4);
    e.diagnostics = stmt->column_text(5);
    out.push_back(std::move(e));
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::optional<std::string> History::between(double from, double to, std::string& error) {
  std::lock_guard lock(mutex_);
  if (!open(error)) return std::nullopt;
  const auto limit = static_cast<std::int64_t>(max_rows_);
  bool truncated = false;
  json patches = json::array(), firings = json::array(), tasks = json::array(),
       signals = json::array();
  auto query = [&](const char* sql, auto&& row) {
    auto stmt = Statement::prepare(*db_, sql);
    if (!stmt) {
      error = db_->error();
      return false;
    }
    stmt->bind(1, from).bind(2, to).bind(3, limit + 1);
    std::int64_t n = 0;
    for (auto step = stmt->step(); step == Statement::Step::Row; step = stmt->step()) {
      if (++n > limit) {
        truncated = true;
        break;
      }
      row(*stmt);
    }
    return true;
  };
  const bool ok =
      query("SELECT number, author, outcome, cycle, time, diagnostics FROM patches "
            "WHERE time >= ? AND time <= ? ORDER BY number LIMIT ?",
            [&](const Statement& s) {
              patches.push_back({{"number", s.column_int(0)},
                                 {"author", s.column_text(1)},
                                 {"status", s.column_text(2)},
                                 {"cycle", s.column_int(3)},
                                 {"time", s.column_double(4)},
                                 {"diagnostics", s.column_text(5)}});
            }) &&
      query("SELECT cycle, time, transition FROM firings "
            "WHERE time >= ? AND time <= ? ORDER BY seq LIMIT ?",
            [&](const Statement& s) {
              firings.push_back({{"cycle", s.column_int(0)},
                                 {"time", s.column_double(1)},
                                 {"transition", s.column_text(2)}});
            }) &&
      query("SELECT cycle, time, task, mission, from_status, to_status, agent, cause "
            "FROM task_events WHERE time >= ? AND time <= ? ORDER BY seq LIMIT ?",
            [&](const Statement& s) {
              tasks.push_back({{"cycle", s.column_int(0)},
                               {"time", s.column_double(1)},
                               {"task", s.column_text(2)},
                               {"mission", s.column_text(3)},
                               {"from", text_or_null(s, 4)},
                               {"to", s.column_text(5)},
                               {"agent", s.column_text(6)},
                               {"cause", s.column_text(7)}});
            });
  // Signal changes (docs/ENGINE.md, "Signals"): updates that changed nothing are left out.
  const bool signals_ok =
      ok && query("SELECT cycle, time, name, value, lat, lon, source, cause FROM signals "
                  "WHERE changed = 1 AND time >= ? AND time <= ? ORDER BY seq LIMIT ?",
                  [&](const Statement& s) {
                    json point = s.column_is_null(4)
                                     ? json()
                                     : json{{"lat", s.column_double(4)}, {"lon", s.column_double(5)}};
                    signals.push_back({{"cycle", s.column_int(0)},
                                       {"time", s.column_double(1)},
                                       {"signal", s.column_text(2)},
                                       {"value", s.column_int(3) != 0},
                                       {"point", std::move(point)},
                                       {"source", s.column_text(6)},
                                       {"cause", s.column_text(7)}});
                  });
  if (!signals_ok) return std::nullopt;
  return json{{"from", from},         {"to", to},           {"patches", std::move(patches)},
              {"firings", std::move(firings)}, {"task_events", std::move(tasks)},
              {"signals", std::move(signals)}, {"truncated", truncated}}
      .dump();
}

}  // namespace csl::server
