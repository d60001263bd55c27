"""Running a scenario: ``manoa.simulate`` and the run's result, and writing traces atomically.

The episode runs in Rust with the GIL released (fixed dt, every robot and obstacle stepped from one
snapshot, ends on arrival, collision or the time limit). Metrics, one definition each:

* ``status``: ``reached`` (centre within the goal tolerance, no collision), ``collision`` (the robot's
  disc touched a blocked cell's square, the border, an obstacle's disc or another robot's disc),
  ``timeout``, ``deadlock`` (the time limit passed while the robot was stuck: not at its goal, not
  holding for a named reason — a secondary departure or a recovery wait — and less than 5 cm moved in
  the last 10 s), or ``no_path`` (the scenario's ``global_planner`` found no path to the goal: the
  robot stays at its start);
* ``moving_time_s``: the time the robot arrived, collided or timed out;
* ``path_length_m``: the sum of the distances between the robot's logged positions;
* ``smoothness``: total absolute heading change (rad) per metre of driven path;
* ``min_clearance_m``: the smallest gap between the robot's disc and anything else over the run;
* ``yields`` / ``wait_time_s``: under the scenario's ``coordination``, the robot's holds (secondary
  departures) and the time it spent holding;
* ``recoveries``: how often the robot, stuck, started a recovery by itself (yielding into free space,
  backing off for a robot it outranks, re-planning around static obstacles);
* against the robot's global path (``None`` unless the scenario's ``global_planner`` planned its guide):
  ``global_length_m``, ``growth_rate`` = (driven − global) / global, and ``mean_deviation_m`` /
  ``max_deviation_m``, the mean and largest distance of its logged positions (the start and one after
  every step it drove) from that path;
* ``wall_ms`` (of the run): wall-clock time of the simulation alone (the world's steps, not the scenario's
  set-up, global planning, metrics or trace), and ``robot_steps``, the running robots summed over the
  steps: ``wall_ms / robot_steps`` is the cost of one robot-step; ``global_ms``: the wall time of the global
  planning that built the world (every robot's route).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Tuple, Union

from . import _native
from ._atomic import atomic_path
from .exceptions import Error
from .scenario import Scenario, ScenarioError, load_scenario

#: The tables' spelling of the local planners.
_LABELS = {"dwa": "DWA", "idwa": "IDWA", "idwa-plus": "IDWA+"}

__all__ = ["RobotResult", "SimulationResult", "simulate", "write_lines_atomic"]


@dataclass(frozen=True)
class RobotResult:
    """One robot's outcome (see the module docs for the definitions)."""

    status: str
    moving_time_s: float
    path_length_m: float
    smoothness: float
    min_clearance_m: float
    yields: int = 0
    wait_time_s: float = 0.0
    recoveries: int = 0
    global_length_m: Optional[float] = None
    growth_rate: Optional[float] = None
    mean_deviation_m: Optional[float] = None
    max_deviation_m: Optional[float] = None

    @property
    def reached(self) -> bool:
        """Whether the robot reached its goal without collision."""
        return self.status == "reached"

    def to_dict(self) -> Dict[str, Any]:
        """The JSON form."""
        return {"status": self.status, "moving_time_s": self.moving_time_s, "path_length_m": self.path_length_m,
                "smoothness": self.smoothness, "min_clearance_m": self.min_clearance_m, "yields": self.yields,
                "wait_time_s": self.wait_time_s, "recoveries": self.recoveries,
                "global_length_m": self.global_length_m, "growth_rate": self.growth_rate,
                "mean_deviation_m": self.mean_deviation_m, "max_deviation_m": self.max_deviation_m}


@dataclass
class SimulationResult:
    """The result of :func:`simulate`: per-robot outcomes, the seed, and the trace (JSON lines) if asked.

    Examples
    --------
    >>> import manoa
    >>> r = manoa.simulate("examples/scenarios/idwa-20.yaml", seed=3)   # doctest: +SKIP
    >>> r.robots[0].status in ("reached", "collision", "timeout", "deadlock")  # doctest: +SKIP
    True
    """

    robots: List[RobotResult]
    seed: int
    planner: str
    steps: int
    time_s: float
    scenario: Scenario = field(repr=False)
    trace_lines: Optional[List[str]] = field(default=None, repr=False)
    wall_ms: float = 0.0
    robot_steps: int = 0
    global_ms: float = 0.0

    @property
    def all_reached(self) -> bool:
        """Whether every robot reached its goal."""
        return all(r.reached for r in self.robots)

    def to_dict(self) -> Dict[str, Any]:
        """The JSON object printed by ``manoa simulate --json``."""
        return {"planner": self.planner, "seed": self.seed, "steps": self.steps, "time_s": self.time_s,
                "all_reached": self.all_reached, "wall_ms": self.wall_ms, "robot_steps": self.robot_steps,
                "global_ms": self.global_ms, "robots": [r.to_dict() for r in self.robots]}

    def trace(self) -> List[Dict[str, Any]]:
        """The trace as parsed JSON objects (header first); requires ``simulate(..., trace=True)``."""
        if self.trace_lines is None:
            raise Error("no trace: call simulate(..., trace=True)")
        return [json.loads(x) for x in self.trace_lines]

    def write_trace(self, path: Union[str, os.PathLike]) -> Path:
        """Writes the trace (JSON lines) atomically to ``path``."""
        if self.trace_lines is None:
            raise Error("no trace: call simulate(..., trace=True)")
        return write_lines_atomic(path, self.trace_lines)


def write_lines_atomic(path: Union[str, os.PathLike], lines: Iterable[str]) -> Path:
    """Writes ``lines`` (newline-terminated) to a temporary file beside ``path``, then renames it.

    An interrupted or failed write leaves no file at ``path`` (and removes the temporary one).
    """
    p = Path(path)
    with atomic_path(p) as tmp:
        with open(tmp, "w", encoding="utf-8", newline="\n") as f:
            for line in lines:
                f.write(line)
                f.write("\n")
            f.flush()
            os.fsync(f.fileno())
    return p


def run_native(scenario: Scenario, trace: bool) -> Tuple[Dict[str, Any], Optional[List[str]]]:
    """The core's run of ``scenario`` (its outcome record and, with ``trace``, the trace lines); a core error is
    mapped to the scenario's file, line and key."""
    text, paths = scenario._json()
    grid = scenario.map
    try:
        return _native.simulate_scenario(text, grid, trace)
    except Error as e:
        raise scenario.remap(e, paths) from None


def simulate(scenario: Union[Scenario, str, os.PathLike], seed: Optional[int] = None,
             trace: bool = False) -> SimulationResult:
    """Runs a scenario (a :class:`~manoa.scenario.Scenario` or the path of a YAML file).

    Parameters
    ----------
    scenario : a loaded scenario or a YAML file path.
    seed : overrides the scenario's ``obstacles.seed`` (the placement, headings and speeds of the
        moving obstacles); the same seed gives the same run.
    trace : keep the trace (JSON lines: a header, then the initial state and every step).

    A scenario whose ``planner`` is ``{name: orca}`` runs ORCA (RVO2, the optional ``pyrvo``:
    :func:`manoa.experiments.orca.simulate_orca`) in the world the core builds for it.

    Returns
    -------
    SimulationResult

    Raises
    ------
    manoa.scenario.ScenarioError
        Bad input (naming the file, line and key).

    Examples
    --------
    >>> import manoa
    >>> from manoa.scenario import parse_scenario
    >>> s = parse_scenario('''
    ... map: {width: 12, height: 12, coverage: 0.0, seed: 1}
    ... robots: [{start: [1.5, 1.5, 0.785], goal: [10.5, 10.5]}]
    ... obstacles: {count: 0, radius_m: 0.3, speed_mps: 0.3, seed: 4}
    ... planner: {name: idwa}
    ... ''')
    >>> manoa.simulate(s).robots[0].status
    'reached'
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    if seed is not None:
        scenario = scenario.with_seed(seed)
    if scenario.is_orca:
        from .experiments.orca import simulate_orca

        return simulate_orca(scenario, trace)
    out, lines = run_native(scenario, trace)

    def opt(r: Dict[str, Any], key: str) -> Optional[float]:
        v = r.get(key)
        return None if v is None else float(v)

    robots = [RobotResult(status=r["status"], moving_time_s=float(r["moving_time_s"]),
                          path_length_m=float(r["path_length_m"]), smoothness=float(r["smoothness"]),
                          min_clearance_m=float(r["min_clearance_m"]), yields=int(r.get("yields", 0)),
                          wait_time_s=float(r.get("wait_time_s", 0.0)),
                          recoveries=int(r.get("recoveries", 0)), global_length_m=opt(r, "global_length_m"),
                          growth_rate=opt(r, "growth_rate"), mean_deviation_m=opt(r, "mean_deviation_m"),
                          max_deviation_m=opt(r, "max_deviation_m")) for r in out["robots"]]
    label = _LABELS.get(scenario.planner.lower(), scenario.planner.upper())
    return SimulationResult(robots=robots, seed=scenario.seed, planner=label,
                            steps=int(out["steps"]), time_s=float(out["time_s"]), scenario=scenario,
                            trace_lines=lines, wall_ms=float(out.get("wall_ms", 0.0)),
                            robot_steps=int(out.get("robot_steps", 0)),
                            global_ms=float(out.get("global_ms", 0.0)))


def read_trace(source: Union[str, os.PathLike, Iterable[str]]) -> List[Dict[str, Any]]:
    """The objects of a trace (a JSON-lines file path or its lines), header first."""
    if isinstance(source, (str, os.PathLike)) and not str(source).lstrip().startswith("{"):
        lines = Path(source).read_text(encoding="utf-8").splitlines()
    elif isinstance(source, str):
        lines = source.splitlines()
    else:
        lines = list(source)
    return [json.loads(x) for x in lines if x.strip()]


def _radius(value: Any, i: int) -> float:
    return float(value[i]) if isinstance(value, list) else float(value)


def check_trace(source: Union[str, os.PathLike, Iterable[str]]) -> List[Dict[str, Any]]:
    """An independent check of a trace, from the trace alone (numpy geometry, no manoa code).

    At every logged step, an active robot **collides** when its disc (radius ``robot_radius_m``)
    touches (distance ≤ 0) a blocked cell's square, the map border, another robot's disc or a
    moving obstacle's disc. ``path_length_m`` is the sum of the distances between its consecutive
    logged positions while active; ``reached`` is: no collision and the last active position within
    ``goal_tolerance_m`` of the header's goal.

    Returns one dict per robot: ``first_collision_step`` (index of the step line, 0 = the initial
    state, or ``None``), ``path_length_m``, ``reached`` (``None`` without goals in the header),
    ``deadlocked`` (the status ``deadlock``: active to the last step, no collision, not reached, and
    over the last 10 s no ``holding`` flag and every position within 5 cm of the last one), ``steps``.

    Examples
    --------
    >>> from manoa.simulate import check_trace
    >>> lines = ['{"map": {"width": 3, "height": 1, "resolution": 1.0, "rows": ["..@"]}, '
    ...          '"robot_radius_m": 0.3, "obstacle_radius_m": 0.2, "dt_s": 0.1}',
    ...          '{"t": 0.0, "robots": [[0.5, 0.5, 0, 0, 0]], "obstacles": []}',
    ...          '{"t": 0.1, "robots": [[1.8, 0.5, 0, 0, 0]], "obstacles": []}']
    >>> v = check_trace(lines)[0]
    >>> v["first_collision_step"], round(v["path_length_m"], 6)
    (1, 1.3)
    """
    import numpy as np

    objs = read_trace(source)
    if not objs:
        raise Error("empty trace")
    head, steps = objs[0], objs[1:]
    mp = head["map"]
    w, h, res = int(mp["width"]), int(mp["height"]), float(mp["resolution"])
    rows = mp["rows"]
    if len(rows) != h or any(len(r) != w for r in rows):
        raise Error("trace header: map rows do not match width × height")
    # blocked[j, i], row 0 at the bottom; a disc whose centre is in a free cell and that touches a
    # blocked square touches one on the blocked region's boundary (a blocked cell with a free or
    # outside 4-neighbour): only those are measured, near each chunk of steps
    blocked = np.array([[c != "." for c in r] for r in reversed(rows)], dtype=bool).reshape(h, w)
    open_nb = np.zeros_like(blocked)
    open_nb[1:, :] |= ~blocked[:-1, :]
    open_nb[:-1, :] |= ~blocked[1:, :]
    open_nb[:, 1:] |= ~blocked[:, :-1]
    open_nb[:, :-1] |= ~blocked[:, 1:]
    if h and w:
        open_nb[[0, -1], :] = True
        open_nb[:, [0, -1]] = True
    boundary = blocked & open_nb
    n = len(steps[0]["robots"]) if steps else 0
    pos = np.array([[r[:2] for r in s["robots"]] for s in steps], dtype=float).reshape(len(steps), n, 2)
    active = np.array([s.get("active") or [True] * n for s in steps], dtype=bool).reshape(len(steps), n)
    out = []
    for i in range(n):
        r = _radius(head["robot_radius_m"], i)
        p = pos[:, i, :]
        hit = (p[:, 0] - r <= 0) | (p[:, 1] - r <= 0) | (p[:, 0] + r >= w * res) | (p[:, 1] + r >= h * res)
        inside = ~hit
        ci = np.clip(np.floor(p[:, 0] / res).astype(int), 0, max(w - 1, 0))
        cj = np.clip(np.floor(p[:, 1] / res).astype(int), 0, max(h - 1, 0))
        if h and w:
            hit[inside] |= blocked[cj[inside], ci[inside]]  # the centre in a blocked square
        for k0 in range(0, len(p), 256):
            q = p[k0:k0 + 256]
            lo = np.floor((q.min(axis=0) - r) / res).astype(int) - 1
            hi = np.floor((q.max(axis=0) + r) / res).astype(int) + 1
            i0, j0 = max(lo[0], 0), max(lo[1], 0)
            i1, j1 = min(hi[0], w - 1), min(hi[1], h - 1)
            if i0 > i1 or j0 > j1:
                continue
            jj, ii = np.nonzero(boundary[j0:j1 + 1, i0:i1 + 1])
            if not len(ii):
                continue
            cells = np.stack([ii + i0, jj + j0], axis=1).astype(float) * res  # lower-left corners
            dx = np.maximum(np.maximum(cells[None, :, 0] - q[:, None, 0], 0.0), q[:, None, 0] - cells[None, :, 0] - res)
            dy = np.maximum(np.maximum(cells[None, :, 1] - q[:, None, 1], 0.0), q[:, None, 1] - cells[None, :, 1] - res)
            hit[k0:k0 + 256] |= (np.hypot(dx, dy) <= r).any(axis=1)
        for k, s in enumerate(steps):
            if hit[k] or not active[k, i]:
                continue
            obs = np.asarray(s["obstacles"], dtype=float).reshape(-1, 2)
            if len(obs):
                ro = np.array([_radius(head["obstacle_radius_m"], j) for j in range(len(obs))])
                if (np.hypot(obs[:, 0] - p[k, 0], obs[:, 1] - p[k, 1]) <= r + ro).any():
                    hit[k] = True
                    continue
            for j in range(n):
                if j != i and np.hypot(*(pos[k, j] - p[k])) <= r + _radius(head["robot_radius_m"], j):
                    hit[k] = True
                    break
        hit &= active[:, i]
        first = int(np.argmax(hit)) if hit.any() else None
        seg = np.hypot(*(p[1:] - p[:-1]).T) if len(p) > 1 else np.zeros(0)
        length = float(seg[active[1:, i]].sum())
        act_idx = np.nonzero(active[:, i])[0]
        reached = None
        goals = head.get("goals") or []
        tol = head.get("goal_tolerance_m")
        if tol is not None and i < len(goals) and len(act_idx):
            last = p[act_idx[-1]]
            reached = bool(first is None and np.hypot(*(last - np.asarray(goals[i], dtype=float))) <= float(tol))
        window = int(round(10.0 / float(head.get("dt_s") or 0.1)))
        deadlocked = False
        if len(act_idx) and act_idx[-1] == len(steps) - 1 and len(steps) > window and first is None \
                and reached is not True:
            tail = p[len(steps) - 1 - window:]
            held = any((s.get("holding") or [False] * n)[i] for s in steps[len(steps) - 1 - window:])
            deadlocked = bool(not held and (np.hypot(*(tail - p[-1]).T) < 0.05).all())
        out.append({"first_collision_step": first, "path_length_m": length, "reached": reached,
                    "deadlocked": deadlocked, "steps": len(steps)})
    return out


__all__ += ["ScenarioError", "check_trace", "read_trace"]
