#!/usr/bin/python3
"""Evaluations-to-target of every optimiser on an expensive problem, from `tmdopt suite` runs kept with their
traces (campaign "keep_trace": true): a Markdown table, a JSON file and one ECDF plot per target.

For each run, the evaluations to a target t are 1 + the index of the first trace entry with f <= t (the
harness's count of requested evaluations, as `tmdopt suite` counts them); a run that never gets there counts
as unsolved (never in the ECDF; "> budget" in the table). Targets are relative to a reference value f_ref:
t = f_ref (1 + r) for each r given.

Usage:
  /usr/bin/python3 scripts/expensive_report.py --ref 1.8364 --rel 0.005 0.001 --out DIR CAMPAIGN_DIR...
  (optional: --abs T, an absolute target instead of --ref/--rel; --label TEXT for titles)
Writes DIR/evaluations_to_target.md, DIR/evaluations_to_target.json and DIR/ecdf_<target>.png.
"""
import argparse
import glob
import json
import math
import os
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def first_reach(trace, target):
    for e in trace:
        f = e["f"]
        if isinstance(f, (int, float)) and f <= target:
            # trace entries carry the 1-based "evaluation" (or, in files written before it, the 0-based
            # "index")
            return e["evaluation"] if "evaluation" in e else e["index"] + 1
    return None


def load_run_files(d):
    """The runs of a campaign stopped before it wrote summary.json: every finished runs/*.json, in the order
    they were written."""
    runs = []
    for path in sorted(glob.glob(os.path.join(d, "runs", "*.json")), key=os.path.getmtime):
        with open(path) as f:
            rec = json.load(f)
        runs.append({"optimizer": rec.get("optimizer_spec") or rec["optimizer"], "seed": rec["seed"],
                     "best_f": rec["best_f"], "evaluations": rec["evaluations"],
                     "termination": rec["termination"], "budget": rec["budget"]["max_evaluations"],
                     "trace": rec["trace"], "campaign": d})
    return runs


def load_runs(dirs):
    runs = []
    for d in dirs:
        if not os.path.exists(os.path.join(d, "summary.json")):
            runs += load_run_files(d)
            continue
        with open(os.path.join(d, "summary.json")) as f:
            summary = json.load(f)
        budget = summary["campaign"]["budget"]["max_evaluations"]
        for r in summary["runs"]:
            with open(os.path.join(d, r["file"])) as f:
                rec = json.load(f)
            if "trace" not in rec:
                raise SystemExit(f"{d}/{r['file']}: no trace (run the campaign with \"keep_trace\": true)")
            runs.append({"optimizer": r["optimizer"], "seed": r["seed"], "best_f": r["best_f"],
                         "evaluations": r["evaluations"], "termination": r["termination"],
                         "budget": budget, "trace": rec["trace"], "campaign": d})
    return runs


def dedupe(runs):
    """A run (optimiser, seed) given by two campaigns (a rerun of the same configuration) is kept once;
    the two must have the same trace (x and f of every evaluation), else this is an error: the comparison
    would mix two different runs under one name."""
    seen = {}
    out = []
    for r in runs:
        key = (r["optimizer"], r["seed"])
        if key in seen:
            a, b = seen[key]["trace"], r["trace"]
            if [(e["x"], e["f"]) for e in a] != [(e["x"], e["f"]) for e in b]:
                raise SystemExit(f"{key}: {seen[key]['campaign']} and {r['campaign']} differ")
            print(f"{key[0]} seed {key[1]}: {r['campaign']} repeats {seen[key]['campaign']} exactly")
            continue
        seen[key] = r
        out.append(r)
    return out


def median_or_none(values, n):
    """Median over all n runs, unsolved runs counted as +inf (None when more than half are unsolved)."""
    full = sorted(values + [math.inf] * (n - len(values)))
    m = statistics.median(full)
    return None if math.isinf(m) else m


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--ref", type=float)
    ap.add_argument("--rel", type=float, nargs="*", default=[])
    ap.add_argument("--abs", type=float, nargs="*", default=[])
    ap.add_argument("--out", required=True)
    ap.add_argument("--label", default="")
    a = ap.parse_args()
    targets = [(f"{100 * r:g} %", a.ref * (1 + r)) for r in a.rel] + [(f"f <= {t:g}", t) for t in a.abs]
    if not targets:
        raise SystemExit("give --ref with --rel, or --abs")
    runs = dedupe(load_runs(a.dirs))
    order = []
    for r in runs:
        if r["optimizer"] not in order:
            order.append(r["optimizer"])
    os.makedirs(a.out, exist_ok=True)
    table = {"reference_f": a.ref, "targets": [{"name": n, "f": t} for n, t in targets], "optimizers": []}
    lines = [f"# Evaluations to target{': ' + a.label if a.label else ''}", ""]
    lines.append("Targets: " + ", ".join(f"{n} (f <= {t:.6g})" for n, t in targets) +
                 ". Median over the runs, an unsolved run counting as infinite (\"—\" when more than half are "
                 "unsolved); the per-run columns list each seed's count, \"x\" = not reached within the budget.")
    lines.append("")
    head = "| optimiser | runs | budget | best f median (min) |" + "".join(
        f" median evals to {n} | per run ({n}) |" for n, _ in targets)
    lines += [head, "|" + " --- |" * (4 + 2 * len(targets))]
    for o in order:
        rs = [r for r in runs if r["optimizer"] == o]
        row = {"optimizer": o, "runs": len(rs), "budget": rs[0]["budget"],
               "best_f": [r["best_f"] for r in rs], "seeds": [r["seed"] for r in rs], "targets": []}
        cells = []
        for n, t in targets:
            per = [first_reach(r["trace"], t) for r in rs]
            solved = [p for p in per if p is not None]
            med = median_or_none(solved, len(rs))
            row["targets"].append({"name": n, "f": t, "per_run": per, "median": med,
                                   "solved": len(solved)})
            cells.append(("—" if med is None else f"{med:g}") + " | " +
                         " ".join("x" if p is None else str(p) for p in per))
        bf = [r["best_f"] for r in rs]
        lines.append(f"| `{o}` | {len(rs)} | {rs[0]['budget']} | {statistics.median(bf):.5f} ({min(bf):.5f}) | " +
                     " | ".join(cells) + " |")
        table["optimizers"].append(row)
    with open(os.path.join(a.out, "evaluations_to_target.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(a.out, "evaluations_to_target.json"), "w") as f:
        json.dump(table, f, indent=1)
    budget = max(r["budget"] for r in runs)
    grid = sorted({max(1, int(round(10 ** (k / 20)))) for k in range(0, int(20 * math.log10(budget)) + 1)} |
                  {budget})
    for (n, t), ti in zip(targets, range(len(targets))):
        fig, ax = plt.subplots(figsize=(8, 5))
        # only the optimisers with a run within the target get a line (a flat zero line says nothing and
        # hides the others); the rest are counted under the plot
        colours = plt.get_cmap("tab20").colors
        unsolved = 0
        drawn = 0
        for row in table["optimizers"]:
            per = row["targets"][ti]["per_run"]
            if not any(p is not None for p in per):
                unsolved += 1
                continue
            frac = [sum(1 for p in per if p is not None and p <= b) / len(per) for b in grid]
            style = "-" if "dycors" in row["optimizer"] else "--"
            ax.step(grid, frac, where="post", linestyle=style, color=colours[drawn % len(colours)],
                    label=f'{row["optimizer"][:40]} ({len(per)})')
            drawn += 1
        if unsolved:
            fig.text(0.01, 0.01, f"{unsolved} more optimiser(s) with no run within the target: see the table",
                     fontsize="x-small")
        ax.set_xscale("log")
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel("evaluations")
        ax.set_ylabel("fraction of runs within target")
        ax.set_title(f"{a.label}: target {n} (f <= {t:.5g})")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize="x-small", loc="upper left", ncol=2)
        fig.tight_layout()
        name = "ecdf_" + n.replace(" ", "").replace("%", "pct").replace("<=", "le").replace("f", "") + ".png"
        fig.savefig(os.path.join(a.out, name), dpi=110)
        plt.close(fig)
        print(f"wrote {os.path.join(a.out, name)}")
    print(f"wrote {os.path.join(a.out, 'evaluations_to_target.md')}")


if __name__ == "__main__":
    main()
