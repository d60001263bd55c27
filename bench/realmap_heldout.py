"""Held-out real maps, checked the way issue 12 says: start and goal in the map frame, every planner's path
starts and ends there and keeps its clearance from every blocked and unknown cell (checked every 5 mm), a
point outside the map frame exits 2 from the CLI, and per query ``optimal ≤ theta ≤ astar`` in length with
the times beside each other.

    python bench/realmap_heldout.py --map FILE [--map FILE …] [--clearance 0,0.1,0.2] [--queries 10]
                                    [--min-distance 0] [--seed 7] [--repeat 3]

Maps are loaded as a user loads them (``manoa.GridMap.load``: a ROS ``map_server`` YAML with a non-zero
``origin``, a Moving AI ``.map``, …); nothing ships with manoa. Nav2's own maps, e.g. ``warehouse.yaml``,
``tb3_sandbox.yaml`` (``nav2_bringup/maps``) and ``map_circular.yaml`` (``nav2_system_tests/maps``), are the
family the issue names. Queries: seeded uniform points of the free cells' box in the map frame, both at least the clearance from
every blocked cell, at least ``--min-distance`` metres apart (default: a quarter of the shorter side of the free cells' box),
joined by an ``astar`` path keeping the clearance. Each planner is timed ``--repeat`` times per query
(median) through ``manoa.plan``; the ratios are per query, to ``astar``. The clearance along a path is
``GridMap.clearance`` (the exact distance to the nearest blocked square or the border) at points 5 mm
apart on every segment.
"""

from __future__ import annotations

import argparse
import math
import statistics
import subprocess
import sys
import time

import numpy as np

import manoa

PLANNERS = ["astar", "theta", "optimal", "shortcut"]


def path_clearance(grid, pts: np.ndarray, step_m: float = 0.005) -> float:
    low = math.inf
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, math.ceil(math.dist(a, b) / step_m))
        for k in range(n + 1):
            q = a + (b - a) * (k / n)
            low = min(low, grid.clearance(float(q[0]), float(q[1])))
    return low


def free_box(grid):
    """The map-frame box `(x0, y0, x1, y1)` of the free cells (SLAM maps are mostly unknown space)."""
    rows, cols = np.nonzero(~grid.to_array())  # row 0 is the top row
    ox, oy, res, h = *grid.origin, grid.resolution, grid.height
    return (ox + cols.min() * res, oy + (h - 1 - rows.max()) * res,
            ox + (cols.max() + 1) * res, oy + (h - rows.min()) * res)


def queries(grid, n, clearance, min_dist, seed):
    x0, y0, x1, y1 = free_box(grid)
    rng = np.random.default_rng(seed)
    out, tries = [], 0
    while len(out) < n and tries < 200_000:
        tries += 1
        s = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)))
        g = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)))
        if math.dist(s, g) < min_dist:
            continue
        try:
            if manoa.plan(grid, s, g, planner="astar", clearance=clearance).status != "ok":
                continue
        except manoa.PointError:  # in a blocked cell or too close to one
            continue
        out.append((s, g))
    return out


def timed(grid, s, g, name, clearance, repeat):
    manoa.plan(grid, s, g, planner=name, clearance=clearance)  # the map's cached data, the buffers
    ts, p = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        p = manoa.plan(grid, s, g, planner=name, clearance=clearance)
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts) * 1e3, p


def outside_exit_status(path: str, grid) -> tuple[int, str]:
    ox, oy = grid.origin
    r = subprocess.run([sys.executable, "-m", "manoa", "plan", path, "--start", str(ox - 1.0), str(oy + 0.5),
                        "--goal", str(ox + 0.5), str(oy + 0.5)], capture_output=True, text=True)
    return r.returncode, (r.stderr.strip().splitlines() or [""])[-1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--map", action="append", required=True, metavar="FILE", help="a map to check (repeatable)")
    ap.add_argument("--clearance", default="0,0.1,0.2", help="comma-separated clearances, m")
    ap.add_argument("--queries", type=int, default=10)
    ap.add_argument("--min-distance", type=float, default=0.0,
                    help="metres between start and goal (0: a quarter of the shorter side of the free cells' box)")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    for path in args.map:
        grid = manoa.GridMap.load(path)
        ox, oy = grid.origin
        print(f"\n== {path}: {grid.width} × {grid.height} at {grid.resolution} m, origin ({ox:g}, {oy:g})")
        code, msg = outside_exit_status(path, grid)
        print(f"a start 1 m outside the map frame: exit {code} ({msg})")
        x0, y0, x1, y1 = free_box(grid)
        min_dist = args.min_distance or min(x1 - x0, y1 - y0) / 4
        for c in (float(x) for x in args.clearance.split(",")):
            qs = queries(grid, args.queries, c, min_dist, args.seed)
            times = {k: [] for k in PLANNERS}
            ratios = {k: [] for k in PLANNERS[1:]}
            bad_ends = bad_clear = bad_order = no_path = 0
            for s, g in qs:
                lengths = {}
                for name in PLANNERS:
                    ms, p = timed(grid, s, g, name, c, args.repeat)
                    if p.status != "ok":
                        no_path += 1
                        print(f"  {name}: {p.status} from {s} to {g}")
                        continue
                    pts = np.asarray(p.path, dtype=float)
                    if tuple(pts[0]) != s or tuple(pts[-1]) != g:
                        bad_ends += 1
                        print(f"  {name}: ends {tuple(pts[0])} → {tuple(pts[-1])}, asked {s} → {g}")
                    low = path_clearance(grid, pts)
                    if low < c - 1e-9:
                        bad_clear += 1
                        print(f"  {name}: clearance {low:.5f} m < {c} m from {s} to {g}")
                    lengths[name] = p.length_m
                    times[name].append(ms)
                if {"astar", "theta", "optimal"} <= lengths.keys():
                    if not (lengths["optimal"] <= lengths["theta"] + 1e-9 <= lengths["astar"] + 2e-9):
                        bad_order += 1
                        print("  order: " + ", ".join(f"{k} {v:.3f} m" for k, v in lengths.items())
                              + f" from {s} to {g}")
                for name in ratios:
                    if name in lengths and "astar" in lengths:
                        ratios[name].append(times[name][-1] / times["astar"][-1])
            if not qs:
                print(f"clearance {c} m: no query found")
                continue
            med = {k: statistics.median(v) for k, v in times.items() if v}
            print(f"clearance {c} m, {len(qs)} queries ≥ {min_dist:.1f} m: median ms "
                  + ", ".join(f"{k} {v:.2f}" for k, v in med.items())
                  + "; per query / astar: "
                  + ", ".join(f"{k} median {statistics.median(v):.2f}× max {max(v):.2f}×"
                              for k, v in ratios.items() if v))
            print(f"  ends wrong {bad_ends}, clearance violations {bad_clear}, optimal ≤ theta ≤ astar violated on "
                  f"{bad_order}/{len(qs)}, no path {no_path}")


if __name__ == "__main__":
    main()
