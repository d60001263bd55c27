"""Fleets on real maps: N robots with seeded start–goal pairs on a map as loaded (a ROS ``map_server`` YAML in
its map frame, a Moving AI ``.map``), prioritized coordination on Theta* guides, each run checked by the
independent trace checker; the CPU of a robot-step from ``wall_ms`` (the simulation alone) and the planning
before the run (``global_ms``).

    python bench/fleet_realmap.py --map FILE [--map FILE …] [--robots 8] [--runs 3] [--planner idwa-plus]
                                  [--radius 0.25] [--seed 0] [--out DIR]

Nothing ships with manoa: Nav2's ``warehouse.yaml`` (``nav2_bringup/maps``) or ``../shared/benchmarks/ros/depot.yaml``
are the kind of map meant. Each run ``t`` draws its robots from ``numpy.random.default_rng([seed, t])``: starts
and goals in the free cells' box, each keeping ``radius + 0.2`` m from every blocked cell, starts (and goals)
at least 1.5 m apart, a start at least a quarter of the box's shorter side from its goal and joined to it by an
``astar`` path at the robot's radius; headings along the straight line to the goal. The time limit is the
longest start–goal distance at 0.1 m/s plus 60 s. Prints per map: runs with every robot home without contact,
robots home, the mean makespan of those runs, µs per robot-step and the failed runs' statuses.
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import manoa
from _fleet_common import Tally
from realmap_heldout import free_box


def robots_for(grid, n, radius, rng):
    x0, y0, x1, y1 = free_box(grid)
    min_run = min(x1 - x0, y1 - y0) / 4
    keep = radius + 0.2

    def point():
        for _ in range(100_000):
            p = (round(float(rng.uniform(x0, x1)), 3), round(float(rng.uniform(y0, y1)), 3))
            if grid.clearance(*p) >= keep:
                return p
        raise SystemExit("no free point keeps the clearance on this map")

    starts, goals = [], []
    tries = 0
    while len(starts) < n:
        tries += 1
        if tries > 20_000:
            raise SystemExit(f"found only {len(starts)} of {n} robots' start–goal pairs")
        s, g = point(), point()
        if math.dist(s, g) < min_run:
            continue
        if any(math.dist(s, q) < 1.5 for q in starts) or any(math.dist(g, q) < 1.5 for q in goals):
            continue
        if manoa.plan(grid, s, g, planner="astar", clearance=radius).status != "ok":
            continue
        starts.append(s)
        goals.append(g)
    return list(zip(starts, goals))


def scenario_text(map_path, pairs, planner, radius, limit):
    lines = [f"map: {map_path}", "robots:"]
    for s, g in pairs:
        yaw = math.atan2(g[1] - s[1], g[0] - s[0])
        lines.append(f"  - {{start: [{s[0]}, {s[1]}, {yaw:.4f}], goal: [{g[0]}, {g[1]}], radius_m: {radius}}}")
    lines += [f"planner: {{name: {planner}}}", "global_planner: {name: theta}", "coordination: {}",
              f"sim: {{max_time_s: {limit}}}"]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--map", action="append", required=True, metavar="FILE")
    ap.add_argument("--robots", type=int, default=8)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--planner", default="idwa-plus")
    ap.add_argument("--radius", type=float, default=0.25, help="robot radius, m")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=None, help="folder for the scenarios and traces (default: a temp dir)")
    a = ap.parse_args(argv)
    out = Path(a.out or tempfile.mkdtemp(prefix="fleet-realmap-"))
    out.mkdir(parents=True, exist_ok=True)
    for path in a.map:
        mp = Path(path).resolve()
        grid = manoa.GridMap.load(str(mp))
        tally, t0 = Tally(), time.time()
        for t in range(a.runs):
            pairs = robots_for(grid, a.robots, a.radius, np.random.default_rng([a.seed, t]))
            limit = round(max(math.dist(s, g) for s, g in pairs) / 0.1 + 60)
            text = scenario_text(mp, pairs, a.planner, a.radius, limit)
            (out / f"{mp.stem}-{t}.yaml").write_text(text)
            tally.run(text, f"{mp.stem}-{t}", out, out / f"{mp.stem}-{t}-{a.planner}.jsonl", t)
        print(f"{mp.name} ({grid.width} × {grid.height} at {grid.resolution} m) {a.robots} robots, {a.planner}: "
              f"runs all home {tally.all_home}/{a.runs}  robots {tally.home}/{tally.robots}  "
              f"makespan {tally.makespan_s:.1f} s  {tally.us_per_robot_step:.0f} µs/robot-step (wall_ms)  "
              f"planning {tally.global_ms / a.runs:.0f} ms a run  {time.time() - t0:.0f} s  failed {tally.fails}",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
