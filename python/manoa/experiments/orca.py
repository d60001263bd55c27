"""ORCA, the peer local planner: RVO2 (Optimal Reciprocal Collision Avoidance, van den Berg et al. 2011) through
the optional ``pyrvo`` package, as a scenario's ``planner: {name: orca}`` (the ``fleet`` suite's ``orca`` arm; any
suite file or ``manoa.simulate`` can use it).

Each robot is an ORCA agent (radius 0.3 m + ``MARGIN_M``, the manoa robots' top speed) whose preferred velocity points at
the next node of its Theta* guide (the same guides as the manoa arms, keeping radius + safety distance);
a node counts as passed within 0.5 m. The static map's blocked cells are polygons (one rectangle per run of
blocked cells in a row, plus the border). The moving obstacles replay the tracks that manoa's simulator gives
the same seed (they do not yield; each step they are placed where the track says, with its velocity, so
ORCA sees their motion). The run is written as a manoa trace and judged by the independent checker, like
the other arms.

What it knows: every robot's Theta* guide (the scenario's ``global_planner``) and every moving obstacle's true
position and velocity at each step (an oracle of their motion, where manoa's planners see them within their
sensing range and predict them at constant velocity); ORCA's agents also see each other's velocities. The world
is the one the core builds for the scenario with IDWA+ and no coordination in place of ORCA (the same guides and
obstacle tracks as the manoa arms of a trial); ``coordination`` is ignored.
"""

from __future__ import annotations

import json
import math
import time
from typing import Any, List, Optional, Tuple

from ..exceptions import Error

#: ORCA's parameters (RVO2's examples: neighbour distance 15 m → 5 m here, 10 neighbours, horizons 5 s / 5 s).
NEIGHBOR_DIST_M = 5.0
MAX_NEIGHBORS = 10
TIME_HORIZON_S = 5.0
TIME_HORIZON_OBST_S = 5.0
NODE_TOLERANCE_M = 0.5
#: ORCA's agents are this much larger than the robots, m: RVO2 keeps discs apart to within its single-precision
#: arithmetic, and touching counts as a contact here (the peers' measurements used a 0.10 m margin).
MARGIN_M = 0.05


def available() -> Optional[str]:
    """``None`` when ``pyrvo`` imports, else the reason it does not."""
    try:
        import pyrvo  # noqa: F401
    except ImportError as e:  # pragma: no cover - depends on the extra
        return f"pyrvo not installed ({e}); pip install \"manoa[orca]\""
    return None


def _polygons(blocked, res: float) -> List[List[Tuple[float, float]]]:
    h, w = blocked.shape
    out = []
    for r in range(h):
        y0, y1 = (h - 1 - r) * res, (h - r) * res
        c = 0
        while c < w:
            if not blocked[r, c]:
                c += 1
                continue
            c0 = c
            while c < w and blocked[r, c]:
                c += 1
            x0, x1 = c0 * res, c * res
            out.append([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])  # counter-clockwise
    W, H, t = w * res, h * res, 1.0
    out += [[(-t, -t), (W + t, -t), (W + t, 0), (-t, 0)], [(-t, H), (W + t, H), (W + t, H + t), (-t, H + t)],
            [(-t, 0), (0, 0), (0, H), (-t, H)], [(W, 0), (W + t, 0), (W + t, H), (W, H)]]
    return out


def _min_clearances(states: List[dict], grid: Any, r: float, ro: float) -> List[float]:
    """Each robot's smallest gap over the logged states (the trace's steps) while it was active: its disc to the nearest blocked cell or
    the border (the map's distance field), to another robot's disc and to a moving obstacle's disc, m — what
    ``min_clearance_m`` is for manoa's robots."""
    import numpy as np

    ox, oy = grid.origin
    n = len(states[0]["robots"]) if states else 0
    out = [math.inf] * n
    for st in states:
        active = st.get("active") or [True] * n
        pos = np.asarray([q[:2] for q in st["robots"]], dtype=float).reshape(n, 2)
        obs = np.asarray([o[:2] for o in st["obstacles"]], dtype=float).reshape(-1, 2)
        for i in range(n):
            if not active[i]:
                continue
            g = grid.clearance(float(pos[i, 0]) + ox, float(pos[i, 1]) + oy) - r
            if n > 1:
                d = np.hypot(*(np.delete(pos, i, axis=0) - pos[i]).T)
                g = min(g, float(d.min()) - 2 * r)
            if len(obs):
                g = min(g, float(np.hypot(*(obs - pos[i]).T).min()) - r - ro)
            out[i] = min(out[i], g)
    return out


class PeerUnavailable(Error):
    """A peer planner's optional package is not installed (a suite's rows say ``skipped`` with this message)."""


def simulate_orca(scenario: Any, trace: bool = False) -> Any:
    """Runs a scenario whose planner is ``orca`` (:attr:`manoa.scenario.Scenario.is_orca`); returns a
    :class:`~manoa.simulate.SimulationResult` (``wall_ms``: ORCA's steps alone, ``robot_steps``: the running robots
    summed over the steps; ``min_clearance_m`` and ``smoothness`` measured from the logged states as for manoa's
    robots, the statuses by the independent checker). Raises :class:`PeerUnavailable` without ``pyrvo``."""
    import numpy as np

    from ..simulate import RobotResult, SimulationResult, check_trace, run_native

    reason = available()
    if reason is not None:
        raise PeerUnavailable(reason)
    import pyrvo

    # the world of the manoa arms: their guides and the obstacles' tracks (the core's run with IDWA+, uncoordinated)
    _ref, ref_lines = run_native(scenario, True)
    assert ref_lines is not None  # asked for
    grid = scenario.map
    head = json.loads(ref_lines[0])
    obs_tracks = [json.loads(x)["obstacles"] for x in ref_lines[1:]]
    robots_in = scenario.robots
    guides = head["guides"]
    goals = head["goals"]
    dt = float(head["dt_s"])
    tol = float(head["goal_tolerance_m"])
    r = float(head["robot_radius_m"])
    ro = float(head["obstacle_radius_m"])
    vmax = float(robots_in[0].get("max_speed_mps", 0.5))
    steps = int(round(float(scenario.data.get("sim", {}).get("max_time_s", 300.0)) / dt))
    start_state = [json.loads(ref_lines[1])["robots"][i][:3] for i in range(len(robots_in))]
    sim = pyrvo.RVOSimulator(dt, NEIGHBOR_DIST_M, MAX_NEIGHBORS, TIME_HORIZON_S, TIME_HORIZON_OBST_S, r + MARGIN_M,
                             vmax)
    for poly in _polygons(np.asarray(grid.to_array(), dtype=bool), float(grid.resolution)):
        sim.add_obstacle([(float(x), float(y)) for x, y in poly])
    sim.process_obstacles()
    n = len(robots_in)
    ids = [sim.add_agent((s[0], s[1])) for s in start_state]
    obs0 = obs_tracks[0] if obs_tracks else []
    oids = [sim.add_agent((o[0], o[1]), NEIGHBOR_DIST_M, MAX_NEIGHBORS, TIME_HORIZON_S,
                          TIME_HORIZON_OBST_S, ro + MARGIN_M, 1.0) for o in obs0]
    node = [1] * n
    done = [False] * n
    lines = [json.dumps({**head, "planner": "ORCA"})]
    t0 = time.perf_counter()
    robot_steps = 0
    state = [[s[0], s[1], s[2], 0.0, 0.0] for s in start_state]
    states: List[dict] = [{"t": 0.0, "robots": state, "obstacles": obs0}]
    lines.append(json.dumps(states[0]))
    arrived = [math.nan] * n
    heading = [s[2] for s in start_state]
    path: List[List[Tuple[float, float]]] = [[(s[0], s[1])] for s in start_state]
    turn = [0.0] * n
    window = int(round(10.0 / dt))  # the simulator's stuck rule: < 5 cm in the last 10 s
    last_k = 0
    for k in range(1, steps + 1):
        last_k = k
        track = obs_tracks[min(k, len(obs_tracks) - 1)] if obs_tracks else []
        prev = obs_tracks[min(k - 1, len(obs_tracks) - 1)] if obs_tracks else []
        for j, oid in enumerate(oids):
            vx, vy = (track[j][0] - prev[j][0]) / dt, (track[j][1] - prev[j][1]) / dt
            sim.set_agent_pref_velocity(oid, (vx, vy))
        for i, aid in enumerate(ids):
            if done[i]:
                sim.set_agent_pref_velocity(aid, (0.0, 0.0))
                continue
            p = sim.get_agent_position(aid).to_tuple()
            g = guides[i] if guides and guides[i] else [start_state[i][:2], goals[i]]
            while node[i] < len(g) - 1 and math.dist(p, g[node[i]]) < NODE_TOLERANCE_M:
                node[i] += 1
            tx, ty = g[min(node[i], len(g) - 1)]
            dx, dy = tx - p[0], ty - p[1]
            d = math.hypot(dx, dy)
            sp = min(vmax, d / dt) if d > 0 else 0.0
            sim.set_agent_pref_velocity(aid, (dx / d * sp if d else 0.0, dy / d * sp if d else 0.0))
            robot_steps += 1
        sim.do_step()
        for j, oid in enumerate(oids):  # the obstacles follow their tracks, whatever ORCA did
            sim.set_agent_position(oid, (track[j][0], track[j][1]))
        state = []
        for i, aid in enumerate(ids):
            if done[i]:  # an arrived robot stays where it arrived, as in manoa's simulator
                sim.set_agent_position(aid, path[i][-1])
                sim.set_agent_velocity(aid, (0.0, 0.0))
            p = sim.get_agent_position(aid).to_tuple()
            v = sim.get_agent_velocity(aid).to_tuple()
            speed = math.hypot(*v)
            if speed > 1e-9:
                new = math.atan2(v[1], v[0])
                if not done[i]:
                    turn[i] += abs(math.remainder(new - heading[i], math.tau))
                heading[i] = new
            state.append([p[0], p[1], heading[i], speed, 0.0])
            path[i].append(p)
        active = [not d for d in done]
        for i in range(n):
            if not done[i] and math.dist(path[i][-1], goals[i]) <= tol:
                done[i] = True
                arrived[i] = k * dt
        states.append({"t": round(k * dt, 10), "robots": state, "obstacles": track, "active": active})
        lines.append(json.dumps(states[-1]))
        if all(done):
            break
    wall_ms = (time.perf_counter() - t0) * 1e3
    verdicts = check_trace(lines)
    clearance = _min_clearances(states, grid, r, ro)
    out = []
    for i, v in enumerate(verdicts):
        if v["first_collision_step"] is not None:
            status, end = "collision", v["first_collision_step"] * dt
        elif done[i]:
            status, end = "reached", arrived[i]
        elif len(path[i]) > window and math.dist(path[i][-1], path[i][-1 - window]) < 0.05:
            status, end = "deadlock", last_k * dt
        else:
            status, end = "timeout", last_k * dt
        length = float(v["path_length_m"])
        out.append(RobotResult(status=status, moving_time_s=float(end), path_length_m=length,
                               smoothness=turn[i] / length if length > 0 else 0.0,
                               min_clearance_m=clearance[i]))
    return SimulationResult(robots=out, seed=scenario.seed, planner="ORCA", steps=last_k, time_s=last_k * dt,
                            scenario=scenario, trace_lines=lines if trace else None, wall_ms=wall_ms,
                            robot_steps=robot_steps, global_ms=float(_ref.get("global_ms", 0.0)))
