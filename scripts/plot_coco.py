#!/usr/bin/python3
"""Plots the COCO statistics written by `tmdopt suite` (statistics.json) into an output folder.

- ecdf_D<D>.png: runtime ECDFs, one panel per bbob function group (f1-5 ... f20-24) and one over all
  functions: the fraction of (function, target, run) triples reached within D * 10^x evaluations against
  x = log10(evaluations / D), one curve per optimiser, up to the budget (a dotted line marks it).
- ecdf_restarts_D<D>.png: the same with COCO's simulated restarts (pprldmany's view): curves go on past the
  budget to 100 times it, as a restarted optimiser would (statistics.json "ecdf_simulated_restarts").
- ert_vs_dim_<target>.png: ERT / D against D (log-log) per function at the targets 1e-8 and 1e-2, one line
  per optimiser; a missing point is a (function, D) where no run reached the target.

Usage: /usr/bin/python3 scripts/plot_coco.py RESULTS/statistics.json [OUTDIR]
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GROUPS = ["f1-5", "f6-9", "f10-14", "f15-19", "f20-24", "all"]
GROUP_NAMES = {
    "f1-5": "separable f1-5",
    "f6-9": "moderate f6-9",
    "f10-14": "ill-conditioned f10-14",
    "f15-19": "multi-modal f15-19",
    "f20-24": "weakly structured f20-24",
    "all": "all functions",
}


def styles(optimizers):
    cmap = plt.get_cmap("tab20")
    out = {}
    for i, o in enumerate(optimizers):
        out[o] = dict(color=cmap(i % 20), linestyle=["-", "--", ":", "-."][(i // 10) % 4])
    return out


def plot_ecdfs(data, outdir, style, field="ecdf", prefix="ecdf", what="runtime ECDFs"):
    written = []
    suites_dims = []
    for c in data.get(field, []):
        key = (c["suite"], c["dimension"])
        if key not in suites_dims:
            suites_dims.append(key)
    for suite, dim in suites_dims:
        curves = [c for c in data[field] if c["suite"] == suite and c["dimension"] == dim]
        budget_x = max(max(c["x_log10_evaluations_per_dim"]) for c in data["ecdf"]
                       if c["suite"] == suite and c["dimension"] == dim)
        groups = [g for g in GROUPS if any(c["group"] == g for c in curves)]
        cols = 3 if len(groups) > 1 else 1
        rows = math.ceil(len(groups) / cols)
        fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.8 * rows), squeeze=False)
        for ax, g in zip(axes.flat, groups):
            for c in curves:
                if c["group"] != g:
                    continue
                ax.step(c["x_log10_evaluations_per_dim"], c["fraction"], where="post", label=c["optimizer"],
                        **style[c["optimizer"]])
            if field != "ecdf":
                ax.axvline(budget_x, color="0.5", linestyle=":", linewidth=1)
            ax.set_ylim(-0.02, 1.02)
            ax.set_xlabel("log10(evaluations / D)")
            ax.set_ylabel("fraction of (function, target, run)" if field == "ecdf"
                          else "fraction of (function, target, simulated run)", fontsize="small")
            ax.set_title(f"{suite or 'listed'} D={dim}: {GROUP_NAMES.get(g, g)}", fontsize="medium")
            ax.grid(True, alpha=0.3)
        for ax in list(axes.flat)[len(groups):]:
            ax.axis("off")
        handles, labels = axes.flat[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="lower center", ncol=min(6, len(labels)), fontsize="small")
        fig.suptitle(f"{data.get('campaign', '')}: {what} over COCO's 51 targets, D = {dim}")
        fig.tight_layout(rect=(0, 0.04 + 0.025 * math.ceil(len(labels) / 6), 1, 0.97))
        name = f"{prefix}_{suite + '_' if suite and suite != 'bbob' else ''}D{dim}.png"
        path = os.path.join(outdir, name)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def plot_ert_vs_dim(data, outdir, style, target):
    rows = [r for r in data["ert"] if r["suite"] == "bbob" and abs(r["target_delta_f"] / target - 1) < 1e-9]
    if not rows:
        return []
    functions = sorted({int(r["function"]) for r in rows})
    optimizers = list(dict.fromkeys(r["optimizer"] for r in rows))
    cols = 6
    nrows = math.ceil(len(functions) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(3.2 * cols, 2.8 * nrows), squeeze=False)
    for ax, f in zip(axes.flat, functions):
        for o in optimizers:
            pts = sorted((r["dimension"], r["ert"]) for r in rows if r["optimizer"] == o and int(r["function"]) == f)
            xs = [d for d, e in pts if isinstance(e, (int, float))]
            ys = [e / d for d, e in pts if isinstance(e, (int, float))]
            if xs:
                ax.plot(xs, ys, marker="o", markersize=3, label=o, **style[o])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"f{f}", fontsize="medium")
        ax.grid(True, which="both", alpha=0.3)
    for ax in list(axes.flat)[len(functions):]:
        ax.axis("off")
    for ax in axes[:, 0]:
        ax.set_ylabel("ERT / D")
    for ax in axes[-1, :]:
        ax.set_xlabel("D")
    handles, labels = [], []
    for o in optimizers:
        handles.append(plt.Line2D([], [], marker="o", markersize=3, **style[o]))
        labels.append(o)
    fig.legend(handles, labels, loc="lower center", ncol=min(7, len(labels)), fontsize="small")
    fig.suptitle(f"{data.get('campaign', '')}: ERT / D against D at target Δf = {target:g} "
                 "(no point: no run reached it)")
    fig.tight_layout(rect=(0, 0.05 + 0.02 * math.ceil(len(labels) / 7), 1, 0.97))
    path = os.path.join(outdir, f"ert_vs_dim_{target:.0e}.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return [path]


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    src = argv[1]
    outdir = argv[2] if len(argv) == 3 else os.path.dirname(src) or "."
    with open(src) as f:
        data = json.load(f)
    optimizers = list(dict.fromkeys(c["optimizer"] for c in data["ecdf"]))
    style = styles(optimizers)
    written = plot_ecdfs(data, outdir, style)
    written += plot_ecdfs(data, outdir, style, "ecdf_simulated_restarts", "ecdf_restarts",
                          "runtime ECDFs with simulated restarts (dotted: the budget)")
    for t in (1e-8, 1e-2):
        written += plot_ert_vs_dim(data, outdir, style, t)
    for w in written:
        print(f"wrote {w}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
