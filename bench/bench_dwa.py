"""Benchmark: one DWA/IDWA control step with 20 disc obstacles, manoa beside python-motion-planning 2.1.

    python bench/bench_dwa.py [--steps 20] [--pmp-python /tmp/pmp21/bin/python]

The scene (the spec's): a 22 m open map, the robot (radius 0.5 m) at (1.5, 1.5) heading π/4 at 0.4
m/s toward (20, 20), 20 disc obstacles of radius 0.5 m (seeded). Two windows:

* matched — PythonRobotics': v ∈ [0, 1] m/s by 0.01, ω ∈ ±40°/s by 1°/s, 3 s at 0.1 s
  (≈ 8,000 rollouts × 31 poses);
* defaults — manoa's (v ≤ 0.5 m/s, accelerations 0.5 m/s² and 200°/s² within one 0.1 s step).

Reported: CPU time per control step and per rollout pose (``time.process_time`` around the native
call, which runs on one thread with the GIL released). python-motion-planning 2.1 runs in its own
virtual environment (``--pmp-python``; never a manoa dependency), as a subprocess in the same run,
on the same obstacles, with its own DWA at the matched window and at its own defaults
(``bench/_pmp21_dwa.py``: its model differs — static obstacles rasterised on a 0.1 m grid, clearance from
that grid's ESDF, heading scored against a lookahead pose; the per-pose ratio is the comparable number).
Targets: PythonRobotics spends 3.1 µs per pose; the target is ≤ 10 ns per pose.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import textwrap
import time

from manoa import _native


def obstacles(seed: int = 1, n: int = 20):
    rng = random.Random(seed)
    return [(rng.uniform(2, 20), rng.uniform(2, 20), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0.5)
            for _ in range(n)]


def bench_manoa(planner: str, matched: bool, steps: int, repeat: int = 5):
    obs = obstacles()
    cpu = []
    for _ in range(repeat):
        t0 = time.process_time()
        rollouts, poses, _wall = _native.bench_dwa_step(planner, obs, matched=matched, steps=steps)
        cpu.append((time.process_time() - t0) / steps)
    per_step = statistics.median(cpu)
    return {"rollouts": rollouts, "poses": poses, "ms_per_step": per_step * 1e3,
            "ns_per_pose": per_step * 1e9 / (rollouts * poses)}


PMP_SCRIPT = textwrap.dedent(r"""
    import json, sys, time, math
    import numpy as np
    obs = json.loads(sys.argv[1]); steps = int(sys.argv[2])
    out = {}
    try:
        import python_motion_planning as pmp
        out["version"] = getattr(pmp, "__version__", "?")
        out["api"] = sorted(n for n in dir(pmp) if "dwa" in n.lower() or "DWA" in n)
    except Exception as e:
        out["error"] = f"import failed: {type(e).__name__}: {e}"
        print(json.dumps(out)); sys.exit(0)
    print(json.dumps(out))
""")


def bench_pmp(python: str, steps: int):
    if not os.path.exists(python):
        return {"error": f"{python} not found (create it: python3 -m venv /tmp/pmp21 && "
                         f"/tmp/pmp21/bin/pip install python-motion-planning==2.1)"}
    obs = [[o[0], o[1], o[4]] for o in obstacles()]
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_pmp21_dwa.py")
    args = [python, script, json.dumps(obs), str(steps)] if os.path.exists(script) else \
        [python, "-c", PMP_SCRIPT, json.dumps(obs), str(steps)]
    try:
        r = subprocess.run(args, capture_output=True, text=True, timeout=900)
    except subprocess.TimeoutExpired:
        return {"error": "timed out"}
    try:
        return json.loads(r.stdout.strip().splitlines()[-1])
    except (ValueError, IndexError):
        return {"error": (r.stderr.strip().splitlines() or ["no output"])[-1]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20, help="control steps per timing (matched window)")
    ap.add_argument("--pmp-python", "--pmp21", dest="pmp_python", default="/tmp/pmp21/bin/python",
                    help="python of a venv with python-motion-planning 2.1 (skipped when missing)")
    a = ap.parse_args(argv)
    print("one control step, 20 disc obstacles (CPU time, median of 5)")
    print(f"{'planner':>8} {'window':>8} {'rollouts':>9} {'poses':>6} {'ms/step':>9} {'ns/pose':>8}")
    ours = {}
    for matched in (True, False):
        for planner in ("DWA", "IDWA"):
            r = bench_manoa(planner, matched, a.steps if matched else 50 * a.steps)
            ours[(planner, matched)] = r
            print(f"{planner:>8} {'matched' if matched else 'default':>8} {r['rollouts']:>9} {r['poses']:>6} "
                  f"{r['ms_per_step']:>9.3f} {r['ns_per_pose']:>8.2f}")
    p = bench_pmp(a.pmp_python, max(1, a.steps // 10))
    if "error" in p:
        print(f"python-motion-planning 2.1 skipped: {p['error']}")
    elif "ns_per_pose" in p:
        print(f"python-motion-planning {p.get('version', '2.1')} DWA (its own model: static discs rasterised on a "
              f"0.1 m grid, ESDF clearance; see bench/_pmp21_dwa.py), CPU time:")
        for key, label, mine in (("matched", "matched", ours[("DWA", True)]), ("defaults", "pmp-dflt", ours[("DWA", False)])):
            r = p.get(key, p)
            print(f"{'pmp2.1':>8} {label:>8} {r['rollouts']:>9} {r['poses']:>6.0f} {r['ms_per_step']:>9.3f} "
                  f"{r['ns_per_pose']:>8.0f}   = {r['ns_per_pose'] / 1e3:.1f} µs per pose, "
                  f"{r['ns_per_pose'] / mine['ns_per_pose']:,.0f}× manoa DWA {'matched' if key == 'matched' else 'default'} per pose"
                  + (f", {r['ms_per_step'] / mine['ms_per_step']:,.0f}× per step" if key == "matched" else ""))
    else:
        print(f"python-motion-planning 2.1 imports (DWA classes: {', '.join(p.get('api', []))}), but its timed "
              f"step is not wired yet (bench/_pmp21_dwa.py absent): no peer number in this run")
    print("targets: ≤ 10 ns per rollout pose (PythonRobotics: 3.1 µs per pose)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
