#include "fuzz/data_entry_points.hpp"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "experiment/coco_export.hpp"
#include "experiment/ioh_export.hpp"
#include "experiment/statistics.hpp"
#include "fuzz/expect_clean.hpp"
#include "optim/json_io.hpp"
#include "optim/output_dir.hpp"
#include "optim/point_csv.hpp"
#include "problems/point_objective.hpp"
#include "problems/static_load_spec.hpp"

namespace tmdopt::fuzz {

namespace {

namespace fs = std::filesystem;

std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// The input cut at form feeds into at most `n` parts (the last keeps any further form feeds).
std::vector<std::string> parts_of(const std::uint8_t* data, std::size_t size, std::size_t n) {
  const std::string text = text_of(data, size);
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (parts.size() + 1 < n) {
    const std::size_t ff = text.find('\f', begin);
    if (ff == std::string::npos) break;
    parts.push_back(text.substr(begin, ff - begin));
    begin = ff + 1;
  }
  parts.push_back(text.substr(begin));
  return parts;
}

/// This process's scratch folder (the folder readers read files, not text); removed at exit.
class Scratch {
 public:
  Scratch() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/tmdopt-fuzz-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    dir_ = pattern;
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

const fs::path& scratch() {
  static const Scratch s;
  return s.dir();
}

/// Writes `text` at `path` (folders created), or removes the file when `text` is absent.
void put(const fs::path& path, const std::vector<std::string>& parts, std::size_t i) {
  std::error_code ec;
  if (i >= parts.size()) {
    fs::remove(path, ec);
    return;
  }
  fs::create_directories(path.parent_path(), ec);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << parts[i];
}

}  // namespace

void run_points_csv(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::size_t dimension = 1 + data[0] % 10;
  expect_clean([&] { (void)optim::parse_points_csv("fuzz.csv", text_of(data + 1, size - 1), dimension); });
}

void run_point_objective(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> names = {"mid", "quarter_lane", "lane"};
  expect_clean([&] {
    const problems::PointObjective p = problems::parse_point_objective(text_of(data, size), names, 0);
    (void)p.to_string(names);
    (void)p.combine({1.0, 2.0, 3.0});
  });
}

void run_ert_csv(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] { (void)experiment::read_ert_csv(text_of(data, size)); });
}

void run_coco_folder(const std::uint8_t* data, std::size_t size) {
  const fs::path dir = scratch() / "coco";
  const std::vector<std::string> parts = parts_of(data, size, 3);
  put(dir / "bbobexp_f1_i1.info", parts, 0);
  put(dir / "data_f1" / "bbobexp_f1_DIM2_i1.dat", parts, 1);
  put(dir / "data_f1" / "bbobexp_f1_DIM2_i1.tdat", parts, 2);
  expect_clean([&] { (void)experiment::read_coco(dir.string()); });
}

void run_ioh_folder(const std::uint8_t* data, std::size_t size) {
  const fs::path dir = scratch() / "ioh";
  const std::vector<std::string> parts = parts_of(data, size, 2);
  put(dir / "IOHprofiler_f1_Sphere.json", parts, 0);
  put(dir / "data_f1_Sphere" / "IOHprofiler_f1_DIM2.dat", parts, 1);
  expect_clean([&] { (void)experiment::read_ioh(dir.string()); });
}

void run_manifest(const std::uint8_t* data, std::size_t size) {
  const fs::path dir = scratch() / "out";
  put(dir / "manifest.json", {text_of(data, size)}, 0);
  // A configuration with nesting, so that a same-command manifest is compared field by field.
  static const nlohmann::json config = {{"budget", 100}, {"problems", {"sphere:dim=2", "vbtmd"}},
                                        {"optimizer", {{"name", "ps"}, {"step", 0.1}}}};
  for (const bool overwrite : {false, true}) {
    try {
      optim::OutputDir::claim(dir.string(), "suite", config, overwrite).finish({{"failed_evaluations", 0}});
    } catch (const optim::OutputError& e) {
      (void)base::echo_text(e.what());
    }
    put(dir / "manifest.json", {text_of(data, size)}, 0);
  }
}

void run_load_spec(const std::uint8_t* data, std::size_t size) {
  expect_clean([&] { (void)problems::parse_static_load(text_of(data, size), 200.0, 12.5); });
}

}  // namespace tmdopt::fuzz
