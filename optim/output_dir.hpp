#pragma once
// An output folder owned by one run at a time, and by one configuration.
//
// claim() takes an exclusive flock(2) on DIR/.tmdopt.lock for as long as the OutputDir lives (a second
// tmdopt into the same folder is refused at once, naming the holder's pid), then reads DIR/manifest.json,
// the record of the run that wrote the folder: command, a hash of its configuration, the configuration
// itself, and its state ("running" until finish(), then "complete"). A different configuration (or
// command) into a used folder is refused unless `overwrite`, so that summary.json never silently mixes
// with runs/ of another budget; the same configuration may rerun there (a killed run's folder is reused).
// A folder without a manifest that holds files (from before manifests) is taken over, and says so.
// With the lock held, claim() removes the temp files a killed writer left (write_*_atomic's
// ".NAME.tmp-XXXXXX", optim/json_io.hpp): no run writes there but the one holding the lock.
// Issue 12 (journals, resume) builds on this: the manifest is where a run's identity lives.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace tmdopt::optim {

/// Now in ISO 8601 UTC, "2026-12-17T21:14:20Z" (the manifest's and the journal's time stamps).
std::string utc_now();

/// 64-bit FNV-1a of the canonical (sorted-key, compact) dump of `config`, as 16 hex digits.
std::string config_hash(const nlohmann::json& config);

/// Removes every write_*_atomic temp file (".NAME.tmp-" + 6 characters) under `dir`, recursively; other
/// files are left alone. Call only with the folder's lock held.
void remove_stale_temp_files(const std::string& dir);

class OutputDir {
 public:
  /// What claim() found in the folder.
  enum class Previous { kNone, kSameConfig, kReplaced, kUnmanaged };

  /// Creates `dir` if needed, locks it, checks and writes the manifest. Throws OutputError naming the
  /// folder: in use by another run, or used by another configuration (with the hashes and "--overwrite").
  static OutputDir claim(const std::string& dir, const std::string& command, const nlohmann::json& config,
                         bool overwrite);
  OutputDir(OutputDir&& other) noexcept;
  OutputDir& operator=(OutputDir&&) = delete;
  OutputDir(const OutputDir&) = delete;
  ~OutputDir();  ///< releases the lock (the manifest stays "running" unless finish() was called)

  /// Marks the manifest "complete" (with the given summary figures, e.g. failed-evaluation counts).
  void finish(const nlohmann::json& summary = nlohmann::json::object());
  const std::string& dir() const { return dir_; }
  Previous previous() const { return previous_; }
  /// The state the folder's manifest had before this claim: "running" (a run that never finished: it was
  /// killed or stopped — the lock rules out one still going), "complete", or "" (no manifest).
  const std::string& previous_state() const { return previous_state_; }
  const std::string& hash() const { return hash_; }

 private:
  OutputDir(std::string dir, int lock_fd, nlohmann::json manifest, Previous previous);
  std::string manifest_path() const;

  std::string dir_;
  int lock_fd_ = -1;
  nlohmann::json manifest_;
  Previous previous_ = Previous::kNone;
  std::string previous_state_;
  std::string hash_;
};

}  // namespace tmdopt::optim
