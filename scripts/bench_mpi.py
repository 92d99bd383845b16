#!/usr/bin/env python3
"""Scaling of tmdopt over MPI ranks x threads (issue 12, item 5): results/bench/mpi_scaling.json.

For each (ranks, threads) it times, as wall time of the whole command:
  - the launcher's start-up alone: mpirun -np R tmdopt --version (0 for one process without a launcher);
  - one study: tmdopt study --quick --no-plots (its study.json gives each section's time: the tables are
    "methods", "peers" and "independent");
  - a bbob-sized campaign: tmdopt suite bench_mpi_bbob --no-plots (configs/campaigns/bench_mpi_bbob.json:
    6 optimisers x bbob f1-24 x D 2, 3, 5, 10, 20 x 5 instances = 3600 runs at 100 D evaluations);
and keeps rank 0's distribution lines (busy time per rank, imbalance, gather and deliver times).
Usage: nice -n 10 scripts/bench_mpi.py [--configs 1x1,1x2,2x1,3x1] [--what study,suite] [--out FILE]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TMDOPT = os.path.join(ROOT, "build", "bin", "tmdopt")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def launch(ranks):
    return [] if ranks == 1 else ["mpirun", "--oversubscribe", "-np", str(ranks)]


def timed(cmd, cwd):
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=cwd, env=ENV, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        sys.exit(f"bench_mpi: {' '.join(cmd)} exited {p.returncode}\n{p.stderr[-3000:]}")
    return wall, p.stderr


def distribution_lines(log):
    return [m.group(0) for m in re.finditer(r"tmdopt (?:suite|study): [^\n]*jobs on [^\n]*", log)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--configs", default="1x1,1x2,2x1,2x2,3x1")
    ap.add_argument("--what", default="study,suite")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "bench", "mpi_scaling.json"))
    a = ap.parse_args()
    rows = []
    for cfg in a.configs.split(","):
        ranks, threads = map(int, cfg.split("x"))
        work = tempfile.mkdtemp(prefix=f"tmdopt_bench_mpi_{cfg}_")
        row = {"ranks": ranks, "threads": threads}
        row["startup_s"] = timed(launch(ranks) + [TMDOPT, "--version"], work)[0] if ranks > 1 else 0.0
        if "study" in a.what:
            out = os.path.join(work, "study")
            wall, log = timed(launch(ranks) + [TMDOPT, "study", "--quick", "--no-plots", "--threads", str(threads),
                                               "--out", out], work)
            with open(os.path.join(out, "study.json")) as f:
                study = json.load(f)
            row["study"] = {"wall_s": wall, "sections_s": study["timing_s"], "distribution": distribution_lines(log)}
        if "suite" in a.what:
            with open(os.path.join(ROOT, "configs", "campaigns", "bench_mpi_bbob.json")) as f:
                campaign = json.load(f)
            campaign["out"] = os.path.join(work, "suite")
            path = os.path.join(work, "campaign.json")
            with open(path, "w") as f:
                json.dump(campaign, f)
            wall, log = timed(launch(ranks) + [TMDOPT, "suite", path, "--no-plots", "--threads", str(threads)], work)
            with open(os.path.join(work, "suite", "summary.json")) as f:
                runs = len(json.load(f)["runs"])
            row["suite"] = {"wall_s": wall, "runs": runs, "distribution": distribution_lines(log)}
        print(json.dumps(row), flush=True)
        rows.append(row)
    meta = {"host": os.uname().nodename, "cores": os.cpu_count(), "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "note": "shared machine: other engineers' builds and tests ran at the same time (load average "
                    + " ".join(f"{x:.1f}" for x in os.getloadavg()) + " at the end); run under nice -n 10"}
    with open(a.out, "w") as f:  # results/bench/mpi_scaling.json keeps them as study_rows and suite_rows
        json.dump({"meta": meta, "rows": rows}, f, indent=1)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
