#pragma once
// What the two exporters of bbob runs (coco_export.cpp, ioh_export.cpp) do alike: walk the runs folder by
// folder and function by function (each function's runs grouped by dimension, as bbob_runs_of gives
// them), and write each data file atomically into a folder made on demand.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "experiment/run_history.hpp"

namespace tmdopt::experiment {

/// One optimiser's runs on one bbob function, as an exporter writes them.
struct BbobFunctionRuns {
  std::string optimizer;
  std::string folder;                    ///< the optimiser's folder name (and algorithm name) in the export
  std::filesystem::path root;            ///< <dir>/<folder>
  int function = 0;                      ///< the bbob function id
  BbobRunsByFunction::mapped_type dims;  ///< dimension → runs (pointers into the caller's runs)
};

/// For each (optimizer, folder) of `folders` in order, each bbob function the optimiser ran, by increasing
/// id (runs on other suites are skipped).
std::vector<BbobFunctionRuns> bbob_function_runs(
    const std::vector<RunHistory>& runs, const std::string& dir,
    const std::vector<std::pair<std::string, std::string>>& folders);

/// Writes `text` to `path` atomically, making its folder first, and appends `path` to `written`.
void write_data_file(const std::string& path, const std::string& text, std::vector<std::string>& written);

}  // namespace tmdopt::experiment
