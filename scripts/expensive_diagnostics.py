#!/usr/bin/python3
"""Why the surrogate is slow to 0.1 % on vbtmd (3 variables): numbers from committed runs, no new evaluations.

1. Leave-one-out (LOO) errors of the cubic RBF with a linear tail (the model `dycors` fits; here SciPy's
   RBFInterpolator(kernel="cubic", degree=1), the same interpolant) on the points each `dycors` run had
   evaluated after n points, in the unit cube and with the unit cube stretched along alpha (an anisotropic
   metric), next to the 0.1 % tolerance (1.84 µm) and the spread of the data.
2. The share of runs' evaluations on the mu = upper-bound ridge (the local minimum near 1.849 mm).
3. What the model fitted to a run's first n points predicts at the best point known, x* (D_z 1.83644 mm,
   results/study/methods.json, Nelder-Mead from the DH point), and where its own minimum is (L-BFGS-B on
   the model from the run's best point): the distance from the run's best point in the unit cube.
4. With --slices POINTS.csv VALUES.json (`tmdopt evaluate` of axis slices through x*): the excess over
   f(x*) at steps h and 2h along each variable (|h| -> twice the excess is a kink, h^2 -> four times a smooth
   minimum) and the interval of each variable, the others at x*, within 0.1 % of 1.8364 mm.
Usage: /usr/bin/python3 scripts/expensive_diagnostics.py [--slices P.csv V.json] RUN.json...
"""
import json
import sys

import numpy as np
from scipy.interpolate import RBFInterpolator
from scipy.optimize import minimize

LO = np.array([0.003, 0.6, 0.0])
HI = np.array([0.09, 1.4, 0.3])
REF = 1.8364
X_STAR = np.array([0.053006722398894666, 0.96798925146296, 0.031753935075410876])


def loo(u, f, scale):
    v = u * scale
    err = []
    for i in range(len(f)):
        keep = np.arange(len(f)) != i
        try:  # a point repeated in the data (a restart re-evaluating one) makes the system singular
            s = RBFInterpolator(v[keep], f[keep], kernel="cubic", degree=1)
        except np.linalg.LinAlgError:
            continue
        err.append(s(v[i:i + 1])[0] - f[i])
    return np.array(err)


def slices(points_csv, values_json):
    x = np.loadtxt(points_csv, delimiter=",")
    f = np.array(json.load(open(values_json))["f"])
    f0 = f[np.all(np.isclose(x, X_STAR, rtol=0, atol=1e-12), axis=1)][0]
    print("slices through x* = %s, f(x*) = %.5f mm" % (X_STAR.round(5).tolist(), f0))
    target = REF * 1.001
    for j, name in enumerate(("mu", "alpha", "zeta")):
        on = np.all(np.isclose(np.delete(x, j, axis=1), np.delete(X_STAR, j)), axis=1)
        t, v = x[on, j], f[on]
        order = np.argsort(t)
        t, v = t[order], v[order]
        h = 0.0025 * (HI[j] - LO[j]) * 0.8  # the fine slice's step: 0.2 % of the range
        rows = []
        for sign in (-1, 1):
            e1 = np.interp(X_STAR[j] + sign * h, t, v) - f0
            e2 = np.interp(X_STAR[j] + 2 * sign * h, t, v) - f0
            rows.append("%s: excess %.5f at h, %.5f at 2h (ratio %.2f)" % ("-" if sign < 0 else "+", e1, e2,
                                                                            e2 / e1))
        # the 0.1 % interval: walk out from x* on each side to the first slice point above the target
        # and interpolate linearly between it and the point before
        def crossing(ts, vs):
            for k in range(1, len(ts)):
                if vs[k] > target:
                    return ts[k - 1] + (target - vs[k - 1]) * (ts[k] - ts[k - 1]) / (vs[k] - vs[k - 1])
            return ts[-1]
        below = t <= X_STAR[j]
        lo = crossing(t[below][::-1], v[below][::-1])
        hi = crossing(t[t >= X_STAR[j]], v[t >= X_STAR[j]])
        print("  %-5s h = %.5f; %s; within 0.1 %%: [%.5f, %.5f], width %.5f = %.2f %% of its range" % (
            name, h, "; ".join(rows), lo, hi, hi - lo, 100 * (hi - lo) / (HI[j] - LO[j])))


def main(paths):
    if paths[:1] == ["--slices"]:
        slices(paths[1], paths[2])
        paths = paths[3:]
    print("LOO errors of the cubic RBF (mm); tolerance of the 0.1 %% target = %.4f mm" % (REF * 0.001))
    print("run  n  scale(mu,alpha,zeta)  median|e|  |e| at the best point  |e| on points within 1 %  std f")
    for path in paths:
        r = json.load(open(path))
        x = np.array([e["x"] for e in r["trace"] if e["status"] == "ok"])
        f = np.array([e["f"] for e in r["trace"] if e["status"] == "ok"])
        u = (x - LO) / (HI - LO)
        _, first = np.unique(np.round(u, 9), axis=0, return_index=True)  # repeated points once
        keep = np.sort(first)
        x, f, u = x[keep], f[keep], u[keep]
        for n in (30, 60):
            if len(f) < n:
                continue
            for scale in ((1, 1, 1), (1, 4, 1)):
                e = np.abs(loo(u[:n], f[:n], np.array(scale, float)))
                if len(e) < n:
                    continue
                near = f[:n] <= REF * 1.01
                print("s%-3d %2d %-20s %.4f     %.4f                 %s   %.4f" % (
                    r["seed"], n, str(scale), np.median(e), e[np.argmin(f[:n])],
                    ("%.4f (%d pts)" % (np.median(e[near]), near.sum())) if near.any() else "—", np.std(f[:n])))
        for n in (40, 60):
            s = RBFInterpolator(u[:n], f[:n], kernel="cubic", degree=1)
            b = int(np.argmin(f[:n]))
            m = minimize(lambda v: s(v[None])[0], u[b], bounds=[(0, 1)] * 3, method="L-BFGS-B")
            print("s%-3d %2d model at x*: %.5f (true 1.83644); run's best %.5f; model minimum %.5f at %.3f "
                  "from the run's best point" % (r["seed"], n, s(((X_STAR - LO) / (HI - LO))[None])[0], f[b],
                                                 m.fun, np.linalg.norm(m.x - u[b])))
        ridge = np.mean(u[:, 0] > 0.95)
        print("s%-3d share of evaluations with mu > 0.95 of its range: %.2f; best %.5f at %s" % (
            r["seed"], ridge, f.min(), np.round(x[np.argmin(f)], 4).tolist()))


if __name__ == "__main__":
    main(sys.argv[1:])
