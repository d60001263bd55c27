"""Quality and speed of manoa's optimizers beside the spec's reference numbers and mealpy 3.0.3.

Shifted-rotated Bent Cigar (F1), Rastrigin (F4) and Ackley at D = 30, population 30, 15,000 FEs: the median
final error over ``--seeds`` runs of manoa's NOA, HHO, SO, WOABAT and FHO, beside the reference medians of
``spec/metaheuristics.md`` and beside mealpy's HHO, WOA and BA run here on the same functions (manoa's
built-in functions wrapped as Python callables). Then the wall time per run on a built-in function against
mealpy's HHO, and the ratio.

mealpy is a bench-only extra (never a core dependency)::

    python -m venv /tmp/benchvenv && /tmp/benchvenv/bin/pip install mealpy==3.0.3
    python bench/bench_optim.py --mealpy-site /tmp/benchvenv/lib/python3.11/site-packages

Without mealpy the script says so and runs manoa's part only.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from manoa import _native
from manoa.optim import minimize, test_function

FUNCTIONS = {  # label -> (manoa name, reference medians from spec/metaheuristics.md)
    "F1 Bent Cigar": ("shifted_rotated_bent_cigar",
                      {"SO": 6.0e6, "NOA": 7.8e6, "HHO": 4.4e8, "WOA": 4.5e9, "FHO": 4.2e10, "BA": 7.7e10}),
    "F4 Rastrigin": ("shifted_rotated_rastrigin",
                     {"SO": 183, "NOA": 294, "HHO": 1417, "WOA": 6488, "FHO": 5.6e4, "BA": 1.05e5}),
    "Ackley": ("shifted_rotated_ackley", {}),
}
MANOA = {"NOA": "noa", "HHO": "hho", "SO": "so", "WOABAT": "woabat", "FHO": "fho"}
D, POP, FES = 30, 30, 15000


def load_mealpy(site):
    if site:
        sys.path.append(str(Path(site)))
    try:
        import mealpy  # noqa: F401
        from mealpy import BA, HHO, WOA, FloatVar

        return {"HHO": HHO.OriginalHHO, "WOA": WOA.OriginalWOA, "BA": BA.OriginalBA}, FloatVar, mealpy.__version__
    except Exception as e:  # noqa: BLE001 - any failure: skip the peer
        print(f"mealpy is not available ({type(e).__name__}: {e}); running manoa's part only")
        return None, None, None


def run_mealpy(cls, FloatVar, f, seed, fes=FES):
    problem = {"obj_func": lambda x: f(x), "bounds": FloatVar(lb=[-100.0] * D, ub=[100.0] * D),
               "minmax": "min", "log_to": None}
    model = cls(epoch=100000, pop_size=POP)
    best = model.solve(problem, termination={"max_fe": fes}, seed=seed)
    return float(best.target.fitness), int(model.nfe_counter)


def fmt(v):
    return "—" if v is None else f"{v:.3g}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--mealpy-seeds", type=int, default=None, help="seeds for mealpy (default: --seeds)")
    ap.add_argument("--mealpy-site", default=None, help="a site-packages folder holding mealpy 3.0.3")
    ap.add_argument("--function-seed", type=int, default=0, help="seed of the shift and rotation")
    args = ap.parse_args()
    mealpy_algos, FloatVar, mealpy_version = load_mealpy(args.mealpy_site)
    mseeds = args.mealpy_seeds or args.seeds
    bounds = [(-100.0, 100.0)] * D
    print(f"D = {D}, population {POP}, {FES} FEs; manoa {args.seeds} seeds"
          + (f", mealpy {mealpy_version} {mseeds} seeds" if mealpy_algos else "") + "; median final error")
    for label, (name, ref) in FUNCTIONS.items():
        print(f"\n## {label} ({name}, function seed {args.function_seed})")
        print(f"{'algorithm':<10} {'manoa':>10} {'mealpy':>10} {'spec ref':>10}")
        rows = {}
        for key, algo in MANOA.items():
            errs = [minimize(name, bounds, algorithm=algo, population=POP, fe_budget=FES,
                             seed=_native.derive_seed(0, ["bench_optim", name, algo, str(k)]),
                             function_seed=args.function_seed).fun for k in range(args.seeds)]
            rows[key] = [statistics.median(errs), None]
        if mealpy_algos:
            f = test_function(name, D, args.function_seed)
            for key, cls in mealpy_algos.items():
                errs = [run_mealpy(cls, FloatVar, f, seed=k)[0] for k in range(mseeds)]
                rows.setdefault(key, [None, None])[1] = statistics.median(errs)
        for key in ["NOA", "SO", "HHO", "WOABAT", "WOA", "FHO", "BA"]:
            if key in rows or key in ref:
                m, p = rows.get(key, [None, None])
                print(f"{key:<10} {fmt(m):>10} {fmt(p):>10} {fmt(ref.get(key)):>10}")

    for name in ["shifted_rotated_rastrigin", "sphere"]:
        time_hho(name, bounds, mealpy_algos, FloatVar)


def _median_time(fn, reps):
    t = []
    for k in range(reps):
        t0 = time.perf_counter()
        out = fn(k)
        t.append(time.perf_counter() - t0)
    return statistics.median(t), out


def time_hho(name, bounds, mealpy_algos, FloatVar, reps=5):
    """Wall time per HHO run on ``name`` (D = 30, 15k FEs): manoa built-in, manoa on a callable, mealpy."""
    print(f"\n## time per run ({name}, HHO, D = {D}, {FES} FEs)")
    f = test_function(name, D, 0)
    manoa_s, _ = _median_time(lambda k: minimize(name, bounds, algorithm="hho", population=POP, fe_budget=FES,
                                                 seed=k, function_seed=0), reps)
    callable_s, _ = _median_time(lambda k: minimize(f, bounds, algorithm="hho", population=POP, fe_budget=FES,
                                                    seed=k), reps)
    print(f"manoa hho, built-in function (Rust, GIL released): {manoa_s * 1e3:9.2f} ms per run")
    print(f"manoa hho, same function as a Python callable:     {callable_s * 1e3:9.2f} ms per run")
    if mealpy_algos:
        mealpy_s, (_, nfe) = _median_time(lambda k: run_mealpy(mealpy_algos["HHO"], FloatVar, f, seed=k), 3)
        print(f"mealpy OriginalHHO, Python callable ({nfe} FEs):   {mealpy_s * 1e3:9.2f} ms per run")
        ratio = mealpy_s / manoa_s
        print(f"ratio mealpy / manoa built-in: {ratio:.0f}x (target >= 100x): {'met' if ratio >= 100 else 'NOT met'}")
        print(f"ratio mealpy / manoa callable: {mealpy_s / callable_s:.1f}x")

if __name__ == "__main__":
    main()
