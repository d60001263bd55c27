"""Held-out fleet scenes: the kinds of the ``fleet`` suite in other geometries, written as scenario YAML files
in the documented schema (only ``global_planner: {name: theta}`` and ``coordination: {}`` beside the robots,
the map and the planner), each run checked by the independent trace checker.

    python bench/fleet_heldout.py [--planner idwa] [--kinds door,bay,bays2,cross,circle8,circle16]
                                  [--runs 10] [--offset 0] [--coordination "plan_margin_m: 0.45"]
                                  [--obstacles 0] [--window "refine: {…}"] [--theta "centres: true"]
                                  [--default-time] [--out DIR]

Kinds (robots r = 0.3 m; each run ``t`` draws its geometry from ``random.Random(kind, t)``):

* ``door``: a room 10, 12 or 14 m wide and 8 m high, a 0.2 m wall across it with a 1.4 m door at a random
  height (3–4 m), 3 + 3 robots swapping (goals ± 0.3 m off the start rows);
* ``bay`` / ``bays2``: a 1.4 m corridor (10–16 / 16–20 m) with one bay at 35–65 % of its length, or two near
  a third and two thirds, above or below the corridor; 1 + 1 / 2 + 2 head-on;
* ``cross``: two 2 m corridors crossing in a square of 14, 16 or 18 m, 4 robots to the opposite ends;
* ``circle8`` / ``circle16``: a circle swap of radius max(4, 0.9 N / 2π) plus 0–1.5 m, rotated at random.

Seeds 0–9 (``--offset 0``) were used to choose ``coordination.plan_margin_m``; report on others
(``--offset 100``). The time limit is the longest start–goal distance at 0.1 m/s plus 60 s (``--default-time``:
the scenario default, 300 s). Prints per kind: runs with every robot home without contact, robots home, the
mean makespan of those runs, the CPU of a robot-step (the runs' ``wall_ms`` over their ``robot_steps``) and the
failed runs' statuses.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from _fleet_common import Tally
from manoa import _native
from manoa.experiments import fleet_scenes as fs


def circle(n, rng):
    radius = max(4.0, n * 0.9 / (2 * math.pi)) + rng.uniform(0, 1.5)
    side = math.ceil((2 * radius + 4.0) / 0.5) * 0.5
    c, off = side / 2, rng.uniform(0, 2 * math.pi)
    robots = []
    for k in range(n):
        a = off + 2 * math.pi * k / n
        robots.append(fs._robot((c + radius * math.cos(a), c + radius * math.sin(a)),
                                (c - radius * math.cos(a), c - radius * math.sin(a))))
    return fs._empty(side, side, 0.5), 0.5, robots


def door(rng):
    res, w, h = 0.1, rng.choice([10.0, 12.0, 14.0]), 8.0
    a = fs._empty(w, h, res)
    x = w / 2
    fs._block(a, res, x - 0.1, 0, x + 0.1, h)
    dy = rng.uniform(3.0, 4.0)
    fs._block(a, res, x - 0.1, dy, x + 0.1, dy + 1.4, value=False)
    ys = [2.5, 4.0, 5.5]
    robots = ([fs._robot((1.5, y), (w - 1.5, y + rng.uniform(-0.3, 0.3))) for y in ys]
              + [fs._robot((w - 1.5, y), (1.5, y + rng.uniform(-0.3, 0.3))) for y in ys])
    return a, res, robots


def corridor(rng, bays):
    res = 0.1
    length = rng.choice([10.0, 14.0, 16.0]) if bays == 1 else rng.choice([16.0, 20.0])
    a = np.ones((40, int(round(length / res))), dtype=bool)
    fs._block(a, res, 0, 1.0, length, 2.4, value=False)
    xs = ([length * rng.uniform(0.35, 0.65)] if bays == 1
          else [length / 3 + rng.uniform(-1, 1), 2 * length / 3 + rng.uniform(-1, 1)])
    up = rng.random() < 0.5
    for bx in xs:
        if up:
            fs._block(a, res, bx - 0.8, 2.4, bx + 0.8, 3.6, value=False)
        else:
            fs._block(a, res, bx - 0.8, 0.0, bx + 0.8, 1.0, value=False)
    if bays == 1:
        robots = [fs._robot((1.0, 1.7), (length - 1.0, 1.7)), fs._robot((length - 1.0, 1.7), (1.0, 1.7))]
    else:
        robots = [fs._robot((1.0, 1.7), (length - 2.5, 1.7)), fs._robot((2.5, 1.7), (length - 1.0, 1.7)),
                  fs._robot((length - 1.0, 1.7), (2.5, 1.7)), fs._robot((length - 2.5, 1.7), (1.0, 1.7))]
    return a, res, robots


def cross(rng):
    res, side = 0.1, rng.choice([14.0, 16.0, 18.0])
    c = side / 2
    a = np.ones((int(side / res), int(side / res)), dtype=bool)
    fs._block(a, res, c - 1, 0, c + 1, side, value=False)
    fs._block(a, res, 0, c - 1, side, c + 1, value=False)
    ends = [(c, 1.0), (side - 1.0, c), (c, side - 1.0), (1.0, c)]
    return a, res, [fs._robot(ends[k], ends[(k + 2) % 4]) for k in range(4)]


KINDS = {"door": door, "bay": lambda r: corridor(r, 1), "bays2": lambda r: corridor(r, 2), "cross": cross,
         "circle8": lambda r: circle(8, r), "circle16": lambda r: circle(16, r)}


def scenario_text(map_name, robots, planner, coordination, obstacles, seed, max_time_s, window="", guide=""):
    rows = "\n".join(f"  - {{start: {json.dumps(s)}, goal: {json.dumps(g)}, radius_m: 0.3}}" for s, g in robots)
    win = f", window: {{{window}}}" if window else ""
    extra = f", options: {{{guide}}}" if guide else ""
    text = (f"map: {map_name}\nrobots:\n{rows}\nplanner: {{name: {planner}{win}}}\nglobal_planner: {{name: theta{extra}}}\n"
            f"coordination: {{{coordination}}}\n")
    if max_time_s is not None:
        text += f"sim: {{max_time_s: {max_time_s}}}\n"
    if obstacles:
        text += f"obstacles: {{count: {obstacles}, radius_m: 0.3, speed_mps: [0.2, 0.4], seed: {seed}}}\n"
    return text


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--planner", default="idwa")
    ap.add_argument("--kinds", default=",".join(KINDS))
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--offset", type=int, default=0, help="first run index (0: the training seeds)")
    ap.add_argument("--coordination", default="", help="the coordination block's keys, e.g. 'plan_margin_m: 0.3'")
    ap.add_argument("--obstacles", type=int, default=0)
    ap.add_argument("--theta", default="", help="the global planner's option keys, e.g. 'centres: true' (Theta* over "
                    "cell centres, the guide before session 10)")
    ap.add_argument("--window", default="", help="the planner's window keys, e.g. 'refine: {v_resolution_mps: 0.03, "
                    "yaw_rate_resolution_rps: 0.0873}'")
    ap.add_argument("--default-time", action="store_true", help="no sim.max_time_s (the default, 300 s)")
    ap.add_argument("--out", default=None, help="folder for the maps, scenarios and traces (default: a temp dir)")
    a = ap.parse_args(argv)
    out = Path(a.out or tempfile.mkdtemp(prefix="fleet-heldout-"))
    out.mkdir(parents=True, exist_ok=True)
    for kind in a.kinds.split(","):
        tally, t0 = Tally(), time.time()
        for t in range(a.offset, a.offset + a.runs):
            rng = random.Random(sum(map(ord, kind)) * 1000 + t)
            blocked, res, robots = KINDS[kind](rng)
            mp = out / f"{kind}-{t}.yaml"
            _native.GridMap.from_array(blocked, resolution=res).save(str(mp))
            longest = max(math.dist(s[:2], g) for s, g in robots)
            limit = None if a.default_time else min(600, round(longest / 0.1 + 60))
            text = scenario_text(mp.name, robots, a.planner, a.coordination, a.obstacles, t, limit, a.window, a.theta)
            (out / f"{kind}-{t}-scenario.yaml").write_text(text)
            tally.run(text, f"{kind}-{t}", out, out / f"{kind}-{t}-{a.planner}.jsonl", t)
        print(f"{kind:9s} {a.planner:9s} runs all home {tally.all_home}/{a.runs}  robots {tally.home}/{tally.robots}  "
              f"makespan {tally.makespan_s:.1f} s  {tally.us_per_robot_step:.0f} µs/robot-step (wall_ms)  "
              f"{time.time() - t0:.0f} s  failed {tally.fails}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
