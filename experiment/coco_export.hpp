#pragma once
// Runs on COCO's bbob suite in COCO's own data format ("bbob-new2", as numbbo/coco's logger_bbob.c writes
// it), so that COCO's post-processing (cocopp) reads them. Per optimiser folder <dir>/<algorithm>/:
//   bbobexp_f<F>_i<I1>.info   (I1 = first instance) one block of three lines per dimension:
//       suite = 'bbob', funcId = F, DIM = D, Precision = 1.000e-08, algId = '<algorithm>',
//           coco_version = '', logger = 'bbob', data_format = 'bbob-new2'
//       % <comment>
//       data_f<F>/bbobexp_f<F>_DIM<D>_i<I1>.dat, <instance>:<evaluations>|<final Δf %.1e>, ...
//   data_f<F>/bbobexp_f<F>_DIM<D>_i<I1>.dat   per run a header line "% f evaluations | g evaluations |
//       best noise-free fitness - Fopt (<f_opt %13.12e>) + sum g_i+ | measured fitness | best measured
//       fitness or single-digit g-values | x1 | x2...", then "%lu %lu %+.16e %+10.9e %+10.9e" rows
//       (evaluations, 0 constraint evaluations, best Δf, measured f, best f) at the target triggers
//       (run_history.hpp); .tdat the same at the evaluation triggers and the last evaluation; .rdat the
//       header lines only (no restarts).
// One difference from the logger: the rows carry no x1 … xD columns (the run history keeps no points, so
// that 40 000 runs fit in memory); cocopp reads columns 1 and 3 only, and COCO's own data from D > 21 has
// none either.

#include <string>
#include <vector>

#include "experiment/run_history.hpp"

namespace tmdopt::experiment {

/// Writes every bbob run of `runs` (others are skipped) under <dir>/<folder of its optimizer>/, where
/// folders[optimizer] names the folder (and algId). Returns the files written. Atomic per file.
std::vector<std::string> write_coco(const std::vector<RunHistory>& runs, const std::string& dir,
                                    const std::vector<std::pair<std::string, std::string>>& folders);

/// Reads a folder written by write_coco (or by COCO) back: one RunHistory per run, with f_opt = 0 and
/// best_f = Δf (the format stores Δf), optimizer = algId, instance and evaluations from the .info file,
/// steps from .dat and samples from .tdat. InvalidInput naming the file and line on malformed input.
std::vector<RunHistory> read_coco(const std::string& algorithm_dir);

}  // namespace tmdopt::experiment
