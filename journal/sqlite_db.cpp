#include "journal/sqlite_db.hpp"

#include <sqlite3.h>

namespace tmdopt::journal {

namespace {
[[noreturn]] void fail(sqlite3* db, const std::string& file, const std::string& what) {
  throw JournalError("journal '" + file + "': " + what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
}
}  // namespace

Statement::Statement(sqlite3* db, const std::string& sql, const std::string& file) : db_(db), file_(file) {
  if (sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &stmt_, nullptr) != SQLITE_OK)
    fail(db_, file_, "cannot prepare '" + sql + "'");
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement& Statement::bind(int i, std::int64_t v) {
  if (sqlite3_bind_int64(stmt_, i, v) != SQLITE_OK) fail(db_, file_, "bind");
  return *this;
}

Statement& Statement::bind(int i, double v) {
  if (sqlite3_bind_double(stmt_, i, v) != SQLITE_OK) fail(db_, file_, "bind");
  return *this;
}

Statement& Statement::bind(int i, std::string_view text) {
  if (sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT) != SQLITE_OK)
    fail(db_, file_, "bind");
  return *this;
}

Statement& Statement::bind_blob(int i, const void* data, std::size_t bytes) {
  if (sqlite3_bind_blob64(stmt_, i, data, bytes, SQLITE_TRANSIENT) != SQLITE_OK) fail(db_, file_, "bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_, file_, "step");
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::int64(int c) const {
  return sqlite3_column_int64(stmt_, c);
}

double Statement::real(int c) const {
  return sqlite3_column_double(stmt_, c);
}

std::string Statement::text(int c) const {
  const auto* p = sqlite3_column_text(stmt_, c);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(stmt_, c)))
           : std::string();
}

std::string Statement::blob(int c) const {
  const void* p = sqlite3_column_blob(stmt_, c);
  const int n = sqlite3_column_bytes(stmt_, c);
  return p ? std::string(static_cast<const char*>(p), static_cast<std::size_t>(n)) : std::string();
}

Database::Database(const std::string& file) : file_(file) {
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
  if (sqlite3_open_v2(file.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw JournalError("journal '" + file + "': cannot open: " + msg);
  }
  sqlite3_extended_result_codes(db_, 1);
  // WAL: a commit appends to the -wal file and is atomic; a process killed mid-commit leaves the last
  // complete commit (https://www.sqlite.org/wal.html). synchronous=NORMAL: no fsync per commit, so a
  // commit survives the process (kill -9, a crash) but the last ones may be lost with the machine (power
  // loss): those evaluations are then computed again on resume, which changes no result.
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=NORMAL");
  exec("PRAGMA busy_timeout=10000");
}

Database::~Database() {
  // close_v2: should a statement still be alive, the connection is freed when it is finalized, instead of
  // sqlite3_close's SQLITE_BUSY, which leaves the connection open for good.
  sqlite3_close_v2(db_);
}

void Database::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw JournalError("journal '" + file_ + "': '" + sql + "': " + msg);
  }
}

std::unique_ptr<Statement> Database::prepare(const std::string& sql) const {
  return std::make_unique<Statement>(db_, sql, file_);
}

}  // namespace tmdopt::journal
