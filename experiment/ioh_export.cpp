#include "experiment/ioh_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "base/json_text.hpp"
#include "experiment/bbob_suite.hpp"
#include "experiment/export_files.hpp"
#include "experiment/strict_data.hpp"
#include "optim/campaign.hpp"
#include "optim/json_io.hpp"
#include "optim/result.hpp"
#include "optim/types.hpp"

namespace tmdopt::experiment {

namespace {
namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  return optim::read_text_file(p.string(), "ioh");
}
}  // namespace

std::vector<std::string> write_ioh(const std::vector<RunHistory>& runs, const std::string& dir,
                                   const std::vector<std::pair<std::string, std::string>>& folders) {
  std::vector<std::string> written;
  for (const auto& [optimizer, folder, root, f, dims] : bbob_function_runs(runs, dir, folders)) {
    const std::string name = bbob_function_name(f);
    const std::string data_dir = "data_f" + std::to_string(f) + "_" + name;
    nlohmann::json scenarios = nlohmann::json::array();
    for (const auto& [d, list] : dims) {
      const std::string rel =
          data_dir + "/IOHprofiler_f" + std::to_string(f) + "_DIM" + std::to_string(d) + ".dat";
      std::string dat;
      nlohmann::json jruns = nlohmann::json::array();
      for (const RunHistory* h : list) {
        const double fopt = *h->f_opt;
        dat += "evaluations raw_y\n";
        char buf[64];
        for (const Step& s : h->steps) {
          std::snprintf(buf, sizeof buf, "%lu %.16e\n", static_cast<unsigned long>(s.evaluation),
                        s.best_f - fopt);
          dat += buf;
        }
        if (h->steps.empty() || h->steps.back().evaluation < h->evaluations) {  // the closing row
          std::snprintf(buf, sizeof buf, "%lu %.16e\n", static_cast<unsigned long>(h->evaluations),
                        h->best_f - fopt);
          dat += buf;
        }
        const std::uint64_t best_at = h->steps.empty() ? 0 : h->steps.back().evaluation;
        jruns.push_back({{"instance", h->instance},
                         {"evals", h->evaluations},
                         {"best",
                          {{"evals", best_at},
                           {"y", optim::json_number(h->best_f - fopt)},
                           {"x", nlohmann::json::array()}}}});
      }
      write_data_file((root / rel).string(), dat, written);
      scenarios.push_back({{"dimension", d}, {"path", rel}, {"runs", jruns}});
    }
    const nlohmann::json meta = {{"version", "0.3.5"},
                                 {"suite", "BBOB"},
                                 {"function_id", f},
                                 {"function_name", name},
                                 {"maximization", false},
                                 {"algorithm", {{"name", folder}, {"info", "tmdopt optimizer " + optimizer}}},
                                 {"attributes", nlohmann::json::array({"evaluations", "raw_y"})},
                                 {"scenarios", scenarios}};
    const std::string meta_path =
        (root / ("IOHprofiler_f" + std::to_string(f) + "_" + name + ".json")).string();
    optim::write_json_atomic(meta_path, meta);
    written.push_back(meta_path);
  }
  return written;
}

namespace {
/// j[key] as a count: a non-negative integer up to `max` (nlohmann's get<int>() of 1e300 or of -1 would
/// cast out of range or wrap).
std::uint64_t count_in(const nlohmann::json& j, const char* key, const fs::path& file, double max) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_number_integer() || v.get<double>() < 0 || v.get<double>() > max)
    throw optim::InvalidInput("ioh: " + file.string() + ": '" + key + "' must be an integer in [0, " +
                              optim::format_number(max) + "], got " + base::echo(v));
  return v.get<std::uint64_t>();
}
}  // namespace

std::vector<RunHistory> read_ioh(const std::string& algorithm_dir) {
  std::vector<fs::path> metas;
  for (const auto& e : fs::directory_iterator(algorithm_dir))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        e.path().filename().string().rfind("IOHprofiler_f", 0) == 0)
      metas.push_back(e.path());
  std::sort(metas.begin(), metas.end());
  std::vector<RunHistory> out;
  for (const auto& meta_path : metas) {
    nlohmann::json meta;
    try {
      meta = base::parse_json_text(read_text(meta_path), "ioh: " + meta_path.string());
      const int f = static_cast<int>(count_in(meta, "function_id", meta_path, 1e6));
      for (const auto& sc : meta.at("scenarios")) {
        const fs::path dat = data_file_in(meta_path.parent_path(), sc.at("path").get<std::string>(),
                                          "ioh: " + meta_path.string());
        std::istringstream in(read_text(dat));
        std::vector<std::vector<Step>> steps;
        std::string line;
        while (std::getline(in, line)) {
          if (line.empty()) continue;
          if (line.rfind("evaluations", 0) == 0) {
            steps.emplace_back();
            continue;
          }
          if (steps.empty())
            throw optim::InvalidInput("ioh: " + dat.string() + ": data before the first header line");
          std::istringstream fields(line);
          std::string e, y, extra;
          if (!(fields >> e >> y) || (fields >> extra))
            throw optim::InvalidInput("ioh: " + dat.string() + ": bad row '" + base::echo_text(line) +
                                      "' (expected: evaluations raw_y)");
          const std::string where = "ioh: " + dat.string();
          steps.back().push_back(
              {data_count(e, where, kMaxDataCount, /*allow_real=*/true), data_real(y, where)});
        }
        const auto& jruns = sc.at("runs");
        if (jruns.size() != steps.size())
          throw optim::InvalidInput("ioh: " + meta_path.string() + " lists " + std::to_string(jruns.size()) +
                                    " runs, " + dat.string() + " holds " + std::to_string(steps.size()));
        for (std::size_t r = 0; r < jruns.size(); ++r) {
          RunHistory h;
          h.optimizer = meta.at("algorithm").at("name").get<std::string>();
          h.suite = "bbob";
          h.function = std::to_string(f);
          h.function_id = f;
          h.dimension = count_in(sc, "dimension", meta_path, 1e6);
          h.instance = count_in(jruns[r], "instance", meta_path, kMaxDataCount);
          h.evaluations = count_in(jruns[r], "evals", meta_path, kMaxDataCount);
          h.budget = h.evaluations;
          h.f_opt = 0.0;
          h.steps = std::move(steps[r]);
          h.best_f = h.steps.empty() ? std::numeric_limits<double>::infinity() : h.steps.back().best_f;
          out.push_back(std::move(h));
        }
      }
    } catch (const nlohmann::json::exception& e) {
      throw optim::InvalidInput("ioh: " + meta_path.string() + ": " + e.what());
    }
  }
  return out;
}

}  // namespace tmdopt::experiment
