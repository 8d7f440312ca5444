#pragma once
// A small RAII wrapper over the SQLite C API: a Database owns the connection, a Statement
// owns a prepared statement, a Transaction rolls back unless committed. Errors throw
// std::runtime_error with SQLite's message and the SQL that failed.
#include <cstdint>
#include <optional>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace tarsus::run {

class Statement;

class Database {
 public:
  // Opens (creating if needed) with a busy timeout so parallel writers wait for each other.
  explicit Database(const std::string& path, bool create = true);
  // Read-only (no schema, no writes; `tarsus status` beside a running experiment).
  struct ReadOnly {};
  Database(const std::string& path, ReadOnly);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const std::string& sql);
  Statement prepare(const std::string& sql);
  sqlite3* handle() { return db_; }
  // True when the connection cannot write (opened ReadOnly, or a file it may not write).
  bool read_only() const;
  // Whether the table has the column (older stores lack columns added since).
  bool has_column(const std::string& table, const std::string& column);
  const std::string& path() const { return path_; }

 private:
  void open(int flags, const char* purpose);  // throws std::runtime_error naming the file

  sqlite3* db_ = nullptr;
  std::string path_;
};

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql);
  ~Statement();
  Statement(Statement&& o) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& operator=(Statement&&) = delete;

  // 1-based parameter index, as in SQLite.
  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, double v);  // non-finite values are stored as NULL
  Statement& bind(int i, const std::string& v);
  Statement& bind_null(int i);

  // Returns true while a row is available.
  bool step();
  // Executes a statement that returns no rows and resets it for reuse.
  void run();
  void reset();

  // 0-based column index, as in SQLite.
  std::int64_t column_int(int c) const;
  double column_double(int c) const;  // NULL reads as NaN
  std::optional<double> column_optional_double(int c) const;
  std::string column_text(int c) const;
  bool column_is_null(int c) const;

 private:
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
};

class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();  // rolls back if commit() was not called
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

// A read transaction: every query inside it sees the store as one snapshot, though a
// run commits generations beside it (WAL). For the readers (status, the analysis), so a
// generation stored between two of their queries is not half seen.
class ReadSnapshot {
 public:
  explicit ReadSnapshot(Database& db);
  ~ReadSnapshot();  // ends it
  ReadSnapshot(const ReadSnapshot&) = delete;
  ReadSnapshot& operator=(const ReadSnapshot&) = delete;

 private:
  Database& db_;
};

}  // namespace tarsus::run
