"""Benchmark: manoa's A* and exact optimum against peers, measured side by side in one run.

    pip install ".[bench]"        # pathfinding, networkx (python-motion-planning where it installs)
    python bench/bench_planners.py [--sizes 20 50 100 500] [--queries 10] [--pmp21 /tmp/pmp21/bin/python]

For each size, seeded solvable random maps (40 % single cells, corner to corner). Prints the median
query time of every planner and the ratios peer / manoa. Targets: A* on 100×100 at least 100× faster
than the `pathfinding` package; the exact optimum on 100×100 in ≤ 20 ms.

python-motion-planning 2.1's A* and Theta* run on the same maps and queries in a subprocess under their
own interpreter (``--pmp21``, its venv; never a manoa dependency) through ``bench/_pmp21_planners.py``,
which times only ``planner.plan()``. Up to ``--pmp21-max-size`` (default 100: its search loop is Python
over numba kernels, 0.06–0.35 s per A* query at 100×100, so 500×500 would take minutes). Printed: pmp A* / manoa astar, and the
path length / exact optimum of pmp Theta*, manoa ``theta`` and manoa ``astar`` (median over queries).
"""

from __future__ import annotations

import argparse
import math
import json
import os
import statistics
import subprocess
import time

import manoa
from manoa import _native


def median_ms(fn, repeat):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(ts)


def pathfinding_astar(grid, start_cell, goal_cell):
    from pathfinding.core.diagonal_movement import DiagonalMovement
    from pathfinding.core.grid import Grid
    from pathfinding.finder.a_star import AStarFinder

    arr = grid.to_array()  # row 0 top
    matrix = [[0 if b else 1 for b in row] for row in arr]
    g = Grid(matrix=matrix)
    finder = AStarFinder(diagonal_movement=DiagonalMovement.only_when_no_obstacle)
    h = grid.height

    def run():
        g.cleanup()
        s = g.node(start_cell[0], h - 1 - start_cell[1])
        e = g.node(goal_cell[0], h - 1 - goal_cell[1])
        path, _ = finder.find_path(s, e, g)
        return path

    return run


def networkx_visibility(grid, start, goal):
    import networkx as nx

    pts = [start, goal] + [tuple(p) for p in _native.convex_corners(grid)]
    edges = _native.visibility_edges(grid, pts)
    G = nx.Graph()
    for a, b in edges:
        G.add_edge(a, b, weight=math.dist(pts[a], pts[b]))

    def run():
        return nx.astar_path_length(G, 0, 1, heuristic=lambda u, v: math.dist(pts[u], pts[v]), weight="weight")

    return run, len(pts), len(edges)


def grid_rows(grid):
    """Top-first rows of '.'/'@' (the `_pmp21_planners.py` job format)."""
    return ["".join("@" if b else "." for b in row) for row in grid.to_array()]


def run_pmp21(python, jobs, timeout=600):
    """Run python-motion-planning 2.1's A*/Theta* on `jobs` in its own interpreter; (results, error)."""
    if not os.path.exists(python):
        return None, f"{python} not found (python3 -m venv /tmp/pmp21 && /tmp/pmp21/bin/pip install python-motion-planning==2.1)"
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_pmp21_planners.py")
    try:
        r = subprocess.run([python, script], input=json.dumps({"jobs": jobs}), capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, f"timed out after {timeout} s"
    try:
        return json.loads(r.stdout.strip().splitlines()[-1]), None
    except (ValueError, IndexError):
        return None, (r.stderr.strip().splitlines() or ["no output"])[-1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[20, 50, 100, 500])
    ap.add_argument("--queries", type=int, default=5, help="maps per size")
    ap.add_argument("--repeat", type=int, default=5, help="timed repetitions per query")
    ap.add_argument("--pmp21", default="/tmp/pmp21/bin/python",
                    help="python of a venv with python-motion-planning 2.1 (skipped when missing)")
    ap.add_argument("--pmp21-max-size", type=int, default=100, help="largest size given to pmp 2.1")
    args = ap.parse_args()
    pmp_ok = os.path.exists(args.pmp21)
    if not pmp_ok:
        print(f"python-motion-planning 2.1 skipped: {args.pmp21} not found (--pmp21 PATH)")
    summary = []
    print(f"{'size':>5} {'planner':>24} {'median ms':>10} {'× manoa':>9}  (length / exact optimum, median over queries)")
    for n in args.sizes:
        res = {}
        lengths = {}  # planner -> per-query length / optimum
        jobs, optima = [], []
        for q in range(args.queries):
            grid = manoa.GridMap.random(n, n, 0.4, seed=1000 + q)
            start, goal = (0.5, 0.5), (n - 0.5, n - 0.5)
            plans = {}
            for planner in ["astar", "theta", "optimal"]:
                if planner == "optimal" and n > 200:
                    continue
                runs = [manoa.plan(grid, start, goal, planner=planner) for _ in range(args.repeat)]
                plans[planner] = runs[0]
                res.setdefault(f"manoa {planner}", []).append(statistics.median(r.wall_ms for r in runs))
            opt = plans["optimal"].length_m if "optimal" in plans and plans["optimal"].ok else None
            optima.append(opt)
            if opt:
                for planner in ["astar", "theta"]:
                    if plans[planner].ok:
                        lengths.setdefault(f"manoa {planner}", []).append(plans[planner].length_m / opt)
            if pmp_ok and n <= args.pmp21_max_size:
                jobs.append({"rows": grid_rows(grid), "start": [0, 0], "goal": [n - 1, n - 1],
                             "repeat": args.repeat, "planners": ["astar", "theta"]})
            try:
                run = pathfinding_astar(grid, (0, 0), (n - 1, n - 1))
                res.setdefault("pathfinding A*", []).append(median_ms(run, max(1, args.repeat // (1 + n // 100))))
            except ImportError:
                pass
            if n <= 100:
                try:
                    run, _, _ = networkx_visibility(grid, start, goal)
                    res.setdefault("networkx vis-graph A*", []).append(median_ms(run, args.repeat))
                except ImportError:
                    pass
        if jobs:
            out, err = run_pmp21(args.pmp21, jobs)
            if err:
                print(f"{n:>5} python-motion-planning 2.1 skipped: {err}")
            else:
                for q, r in enumerate(out["results"]):
                    for key, name in [("astar", "pmp2.1 A*"), ("theta", "pmp2.1 Theta*")]:
                        res.setdefault(name, []).append(r[key]["ms"])
                        if r[key]["found"] and optima[q]:
                            lengths.setdefault(name, []).append(r[key]["length"] / optima[q])
                        elif not r[key]["found"]:
                            print(f"{n:>5} {name} found no path on query {q}")
        elif pmp_ok:
            print(f"{n:>5} python-motion-planning 2.1 skipped at this size (> --pmp21-max-size {args.pmp21_max_size}; "
                  f"25× the cells of 100×100: seconds per query for its Python A* and Theta*, minutes for the run)")
        base = {"pathfinding A*": "manoa astar", "networkx vis-graph A*": "manoa optimal",
                "pmp2.1 A*": "manoa astar", "pmp2.1 Theta*": "manoa theta"}
        for name, ts in res.items():
            m = statistics.median(ts)
            ref = base.get(name)
            ratio = f"{m / statistics.median(res[ref]):9.1f}" if ref in res else f"{'':9}"
            lr = f"  length/optimum {statistics.median(lengths[name]):.3f}" if lengths.get(name) else ""
            print(f"{n:>5} {name:>24} {m:>10.3f} {ratio}{lr}")


if __name__ == "__main__":
    main()
