#include "experiment/coco_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "base/json_text.hpp"
#include "experiment/export_files.hpp"
#include "experiment/strict_data.hpp"
#include "optim/campaign.hpp"
#include "optim/json_io.hpp"
#include "optim/types.hpp"

namespace tmdopt::experiment {

namespace {
namespace fs = std::filesystem;

// logger_bbob.c: infinite and NaN values are logged as these numbers
constexpr double kLoggedForInfinite = 3e21;
constexpr double kLoggedForNan = 2e21;

double logged(double v) {
  return std::isnan(v) ? kLoggedForNan : std::isinf(v) ? kLoggedForInfinite : v;
}

std::string header_line(double f_opt) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%% f evaluations | g evaluations | best noise-free fitness - Fopt (%13.12e) + sum g_i+ | "
                "measured fitness | best measured fitness or single-digit g-values | x1 | x2...\n",
                f_opt);
  return buf;
}

std::string row(std::uint64_t evaluations, double best_delta, double f, double best_f) {
  char buf[160];
  // Δf with 17 significant digits (COCO's logger writes %+10.9e): cocopp reads the printed Δf, and 10 digits
  // can round a value just above a target onto it (bbob f5, whose Δf on the box boundary is 10 + a few
  // ulp, printed 1.000000000e+01: cocopp counted a hit that never happened)
  std::snprintf(buf, sizeof buf, "%lu %lu %+.16e %+10.9e %+10.9e\n", static_cast<unsigned long>(evaluations),
                0ul, best_delta, logged(f), logged(best_f));
  return buf;
}

std::string read_text(const fs::path& p) {
  return optim::read_text_file(p.string(), "coco");
}

/// Splits a data file into runs: each starts at a header line ("% f evaluations ..."); rows are the
/// whitespace-separated numbers of the other non-empty, non-comment lines.
std::vector<std::vector<std::vector<double>>> data_runs(const fs::path& p) {
  std::vector<std::vector<std::vector<double>>> runs;
  std::istringstream in(read_text(p));
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    if (line[0] == '%') {
      if (line.find("f evaluations") != std::string::npos ||
          line.find("function evaluation") != std::string::npos)
        runs.emplace_back();
      continue;
    }
    if (runs.empty())
      throw optim::InvalidInput("coco: " + p.string() + ":" + std::to_string(n) +
                                ": data before the first header line");
    std::istringstream fields(line);
    std::vector<double> r;
    std::string t;
    while (fields >> t) r.push_back(data_real(t, "coco: " + p.string() + ":" + std::to_string(n)));
    if (r.size() < 5)
      throw optim::InvalidInput("coco: " + p.string() + ":" + std::to_string(n) + ": fewer than 5 columns");
    runs.back().push_back(std::move(r));
  }
  return runs;
}

/// A data row's evaluation count (column 1): a whole number in [0, 2^53], not a real cast blindly.
std::uint64_t evaluations_of(double v, const fs::path& p) {
  if (!(v >= 0 && v <= kMaxDataCount && v == std::floor(v)))
    throw optim::InvalidInput("coco: " + p.string() + ": evaluation count " + optim::format_number(v) +
                              " is not a whole number in [0, 2^53]");
  return static_cast<std::uint64_t>(v);
}
}  // namespace

std::vector<std::string> write_coco(const std::vector<RunHistory>& runs, const std::string& dir,
                                    const std::vector<std::pair<std::string, std::string>>& folders) {
  std::vector<std::string> written;
  for (const auto& [optimizer, folder, root, f, dims] : bbob_function_runs(runs, dir, folders)) {
    const std::uint64_t first = dims.begin()->second.front()->instance;
    const std::string suffix = "_i" + std::to_string(first);
    std::string info;
    for (const auto& [d, list] : dims) {
      const std::string stem = "data_f" + std::to_string(f) + "/bbobexp_f" + std::to_string(f) + "_DIM" +
                               std::to_string(d) + suffix;
      if (!info.empty()) info += "\n";
      info += "suite = 'bbob', funcId = " + std::to_string(f) + ", DIM = " + std::to_string(d) +
              ", Precision = 1.000e-08, algId = '" + folder +
              "', coco_version = '', logger = 'bbob', data_format = 'bbob-new2'\n";
      info += "% tmdopt optimizer " + optimizer + "\n";
      info += stem + ".dat";
      std::string dat, tdat, rdat;
      for (const RunHistory* h : list) {
        const double fopt = *h->f_opt;
        char entry[64];
        std::snprintf(entry, sizeof entry, ", %lu:%lu|%.1e", static_cast<unsigned long>(h->instance),
                      static_cast<unsigned long>(h->evaluations), h->best_f - fopt);
        info += entry;
        dat += header_line(fopt);
        tdat += header_line(fopt);
        rdat += header_line(fopt);
        for (const Step& s : h->steps) dat += row(s.evaluation, s.best_f - fopt, s.best_f, s.best_f);
        const auto triggers = coco_evaluation_triggers(h->evaluations, h->dimension);
        for (const Sample& s : h->samples) {
          // the logger's closing row (the last evaluation, when no trigger wrote it) logs the best f
          const bool closing = !std::binary_search(triggers.begin(), triggers.end(), s.evaluation);
          tdat += row(s.evaluation, s.best_f - fopt, closing ? s.best_f : s.f, s.best_f);
        }
      }
      const std::pair<const char*, const std::string*> files[] = {
          {".dat", &dat}, {".tdat", &tdat}, {".rdat", &rdat}};
      for (const auto& [ext, text] : files) write_data_file((root / (stem + ext)).string(), *text, written);
    }
    const std::string info_path = (root / ("bbobexp_f" + std::to_string(f) + suffix + ".info")).string();
    optim::write_text_atomic(info_path, info + "\n");
    written.push_back(info_path);
  }
  return written;
}

std::vector<RunHistory> read_coco(const std::string& algorithm_dir) {
  std::vector<RunHistory> out;
  std::vector<fs::path> infos;
  for (const auto& e : fs::recursive_directory_iterator(algorithm_dir))
    if (e.is_regular_file() && e.path().extension() == ".info") infos.push_back(e.path());
  std::sort(infos.begin(), infos.end());
  // Compiled once (std::regex construction costs far more than reading a small .info file).
  static const std::regex header_re(R"(funcId\s*=\s*(\d+).*DIM\s*=\s*(\d+).*algId\s*=\s*'([^']*)')");
  static const std::regex entry_re(R"(^\s*(\d+):(\d+)\|(\S+)\s*$)");
  for (const auto& info : infos) {
    std::istringstream in(read_text(info));
    std::string line;
    int f = 0;
    std::size_t d = 0;
    std::string alg;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      ++n;
      const std::string where = info.string() + ":" + std::to_string(n);
      if (line.empty() || line[0] == '%') continue;
      std::smatch m;
      if (std::regex_search(line, m, header_re)) {
        f = static_cast<int>(data_count(m[1], where + ": funcId", 1e6));
        d = data_count(m[2], where + ": DIM", 1e6);
        alg = m[3];
        if (f == 0) throw optim::InvalidInput("coco: " + where + ": funcId 0 (functions count from 1)");
        continue;
      }
      if (f == 0) throw optim::InvalidInput("coco: " + where + ": data line before a header line");
      std::vector<std::string> parts;
      std::stringstream items(line);
      std::string item;
      while (std::getline(items, item, ',')) parts.push_back(item);
      const fs::path dat = data_file_in(info.parent_path(), parts.at(0), "coco: " + where);
      const fs::path tdat = data_file_in(
          info.parent_path(), fs::path(parts.at(0)).replace_extension(".tdat").string(), "coco: " + where);
      const auto dat_runs = data_runs(dat);
      const auto tdat_runs = data_runs(tdat);
      if (dat_runs.size() != parts.size() - 1 || tdat_runs.size() != parts.size() - 1)
        throw optim::InvalidInput("coco: " + where + ": " + std::to_string(parts.size() - 1) +
                                  " runs listed, " + std::to_string(dat_runs.size()) + " in " + dat.string());
      for (std::size_t r = 1; r < parts.size(); ++r) {
        std::smatch e;
        if (!std::regex_match(parts[r], e, entry_re))
          throw optim::InvalidInput("coco: " + where + ": run entry '" + base::echo_text(parts[r]) +
                                    "' is not instance:evaluations|value");
        RunHistory h;
        h.optimizer = alg;
        h.suite = "bbob";
        h.function = std::to_string(f);
        h.function_id = f;
        h.dimension = d;
        h.instance = data_count(e[1], "coco: " + where + ": instance", kMaxDataCount);
        h.evaluations = data_count(e[2], "coco: " + where + ": evaluations", kMaxDataCount);
        h.budget = h.evaluations;
        h.f_opt = 0.0;
        for (const auto& row : dat_runs[r - 1]) h.steps.push_back({evaluations_of(row[0], dat), row[2]});
        for (const auto& row : tdat_runs[r - 1])
          h.samples.push_back({evaluations_of(row[0], tdat), row[3], row[2]});
        h.best_f =
            h.steps.empty() ? data_real(e[3], "coco: " + where + ": final value") : h.steps.back().best_f;
        out.push_back(std::move(h));
      }
    }
  }
  return out;
}

}  // namespace tmdopt::experiment
