#pragma once
// The journal of a suite or a study (tmdopt suite|study; --resume continues from it): DIR/journal.sqlite,
// an SQLite database in WAL mode holding
//   meta         what wrote it: the command, the resolved configuration (threads left out: they change no
//                result) and its hash, and the code (version, git commit, whether the tree was dirty, and
//                then the executable's FNV-1a hash);
//   evaluations  every computed evaluation of every run (a suite: of the runs whose evaluations are costly,
//                Evaluations::kCostly), in the harness's record order: run, sequence number, point, value
//                (its bit pattern: NaN and inf exactly), status, error, trace time, cost in seconds, and the
//                runner's aux values;
//   runs         every finished run: its key and its runner's payload (the study: the Result,
//                result_codec.hpp; a suite: the run as the campaign keeps it, experiment/run_codec.hpp).
// Each batch of evaluations is one transaction, committed before the batch's values reach the optimiser
// (so before they are counted anywhere); a finished run is one transaction too, after its output files.
// A process killed at any moment leaves the journal as of its last commit (WAL commits are atomic).
//
// Resume: a finished run is restored from its recorded result (not recomputed: its values, trace and
// recorded costs are the first run's); an unfinished run is replayed — its optimiser is run again from its
// seed, asks the same points, and its RunLog answers them from the journal without computing — and goes
// on where the journal ends. A journal written by another command, configuration or code is refused
// naming what differs.
//
// Thread-safe: runs on several threads share one Journal (a mutex around the connection); each run has its
// own RunLog, used by its harness's thread only. Keys are the runners' (e.g. "12|sphere:dim=2|ps|seed 3"):
// they must name a run the same way in every process, whatever the thread count. The process that gathers
// the results (rank 0 under MPI) is the journal's only writer.

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "journal/sqlite_db.hpp"
#include "optim/evaluation_log.hpp"

namespace tmdopt::journal {

/// What a journal must match to be resumed.
struct JournalIdentity {
  std::string command;      ///< "suite", "study"
  nlohmann::json config;    ///< the resolved configuration, without a top-level "threads"
  std::string config_hash;  ///< provenance::config_hash(config)
  nlohmann::json code;      ///< {"version", "git_commit", "git_dirty"[, "executable_fnv1a64"]}
};

/// The identity of this process's `command` on `config` (its "threads" key is dropped). The executable's
/// hash is part of the code only when the tree it was built from had uncommitted changes (or git was
/// unknown): then the commit alone does not say which code ran.
JournalIdentity journal_identity(const std::string& command, nlohmann::json config);

class Journal;

/// One run's log (optim/evaluation_log.hpp): replays the run's recorded evaluations, records the new ones.
class RunLog : public optim::EvaluationLog {
 public:
  std::optional<optim::LoggedEvaluation> replay(const optim::Point& x) override;
  void record(const optim::LoggedEvaluation& e) override;
  void commit() override;

  const std::string& run() const { return run_; }
  std::size_t recorded() const { return recorded_.size(); }  ///< evaluations found in the journal
  std::size_t replayed() const { return replayed_; }         ///< of those, answered so far

 private:
  friend class Journal;
  RunLog(Journal& journal, std::string run, std::vector<optim::LoggedEvaluation> recorded, bool costly_only);

  Journal& journal_;
  std::string run_;
  std::vector<optim::LoggedEvaluation> recorded_;
  std::map<std::string, std::deque<std::size_t>> by_point_;  ///< x's bytes → its recorded computations
  std::size_t replayed_ = 0;
  std::vector<optim::LoggedEvaluation> pending_;  ///< recorded since the last commit
  std::uint64_t next_seq_ = 0;
  bool undecided_ = false;  ///< Evaluations::kCostly before the first commit
  bool off_ = false;        ///< decided: this run's evaluations are not journaled
};

class Journal {
 public:
  static constexpr const char* kFileName = "journal.sqlite";
  enum class Mode {
    kFresh,   ///< start a new journal (an old one in the folder is removed)
    kResume,  ///< continue the folder's journal (a new one when there is none)
  };

  /// Opens DIR/journal.sqlite. Throws JournalError naming what differs when resuming a journal of
  /// another command, configuration or code.
  Journal(const std::string& dir, JournalIdentity identity, Mode mode);
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// True when an existing journal was opened (kResume and the file was there).
  bool resumed() const { return resumed_; }
  /// Finished runs and recorded evaluations found when the journal was opened.
  std::size_t finished_at_open() const { return finished_at_open_; }
  std::size_t evaluations_at_open() const { return evaluations_at_open_; }
  const std::string& file() const { return file_; }
  /// Closes the journal and deletes its files (the run completed).
  static void remove(std::unique_ptr<Journal> journal);

  /// The recorded result of `run` when it finished, else nullopt. The first question about a key: each
  /// run's key may be asked once per process (a second run with the same key is an error).
  std::optional<std::string> finished(const std::string& run);
  /// Which evaluations a run's log journals.
  enum class Evaluations {
    kAll,  ///< every one (the study: its figures are rebuilt from a finished run's evaluations)
    /// only when they are worth it: a run whose first committed batch cost less than
    /// kMinJournaledCostS per evaluation (mean of the problem's own cost_s) journals none of its
    /// evaluations — on resume an interrupted run is computed again from its seed, which gives the same
    /// values faster than reading them back (a bbob evaluation is ~1 µs, a journal row ~10 µs and ~100
    /// bytes per variable-sized point). The decision is made once per run, before anything of it is
    /// written, so a run's journaled evaluations are always its first ones.
    kCostly,
  };
  /// Mean seconds per evaluation from which Evaluations::kCostly journals a run's evaluations.
  static constexpr double kMinJournaledCostS = 1e-3;
  /// The log of an unfinished run (its recorded evaluations, if any, ready to be replayed). A run that
  /// has recorded evaluations keeps journaling them, whatever `which`.
  std::unique_ptr<RunLog> begin_run(const std::string& run, Evaluations which = Evaluations::kAll);
  /// Commits the run's last evaluations and records it as finished with `payload` (its encoded result);
  /// with keep_evaluations false its evaluation rows are dropped (the payload holds what the runner needs).
  /// Throws JournalError when recorded evaluations of the run were never asked for on replay (the optimiser
  /// asked other points: the journal does not describe this code's run).
  void finish_run(RunLog& log, const std::string& payload, bool keep_evaluations);
  /// Records `run` as finished with `payload` when it was computed where this journal kept no log of it
  /// (another rank of an MPI job): any evaluations an earlier process journaled for it are dropped.
  void record_finished(const std::string& run, const std::string& payload);
  /// A run's recorded evaluations in record order (kept by finish_run with keep_evaluations).
  std::vector<optim::LoggedEvaluation> evaluations(const std::string& run);

 private:
  friend class RunLog;
  void append(const std::string& run, std::uint64_t first_seq,
              const std::vector<optim::LoggedEvaluation>& es);
  std::vector<optim::LoggedEvaluation> evaluations_locked(const std::string& run);
  void insert_finished(const std::string& run, std::uint64_t evaluations, const std::string& payload,
                       bool keep_evaluations);
  void create_schema(const JournalIdentity& id);
  void check_identity(const JournalIdentity& id);

  std::mutex mutex_;
  std::string file_;
  std::unique_ptr<Database> db_;
  std::unique_ptr<Statement> insert_evaluation_, select_evaluations_, select_run_, insert_run_,
      delete_evaluations_;
  std::set<std::string> asked_;
  bool resumed_ = false;
  std::size_t finished_at_open_ = 0;
  std::size_t evaluations_at_open_ = 0;
};

}  // namespace tmdopt::journal
