#pragma once
// RAII over the sqlite3 C API: a Database owns one connection, a Statement one prepared
// statement, a Transaction rolls back unless committed. Errors are returned, not thrown:
// every call that can fail returns false and leaves the message in Database::error().
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace csl::runtime::sql {

class Database {
 public:
  // Opens a database file (Create: creating it if needed; Existing: it must exist). A
  // symbolic link is never followed. nullopt with `error` set on failure.
  enum class Mode { Create, Existing };
  static std::optional<Database> open(const std::string& path, std::string& error,
                                      Mode mode = Mode::Create);

  Database(Database&&) noexcept = default;
  Database& operator=(Database&&) noexcept = default;
  ~Database() = default;

  // Runs one or more statements without results. false: see error().
  bool exec(std::string_view sql);
  [[nodiscard]] std::string error() const;
  [[nodiscard]] sqlite3* handle() const { return db_.get(); }
  [[nodiscard]] std::int64_t last_insert_rowid() const;

 private:
  struct Closer {
    void operator()(sqlite3* db) const;
  };
  explicit Database(sqlite3* db) : db_(db) {}
  std::unique_ptr<sqlite3, Closer> db_;
};

// One prepared statement. Bind parameters are 1-based, as in SQLite.
class Statement {
 public:
  static std::optional<Statement> prepare(Database& db, std::string_view sql);

  Statement(Statement&&) noexcept = default;
  Statement& operator=(Statement&&) noexcept = default;
  ~Statement() = default;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view text);
  Statement& bind_null(int index);

  // Steps once: Row (a result row is available), Done, or Error (see Database::error()).
  enum class Step { Row, Done, Error };
  Step step();
  // Runs a statement without results to completion and resets it for reuse.
  bool run();
  void reset();

  [[nodiscard]] int column_count() const;
  [[nodiscard]] std::int64_t column_int(int index) const;
  [[nodiscard]] double column_double(int index) const;
  [[nodiscard]] std::string column_text(int index) const;
  [[nodiscard]] bool column_is_null(int index) const;
  // The storage class of a column's value (SQLite's dynamic typing: a column declared
  // INTEGER may hold text in a damaged or hand-edited file).
  enum class Type { Integer, Real, Text, Blob, Null };
  [[nodiscard]] Type column_type(int index) const;

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* stmt) const;
  };
  explicit Statement(sqlite3_stmt* stmt) : stmt_(stmt) {}
  std::unique_ptr<sqlite3_stmt, Finalizer> stmt_;
};

// BEGIN IMMEDIATE on construction; rolls back in the destructor unless commit() succeeded.
class Transaction {
 public:
  explicit Transaction(Database& db);
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();
  [[nodiscard]] bool began() const { return began_; }
  bool commit();

 private:
  Database& db_;
  bool began_ = false;
  bool done_ = false;
};

}  // namespace csl::runtime::sql
