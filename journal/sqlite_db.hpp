#pragma once
// A small RAII face of SQLite's C API (sqlite3.h) for the journal: one connection, prepared statements
// with typed binds and columns, and errors as exceptions naming the database file and SQLite's message.
// Not thread-safe by itself: the journal serialises every use behind its mutex.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace tmdopt::journal {

/// A failure of SQLite or of the journal's file (the message names the file).
class JournalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& file);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Binds are 1-based, as in SQLite.
  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, double v);
  Statement& bind(int i, std::string_view text);
  Statement& bind_blob(int i, const void* data, std::size_t bytes);
  /// Steps once: true while a row is available, false when done. Throws JournalError on failure.
  bool step();
  /// Resets for new binds (keeps the compiled statement).
  void reset();
  // Columns are 0-based.
  std::int64_t int64(int c) const;
  double real(int c) const;
  std::string text(int c) const;
  std::string blob(int c) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string file_;
};

class Database {
 public:
  /// Opens (creating when needed) `file` read-write; WAL mode, synchronous=NORMAL (see journal.hpp).
  explicit Database(const std::string& file);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const std::string& sql);
  std::unique_ptr<Statement> prepare(const std::string& sql) const;
  const std::string& file() const { return file_; }

 private:
  sqlite3* db_ = nullptr;
  std::string file_;
};

}  // namespace tmdopt::journal
