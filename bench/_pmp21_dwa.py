"""Helper run under python-motion-planning 2.1's own venv (never imported by manoa): one DWA step.

    /tmp/pmp21/bin/python bench/_pmp21_dwa.py '[[x, y, r], ...]' STEPS

Builds pmp 2.1's ``controller.DWA`` on the scene of ``bench_dwa.py`` as close as its model allows:

* robot: ``DiffDriveRobot(radius=0.5)`` (unicycle: pmp samples (v_x, v_y, ω) in the robot frame; the
  diff-drive model pins the lateral window to one value) at (1.5, 1.5) heading π/4, goal (20, 20) as a
  two-point path (pmp's DWA is a path tracker: its heading term scores the distance and angle to a
  lookahead pose on that path, not to the goal);
* obstacles: pmp has no moving-disc obstacles: the discs are rasterised, static, onto a 22 m ×
  22 m ``Grid`` at 0.1 m (cells whose centre lies in a disc), and pmp's clearance term reads the ESDF of
  that grid at each rollout pose (manoa: exact distances to discs moving at their velocities);
* windows: "matched" — PythonRobotics' v ∈ [0, 1] m/s by 0.01, ω ∈ ±40°/s by 1°/s, 3 s at 0.1 s
  (pmp's window is vel ± action bound × dt, so the robot starts at 0.5 m/s with bounds ±5 m/s²,
  ±400°/s²); "pmp defaults" — its own vel_reso (0.2 m/s, 15°/s), predict_time = lookahead / max speed
  (1 s at 0.5 m/s), robot action bounds ±1, dt 0.1 s, starting at 0.4 m/s.

Rollouts and poses are counted by wrapping ``DWA._forward_sim`` during one untimed warm-up call (it
also compiles pmp's numba kernels); then ``get_action`` is timed with ``time.process_time`` over STEPS
calls (median). Prints one JSON line.
"""

import json
import math
import statistics
import sys
import time
import warnings

import numpy as np
from gymnasium import spaces
from importlib.metadata import version

from python_motion_planning.common import TYPES, Grid
from python_motion_planning.common.env.robot.diff_drive_robot import DiffDriveRobot
from python_motion_planning.controller.path_tracker.dwa import DWA

SIZE, RES = 22.0, 0.1
START, GOAL = (1.5, 1.5, math.pi / 4), (20.0, 20.0)


def build_grid(obs):
    n = int(round(SIZE / RES))
    c = (np.arange(n) + 0.5) * RES
    X, Y = np.meshgrid(c, c, indexing="ij")  # type_map[x, y]
    tm = np.zeros((n, n), dtype=np.int8)
    for x, y, r in obs:
        tm[(X - x) ** 2 + (Y - y) ** 2 <= r * r] = TYPES.OBSTACLE
    g = Grid(bounds=[[0, SIZE], [0, SIZE]], resolution=RES, type_map=tm)
    g.update_esdf()
    return g


def build(grid, matched):
    if matched:
        v0, max_v, max_w = 0.5, 1.0, math.radians(40) + 1e-9
        amin, amax = [-5.0, 0.0, -math.radians(400)], [5.0, 0.0, math.radians(400)]
        kw = dict(vel_reso=np.array([0.01, 0.01, math.radians(1)]), predict_time=3.0)
    else:
        v0, max_v, max_w = 0.4, 0.5, math.radians(200)
        amin, amax = [-1.0, 0.0, -1.0], [1.0, 0.0, 1.0]
        kw = {}
    robot = DiffDriveRobot(radius=0.5, max_lin_speed=max_v, max_ang_speed=max_w, action_min=amin, action_max=amax)
    lo, hi = np.array(amin), np.array(amax)
    ctrl = DWA(observation_space=spaces.Box(-np.inf, np.inf, shape=(6,)), action_space=spaces.Box(lo, hi),
               dt=0.1, path=[START[:2], GOAL], max_lin_speed=max_v, max_ang_speed=max_w, robot_model=robot,
               obstacle_grid=grid, **kw)
    th = START[2]
    obs = np.array([START[0], START[1], th, v0 * math.cos(th), v0 * math.sin(th), 0.0])
    return ctrl, obs


def bench(grid, matched, steps):
    ctrl, obs = build(grid, matched)
    counts = {"rollouts": 0, "poses": 0}
    orig = ctrl._forward_sim

    def counted(pose, vel):
        traj = orig(pose, vel)
        counts["rollouts"] += 1
        counts["poses"] += len(traj)
        return traj

    ctrl._forward_sim = counted
    ctrl.get_action(obs)  # warm-up + count
    ctrl._forward_sim = orig
    ts = []
    for _ in range(steps):
        t0 = time.process_time()
        ctrl.get_action(obs)
        ts.append(time.process_time() - t0)
    per_step = statistics.median(ts)
    rollouts = counts["rollouts"]
    poses = counts["poses"] / max(1, rollouts)
    return {"rollouts": rollouts, "poses": round(poses, 2), "ms_per_step": per_step * 1e3,
            "ns_per_pose": per_step * 1e9 / max(1, counts["poses"]), "steps_timed": steps}


def main():
    warnings.filterwarnings("ignore")  # gymnasium's float32 Box casts, pmp's 1/0 in its orient score
    obs = json.loads(sys.argv[1])
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    grid = build_grid(obs)
    out = {"version": version("python-motion-planning"), "grid_cells": int(grid.shape[0] * grid.shape[1])}
    out["matched"] = bench(grid, True, steps)
    out["defaults"] = bench(grid, False, max(steps, 20))
    out.update(out["matched"])  # bench_dwa.py reads the top-level numbers (matched window)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
