#!/usr/bin/env python3
"""The table of results/bbob/README.md from a bbob campaign's statistics.json (so no figure is hand-typed).

Usage: scripts/bbob_readme_table.py results/bbob/statistics.json [--restarts]

Per dimension and bbob group: the fraction of (function, target, run) triples reached within the budget
(the last point of each ECDF; with --restarts the ECDF with simulated restarts at the budget), for the best
of the paper's methods, the best peer (NLopt and pagmo), CMA-ES with IPOP restarts (when the campaign has
it: the CMA-ES of COCO's literature), random search, and VAPS against PS; then the cell counts and the
final-target (1e-8) success counts of VAPS against PS.
"""
import json
import sys

PAPER = ["sweep", "grid:points=0", "boundary_grid:points=0", "ga", "ps", "vaps"]
CMAES = "restart:inner=[pagmo_cmaes],policy=ipop"
GROUPS = ["f1-5", "f6-9", "f10-14", "f15-19", "f20-24", "all"]


def at_budget(curve, budget_x):
    """The fraction at x = budget_x (the curve's last point at or below it)."""
    value = 0.0
    for x, f in zip(curve["x_log10_evaluations_per_dim"], curve["fraction"]):
        if x <= budget_x + 1e-9:
            value = f
    return value


def main(argv):
    restarts = "--restarts" in argv
    args = [a for a in argv[1:] if a != "--restarts"]
    with open(args[0]) as f:
        s = json.load(f)
    plain = {(c["optimizer"], c["dimension"], c["group"]): c for c in s["ecdf"]}
    curves = {(c["optimizer"], c["dimension"], c["group"]): c
              for c in s["ecdf_simulated_restarts" if restarts else "ecdf"]}
    optimizers = s["optimizers"]
    peers = [o for o in optimizers if o not in PAPER and o != "random"]
    cmaes = CMAES in optimizers
    dims = sorted({d for _, d, _ in curves})
    print("| D | group | best paper method | best peer |" + (" CMA-ES IPOP |" if cmaes else "") +
          " random | VAPS vs PS |")
    print("|---|---|---|---|" + ("---|" if cmaes else "") + "---|---|")
    vaps_ahead = ps_ahead = equal = 0
    for d in dims:
        for g in GROUPS:
            budget_x = max(plain[(o, d, g)]["x_log10_evaluations_per_dim"][-1] for o in optimizers)
            v = {o: at_budget(curves[(o, d, g)], budget_x) for o in optimizers}
            bp = max((o for o in PAPER if o in v), key=lambda o: v[o])
            bq = max(peers, key=lambda o: v[o])
            shown_bq = "CMA-ES IPOP" if bq == CMAES else bq
            print(f"| {d} | {g} | `{bp}` {v[bp]:.3f} | `{shown_bq}` {v[bq]:.3f} | " +
                  (f"{v[CMAES]:.3f} | " if cmaes else "") +
                  f"{v['random']:.3f} | {v['vaps']:.3f} vs {v['ps']:.3f} |")
            if g != "all":
                if round(v["vaps"], 3) > round(v["ps"], 3):
                    vaps_ahead += 1
                elif round(v["vaps"], 3) < round(v["ps"], 3):
                    ps_ahead += 1
                else:
                    equal += 1
    cells = vaps_ahead + ps_ahead + equal
    print(f"\nVAPS ahead in {vaps_ahead}, PS ahead in {ps_ahead}, equal in {equal} of the {cells} (group, D) "
          "cells (to 3 decimals)")
    succ = {(r["optimizer"], r["function"], r["dimension"]): r["successes"] for r in s["ert"]
            if abs(r["target_delta_f"] / 1e-8 - 1) < 1e-9}
    pairs = sorted({(f, d) for (_, f, d) in succ})
    more_vaps = sum(succ[("vaps", f, d)] > succ[("ps", f, d)] for f, d in pairs)
    more_ps = sum(succ[("ps", f, d)] > succ[("vaps", f, d)] for f, d in pairs)
    print(f"target 1e-8: VAPS more successful on {more_vaps}, PS on {more_ps} of {len(pairs)} (function, D)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
