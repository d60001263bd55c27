"""``manoa optimize``: several algorithms on a built-in test function, several seeds each.

Prints the median / best / worst final error per algorithm (the functions' minimum is 0, so the error is the
best cost) and, with ``--plot``, draws the median convergence curves (best-so-far cost against FEs, log y).

Example::

    manoa optimize --function shifted_rotated_rastrigin --algorithms noa,hho,so --dim 10 \
        --fe-budget 3000 --seeds 3 --plot conv.png
"""

from __future__ import annotations

import json
import statistics
from typing import Dict, List

import numpy as np

from ._args import EXIT_OK, BadInput, _nonneg_int, _pos_int
from ..exceptions import Error

#: Most coordinate updates (runs × FE budget × dimension) one ``manoa optimize`` command may ask for: 10¹⁰, the
#: time budget of one run in the Rust core (``manoa_optim::limits::MAX_EVALUATION_COORDS``, about a minute at a
#: few ns per coordinate) for the whole command, so many seeds cannot add up to hours.
MAX_COMMAND_COORDS = 1e10

#: Largest seed (the Rust core's seeds are unsigned 64-bit numbers).
MAX_SEED = 2 ** 64 - 1


def add_optimize(sub) -> None:
    """Adds the ``optimize`` sub-command to the sub-parsers ``sub``."""
    p = sub.add_parser("optimize", help="compare optimizers on a built-in test function",
                       description="Run each algorithm on a built-in test function for K seeds; print the median, "
                                   "best and worst final error; optionally plot median convergence curves.")
    p.add_argument("--function", required=True,
                   help="[shifted_][rotated_]<base>, base: sphere, rastrigin, ackley, rosenbrock, bent_cigar, "
                        "schwefel")
    p.add_argument("--algorithms", default="noa,hho,woabat,fho,so",
                   help="comma-separated registry names (default noa,hho,woabat,fho,so)")
    p.add_argument("--dim", type=_pos_int, default=30, help="dimension (default 30)")
    p.add_argument("--population", type=_pos_int, default=30, help="agents (default 30)")
    p.add_argument("--fe-budget", type=_pos_int, default=15000, help="evaluations per run (default 15000)")
    p.add_argument("--seeds", type=_pos_int, default=5, help="runs per algorithm (default 5)")
    p.add_argument("--seed", type=_nonneg_int, default=0,
                   help="master seed (default 0); also the seed of the function's shift and rotation")
    p.add_argument("--plot", metavar="FILE.png", default=None, help="draw the median convergence curves")
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    p.set_defaults(func=cmd_optimize)


def _curve_on_grid(history: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """Best-so-far cost at each FE count of ``grid`` (a step function of the history rows)."""
    idx = np.searchsorted(history[:, 0], grid, side="right") - 1
    out = np.full(grid.shape, np.nan)
    ok = idx >= 0
    out[ok] = history[idx[ok], 1]
    return out


def _check_sizes(args, n_algorithms: int) -> None:
    """Refuses sizes beyond the Rust core's limits (``manoa_optim::limits``) before anything is allocated: the
    dimension (checked by building the function once), then population and FE budget (checked by a run on the
    function whose budget is refused before it starts), and the command's total work."""
    from .. import _native

    if args.seed > MAX_SEED:
        raise BadInput(f"optimize: --seed {args.seed}: more than the largest seed {MAX_SEED}")
    for option, value in (("--dim", args.dim), ("--population", args.population), ("--fe-budget", args.fe_budget)):
        if value > MAX_SEED:
            raise BadInput(f"optimize: {option} {value}: far above the limit (see manoa.optim limits)")
    try:
        _native.TestFunction(args.function, args.dim, args.seed)
    except Error as e:
        raise BadInput(f"optimize: --dim {args.dim}: {str(e).split(': ', 1)[-1]}") from None
    total = float(args.seeds) * n_algorithms * args.fe_budget * args.dim
    if total > MAX_COMMAND_COORDS:
        raise BadInput(f"optimize: --seeds {args.seeds} × {n_algorithms} algorithms × --fe-budget {args.fe_budget} "
                       f"× --dim {args.dim} = {total:.3g} coordinate updates, more than the limit of "
                       f"{MAX_COMMAND_COORDS:.0e}")


def cmd_optimize(args) -> int:
    """Runs the ``optimize`` sub-command; returns the exit status."""
    from .. import _native
    from .._outputs import FIGURE_EXTENSIONS, check_output
    from ..optim import algorithm_names, function_names, minimize

    if args.plot:
        check_output(args.plot, "--plot", FIGURE_EXTENSIONS)
    if args.function not in function_names():
        raise BadInput(f"optimize: unknown function {args.function!r} (names: [shifted_][rotated_]<base>, base one "
                       f"of sphere, rastrigin, ackley, rosenbrock, bent_cigar, schwefel)")
    algos = [a.strip() for a in args.algorithms.split(",") if a.strip()]
    if not algos:
        raise BadInput("optimize: --algorithms is empty")
    known = algorithm_names()
    for a in algos:
        if a not in known:
            raise BadInput(f"optimize: unknown algorithm {a!r} in --algorithms (known: {', '.join(known)})")
    if len(set(algos)) != len(algos):
        raise BadInput("optimize: --algorithms lists an algorithm twice")
    if args.population < 2:
        raise BadInput(f"optimize: --population {args.population}: must be at least 2")
    if args.fe_budget < args.population:
        raise BadInput(f"optimize: --fe-budget {args.fe_budget} is below --population {args.population}")
    if args.dim < 2 and ("bent_cigar" in args.function or "rosenbrock" in args.function):
        raise BadInput(f"optimize: --dim {args.dim}: {args.function} needs at least 2 dimensions")
    _check_sizes(args, len(algos))

    bounds = [(-100.0, 100.0)] * args.dim
    grid = np.unique(np.linspace(1, args.fe_budget, 200).round().astype(np.int64))
    results: Dict[str, dict] = {}
    for a in algos:
        finals: List[float] = []
        curves = []
        for k in range(args.seeds):
            s = _native.derive_seed(args.seed, ["optimize", args.function, a, str(k)])
            try:
                r = minimize(args.function, bounds, algorithm=a, population=args.population,
                             fe_budget=args.fe_budget, seed=s, function_seed=args.seed)
            except Error as e:  # a population or FE budget beyond manoa_optim::limits, refused before the run
                raise BadInput(f"optimize: {e}") from None
            finals.append(r.fun)
            curves.append(_curve_on_grid(r.history, grid))
        results[a] = {"median": statistics.median(finals), "best": min(finals), "worst": max(finals),
                      "errors": finals, "median_curve": np.nanmedian(np.vstack(curves), axis=0)}

    if args.plot:
        from ..plots import pyplot

        plt = pyplot()
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for a, r in results.items():
            y = np.maximum(r["median_curve"], 1e-300)
            ax.plot(grid, y, label=f"{a} (median {r['median']:.3g})")
        ax.set_yscale("log")
        ax.set_xlabel("function evaluations")
        ax.set_ylabel("best-so-far cost (median of %d runs)" % args.seeds)
        ax.set_title(f"{args.function}, D = {args.dim}, population {args.population}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="best", framealpha=0.85, fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        plt.close(fig)

    if args.json:
        print(json.dumps({"function": args.function, "dim": args.dim, "population": args.population,
                          "fe_budget": args.fe_budget, "seeds": args.seeds, "seed": args.seed,
                          "algorithms": {a: {k: r[k] for k in ("median", "best", "worst", "errors")}
                                         for a, r in results.items()},
                          "plot": args.plot}))
    else:
        print(f"{args.function}, D = {args.dim}, population {args.population}, {args.fe_budget} FEs, "
              f"{args.seeds} seeds (master seed {args.seed}); final error (minimum is 0)")
        print(f"{'algorithm':<14} {'median':>12} {'best':>12} {'worst':>12}")
        for a, r in sorted(results.items(), key=lambda kv: kv[1]["median"]):
            print(f"{a:<14} {r['median']:>12.4g} {r['best']:>12.4g} {r['worst']:>12.4g}")
        if args.plot:
            print(f"plot: {args.plot}")
    return EXIT_OK
