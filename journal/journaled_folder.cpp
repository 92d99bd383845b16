#include "journal/journaled_folder.hpp"

#include <filesystem>
#include <ostream>

#include "base/json_text.hpp"
#include "optim/json_io.hpp"
#include "optim/types.hpp"

namespace tmdopt::journal {

void JournaledFolder::finish(const nlohmann::json& summary) {
  dir.finish(summary);
  if (journal) Journal::remove(std::move(journal));
}

void check_resume_flags(bool resume, bool overwrite) {
  if (resume && overwrite)
    throw optim::InvalidOption(
        "--resume and --overwrite exclude each other (continue the folder's run, or "
        "replace it)");
}

void check_resume_ranks(const std::string& command, bool resume, unsigned ranks) {
  if (resume && ranks > 1)
    throw optim::InvalidOption("--resume of a " + command +
                               " needs one process: under mpirun it keeps no journal (got " +
                               std::to_string(ranks) +
                               " processes), so the folder of a run under mpirun has none to continue; run "
                               "it again with --overwrite, or resume as one process (`tmdopt " +
                               command +
                               " ... --resume`) a folder that one process journaled (a suite "
                               "keeps its journal and resumes under mpirun too)");
}

JournaledFolder open_journaled_folder(const std::string& dir, const std::string& command,
                                      const nlohmann::json& manifest_config, bool resume, bool overwrite,
                                      std::ostream& log) {
  check_resume_flags(resume, overwrite);
  optim::OutputDir out = optim::OutputDir::claim(dir, command, manifest_config, overwrite);
  const bool has_journal = std::filesystem::exists(std::filesystem::path(dir) / Journal::kFileName);
  if (!resume && !overwrite && has_journal && out.previous() == optim::OutputDir::Previous::kSameConfig &&
      out.previous_state() == "running")
    throw optim::OutputError("output folder '" + base::echo_text(dir) + "' holds an interrupted '" + command +
                             "' run of this configuration (its journal: " + Journal::kFileName +
                             "); continue it with --resume, or start again with --overwrite");
  auto journal = std::make_unique<Journal>(dir, journal_identity(command, manifest_config),
                                           resume ? Journal::Mode::kResume : Journal::Mode::kFresh);
  if (resume) {
    if (journal->resumed())
      log << "tmdopt: resuming from " << journal->file() << ": " << journal->finished_at_open()
          << " finished runs to restore, " << journal->evaluations_at_open() << " recorded evaluations\n";
    else
      log << "tmdopt: --resume: no journal in '" << dir << "', starting from the beginning\n";
  }
  return {std::move(out), std::move(journal)};
}

}  // namespace tmdopt::journal
