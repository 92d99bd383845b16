#include "journal/journal.hpp"

#include <bit>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "journal/byte_stream.hpp"
#include "optim/json_diff.hpp"
#include "optim/output_dir.hpp"
#include "provenance/provenance.hpp"

namespace tmdopt::journal {

namespace fs = std::filesystem;

namespace {
constexpr const char* kFormat = "tmdopt journal 1";

/// FNV-1a 64 of the running executable (Fowler, Noll, Vo; as provenance's config_hash), as 16 hex digits.
std::string executable_hash() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  if (!in) return "unknown";
  std::uint64_t h = 14695981039346656037ull;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ull;
    }
    if (!in) break;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string point_key(const optim::Point& x) {
  return std::string(reinterpret_cast<const char*>(x.data()), x.size() * sizeof(double));
}

std::vector<double> doubles_of(const std::string& bytes) {
  std::vector<double> v(bytes.size() / sizeof(double));
  if (!v.empty())
    std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));  // data() may be null when empty
  return v;
}
}  // namespace

JournalIdentity journal_identity(const std::string& command, nlohmann::json config) {
  if (config.is_object()) config.erase("threads");
  JournalIdentity id;
  id.command = command;
  id.config_hash = provenance::config_hash(config);
  id.config = std::move(config);
  id.code = {{"version", provenance::version()},
             {"git_commit", provenance::git_commit()},
             {"git_dirty", provenance::git_dirty()}};
  if (provenance::git_dirty() != "false") id.code["executable_fnv1a64"] = executable_hash();
  return id;
}

// ---- RunLog ----

RunLog::RunLog(Journal& journal, std::string run, std::vector<optim::LoggedEvaluation> recorded,
               bool costly_only)
    : journal_(journal),
      run_(std::move(run)),
      recorded_(std::move(recorded)),
      next_seq_(recorded_.size()),
      undecided_(costly_only && recorded_.empty()) {
  for (std::size_t i = 0; i < recorded_.size(); ++i) by_point_[point_key(recorded_[i].x)].push_back(i);
}

std::optional<optim::LoggedEvaluation> RunLog::replay(const optim::Point& x) {
  if (replayed_ == recorded_.size()) return std::nullopt;
  const auto it = by_point_.find(point_key(x));
  if (it == by_point_.end()) return std::nullopt;
  const std::size_t i = it->second.front();
  it->second.pop_front();
  if (it->second.empty()) by_point_.erase(it);
  ++replayed_;
  return recorded_[i];
}

void RunLog::record(const optim::LoggedEvaluation& e) {
  if (!off_) pending_.push_back(e);
}

void RunLog::commit() {
  if (pending_.empty()) return;
  if (undecided_) {  // Journal::Evaluations::kCostly: journal this run's evaluations, or none of them
    undecided_ = false;
    double cost_s = 0.0;
    for (const auto& e : pending_) cost_s += e.cost_s;
    if (cost_s < Journal::kMinJournaledCostS * static_cast<double>(pending_.size())) {
      off_ = true;
      pending_.clear();
      return;
    }
  }
  journal_.append(run_, next_seq_, pending_);
  next_seq_ += pending_.size();
  pending_.clear();
}

// ---- Journal ----

Journal::Journal(const std::string& dir, JournalIdentity identity, Mode mode)
    : file_((fs::path(dir) / kFileName).string()) {
  std::error_code ec;
  const bool exists = fs::exists(file_, ec);
  if (mode == Mode::kFresh || !exists)
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(file_ + suffix, ec);
  db_ = std::make_unique<Database>(file_);
  // A process killed while it created the journal leaves a file without the schema (one transaction):
  // that journal holds nothing yet.
  bool has_schema = false;
  {  // the statement is finalized before the connection may be reopened below (sqlite3_close refuses a
     // connection with a live statement, and the connection would leak)
    const auto schema =
        db_->prepare("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'");
    has_schema = schema->step() && schema->int64(0) > 0;
  }
  resumed_ = mode == Mode::kResume && exists && has_schema;
  if (mode == Mode::kResume && exists && !has_schema) {
    db_.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(file_ + suffix, ec);
    db_ = std::make_unique<Database>(file_);
  }
  if (resumed_)
    check_identity(identity);
  else
    create_schema(identity);
  insert_evaluation_ = db_->prepare(
      "INSERT INTO evaluations(run, seq, x, f_bits, status, error, elapsed_s, cost_s, aux) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  select_evaluations_ = db_->prepare(
      "SELECT x, f_bits, status, error, elapsed_s, cost_s, aux FROM evaluations WHERE run = ? ORDER BY seq");
  select_run_ = db_->prepare("SELECT payload FROM runs WHERE run = ?");
  insert_run_ = db_->prepare("INSERT INTO runs(run, evaluations, finished_utc, payload) VALUES (?, ?, ?, ?)");
  delete_evaluations_ = db_->prepare("DELETE FROM evaluations WHERE run = ?");
  auto count = [&](const char* sql) {
    const auto s = db_->prepare(sql);
    return s->step() ? static_cast<std::size_t>(s->int64(0)) : 0;
  };
  finished_at_open_ = count("SELECT COUNT(*) FROM runs");
  evaluations_at_open_ = count("SELECT COUNT(*) FROM evaluations");
}

void Journal::create_schema(const JournalIdentity& id) {
  db_->exec(
      "BEGIN;"
      "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "CREATE TABLE evaluations(run TEXT NOT NULL, seq INTEGER NOT NULL, x BLOB NOT NULL,"
      " f_bits INTEGER NOT NULL, status INTEGER NOT NULL, error TEXT NOT NULL, elapsed_s REAL NOT NULL,"
      " cost_s REAL NOT NULL, aux BLOB, PRIMARY KEY(run, seq)) WITHOUT ROWID;"
      "CREATE TABLE runs(run TEXT PRIMARY KEY, evaluations INTEGER NOT NULL, finished_utc TEXT NOT NULL,"
      " payload BLOB NOT NULL);");
  const auto put = db_->prepare("INSERT INTO meta(key, value) VALUES (?, ?)");
  for (const auto& [k, v] : std::map<std::string, std::string>{{"format", kFormat},
                                                               {"command", id.command},
                                                               {"config", id.config.dump()},
                                                               {"config_hash", id.config_hash},
                                                               {"code", id.code.dump()},
                                                               {"created_utc", optim::utc_now()}}) {
    put->bind(1, k).bind(2, v);
    put->step();
    put->reset();
  }
  db_->exec("COMMIT");
}

void Journal::check_identity(const JournalIdentity& id) {
  std::map<std::string, std::string> meta;
  try {
    const auto s = db_->prepare("SELECT key, value FROM meta");
    while (s->step()) meta[s->text(0)] = s->text(1);
  } catch (const JournalError& e) {
    throw JournalError("journal '" + file_ + "' cannot be read (" + e.what() +
                       "); pass --overwrite to start again");
  }
  const std::string where = "journal '" + file_ + "'";
  const std::string again = "; resume it with the same command and binary, or start again with --overwrite";
  if (meta["format"] != kFormat)
    throw JournalError(where + " has format '" + meta["format"] + "', this tmdopt writes '" + kFormat + "'" +
                       again);
  if (meta["command"] != id.command)
    throw JournalError(where + " was written by 'tmdopt " + meta["command"] + "', not 'tmdopt " + id.command +
                       "'" + again);
  if (meta["config_hash"] != id.config_hash) {
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(meta["config"]);
    } catch (const nlohmann::json::exception&) {
    }
    throw JournalError(where + " was written by another configuration (" + meta["config_hash"] +
                       ", this one " + id.config_hash +
                       "): " + optim::describe_json_differences(old, id.config) + again);
  }
  nlohmann::json code;
  try {
    code = nlohmann::json::parse(meta["code"]);
  } catch (const nlohmann::json::exception&) {
  }
  if (code != id.code)
    throw JournalError(
        where + " was written by other code: " + optim::describe_json_differences(code, id.code) + again);
}

void Journal::remove(std::unique_ptr<Journal> journal) {
  const std::string file = journal->file_;
  journal.reset();  // closes the connection (SQLite checkpoints and drops -wal and -shm)
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(file + suffix, ec);
}

std::optional<std::string> Journal::finished(const std::string& run) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!asked_.insert(run).second)
    throw JournalError("journal: two runs share the key '" + run + "' (a runner must name each run once)");
  select_run_->bind(1, run);
  std::optional<std::string> payload;
  if (select_run_->step()) payload = select_run_->blob(0);
  select_run_->reset();
  return payload;
}

std::vector<optim::LoggedEvaluation> Journal::evaluations_locked(const std::string& run) {
  std::vector<optim::LoggedEvaluation> out;
  select_evaluations_->bind(1, run);
  while (select_evaluations_->step()) {
    optim::LoggedEvaluation e;
    e.x = doubles_of(select_evaluations_->blob(0));
    e.f = std::bit_cast<double>(select_evaluations_->int64(1));
    e.status = static_cast<optim::EvalStatus>(select_evaluations_->int64(2));
    e.error = select_evaluations_->text(3);
    e.elapsed_s = select_evaluations_->real(4);
    e.cost_s = select_evaluations_->real(5);
    e.aux = doubles_of(select_evaluations_->blob(6));
    out.push_back(std::move(e));
  }
  select_evaluations_->reset();
  return out;
}

std::vector<optim::LoggedEvaluation> Journal::evaluations(const std::string& run) {
  std::lock_guard<std::mutex> lock(mutex_);
  return evaluations_locked(run);
}

std::unique_ptr<RunLog> Journal::begin_run(const std::string& run, Evaluations which) {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::unique_ptr<RunLog>(
      new RunLog(*this, run, evaluations_locked(run), which == Evaluations::kCostly));
}

void Journal::append(const std::string& run, std::uint64_t first_seq,
                     const std::vector<optim::LoggedEvaluation>& es) {
  std::lock_guard<std::mutex> lock(mutex_);
  db_->exec("BEGIN IMMEDIATE");
  try {
    std::uint64_t seq = first_seq;
    for (const auto& e : es) {
      insert_evaluation_->bind(1, run)
          .bind(2, static_cast<std::int64_t>(seq++))
          .bind_blob(3, e.x.data(), e.x.size() * sizeof(double))
          .bind(4, std::bit_cast<std::int64_t>(e.f))
          .bind(5, static_cast<std::int64_t>(e.status))
          .bind(6, e.error)
          .bind(7, e.elapsed_s)
          .bind(8, e.cost_s)
          .bind_blob(9, e.aux.data(), e.aux.size() * sizeof(double));
      insert_evaluation_->step();
      insert_evaluation_->reset();
    }
    db_->exec("COMMIT");
  } catch (...) {
    insert_evaluation_->reset();
    db_->exec("ROLLBACK");
    throw;
  }
}

void Journal::finish_run(RunLog& log, const std::string& payload, bool keep_evaluations) {
  log.commit();
  if (log.replayed() != log.recorded())
    throw JournalError("journal '" + file_ + "': run '" + log.run() +
                       "': " + std::to_string(log.recorded() - log.replayed()) + " of its " +
                       std::to_string(log.recorded()) +
                       " recorded evaluations were never asked for when it was replayed (the optimiser "
                       "asked other points: the journal does not describe this code's run); start again "
                       "with --overwrite");
  insert_finished(log.run(), log.next_seq_, payload, keep_evaluations);
}

void Journal::record_finished(const std::string& run, const std::string& payload) {
  insert_finished(run, 0, payload, /*keep_evaluations=*/false);
}

void Journal::insert_finished(const std::string& run, std::uint64_t evaluations, const std::string& payload,
                              bool keep_evaluations) {
  std::lock_guard<std::mutex> lock(mutex_);
  db_->exec("BEGIN IMMEDIATE");
  try {
    insert_run_->bind(1, run)
        .bind(2, static_cast<std::int64_t>(evaluations))
        .bind(3, optim::utc_now())
        .bind_blob(4, payload.data(), payload.size());
    insert_run_->step();
    insert_run_->reset();
    if (!keep_evaluations) {
      delete_evaluations_->bind(1, run);
      delete_evaluations_->step();
      delete_evaluations_->reset();
    }
    db_->exec("COMMIT");
  } catch (...) {
    insert_run_->reset();
    delete_evaluations_->reset();
    db_->exec("ROLLBACK");
    throw;
  }
}

}  // namespace tmdopt::journal
