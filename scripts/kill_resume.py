#!/usr/bin/env python3
"""Kill a real run with SIGKILL at seeded random moments, resume it, and compare with an uninterrupted run.

Issue 12's test at full size (CTest's Resume.* tests do the same on a miniature study and a small suite,
so that CI stays fast): the command is run once uninterrupted (its wall time T), then KILLS times into a
fresh folder, killed with SIGKILL after a uniform random delay in (0.05 T, 0.95 T) (numpy-free: Python's
random.Random(seed)), and continued with `--resume` until it exits 0. Each resumed folder must hold the
same files as the uninterrupted one, equal after dropping timing and provenance (the comparison of
tests/mpi/check_ranks.py: JSON without provenance and wall times, Markdown without the wall column).

With --launcher (e.g. "mpirun --oversubscribe -np 2"; suites only) the killed run and its resumes run under
it, the whole job killed at once (every process of its session, as when a node loses power), and the
reference stays one process: the check is that a job killed under mpirun resumes to one process's outputs.

Usage:
  scripts/kill_resume.py --tmdopt build/bin/tmdopt study [--kills 10] [--seed 1]   # tmdopt study --quick
  scripts/kill_resume.py --tmdopt build/bin/tmdopt suite CAMPAIGN.json [--kills 10]   (its "out" replaced)
  scripts/kill_resume.py --tmdopt build/bin/tmdopt suite CAMPAIGN.json --launcher "mpirun -np 2"
Prints one line per kill (delay, whether the journal held work, the resume's wall time) and exits 1 on any
difference.
"""
import argparse
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tests", "mpi"))
import check_ranks  # noqa: E402  (the one comparison of outputs, shared with the MPI check)


def command(args, here):
    """The command for a run whose folder is `here`/out; it runs with `here` as its working directory, so
    that every run names its output folder alike ("out") and the outputs can be compared as they are."""
    tmdopt = os.path.abspath(args.tmdopt)
    if args.kind == "study":
        return [tmdopt, "study", "--quick", "--no-plots", "--out", "out"]
    with open(args.campaign) as f:
        campaign = json.load(f)
    campaign["out"] = "out"
    os.makedirs(here, exist_ok=True)
    with open(os.path.join(here, "campaign.json"), "w") as f:
        json.dump(campaign, f)
    return [tmdopt, "suite", "campaign.json", "--no-plots"]


def run(cmd, here, log):
    t0 = time.monotonic()
    with open(log, "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=here, env=check_ranks.ENV)
    return rc, time.monotonic() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("kind", choices=["study", "suite"])
    ap.add_argument("campaign", nargs="?")
    ap.add_argument("--tmdopt", required=True)
    ap.add_argument("--kills", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", help="folder for the runs (default: a new temporary folder)")
    ap.add_argument("--launcher", default="", help='e.g. "mpirun --oversubscribe -np 2": the killed runs and '
                    "their resumes run under it (the reference does not)")
    args = ap.parse_args()
    launcher = args.launcher.split()
    if launcher and args.kind != "suite":
        ap.error("--launcher: only a suite resumes under mpirun (a study keeps no journal there)")
    if args.kind == "suite" and not args.campaign:
        ap.error("suite needs a CAMPAIGN")
    work = args.work or tempfile.mkdtemp(prefix="tmdopt-kill-")
    os.makedirs(work, exist_ok=True)
    here = os.path.join(work, "reference")
    os.makedirs(here, exist_ok=True)
    reference = os.path.join(here, "out")
    rc, full_s = run(command(args, here), here, os.path.join(work, "reference.log"))
    if rc != 0:
        sys.exit(f"kill_resume: the uninterrupted run failed (exit {rc}); see {work}/reference.log")
    print(f"kill_resume: uninterrupted {args.kind} took {full_s:.1f} s; outputs in {reference}")
    rng = random.Random(args.seed)
    failures = 0
    for i in range(args.kills):
        here = os.path.join(work, f"kill{i}")
        os.makedirs(here, exist_ok=True)
        out = os.path.join(here, "out")
        delay = rng.uniform(0.05, 0.95) * full_s
        with open(os.path.join(work, f"kill{i}.log"), "w") as f:
            p = subprocess.Popen(launcher + command(args, here), stdout=f, stderr=subprocess.STDOUT, cwd=here,
                                 env=check_ranks.ENV, start_new_session=True)
            try:
                p.wait(timeout=delay)
                killed = False
            except subprocess.TimeoutExpired:
                check_ranks.kill_session(p)
                killed = True
        journal = os.path.exists(os.path.join(out, "journal.sqlite"))
        resumes, rc, resume_s = 0, 1, 0.0
        while rc != 0 and resumes < 3:
            resumes += 1
            rc, resume_s = run(launcher + command(args, here) + ["--resume"], here,
                               os.path.join(work, f"kill{i}.resume.log"))
        problems, compared = check_ranks.compare(reference, out, f"kill {i}")
        if rc != 0:
            problems.append(f"kill {i}: the resume failed (exit {rc}); see {work}/kill{i}.resume.log")
        status = "OK" if not problems else "DIFFERS"
        print(f"kill {i}: after {delay:.1f} s ({'killed' if killed else 'had finished'}, journal "
              f"{'kept' if journal else 'absent'}); resume {resume_s:.1f} s; {compared} files compared: {status}")
        for line in problems:
            print("  " + line)
        failures += bool(problems)
    print(f"kill_resume: {args.kills - failures} of {args.kills} killed runs resumed to the uninterrupted outputs")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
