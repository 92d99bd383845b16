#pragma once
// Fuzz entry points for the readers of outside data (points CSV, ert.csv, COCO and IOHprofiler folders,
// an output folder's manifest.json), of vbtmd's point= expressions and of `static --load` values; fuzz/entry_points.cpp lists them with the config and spec parsers.

#include <cstddef>
#include <cstdint>

namespace tmdopt::fuzz {

/// First byte: the dimension (1 + byte % 10); the rest: the CSV text.
void run_points_csv(const std::uint8_t* data, std::size_t size);
/// The text against a case with the output points mid, quarter_lane and lane (reference point: mid).
void run_point_objective(const std::uint8_t* data, std::size_t size);
/// The text as an ert.csv.
void run_ert_csv(const std::uint8_t* data, std::size_t size);
/// Parts split at form feeds ('\f'): the .info file, its .dat and its .tdat, written into a scratch folder
/// under the names a COCO export uses for function 1 in 2-D, then read back with read_coco.
void run_coco_folder(const std::uint8_t* data, std::size_t size);
/// Parts split at form feeds: the IOHprofiler meta JSON of function 1 and its .dat, read with read_ioh.
void run_ioh_folder(const std::uint8_t* data, std::size_t size);

/// The text as DIR/manifest.json of an output folder that a "suite" run then claims (optim::OutputDir),
/// once without and once with --overwrite; a refusal (OutputError) is a clean outcome.
void run_manifest(const std::uint8_t* data, std::size_t size);
/// The text as one `tmdopt static --load` value on a 200 m bridge with a 12.5 m deck half width.
void run_load_spec(const std::uint8_t* data, std::size_t size);

}  // namespace tmdopt::fuzz
