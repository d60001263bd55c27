"""MANOA plan time at the default budget on 30×30 and 100×100 maps, beside python-motion-planning
1.1.1's PSO and ACO where they install (``--pmp PYTHON``: the interpreter of a venv holding
python-motion-planning==1.1.1, e.g. /tmp/pmp111/bin/python).

    python bench/bench_manoa.py [--repeat 5] [--pmp /tmp/pmp111/bin/python]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import time

import manoa

PMP_SNIPPET = r"""
import json, sys, time
import numpy as np
n, algo, obstacles = int(sys.argv[1]), sys.argv[2], json.loads(sys.argv[3])
from python_motion_planning.utils import Grid
from python_motion_planning import global_planner as gp
env = Grid(n + 2, n + 2)
obs = env.obstacles
for (x, y) in obstacles:
    obs.add((x + 1, y + 1))
env.update(obs)
cls = {"pso": gp.PSO, "aco": gp.ACO}[algo]
p = cls(start=(1, 1), goal=(n, n), env=env)
t = time.perf_counter()
cost, path, _ = p.plan()
print(json.dumps({"ms": (time.perf_counter() - t) * 1e3, "cost": cost, "nodes": len(path)}))
"""


def bench(n: int, repeat: int):
    times, ratios = [], []
    for seed in range(repeat):
        m = manoa.GridMap.random(n, n, 0.35, seed=seed, style="blocks")
        s, g = (0.5, 0.5), (n - 0.5, n - 0.5)
        opt = manoa.plan(m, s, g, planner="optimal").length_m
        t = time.perf_counter()
        p = manoa.plan(m, s, g, planner="manoa", seed=7)
        times.append((time.perf_counter() - t) * 1e3)
        ratios.append(p.length_m / opt)
    return statistics.median(times), statistics.median(ratios)


def pmp(python: str, n: int, algo: str):
    m = manoa.GridMap.random(n, n, 0.35, seed=0, style="blocks")
    arr = m.to_array()  # top row first
    obstacles = [(i, n - 1 - r) for r in range(n) for i in range(n) if arr[r, i]]
    try:
        out = subprocess.run([python, "-c", PMP_SNIPPET, str(n), algo, json.dumps(obstacles)], capture_output=True,
                             text=True, timeout=600)
    except (OSError, subprocess.SubprocessError) as e:
        return f"did not run ({e.__class__.__name__})"
    if out.returncode != 0:
        return "did not run: " + (out.stderr.strip().splitlines() or ["?"])[-1][:120]
    d = json.loads(out.stdout.strip().splitlines()[-1])
    return f"{d['ms']:.0f} ms, cost {d['cost']:.2f}, {d['nodes']} nodes"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--pmp", default=None, help="python of a venv with python-motion-planning==1.1.1")
    ap.add_argument("--pmp-sizes", type=int, nargs="*", default=[30],
                    help="map sizes for PSO/ACO (default 30: their 30x30 PSO alone took 229 s here)")
    a = ap.parse_args()
    for n in (30, 100):
        ms, r = bench(n, a.repeat)
        print(f"manoa {n}x{n} (35% blocks, corners, default budget): median {ms:.1f} ms, median length/optimum {r:.4f}")
    for n in a.pmp_sizes:
        for algo in ("pso", "aco"):
            res = pmp(a.pmp, n, algo) if a.pmp else "not run (no --pmp interpreter given; pip install python-motion-planning==1.1.1 in a separate venv)"
            print(f"python-motion-planning 1.1.1 {algo.upper()} {n}x{n}: {res}")


if __name__ == "__main__":
    main()
