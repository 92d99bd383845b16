#pragma once
// An output folder with its journal, as `tmdopt suite` and `tmdopt study` open it (after --resume and
// --overwrite): the folder is claimed first (optim/output_dir.hpp: the lock refuses a second process, the
// manifest another configuration), then
//   --resume     continues the folder's journal (refused, naming what differs, when another configuration
//                or code wrote it; a new journal when there is none);
//   --overwrite  starts a new journal;
//   neither      starts a new journal when the folder's last run completed, and refuses a folder whose
//                last run was interrupted (it names --resume and --overwrite): work is never thrown away
//                silently.
// A completed run removes its journal (finish()).

#include <iosfwd>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "journal/journal.hpp"
#include "optim/output_dir.hpp"

namespace tmdopt::journal {

struct JournaledFolder {
  optim::OutputDir dir;
  std::unique_ptr<Journal> journal;

  /// The run completed: the manifest says so (optim::OutputDir::finish) and the journal is removed — the
  /// outputs now hold everything it did, and a completed folder (results/study) carries no database.
  void finish(const nlohmann::json& summary = nlohmann::json::object());
};

/// Throws InvalidOption when both are given (called first, before anything is printed or claimed).
void check_resume_flags(bool resume, bool overwrite);
/// Throws InvalidOption when `resume` is asked of `command` (the study) running on `ranks` > 1 processes:
/// a study keeps no journal under mpirun (its runs' evaluations are computed on ranks other than the one
/// that would journal them), so the message says what works instead. A suite journals under mpirun (its
/// finished runs reach rank 0 in parts) and does not call this.
void check_resume_ranks(const std::string& command, bool resume, unsigned ranks);

/// `manifest_config` is what the manifest records (the command's configuration); the journal's identity
/// is the same without "threads". Says on `log` what a resume found. Throws OutputError / JournalError.
JournaledFolder open_journaled_folder(const std::string& dir, const std::string& command,
                                      const nlohmann::json& manifest_config, bool resume, bool overwrite,
                                      std::ostream& log);

}  // namespace tmdopt::journal
