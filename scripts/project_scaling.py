#!/usr/bin/env python3
"""Projection of tmdopt's scaling to many cores (issue 12, item 5), from committed measurements only.

Full study (fixed job, Amdahl with granularity): from results/study (the committed full study, 2 threads):
each run's own wall time (methods.json; the tables run one run per thread), each section's time
(study.json), the paper config's sizes (configs/studies/paper.json) and the surfaces' PS evaluations
(fig16_surfaces.json). On N cores (ranks x threads, one run or one point per core):
  table phases (whole runs):  LPT makespan of the runs' measured times on N cores (>= the longest run)
  speed sweep (whole sims):   ceil(K / N) x t_sim,   t_sim = section time x 2 threads / K
  DH sweeps, surfaces (batch points spread):  sum over batches of ceil(batch / N) x t_eval
  serial:                     set-up, spectrum, time histories, writing (study total minus the sections)
Amdahl's law for comparison: S(N) = 1 / (s + (1 - s) / N), s = serial time / one-core time.

Large campaign (growing job, Gustafson): from results/bench/mpi_scaling.json (bench_mpi.py): the suite's
serial time at R ranks (wall - slowest rank's busy time) and its rank-0 cost per run (deliver), giving
  S(N) = N - s_N (N - 1), s_N the serial fraction of the N-core run when the campaign grows with N; with
  rank 0 gathering every run, s_N itself grows with the campaign (deliver x runs), printed beside.
Usage: scripts/project_scaling.py  (prints Markdown for results/bench/README.md)
"""
import json
import math
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORES = [1, 2, 8, 64, 1000]


def load(path):
    with open(os.path.join(ROOT, path)) as f:
        text = f.read()
    return json.loads("\n".join(l for l in text.splitlines() if not l.lstrip().startswith("//")))


def lpt(times, n):
    loads = [0.0] * min(n, max(len(times), 1))
    for t in sorted(times, reverse=True):
        i = loads.index(min(loads))
        loads[i] += t
    return max(loads) if loads else 0.0


def study_projection():
    study = load("results/study/study.json")
    runs = load("results/study/methods.json")["runs"]
    cfg = load("configs/studies/paper.json")
    fig16 = load("results/study/fig16_surfaces.json")
    t = study["timing_s"]
    threads = study["threads"]
    labels = {"methods": {m["label"] for m in cfg["comparison"]["methods"]},
              "peers": {m["label"] for m in cfg["comparison"]["peers"]},
              "independent": {m["label"] for m in cfg["independent"]["methods"]}}
    # methods.json lists Table 3's rows (DH, designs, methods), then the peers, then the independent runs.
    n3 = sum(len(m.get("seeds", [0])) for m in cfg["comparison"]["methods"])
    npeer = sum(len(m.get("seeds", [0])) for m in cfg["comparison"]["peers"])
    table = [r for r in runs if r["label"] in labels["methods"]][:n3]
    rest = runs[runs.index(table[-1]) + 1:]
    peers, independent = rest[:npeer], rest[npeer:]
    phases = {"methods": [r["wall_time_s"] for r in table], "peers": [r["wall_time_s"] for r in peers],
              "independent": [r["wall_time_s"] for r in independent]}
    sweep = cfg["speed_sweep"]
    k_sims = len(sweep["speeds_kmh"]) * len(sweep["road_classes"]) * len(sweep["seeds"])
    t_sim = t["speed_sweep"] * threads / k_sims
    dh = cfg["dh_method"]
    dh_batches = [dh["mu_points"], dh["alpha_points"], dh["zeta_points"]] * (1 if cfg["tmds"] == 1 else 2)
    t_eval = t["dh_method"] * threads / sum(dh_batches)
    grid = cfg["surfaces"]["points"][0] * cfg["surfaces"]["points"][1]
    ps_evals = [s["ps_best"]["evaluations"] for s in fig16["surfaces"]]  # polls of 2 x 2 = 4 points
    sections = sum(v for k, v in t.items() if k != "total")
    serial = t["total"] - sections + t.get("spectrum", 0) + t.get("histories", 0)
    one_core = serial + sum(sum(v) for v in phases.values()) + k_sims * t_sim + sum(dh_batches) * t_eval + \
        len(ps_evals) * grid * t_eval + sum(ps_evals) * t_eval
    rows = []
    for n in CORES:
        tables = sum(lpt(v, n) for v in phases.values())
        sweep_s = math.ceil(k_sims / n) * t_sim
        dh_s = sum(math.ceil(b / n) for b in dh_batches) * t_eval
        surf_s = len(ps_evals) * math.ceil(grid / n) * t_eval + sum(math.ceil(e / 4) * math.ceil(4 / n) for e in ps_evals) * t_eval
        total = serial + tables + sweep_s + dh_s + surf_s
        s = serial / one_core
        amdahl = one_core / (s * one_core + (1 - s) * one_core / n)
        rows.append((n, total, one_core / total, amdahl, tables))
    longest = {k: max(v) for k, v in phases.items()}
    return {"one_core_s": one_core, "serial_s": serial, "serial_fraction": serial / one_core, "rows": rows,
            "longest_run_s": longest, "runs": {k: len(v) for k, v in phases.items()}, "t_eval_s": t_eval,
            "t_sim_s": t_sim, "k_sims": k_sims}


def campaign_projection():
    path = os.path.join(ROOT, "results", "bench", "mpi_scaling.json")
    if not os.path.exists(path):
        return None
    rows = load("results/bench/mpi_scaling.json")["suite_rows"]
    out = []
    for r in rows:
        r = {"ranks": r["ranks"], "threads": r["threads"], "startup_s": r["startup_s"], "suite": r}
        if not r["suite"]["distribution"]:
            continue
        line = r["suite"]["distribution"][0]
        busy = [float(x) for x in re.search(r"busy ([0-9., e+-]+) s", line).group(1).split(",")]
        deliver = float(re.search(r"deliver ([0-9.e+-]+) s", line).group(1))
        gather = float(re.search(r"gather ([0-9.e+-]+) s", line).group(1))
        wall = r["suite"]["wall_s"]
        serial = wall - max(busy)
        out.append({"ranks": r["ranks"], "threads": r["threads"], "wall_s": wall, "busy_s": busy,
                    "serial_s": serial, "serial_fraction": serial / wall, "deliver_per_run_s": deliver / r["suite"]["runs"],
                    "gather_s": gather, "runs": r["suite"]["runs"], "startup_s": r["startup_s"]})
    return out


def main():
    p = study_projection()
    print(f"Full study, one core: {p['one_core_s']:.0f} s of which serial {p['serial_s']:.1f} s "
          f"(s = {100 * p['serial_fraction']:.2f} %); t_eval {p['t_eval_s']:.3f} s, t_sim {p['t_sim_s']:.2f} s; "
          f"runs per table {p['runs']}, longest run per table {{{', '.join(f'{k}: {v:.1f} s' for k, v in p['longest_run_s'].items())}}}\n")
    print("| cores N | projected wall (s) | speed-up | Amdahl's bound with s | of which tables (s) |")
    print("|---|---|---|---|---|")
    for n, total, speedup, amdahl, tables in p["rows"]:
        print(f"| {n} | {total:.1f} | {speedup:.1f} | {amdahl:.1f} | {tables:.1f} |")
    c = campaign_projection()
    if c:
        print("\n| suite ranks x threads | wall (s) | slowest rank busy (s) | serial (s) | s | rank-0 deliver per run (µs) |")
        print("|---|---|---|---|---|---|")
        for r in c:
            print(f"| {r['ranks']} x {r['threads']} | {r['wall_s']:.1f} | {max(r['busy_s']):.1f} | {r['serial_s']:.1f} | "
                  f"{r['serial_fraction']:.3f} | {1e6 * r['deliver_per_run_s']:.0f} |")
        s = max(r["serial_fraction"] for r in c)
        print("\nGustafson (campaign growing with N, serial fraction s = %.3f of the parallel run):" % s)
        print("| cores N | scaled speed-up N - s (N - 1) |")
        print("|---|---|")
        for n in CORES:
            print(f"| {n} | {n - s * (n - 1):.0f} |")


if __name__ == "__main__":
    main()
