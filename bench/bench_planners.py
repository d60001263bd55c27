"""Benchmark: manoa's A* and exact optimum against peers, measured side by side in one run.

    pip install ".[bench]"        # pathfinding, networkx (python-motion-planning where it installs)
    python bench/bench_planners.py [--sizes 20 50 100 500] [--queries 10]

For each size, seeded solvable random maps (40 % single cells, corner to corner). Prints the median
query time of every planner and the ratios peer / manoa. Targets: A* on 100×100 at least 100× faster
than the `pathfinding` package; the exact optimum on 100×100 in ≤ 20 ms.
"""

from __future__ import annotations

import argparse
import math
import statistics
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[20, 50, 100, 500])
    ap.add_argument("--queries", type=int, default=5, help="maps per size")
    ap.add_argument("--repeat", type=int, default=5, help="timed repetitions per query")
    args = ap.parse_args()
    print(f"{'size':>5} {'planner':>24} {'median ms':>10} {'× manoa':>9}")
    for n in args.sizes:
        res = {}
        for q in range(args.queries):
            grid = manoa.GridMap.random(n, n, 0.4, seed=1000 + q)
            start, goal = (0.5, 0.5), (n - 0.5, n - 0.5)
            for planner in ["astar", "optimal"]:
                if planner == "optimal" and n > 200:
                    continue
                ms = [manoa.plan(grid, start, goal, planner=planner).wall_ms for _ in range(args.repeat)]
                res.setdefault(f"manoa {planner}", []).append(statistics.median(ms))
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
        base = {"pathfinding A*": "manoa astar", "networkx vis-graph A*": "manoa optimal"}
        for name, ts in res.items():
            m = statistics.median(ts)
            ref = base.get(name)
            ratio = f"{m / statistics.median(res[ref]):9.1f}" if ref in res else f"{'':9}"
            print(f"{n:>5} {name:>24} {m:>10.3f} {ratio}")


if __name__ == "__main__":
    main()
