#pragma once
// GET /api/v1/history?from=S&to=S: what the journal holds between two run times
// (patches with their authors, firings, task changes, signal changes), read through a connection of
// the server's own (the journal is in WAL mode: readers never block the engine's commits).
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>

#include "runtime/engine/sqlite_db.h"
#include "server/snapshot_store.h"

namespace csl::server {

class History {
 public:
  // `journal`: OUT/journal.sqlite (the engine has created it). `max_rows`: per table.
  History(std::string journal, std::size_t max_rows) : path_(std::move(journal)), max_rows_(max_rows) {}
  // The JSON answer, or nullopt with `error`.
  std::optional<std::string> between(double from, double to, std::string& error);
  // The journaled patches (applied or rejected, this run and the ones before a restart),
  // by number, at most `max_rows`; `submitted` is left 0 (the journal does not keep it).
  std::optional<std::vector<PatchEntry>> patches(std::string& error);

 private:
  std::string path_;
  std::size_t max_rows_;
  std::mutex mutex_;  // one request at a time on the one connection
  bool open(std::string& error);
  std::optional<runtime::sql::Database> db_;
};

}  // namespace csl::server
