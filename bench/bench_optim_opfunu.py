"""NOA, HHO and SO through ``manoa.optim.minimize`` on opfunu 1.0.4's CEC2017 F1 and F4 (the functions
the spec's reference numbers were measured on): median error over seeds beside the reference medians.

    pip install opfunu==1.0.4      # bench-only; never a core dependency
    python bench/bench_optim_opfunu.py [--seeds 10] [--dim 30]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import manoa

REFERENCE = {("so", "F1"): 6.0e6, ("noa", "F1"): 7.8e6, ("hho", "F1"): 4.4e8,
             ("so", "F4"): 183, ("noa", "F4"): 294, ("hho", "F4"): 1417}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--dim", type=int, default=30)
    ap.add_argument("--algorithms", default="noa,hho,so")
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


if __name__ == "__main__":
    main()
