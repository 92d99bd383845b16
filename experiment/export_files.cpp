#include "experiment/export_files.hpp"

#include "optim/json_io.hpp"

namespace tmdopt::experiment {

std::vector<BbobFunctionRuns> bbob_function_runs(
    const std::vector<RunHistory>& runs, const std::string& dir,
    const std::vector<std::pair<std::string, std::string>>& folders) {
  std::vector<BbobFunctionRuns> out;
  for (const auto& [optimizer, folder] : folders) {
    const std::filesystem::path root = std::filesystem::path(dir) / folder;
    for (auto& [f, dims] : bbob_runs_of(runs, optimizer))  // function → dimension → runs
      out.push_back({optimizer, folder, root, f, std::move(dims)});
  }
  return out;
}

void write_data_file(const std::string& path, const std::string& text, std::vector<std::string>& written) {
  optim::ensure_writable_directory(std::filesystem::path(path).parent_path().string());
  optim::write_text_atomic(path, text);
  written.push_back(path);
}

}  // namespace tmdopt::experiment
