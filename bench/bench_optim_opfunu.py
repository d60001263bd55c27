"""NOA, HHO and SO through ``manoa.optim.minimize`` on opfunu 1.0.4's CEC2017 F1 and F4 (the functions
the spec's reference numbers were measured on): median error over seeds beside the reference medians.

    pip install opfunu==1.0.4      # bench-only; never a core dependency
    python bench/bench_optim_opfunu.py [--seeds 10] [--dim 30] [--hho-port]

``--hho-port`` adds the budget question for HHO: the numpy port of ``HHO.m`` (``bench/hho_m_port.py``) run
for its configured 500 iterations (which reproduces the spec's HHO medians and spends ≈ 34,500 FEs) and
stopped at 15,000 FEs, beside manoa's HHO at 15,000 FEs and at the port's own evaluation count.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

import manoa

REFERENCE = {("so", "F1"): 6.0e6, ("noa", "F1"): 7.8e6, ("hho", "F1"): 4.4e8,
             ("so", "F4"): 183, ("noa", "F4"): 294, ("hho", "F4"): 1417}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--dim", type=int, default=30)
    ap.add_argument("--algorithms", default="noa,hho,so")
    ap.add_argument("--hho-port", action="store_true", help="also run the HHO.m port at both budgets")
    args = ap.parse_args()
    from opfunu.cec_based import cec2017

    funcs = {"F1": cec2017.F12017(ndim=args.dim), "F4": cec2017.F42017(ndim=args.dim)}
    print(f"{'alg':>5} {'fn':>3} {'median error':>13} {'reference':>11} {'ratio':>7} {'s/run':>6}")
    for alg in args.algorithms.split(","):
        for name, f in funcs.items():
            errs, t0 = [], time.perf_counter()
            for s in range(args.seeds):
                res = manoa.optim.minimize(lambda x: float(f.evaluate(x)), f.bounds.tolist(), algorithm=alg,
                                           population=30, fe_budget=15000, seed=s)
                errs.append(res.fun - f.f_global)
            med = statistics.median(errs)
            ref = REFERENCE.get((alg, name))
            ratio = f"{med / ref:7.2f}" if ref else ""
            print(f"{alg:>5} {name:>3} {med:13.4g} {ref if ref else '':>11} {ratio} "
                  f"{(time.perf_counter() - t0) / args.seeds:6.2f}")
    if args.hho_port:
        hho_budgets(funcs, args.seeds)


def hho_budgets(funcs, seeds):
    """HHO.m's port at its two budgets beside manoa's HHO at 15,000 FEs and at the port's FE count."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from hho_m_port import hho

    print(f"\nHHO budgets ({seeds} seeds; median error, median FEs)")
    print(f"{'fn':>3} {'run':<44} {'median error':>13} {'FEs':>7}")
    for name, f in funcs.items():
        lb, ub = f.bounds[:, 0], f.bounds[:, 1]
        full = [hho(f.evaluate, lb, ub, seed=s) for s in range(seeds)]
        cut = [hho(f.evaluate, lb, ub, max_fe=15000, seed=s) for s in range(seeds)]
        port_fes = int(statistics.median(o[1] for o in full))
        rows = [("HHO.m port, T = 500 (as configured)", full),
                ("HHO.m port, T = 500, stopped at 15000 FEs", cut)]
        for fes in (15000, port_fes):
            ours = [manoa.optim.minimize(lambda x: float(f.evaluate(x)), f.bounds.tolist(), algorithm="hho",
                                         population=30, fe_budget=fes, seed=s) for s in range(seeds)]
            rows.append((f"manoa hho, {fes} FEs", [(r.fun, r.nfev) for r in ours]))
        for label, out in rows:
            err = statistics.median(o[0] - f.f_global for o in out)
            print(f"{name:>3} {label:<44} {err:13.4g} {statistics.median(o[1] for o in out):7.0f}")


if __name__ == "__main__":
    main()
