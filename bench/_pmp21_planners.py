"""Helper run under python-motion-planning 2.1's own venv (never imported by manoa).

    /tmp/pmp21/bin/python bench/_pmp21_planners.py < job.json

stdin: {"jobs": [{"rows": ["..@.", ...] (top row first, '@' blocked), "start": [x, y], "goal": [x, y]
(cells, x right, y up from the bottom row), "repeat": k, "planners": ["astar", "theta"]}, ...]}
stdout: one JSON line {"version": ..., "results": [{"astar": {...}, "theta": {...}}, ...]} where each
entry has the median ms of ``planner.plan()`` (time.perf_counter; the planner is built and one untimed
warm-up call made first, so numba compilation and pmp's ESDF update are excluded), whether a path was
found, the path length in metres (= cells: resolution 1, cell centres) and its number of waypoints.

The pmp model: ``Grid(bounds=[[0, w], [0, h]], resolution=1)``, ``type_map[x, y] = TYPES.OBSTACLE``,
8-connected (``diagonal=True``) with pmp's default ``strict_collision=True`` (no diagonal step past a
blocked side cell; Theta*'s line of sight is a Bresenham cell walk with the same rule), paths between
cell centres.
"""

import json
import statistics
import sys
import time

from importlib.metadata import version

import numpy as np
from python_motion_planning.common import TYPES, Grid
from python_motion_planning.path_planner.graph_search.a_star import AStar
from python_motion_planning.path_planner.graph_search.theta_star import ThetaStar

PLANNERS = {"astar": AStar, "theta": ThetaStar}


def run_job(job):
    rows = job["rows"]
    h, w = len(rows), len(rows[0])
    tm = np.zeros((w, h), dtype=np.int8)
    for r, line in enumerate(rows):
        y = h - 1 - r
        for x, ch in enumerate(line):
            if ch == "@":
                tm[x, y] = TYPES.OBSTACLE
    start, goal = tuple(job["start"]), tuple(job["goal"])
    out = {}
    for name in job.get("planners", ["astar", "theta"]):
        grid = Grid(bounds=[[0, w], [0, h]], resolution=1.0, type_map=tm.copy())
        planner = PLANNERS[name](map_=grid, start=start, goal=goal, diagonal=True)
        path, info = planner.plan()  # warm-up (numba, lazy maps)
        ts = []
        for _ in range(max(1, int(job.get("repeat", 3)))):
            t0 = time.perf_counter()
            path, info = planner.plan()
            ts.append((time.perf_counter() - t0) * 1e3)
        out[name] = {"ms": statistics.median(ts), "found": bool(info["success"]),
                     "length": float(info["length"]) if info["success"] else None,
                     "nodes": len(path)}
    return out


def main():
    req = json.load(sys.stdin)
    try:
        ver = version("python-motion-planning")
    except Exception:
        ver = "?"
    print(json.dumps({"version": ver, "results": [run_job(j) for j in req["jobs"]]}))


if __name__ == "__main__":
    main()
