"""Benchmark: one fleet step, per robot, in the circle swap — manoa beside ORCA (RVO2 via ``pyrvo``).

    python bench/bench_fleet.py [--sizes 4,8,16,32,64] [--planner idwa-plus] [--coordination | --prioritized]
                                [--max-time 120] [--resolution 1.0] [--window "refine: {…}"] [--json]

The scene: N robots (radius 0.3 m, 0.5 m/s) evenly on a circle of radius ``max(4, N / 2π)`` m (neighbours
about 1 m apart) in an open square map of 1 m cells (``--resolution``: the same map in finer cells), each
going to the antipodal point; no moving obstacles. (Static obstacles at several resolutions:
``cargo run --release -p manoa-core --example fleet_timing -- 8 0.05 pillars``.)
manoa runs it as a scenario (``manoa.simulate``; the local planner ``--planner``, optionally with
``coordination: {}`` — without a global planner, the reactive priority coordination — or, with ``--prioritized``,
``global_planner: {name: theta}`` beside it: prioritized planning in space–time, whose schedule is part of the
CPU column and not of the wall column); ORCA (RVO2's solver through ``pyrvo``: neighbour distance 5 m as manoa's sensing
range, 10 neighbours, time horizons 5 s, the same radius, speed and 0.1 s step; preferred velocity toward
the goal) runs the same starts and goals in the same process, in the same run.

Reported per N:

* manoa: the CPU time of the whole ``simulate`` call (``time.process_time``; the scenario's set-up is a
  negligible part) per robot-step, and ``wall_ms / robot_steps`` from the run (the simulation alone: the
  world's steps — sensing, every robot's local planner, coordination and recovery, motion, collision
  checks; one thread; wall-clock, so inflated on a loaded machine);
* ORCA: CPU time of ``do_step`` (and setting the preferred velocities) per agent-step;
* robots home without contact (manoa: status ``reached``; ORCA: within 0.5 m of the goal, no two discs
  ever overlapping), runs with every robot home, deadlocked robots (manoa's status ``deadlock``);
* the ratios manoa / ORCA: ``ratio step`` of the fleet step (manoa's wall column, the simulation alone: the
  measure of issue 11's target) and ``ratio CPU`` of the whole call (with ``--prioritized`` it includes the
  space–time schedule, which RVO2 has no counterpart of).

Target (issue 11): ≤ 30 µs CPU per robot-step at N = 64. Timings never go in tests; results and the
machine they were measured on go in ``bench/README.md``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

RADIUS_M = 0.3
SPEED_MPS = 0.5
DT_S = 0.1
GOAL_TOLERANCE_M = 0.5


def circle(n: int):
    """Starts ``(x, y, θ)`` and antipodal goals on a circle centred in the map, and the map side (m)."""
    r = max(4.0, n / (2 * math.pi))
    side = int(math.ceil(2 * r + 4))
    c = side / 2
    starts, goals = [], []
    for k in range(n):
        a = 2 * math.pi * k / n
        x, y = c + r * math.cos(a), c + r * math.sin(a)
        starts.append((x, y, a + math.pi))
        goals.append((c - r * math.cos(a), c - r * math.sin(a)))
    return starts, goals, side


def scenario_yaml(n: int, planner: str, coordination: bool, max_time_s: float, resolution_m: float = 1.0,
                  window: str = "", prioritized: bool = False) -> str:
    starts, goals, side = circle(n)
    cells = int(round(side / resolution_m))
    robots = "\n".join(
        f"  - {{start: [{x:.6f}, {y:.6f}, {t:.6f}], goal: [{gx:.6f}, {gy:.6f}], radius_m: {RADIUS_M}, "
        f"max_speed_mps: {SPEED_MPS}}}"
        for (x, y, t), (gx, gy) in zip(starts, goals))
    coord = "coordination: {}\n" if coordination or prioritized else ""
    if prioritized:
        coord += "global_planner: {name: theta}\n"
    return (f"map: {{width: {cells}, height: {cells}, coverage: 0.0, seed: 1, resolution_m: {resolution_m}}}\n"
            f"robots:\n{robots}\n"
            f"obstacles: {{count: 0, radius_m: 0.3, speed_mps: 0.3, seed: 1}}\n"
            f"planner: {{name: {planner}{', window: {' + window + '}' if window else ''}}}\n{coord}"
            f"sim: {{dt_s: {DT_S}, max_time_s: {max_time_s}, goal_tolerance_m: {GOAL_TOLERANCE_M}}}\n")


def run_manoa(n: int, planner: str, coordination: bool, max_time_s: float, resolution_m: float = 1.0,
              window: str = "", prioritized: bool = False) -> dict:
    import manoa
    from manoa.scenario import parse_scenario

    s = parse_scenario(scenario_yaml(n, planner, coordination, max_time_s, resolution_m, window, prioritized))
    t0 = time.process_time()
    r = manoa.simulate(s)
    cpu = time.process_time() - t0
    st = [x.status for x in r.robots]
    rs = max(r.robot_steps, 1)
    return {"us_per_robot_step": 1e3 * r.wall_ms / rs, "cpu_us_per_robot_step": 1e6 * cpu / rs,
            "robot_steps": r.robot_steps, "home": st.count("reached"), "robots": n,
            "all_home": all(x == "reached" for x in st), "deadlock": st.count("deadlock"),
            "collision": st.count("collision"), "timeout": st.count("timeout"), "time_s": r.time_s}


def run_orca(n: int, max_time_s: float) -> dict:
    try:
        import pyrvo
    except ImportError as e:  # the optional extra `orca`
        return {"skipped": f"pyrvo not installed ({e}); pip install '.[orca]'"}
    starts, goals, _ = circle(n)
    sim = pyrvo.RVOSimulator(DT_S, 5.0, 10, 5.0, 5.0, RADIUS_M, SPEED_MPS)
    ids = [sim.add_agent((x, y)) for x, y, _ in starts]
    home = [False] * n
    touched = [False] * n
    steps = agent_steps = 0
    cpu = 0.0
    while steps * DT_S < max_time_s and not all(home):
        pos = [sim.get_agent_position(i) for i in ids]
        t0 = time.process_time()
        for i, p in zip(ids, pos):
            dx, dy = goals[i][0] - p.x, goals[i][1] - p.y
            d = math.hypot(dx, dy)
            v = 0.0 if home[i] else min(SPEED_MPS, d / DT_S)
            sim.set_agent_pref_velocity(i, (v * dx / d, v * dy / d) if d > 1e-9 else (0.0, 0.0))
        sim.do_step()
        cpu += time.process_time() - t0
        steps += 1
        agent_steps += n - sum(home)
        pos = [sim.get_agent_position(i) for i in ids]
        for i in range(n):  # contacts (discs overlapping), then arrivals
            for j in range(i + 1, n):
                if math.hypot(pos[i].x - pos[j].x, pos[i].y - pos[j].y) <= 2 * RADIUS_M:
                    touched[i] = touched[j] = True
        for i in range(n):
            if not home[i] and math.hypot(pos[i].x - goals[i][0], pos[i].y - goals[i][1]) <= GOAL_TOLERANCE_M:
                home[i] = True
    ok = [h and not t for h, t in zip(home, touched)]
    return {"us_per_robot_step": 1e6 * cpu / max(agent_steps, 1), "robot_steps": agent_steps,
            "home": sum(ok), "robots": n, "all_home": all(ok), "contacts": sum(touched),
            "time_s": steps * DT_S}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="4,8,16,32,64")
    ap.add_argument("--planner", default="idwa-plus")
    ap.add_argument("--coordination", action="store_true", help="add coordination: {} to manoa's scenario")
    ap.add_argument("--prioritized", action="store_true", help="prioritized planning in space-time: coordination: {} "
                    "with global_planner: {name: theta}")
    ap.add_argument("--max-time", type=float, default=120.0, help="time limit of each run, s")
    ap.add_argument("--resolution", type=float, default=1.0, help="manoa's map cell size, m (the same open map)")
    ap.add_argument("--window", default="", help="manoa's planner.window keys, e.g. 'refine: {v_resolution_mps: "
                    "0.03, yaw_rate_resolution_rps: 0.0873}' (coarse-to-fine sampling)")
    ap.add_argument("--json", action="store_true", help="print the rows as JSON lines too")
    a = ap.parse_args(argv)
    sizes = [int(x) for x in a.sizes.split(",")]
    print(f"circle swap, r = {RADIUS_M} m, {SPEED_MPS} m/s, dt {DT_S} s, planner {a.planner}"
          f"{' + coordination' if a.coordination else ''}{' + prioritized' if a.prioritized else ''}{', window {' + a.window + '}' if a.window else ''}, "
          f"{a.resolution:g} m cells, time limit {a.max_time:g} s")
    print(f"{'N':>4} | {'manoa CPU µs/r-step':>20} {'(wall, sim alone)':>19} {'home':>7} {'all':>4} {'dl':>3}"
          f" | {'ORCA CPU µs/r-step':>19} {'home':>7} {'all':>4} | {'ratio step':>10} {'ratio CPU':>9}")
    for n in sizes:
        m = run_manoa(n, a.planner, a.coordination, a.max_time, a.resolution, a.window, a.prioritized)
        o = run_orca(n, a.max_time)
        if "skipped" in o:
            orca, ratio = f"{'skipped':>19} {'':>7} {'':>4}", f"{'-':>10} {'-':>9}"
        else:
            orca = f"{o['us_per_robot_step']:>19.2f} {o['home']:>3}/{n:<3} {str(o['all_home'])[0]:>4}"
            per = max(o['us_per_robot_step'], 1e-9)
            ratio = f"{m['us_per_robot_step'] / per:>10.1f} {m['cpu_us_per_robot_step'] / per:>9.1f}"
        print(f"{n:>4} | {m['cpu_us_per_robot_step']:>20.1f} {m['us_per_robot_step']:>19.1f} "
              f"{m['home']:>3}/{n:<3} {str(m['all_home'])[0]:>4} {m['deadlock']:>3} | {orca} | {ratio}", flush=True)
        if a.json:
            print(json.dumps({"n": n, "manoa": m, "orca": o}), flush=True)
        if "skipped" in o and n == sizes[0]:
            print(f"  ORCA {o['skipped']}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
