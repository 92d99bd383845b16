#!/usr/bin/env python3
"""tmdopt under mpirun gives the outputs of one process (issue 12, item 1).

Runs one command of tmdopt as one process (no launcher) and under `mpirun --oversubscribe` with N processes
for each N given, each into its own folder, then compares every output file with the one-process run's: JSON after
dropping the timing and provenance fields (provenance, wall_time_s, elapsed_s, timing_s, started_at,
finished_at), Markdown after dropping the "wall (s)" column and the study's wall-time sentence, everything
else byte for byte. The same files must exist. It also checks that ranks > 0 write nothing: the N processes
are launched MPMD-style, rank 0 in one working directory and ranks 1..N-1 in another with the same relative
output path, which must stay empty; and that only rank 0 prints (optimize's summary appears once).

suite_resume: a suite under mpirun -np 2 killed (SIGKILL to the whole job) once its journal holds a third of
the runs, resumed with --resume under mpirun -np 2, killed again at two thirds and resumed under -np 3,
killed at five sixths and resumed as one process: the outputs equal the uninterrupted one-process run's, the
journal grew before each kill, and the last resume restored runs.

Usage: check_ranks.py optimize|optimize_vbtmd|suite|study|suite_resume --tmdopt BIN --mpiexec MPIEXEC --ranks 2 3
       check_ranks.py --compare DIR_ONE DIR_OTHER   (only the comparison)
       check_ranks.py --not-built   (prints why the test is skipped, exits 77: CTest's SKIP_RETURN_CODE)
"""
import argparse
import json
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

SKIP = 77
VOLATILE = {"provenance", "wall_time_s", "elapsed_s", "timing_s", "started_at", "finished_at"}
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if k not in VOLATILE}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


def normal_markdown(text):
    out = []
    drop = None
    for line in text.splitlines():
        if line.startswith("|"):
            cells = line.split("|")
            if drop is None and "wall (s)" in [c.strip() for c in cells]:
                drop = [c.strip() for c in cells].index("wall (s)")
            if drop is not None and len(cells) > drop:
                del cells[drop]
            line = "|".join(cells)
        else:
            drop = None
            line = re.sub(r"Wall time of the whole study: .*? on ", "Wall time of the whole study: … on ", line)
        out.append(line)
    return "\n".join(out)


def files_under(root):
    found = set()
    for base, _, names in os.walk(root):
        for n in names:
            if n in (".tmdopt.lock", "manifest.json") or n.endswith(".png"):
                continue
            found.add(os.path.relpath(os.path.join(base, n), root))
    return found


def compare(one, other, label):
    a, b = files_under(one), files_under(other)
    problems = []
    if a != b:
        problems.append(f"{label}: files differ: only in 1 process {sorted(a - b)[:5]}, only in {label} "
                        f"{sorted(b - a)[:5]}")
    for rel in sorted(a & b):
        pa, pb = os.path.join(one, rel), os.path.join(other, rel)
        if rel.endswith(".json"):
            with open(pa) as fa, open(pb) as fb:
                same = strip(json.load(fa)) == strip(json.load(fb))
        elif rel.endswith(".md"):
            with open(pa) as fa, open(pb) as fb:
                same = normal_markdown(fa.read()) == normal_markdown(fb.read())
        else:
            with open(pa, "rb") as fa, open(pb, "rb") as fb:
                same = fa.read() == fb.read()
        if not same:
            problems.append(f"{label}: {rel} differs from the one-process run's")
    return problems, len(a & b)


def mini_case(work):
    """The study test's miniature of the reference case: 2 trucks, 10 modes, dt 10 ms, short tail."""
    with open(os.path.join(SOURCE, "configs", "cases", "hongqi.json")) as f:  # "//" comment lines allowed
        c = json.loads("".join(line for line in f if not line.lstrip().startswith("//")))
    c["traffic"]["motorcade"]["count"] = 2
    c["solver"] = {"type": "fast", "num_modes": 10, "time_step_s": 0.01, "tail_s": 0.5}
    path = os.path.join(work, "mini_case.json")
    with open(path, "w") as f:
        json.dump(c, f, indent=1)
    return path


def setup(kind, work):
    """The command (arguments after the binary) writing into the folder 'OUT', relative to the cwd."""
    if kind == "optimize":  # an analytic problem, a batch optimiser: each generation is one batch
        return ["optimize", "--problem", "rosenbrock:dim=4", "--optimizer", "pagmo_pso_gen:population=7",
                "--budget", "300", "--seed", "3", "--threads", "2", "--out", "OUT/result.json"]
    if kind == "optimize_vbtmd":  # the flagship problem on the miniature case, batches of 5 random points
        return ["optimize", "--problem", f"vbtmd:case={mini_case(work)},tmds=1", "--optimizer",
                "random:batch_size=5", "--budget", "12", "--seed", "1", "--threads", "1", "--out",
                "OUT/result.json"]
    if kind == "suite_resume":  # enough runs (1 440, a few seconds) to be killed in the middle
        campaign = {"name": "mpi_resume", "optimizers": ["random:batch_size=4", "nlopt_bobyqa", "pagmo_pso_gen",
                                                           "ps"],
                    "suite": {"name": "bbob", "functions": "1-24", "dimensions": [2, 3, 5], "instances": "1-5"},
                    "budget": {"evaluations_per_dim": 100}, "export": ["coco"], "out": "OUT", "threads": 1}
        path = os.path.join(work, "campaign.json")
        with open(path, "w") as f:
            json.dump(campaign, f)
        return ["suite", path, "--threads", "1", "--no-plots"]
    if kind == "suite":
        campaign = {"name": "mpi_check", "optimizers": ["random:batch_size=4", "nlopt_bobyqa", "pagmo_pso_gen"],
                    "problems": ["sphere:dim=2,instance=1", "branin:instance=1"], "repeats": 2,
                    "suite": {"name": "bbob", "functions": "1,8,15", "dimensions": [2, 3], "instances": "1-2"},
                    "budget": {"evaluations_per_dim": 60}, "target": {"relative_to_known": 1e-3},
                    "export": ["coco"], "out": "OUT", "threads": 1}
        path = os.path.join(work, "campaign.json")
        with open(path, "w") as f:
            json.dump(campaign, f)
        return ["suite", path, "--threads", "2", "--no-plots"]
    if kind == "study":
        case = mini_case(work)
        study = {
            "case": case, "tmds": 3, "mu0": 0.03,
            "speed_sweep": {"speeds_kmh": [40, 50, 60], "road_classes": ["C"], "seeds": [1],
                            "design_class": "C", "envelope_points": 7},
            "dh_method": {"mu": [0.005, 0.05], "alpha": [0.6, 1.4], "zeta": [0.0, 0.3], "mu_points": 3,
                          "alpha_points": 3, "zeta_points": 3},
            "box": {"mu": [0.003, 0.09], "alpha": [0.6, 1.4], "zeta": [0.0, 0.3]},
            "surfaces": {"mu_values": [0.03], "points": [3, 3], "ps_spec": "ps:step=[0.1;0.1],eps=0.05"},
            "comparison": {"budget": 12, "methods": [
                {"label": "ergodic search", "spec": "grid:points=[2;2;2]", "figure": "fig17"},
                {"label": "GA", "spec": "ga:population=4,generations=3", "seeds": [1, 2], "figure": "fig18"},
                {"label": "PS", "spec": "ps:step=[0.1;0.1;0.1],eps=0.05", "start_mu": 0.03, "figure": "fig20a"},
                {"label": "VAPS", "spec": "vaps:eta=[0.1;0.1;0.1],eps=0.05", "start_mu": 0.03,
                 "figure": "fig20a"}],
                "peers": [{"label": "nlopt_bobyqa", "spec": "nlopt_bobyqa", "start_mu": 0.03},
                          {"label": "random", "spec": "random", "seeds": [1, 2]}]},
            "independent": {"budget": 15, "methods": [
                {"label": "PS 9", "spec": "ps:step=[0.1;0.1;0.1;0.1;0.1;0.1;0.1;0.1;0.1],eps=0.05",
                 "start_mu": 0.03},
                {"label": "random 9", "spec": "random", "seeds": [1, 2]}]}}
        path = os.path.join(work, "study.json")
        with open(path, "w") as f:
            json.dump(study, f)
        return ["study", "--config", path, "--out", "OUT", "--threads", "2", "--no-plots"]
    raise SystemExit(f"check_ranks: unknown kind '{kind}'")


# Open MPI as root, oversubscribed (CI runs as root on 2 cores).
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")


def run(cmd, cwd):
    p = subprocess.run(cmd, cwd=cwd, env=ENV, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"check_ranks: {' '.join(cmd)} exited {p.returncode}\n{p.stdout[-2000:]}\n"
                         f"{p.stderr[-3000:]}")
    return p


def journaled_runs(folder):
    """Finished runs in the folder's journal (0 while there is none yet)."""
    db = os.path.join(folder, "journal.sqlite")
    if not os.path.exists(db):
        return 0
    try:
        with sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=1) as c:
            return c.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    except sqlite3.Error:
        return 0


def session_members(sid):
    """Live processes (not zombies) of session `sid`."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if fields[0] != "Z" and int(fields[3]) == sid:  # state, ppid, pgrp, session
            found.append(int(entry))
    return found


def kill_session(p):
    """SIGKILL to every live process of p's session (p was started in a session of its own): the whole
    job at once, whatever process group the launcher gave its ranks, as when a node loses power."""
    for _ in range(500):
        members = session_members(p.pid)
        if not members:
            break
        for pid in members:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        p.poll()
        time.sleep(0.01)
    p.wait()


def killed_when(cmd, cwd, folder, runs):
    """Starts `cmd` in its own session and SIGKILLs the whole session once the journal in `folder` holds
    `runs` finished runs. Returns False when the command ended first."""
    p = subprocess.Popen(cmd, cwd=cwd, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    while p.poll() is None:
        if journaled_runs(folder) >= runs:
            kill_session(p)
            return True
        time.sleep(0.02)
    return False


def suite_resume(a, args, work):
    """The suite killed and resumed under 2 ranks, 3 ranks and one process (module comment)."""
    one = os.path.join(work, "np1")
    os.makedirs(os.path.join(one, "OUT"))
    run([a.tmdopt] + args, one)
    with open(os.path.join(one, "OUT", "summary.json")) as f:
        total = len(json.load(f)["runs"])
    folder = os.path.join(work, "killed")
    os.makedirs(os.path.join(folder, "OUT"))
    out = os.path.join(folder, "OUT")
    problems = []
    mpi = lambda n: [a.mpiexec, "--oversubscribe", "-np", str(n), a.tmdopt]
    if not killed_when(mpi(2) + args, folder, out, total // 3):
        return [f"the first run under -np 2 ended before its journal held {total // 3} of {total} runs"]
    before = journaled_runs(out)
    for n, kill_at in ((2, 2 * total // 3), (3, 5 * total // 6)):
        if not killed_when(mpi(n) + args + ["--resume"], folder, out, kill_at):
            return problems + [f"the resume under -np {n} ended before its journal held {kill_at} of {total} runs"]
        now = journaled_runs(out)
        print(f"resumed under -np {n} from {before} journaled runs, killed again at {now}")
        if now <= before:
            problems.append(f"-np {n}: the journal did not grow ({before} -> {now})")
        before = now
    p = run([a.tmdopt] + args + ["--resume"], folder)
    m = re.search(r"resuming from .*?: (\d+) finished runs to restore", p.stderr)
    restored = int(m.group(1)) if m else 0
    print(f"resumed under one process: {restored} of {total} runs restored, the rest computed")
    if not 0 < restored < total:
        problems.append(f"one process: {restored} runs restored of {total}")
    found, compared = compare(os.path.join(one, "OUT"), out, "killed and resumed")
    print(f"{compared} files compared with the uninterrupted one-process run's")
    return problems + found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("kind", nargs="?")
    ap.add_argument("--tmdopt")
    ap.add_argument("--mpiexec")
    ap.add_argument("--ranks", type=int, nargs="+", default=[2, 3])
    ap.add_argument("--not-built", action="store_true")
    ap.add_argument("--compare", nargs=2, metavar=("ONE", "OTHER"),
                    help="only compare two output folders (e.g. .ci/run's quick study on 1 and 2 ranks)")
    a = ap.parse_args()
    if a.compare:
        found, compared = compare(a.compare[0], a.compare[1], a.compare[1])
        print("\n".join(found) if found else f"{compared} files identical (timing and provenance aside)")
        return 1 if found else 0
    a.tmdopt = os.path.abspath(a.tmdopt) if a.tmdopt else a.tmdopt
    if a.not_built:
        print("SKIPPED: this build has no MPI component (apt-get install libopenmpi-dev openmpi-bin, then "
              "reconfigure; CMake option TMDOPT_MPI)")
        return SKIP
    work = tempfile.mkdtemp(prefix=f"tmdopt_mpi_{a.kind}_")
    try:
        args = setup(a.kind, work)
        if a.kind == "suite_resume":
            problems = suite_resume(a, args, work)
            print("\n".join(problems) if problems else "suite_resume: killed under mpirun, resumed under 2 and 3 "
                  "ranks and one process: the uninterrupted outputs")
            return 1 if problems else 0
        problems = []
        # One process, no launcher: the reference.
        one = os.path.join(work, "np1")
        os.makedirs(os.path.join(one, "OUT"))
        p = run([a.tmdopt] + args, one)
        # N ranks as an MPMD launch: rank 0 in a folder of its own, ranks 1..N-1 in another, with the same
        # relative output paths, so that anything a rank > 0 wrote would show up in the second folder.
        for n in a.ranks:
            r0, rest = os.path.join(work, f"np{n}_rank0"), os.path.join(work, f"np{n}_others")
            for d in (r0, rest):
                os.makedirs(os.path.join(d, "OUT"))
            p = run([a.mpiexec, "--oversubscribe", "-np", "1", "-wdir", r0, a.tmdopt] + args +
                    [":", "-np", str(n - 1), "-wdir", rest, a.tmdopt] + args, work)
            if a.kind.startswith("optimize") and p.stdout.count("wrote ") != 1:  # rank 0 alone prints
                problems.append(f"np {n}: the summary was printed {p.stdout.count('wrote ')} times")
            found, compared = compare(os.path.join(one, "OUT"), os.path.join(r0, "OUT"), f"np {n}")
            problems += found
            stray = sorted(files_under(rest) | set(os.listdir(os.path.join(rest, "OUT"))))
            if stray:
                problems.append(f"np {n}: ranks > 0 wrote files: {stray[:5]}")
            print(f"np {n}: {compared} files compared with the one-process run's; ranks > 0 wrote "
                  f"{len(stray)} files")
        if problems:
            print("\n".join(problems))
            return 1
        print(f"{a.kind}: identical outputs on 1, " + ", ".join(map(str, a.ranks)) + " ranks; ranks > 0 wrote "
              "nothing")
        return 0
    finally:
        if not os.environ.get("TMDOPT_KEEP_TEST_OUTPUT"):
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
