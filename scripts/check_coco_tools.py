#!/usr/bin/env python3
"""Reads a bbob campaign's exports with the field's own tools and checks their ERTs against ert.csv.

Usage: scripts/check_coco_tools.py OUT [--cocopp-html DIR] [--optimizers a,b,...]

OUT is a campaign output folder written with "export": ["coco", "ioh"] (ert.csv, statistics.json, coco/,
ioh/). Optional, not in CI: each check runs only when its tool is present, and says when it is skipped.

- COCO's post-processing (cocopp, numbbo/coco-postprocess; `import cocopp` must work, e.g. PYTHONPATH at a
  source checkout's src/): every data set of coco/<optimizer>/ is loaded with cocopp.pproc.DataSetList,
  its ERT (DataSet.detERT) at COCO's 51 targets compared with ert.csv, and its fixed-budget medians (the
  .tdat values in DataSet.funvals) with statistics.json. With --cocopp-html DIR, cocopp's whole
  post-processing (cocopp.main: tables, ECDFs, ERT-vs-dimension figures) also runs on the folders.
- IOHanalyzer (R; `library(IOHanalyzer)` must load, e.g. R_LIBS at a library holding it): get_ERT on every
  data set of ioh/<optimizer>/, compared with ert.csv and with IOHanalyzer's own convention recomputed from
  the export (it charges an unsuccessful run the longest run of the data set, R/stats.R SP, where COCO
  charges the run's own length; see experiment/ioh_export.hpp).

Targets are handed to both tools 1e-13 above COCO's 10^(2 - k/5): cocopp builds them with numpy.power,
which can be one ulp above the C library's pow, and picks the next harder target for one ulp below.
Exit 0: every check that ran agreed; 1: a disagreement; 77: no tool found.
"""
import argparse
import csv
import glob
import inspect
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

TARGETS = [10 ** (2 - k / 5) for k in range(51)]
NUDGE = 1 + 1e-13


def read_ert_csv(path):
    """(optimizer, function, dimension, k) -> ERT (inf where no run reached the target)."""
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            k = round((2 - math.log10(float(r["target_delta_f"]))) * 5)
            out[(r["optimizer"], int(r["function"]), int(r["dimension"]), k)] = (
                math.inf if r["ert"] in ("", "inf") else float(r["ert"]))
    return out


def compare(ours, theirs):
    """Counts of compared values, disagreements (relative 1e-12, inf against finite) and the worst."""
    n = bad = 0
    worst = 0.0
    for key, v in theirs.items():
        o = ours[key]
        n += 1
        if math.isinf(o) and math.isinf(v):
            continue
        if math.isinf(o) != math.isinf(v):
            bad += 1
            continue
        rel = abs(o - v) / o
        worst = max(worst, rel)
        bad += rel > 1e-12
    return n, bad, worst


def import_cocopp():
    try:
        import platformdirs
        # cocopp asks platformdirs >= 3.8 for ensure_exists; Debian 12 has 2.6: accept it here.
        if "ensure_exists" not in inspect.signature(platformdirs.user_cache_dir).parameters:
            plain = platformdirs.user_cache_dir

            def user_cache_dir(*a, ensure_exists=False, **k):
                d = plain(*a, **k)
                if ensure_exists:
                    os.makedirs(d, exist_ok=True)
                return d

            platformdirs.user_cache_dir = user_cache_dir
        import cocopp
        import cocopp.pproc
        return cocopp
    except Exception as e:  # not installed, or not importable here
        print(f"cocopp: skipped ({type(e).__name__}: {e})")
        return None


def check_cocopp(cocopp, out, optimizers, ours, stats, html_dir):
    import numpy as np
    fixed = {(r["optimizer"], int(r["function"]), r["dimension"]): r for r in stats["fixed_budget"]}
    ok = True
    for opt in optimizers:
        folder = os.path.join(out, "coco", opt)
        dsl = cocopp.pproc.DataSetList(folder)
        theirs = {}
        for ds in dsl:
            for k, e in enumerate(ds.detERT([t * NUDGE for t in TARGETS])):
                theirs[(opt, ds.funcId, ds.dim, k)] = float(e)
        n, bad, worst = compare(ours, theirs)
        fb_n = fb_bad = 0
        fb_worst = 0.0
        for ds in dsl:
            r = fixed[(opt, ds.funcId, ds.dim)]
            for b, med in zip(r["budgets"], r["median_delta_f"]):
                rows = ds.funvals[ds.funvals[:, 0] <= b]
                if len(rows) == 0 or med is None:
                    continue
                c = float(np.median(rows[-1, 1:]))
                rel = abs(c - med) / max(abs(med), 1e-300)  # .tdat values carry 10 digits
                fb_n += 1
                fb_bad += rel > 1e-9
                fb_worst = max(fb_worst, rel)
        print(f"cocopp {opt}: {len(dsl)} data sets, {n} ERTs, {bad} differ from ert.csv "
              f"(max rel {worst:.3g}); {fb_n} fixed-budget medians, {fb_bad} differ (max rel {fb_worst:.3g})")
        ok = ok and bad == 0 and fb_bad == 0
    if html_dir:
        cocopp.main(["-o", html_dir] + [os.path.join(out, "coco", o) for o in optimizers])
        print(f"cocopp: post-processing written to {html_dir}")
    return ok


R_DUMP = r"""
suppressMessages(library(IOHanalyzer))
args <- commandArgs(trailingOnly = TRUE)
dsl <- suppressWarnings(suppressMessages(DataSetList(args[1])))
targets <- 10^(2 - (0:50) / 5) * (1 + 1e-13)
out <- NULL
for (ds in dsl) {
  e <- get_ERT(ds, targets)
  out <- rbind(out, data.frame(f = attr(ds, "funcId"), d = attr(ds, "DIM"), k = 0:50,
                               ert = as.numeric(e$ERT)))
}
write.csv(out, args[2], row.names = FALSE)
"""


def ioh_convention(folder, opt):
    """IOHanalyzer's ERT recomputed from the export: unsuccessful runs charged the longest run."""
    conv = {}
    for meta_path in glob.glob(os.path.join(folder, "IOHprofiler_f*.json")):
        with open(meta_path) as f:
            meta = json.load(f)
        for sc in meta["scenarios"]:
            runs = []
            with open(os.path.join(folder, sc["path"])) as f:
                for line in f:
                    if line.startswith("evaluations"):
                        runs.append([])
                    else:
                        e, y = line.split()
                        runs[-1].append((int(e), float(y)))
            longest = max(r[-1][0] for r in runs)
            for k, t in enumerate(TARGETS):
                hits = [next((e for e, y in r if y <= t * NUDGE), None) for r in runs]
                s = sum(h is not None for h in hits)
                conv[(opt, meta["function_id"], sc["dimension"], k)] = (
                    math.inf if s == 0 else sum(h if h is not None else longest for h in hits) / s)
    return conv


def check_iohanalyzer(out, optimizers, ours):
    rscript = shutil.which("Rscript")
    if rscript is None:
        print("IOHanalyzer: skipped (no Rscript)")
        return None
    probe = subprocess.run([rscript, "-e", "suppressMessages(library(IOHanalyzer))"], capture_output=True)
    if probe.returncode != 0:
        print("IOHanalyzer: skipped (library(IOHanalyzer) does not load; set R_LIBS)")
        return None
    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "dump.R")
        with open(script, "w") as f:
            f.write(R_DUMP)
        for opt in optimizers:
            folder = os.path.join(out, "ioh", opt)
            dumped = os.path.join(tmp, opt + ".csv")
            subprocess.run([rscript, script, folder, dumped], check=True, capture_output=True)
            theirs = {}
            with open(dumped) as f:
                for r in csv.DictReader(f):
                    theirs[(opt, int(r["f"]), int(r["d"]), int(r["k"]))] = (
                        math.inf if r["ert"] in ("Inf", "NA") else float(r["ert"]))
            n, bad, worst = compare(ours, theirs)
            _, conv_bad, conv_worst = compare(ioh_convention(folder, opt), theirs)
            print(f"IOHanalyzer {opt}: {n} ERTs, {bad} differ from ert.csv (max rel {worst:.3g}; runs that "
                  f"stopped before the longest one), {conv_bad} from its own convention recomputed "
                  f"(max rel {conv_worst:.3g})")
            ok = ok and conv_bad == 0
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--cocopp-html", default=None)
    ap.add_argument("--optimizers", default=None, help="comma-separated folder names (default: all)")
    a = ap.parse_args()
    ours = read_ert_csv(os.path.join(a.out, "ert.csv"))
    with open(os.path.join(a.out, "statistics.json")) as f:
        stats = json.load(f)
    folders = sorted(os.listdir(os.path.join(a.out, "coco")))
    optimizers = a.optimizers.split(",") if a.optimizers else folders
    spec = {f: spec_of(os.path.join(a.out, "coco", f)) for f in optimizers}
    ours = {(f,) + key[1:]: v for key, v in ours.items() for f in optimizers if spec[f] == key[0]}
    stats = dict(stats, fixed_budget=[dict(r, optimizer=f) for r in stats["fixed_budget"] for f in optimizers
                                      if spec[f] == r["optimizer"]])
    results = []
    cocopp = import_cocopp()
    if cocopp is not None:
        results.append(check_cocopp(cocopp, a.out, optimizers, ours, stats, a.cocopp_html))
    r = check_iohanalyzer(a.out, optimizers, ours)
    if r is not None:
        results.append(r)
    if not results:
        return 77
    return 0 if all(results) else 1


def spec_of(folder):
    """The optimiser spec an export folder holds (the .info comment line "% tmdopt optimizer SPEC")."""
    for info in sorted(glob.glob(os.path.join(folder, "*.info"))):
        with open(info) as f:
            for line in f:
                if line.startswith("% tmdopt optimizer "):
                    return line[len("% tmdopt optimizer "):].strip()
    raise SystemExit(f"check_coco_tools: {folder} holds no .info file naming its optimizer")


if __name__ == "__main__":
    sys.exit(main())
