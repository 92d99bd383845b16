// tmdopt — benchmarking gradient-free optimisers on the vehicle–bridge–TMD design problem.
// CLI11 (Debian libcli11-dev) parses the command line: subcommands, typed options and --help come free.
#include <cctype>
#include <exception>
#include <iostream>
#include <string>

#include "app/commands.hpp"
#include "optim/harness.hpp"
#include "optim/signal_cleanup.hpp"
#include "provenance/provenance.hpp"

namespace {
/// The command line that resumes this one: the same words, shell-quoted where needed, with --resume
/// (and without --overwrite, which the first run has done already).
std::string resume_command(int argc, char** argv) {
  std::string line;
  bool has_resume = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--overwrite") continue;
    has_resume = has_resume || a == "--resume";
    bool plain = !a.empty();
    for (char c : a)
      plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                        std::string("-_./=:,+@%").find(c) != std::string::npos);
    std::string q = "'";
    for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += (i == 0 ? "" : " ") + (plain ? a : q + "'");
  }
  return has_resume ? line : line + " --resume";
}
}  // namespace

int main(int argc, char** argv) {
  tmdopt::provenance::mark_process_start();
  // Ctrl-C or kill: temp files removed, plotting children stopped, then the signal's own exit status.
  tmdopt::optim::install_signal_cleanup();
  CLI::App app{"tmdopt: black-box optimisers on TMD design problems (Liu, Li & Yu, PLOS ONE 2019)"};
  app.set_version_flag("--version", tmdopt::provenance::version_line(), "print the version and git commit");
  app.require_subcommand(1);
  tmdopt::app::add_list_command(app);
  tmdopt::app::add_optimize_command(app);
  tmdopt::app::add_evaluate_command(app);
  tmdopt::app::add_modal_command(app);
  tmdopt::app::add_static_command(app);
  tmdopt::app::add_suite_command(app);
  tmdopt::app::add_simulate_command(app);
  tmdopt::app::add_convergence_command(app);
  tmdopt::app::add_study_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help: CLI11 prints the help on stdout, exit 0
  } catch (const CLI::ParseError& e) {
    // Unknown flag, missing required option, bad value: CLI11's message names the option; an unknown
    // command leaves only "A subcommand is required", so name what was given instead.
    std::cerr << "tmdopt: error: " << e.what();
    if (app.get_subcommands().empty() && !app.remaining().empty())
      std::cerr << " (got '" << app.remaining().front() << "'; see tmdopt --help)";
    std::cerr << "\n";
    return 2;
  } catch (const tmdopt::optim::StopRequested& e) {
    // A graceful stop (suite, study): the evaluations in flight have finished and the journal is
    // committed; the folder keeps every finished run, its manifest stays "running".
    std::cerr << "tmdopt: " << e.what()
              << ": every finished run and every computed evaluation is in the journal; resume with:\n  "
              << resume_command(argc, argv) << "\n";
    return 128 + e.signal();
  } catch (const std::exception& e) {
    std::cerr << "tmdopt: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
