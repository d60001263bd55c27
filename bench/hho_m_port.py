"""A line-by-line numpy port of the reference code ``HHO.m`` (Heidari et al. 2019), counting every
call of the objective — the rapid dives' re-evaluations of ``X(i,:)`` included.

It exists to answer one question: on what budget were the spec's reference HHO medians measured?
Run for ``T = 500`` iterations, as ``HHO.m`` is configured, it reproduces them (opfunu 1.0.4 CEC2017 F1
4.435e8, F4 1417 over seeds 0–9) while spending ≈ 34,500 evaluations, not 15,000.

    python bench/hho_m_port.py            # the two budgets, F1 and F4, 10 seeds (≈ 1 min)
"""

from __future__ import annotations

import math
import statistics
import sys

import numpy as np


class _Budget(Exception):
    pass


def levy(rng, d, beta=1.5):
    """``Levy.m`` of the reference code: Mantegna's step, no 0.01 factor."""
    sigma = (math.gamma(1 + beta) * math.sin(math.pi * beta / 2)
             / (math.gamma((1 + beta) / 2) * beta * 2 ** ((beta - 1) / 2))) ** (1 / beta)
    u = rng.standard_normal(d) * sigma
    v = rng.standard_normal(d)
    return u / np.abs(v) ** (1 / beta)


def hho(fobj, lb, ub, n=30, iterations=500, max_fe=None, seed=0):
    """``HHO.m`` with ``N = n``, ``T = iterations``; stops early once ``max_fe`` evaluations are spent.

    Returns (best cost, evaluations used, iterations completed)."""
    rng = np.random.default_rng(seed)
    dim = len(lb)
    fe = 0

    def f(x):
        nonlocal fe
        if max_fe is not None and fe >= max_fe:
            raise _Budget
        fe += 1
        return fobj(x)

    X = rng.random((n, dim)) * (ub - lb) + lb
    rabbit_loc, rabbit_e = np.zeros(dim), math.inf
    t = 0
    try:
        while t < iterations:
            for i in range(n):
                X[i] = np.clip(X[i], lb, ub)
                fit = f(X[i])
                if fit < rabbit_e:
                    rabbit_e, rabbit_loc = fit, X[i].copy()
            e1 = 2 * (1 - t / iterations)
            for i in range(n):
                e = e1 * (2 * rng.random() - 1)
                if abs(e) >= 1:
                    q = rng.random()
                    xr = X[int(math.floor(n * rng.random()))].copy()
                    if q < 0.5:
                        X[i] = xr - rng.random() * np.abs(xr - 2 * rng.random() * X[i])
                    else:
                        X[i] = (rabbit_loc - X.mean(axis=0)) - rng.random() * ((ub - lb) * rng.random() + lb)
                    continue
                r = rng.random()
                if r >= 0.5 and abs(e) < 0.5:
                    X[i] = rabbit_loc - e * np.abs(rabbit_loc - X[i])
                if r >= 0.5 and abs(e) >= 0.5:
                    jump = 2 * (1 - rng.random())
                    X[i] = (rabbit_loc - X[i]) - e * np.abs(jump * rabbit_loc - X[i])
                if r < 0.5:
                    jump = 2 * (1 - rng.random())
                    base = X[i] if abs(e) >= 0.5 else X.mean(axis=0)
                    x1 = rabbit_loc - e * np.abs(jump * rabbit_loc - base)
                    if f(x1) < f(X[i]):
                        X[i] = x1
                    else:
                        x2 = rabbit_loc - e * np.abs(jump * rabbit_loc - base) + rng.random(dim) * levy(rng, dim)
                        if f(x2) < f(X[i]):
                            X[i] = x2
            t += 1
    except _Budget:
        pass
    return rabbit_e, fe, t


def budgets_table(seeds=10, dim=30, fe_budget=15000):
    """The port on opfunu's F1 and F4: at ``T = 500`` (its own budget) and stopped at ``fe_budget``."""
    from opfunu.cec_based import cec2017

    rows = []
    for name, fn in [("F1", cec2017.F12017(ndim=dim)), ("F4", cec2017.F42017(ndim=dim))]:
        lb, ub = fn.bounds[:, 0], fn.bounds[:, 1]
        for label, kw in [("T = 500 (HHO.m as configured)", {}),
                          (f"T = 500, stopped at {fe_budget} FEs", {"max_fe": fe_budget})]:
            out = [hho(fn.evaluate, lb, ub, max_fe=kw.get("max_fe"), seed=s) for s in range(seeds)]
            rows.append((name, label, statistics.median(o[0] - fn.f_global for o in out),
                         statistics.median(o[1] for o in out), statistics.median(o[2] for o in out)))
    return rows


if __name__ == "__main__":
    seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    print(f"{'fn':>3} {'budget':<36} {'median error':>13} {'FEs':>7} {'iterations':>10}")
    for name, label, err, fes, its in budgets_table(seeds):
        print(f"{name:>3} {label:<36} {err:13.4g} {fes:7.0f} {its:10.0f}")
