"""Suite ``fleet``: the standard multi-robot scenes of the field (``fleet_scenes``) — circle swaps of 4 to 64
robots, a doorway, corridors with bays, a four-way crossing, the Moving AI warehouse — each without and with
moving obstacles, for four arms:

- ``coordinated``: ours — IDWA+ with ``global_planner: {name: theta}`` (its paths' lengths give the priorities)
  and ``coordination: {}``, which with several robots and a global planner is prioritized planning in
  space–time (``manoa_core::fleet``: safe-interval planning in priority order, start reservation,
  re-scheduling; the timed plans are the guides and their order of passage is kept);
- ``reactive``: the same with ``coordination: {mode: reactive}`` — the paper's priority coordination as we read
  it (priority and secondary departures, step by step) on the Theta* guides;
- ``uncoordinated``: the same without coordination;
- ``orca``: ORCA (RVO2 via the optional ``pyrvo``; ``pip install "manoa[orca]"``), its preferred velocity
  towards the next node of the same Theta* guide, the same static map as polygons and the same moving
  obstacles (their recorded tracks, non-yielding) — rows say ``skipped`` with the reason when it is missing.

The trial seed comes from the master seed, the scene, the obstacle setting and the trial — not the arm —
so every arm meets the same moving obstacles. Robots have radius 0.3 m (``fleet_scenes.ROBOT_RADIUS_M``),
obstacles 0.25 m at 0.2–0.4 m/s; "20 obstacles" means 20, or fewer where the free space is small (one per
4 m² of free space; the row's ``moving_obstacles`` says how many).

Outputs in ``DIR/fleet``: ``runs.csv`` (one row per run: robots home without contact, the contacts by kind,
deadlocks, timeouts, makespan, CPU per robot-step, every robot's first event), ``table.md`` / ``table.csv``
and, with ``--trace``, ``traces/{scene}-{obstacles}-{arm}-{trial}.jsonl``, ``trace-check.md`` (every trace
checked by the independent checker against the row) and ``replays/{scene}.html`` (trial 0, coordinated, no
obstacles). ``--scenes a,b`` runs a subset (a later run without it adds the rest).
"""

from __future__ import annotations

import hashlib
import json
import math
import tempfile
import threading
import time
from pathlib import Path
from typing import Any, Dict, List, Optional

import numpy as np

from .. import _native
from ..report import mean, median, write_table
from . import fleet_scenes
from .events import count, first_events
from .runner import Suite, Trial, numeric, trial_seed

NAME = "fleet"
ARMS = ["coordinated", "reactive", "uncoordinated", "orca"]
SETTINGS = [0, 20]
COLUMNS = ["scene", "obstacles", "arm", "trial", "seed", "status", "robots", "home", "collision_robot",
           "collision_obstacle", "collision_static", "deadlocks", "timeouts", "no_path", "makespan_s",
           "us_per_robot_step", "moving_obstacles", "events", "note", "wall_ms"]
KEY = ["scene", "obstacles", "arm", "trial"]
OBSTACLE_RADIUS_M = 0.25
OBSTACLE_SPEED_MPS = (0.2, 0.4)


def trace_name(scene: str, obstacles: int, arm: str, trial: int) -> str:
    """The trace file name of a run, e.g. ``doorway-20-coordinated-3.jsonl``."""
    return f"{scene}-{obstacles}-{arm}-{trial}.jsonl"


def _maps_dir(folder: Optional[Path]) -> Path:
    d = (Path(folder) / "maps") if folder is not None else Path(tempfile.gettempdir()) / "manoa-fleet-maps"
    d.mkdir(parents=True, exist_ok=True)
    return d


_map_lock = threading.Lock()


def map_file(scene: fleet_scenes.Scene, folder: Optional[Path]) -> Path:
    """The scene's map as a ROS ``map_server`` YAML + PGM in the suite's ``maps/`` folder (written once; the name
    carries a digest of the cells, so a changed scene never reads an old file)."""
    digest = hashlib.sha256(np.packbits(scene.blocked).tobytes() + repr((scene.blocked.shape, scene.resolution_m))
                            .encode()).hexdigest()[:10]
    p = _maps_dir(folder) / f"{scene.name}-{digest}.yaml"
    with _map_lock:
        if not p.exists():
            _native.GridMap.from_array(scene.blocked, resolution=scene.resolution_m).save(str(p))
    return p


def obstacle_count(scene: fleet_scenes.Scene, setting: int) -> int:
    """The moving obstacles of a setting: ``setting``, at most one per 4 m² of free space."""
    free_m2 = float((~scene.blocked).sum()) * scene.resolution_m ** 2
    return min(setting, int(free_m2 // 4))


def max_time_s(scene: fleet_scenes.Scene) -> float:
    """The time limit: the longest start–goal distance at 0.1 m/s plus 60 s, at most 600 s."""
    longest = max(math.dist(s[:2], g) for s, g in scene.robots)
    return min(600.0, round(longest / 0.1 + 60.0))


def scenario_text(scene: fleet_scenes.Scene, map_name: str, n_obstacles: int, seed: int, arm: str) -> str:
    """The scenario of one run in the documented YAML schema."""
    safety = "" if scene.safety_m is None else f", safety_distance_m: {scene.safety_m}"
    robots = "\n".join(f"  - {{start: {json.dumps(s)}, goal: {json.dumps(g)}, radius_m: "
                       f"{fleet_scenes.ROBOT_RADIUS_M}{safety}}}" for s, g in scene.robots)
    lo, hi = OBSTACLE_SPEED_MPS
    text = (f"map: {map_name}\nrobots:\n{robots}\n"
            f"obstacles: {{count: {n_obstacles}, radius_m: {OBSTACLE_RADIUS_M}, speed_mps: [{lo}, {hi}], "
            f"seed: {seed}, min_spawn_distance_m: 1.5}}\n"
            f"planner: {{name: idwa-plus}}\nglobal_planner: {{name: theta}}\n"
            f"sim: {{max_time_s: {max_time_s(scene)}}}\n")
    if arm == "coordinated":
        text += "coordination: {}\n"
    elif arm == "reactive":
        text += "coordination: {mode: reactive}\n"
    return text


def _row(robots: int, statuses: List[str], events: List[Dict[str, Any]], times: List[float], wall_ms: float,
         robot_steps: int, n_obs: int, note: str = "") -> Dict[str, Any]:
    home = sum(s == "reached" for s in statuses)
    return {"status": "all_home" if home == robots else "failed", "robots": robots, "home": home,
            "collision_robot": count(events, "collision_robot"),
            "collision_obstacle": count(events, "collision_obstacle"),
            "collision_static": count(events, "collision_static"), "deadlocks": count(events, "deadlock"),
            "timeouts": count(events, "timeout"), "no_path": count(events, "no_path"),
            "makespan_s": max(times) if home == robots and times else math.nan,
            "us_per_robot_step": round(1e3 * wall_ms / robot_steps, 3) if robot_steps else math.nan,
            "moving_obstacles": n_obs, "events": json.dumps(events, separators=(",", ":")), "note": note}


def _skipped(robots: int, note: str) -> Dict[str, Any]:
    return {"status": "skipped", "robots": robots, "home": "", "collision_robot": "", "collision_obstacle": "",
            "collision_static": "", "deadlocks": "", "timeouts": "", "no_path": "", "makespan_s": math.nan,
            "us_per_robot_step": math.nan, "moving_obstacles": "", "events": "[]", "note": note}


def run_manoa(scene: fleet_scenes.Scene, setting: int, arm: str, seed: int, folder: Optional[Path] = None):
    """One run of a manoa arm; returns the row's values and the trace lines."""
    import manoa
    from ..scenario import parse_scenario

    mp = map_file(scene, folder)
    n_obs = obstacle_count(scene, setting)
    s = parse_scenario(scenario_text(scene, mp.name, n_obs, seed, arm), source=f"fleet:{scene.name}",
                       base_dir=mp.parent)
    r = manoa.simulate(s, trace=True)
    statuses = [x.status for x in r.robots]
    events = first_events(r.trace_lines, statuses)
    row = _row(len(r.robots), statuses, events, [x.moving_time_s for x in r.robots], r.wall_ms, r.robot_steps,
               n_obs)
    return row, r.trace_lines


def run_one(scene_name: str, setting: int, arm: str, seed: int, trace_path: Optional[Path] = None,
            folder: Optional[Path] = None) -> Dict[str, Any]:
    """Runs one trial; with ``trace_path``, writes its trace there atomically. Returns the row's values."""
    from ..simulate import write_lines_atomic

    t0 = time.perf_counter()
    scene = fleet_scenes.scene(scene_name)
    if scene is None:
        row, lines = _skipped(0, f"benchmark map absent ({fleet_scenes.movingai_dir()})"), None
    elif arm == "orca":
        from . import orca

        row, lines = orca.run(scene, setting, seed, folder)
    else:
        row, lines = run_manoa(scene, setting, arm, seed, folder)
    if trace_path is not None and lines is not None:
        write_lines_atomic(trace_path, lines)
    row["wall_ms"] = round((time.perf_counter() - t0) * 1e3, 3)
    return row


def _make_trials(runs: int, master: int, trace: bool = False, folder: Optional[Path] = None,
                 scenes: Optional[List[str]] = None) -> List[Trial]:
    from .runner import ExperimentError

    names = list(scenes or fleet_scenes.SCENE_NAMES)
    bad = [n for n in names if n not in fleet_scenes.SCENE_NAMES]
    if bad:
        raise ExperimentError(f"--scenes: unknown scene {bad[0]!r} (known: {', '.join(fleet_scenes.SCENE_NAMES)})")
    return scene_trials(NAME, names, SETTINGS, ARMS, runs, master, trace, folder)


def scene_trials(suite: str, names: List[str], settings: List[int], arms: List[str], runs: int, master: int,
                 trace: bool, folder: Optional[Path]) -> List[Trial]:
    """The trials of a suite of fleet scenes: per scene, obstacle setting and trial index one seed
    (``trial_seed(master, suite, scene, setting, trial)``) shared by every arm; with ``trace``, each writes its
    trace to ``folder/traces``."""
    tdir = Path(folder) / "traces" if (trace and folder is not None) else None
    if tdir is not None:
        tdir.mkdir(parents=True, exist_ok=True)
    out = []
    for name in names:
        for setting in settings:
            for t in range(runs):
                seed = trial_seed(master, suite, name, setting, t)
                for arm in arms:
                    def run(tr: Trial, name=name, setting=setting, arm=arm, t=t) -> Dict[str, Any]:
                        p = tdir / trace_name(name, setting, arm, t) if tdir is not None else None
                        return run_one(name, setting, arm, tr.seed, trace_path=p, folder=folder)

                    out.append(Trial(key={"scene": name, "obstacles": setting, "arm": arm, "trial": t}, seed=seed,
                                     run=run))
    return out


def _config(runs: int) -> Dict[str, Any]:
    return {"scenes": fleet_scenes.SCENE_NAMES, "obstacles": SETTINGS, "arms": ARMS,
            "robot_radius_m": fleet_scenes.ROBOT_RADIUS_M, "obstacle_radius_m": OBSTACLE_RADIUS_M,
            "obstacle_speed_mps": list(OBSTACLE_SPEED_MPS), "local_planner": "idwa-plus",
            "global_planner": "theta", "seed_from": ["scene", "obstacles", "trial"]}


def check_traces(folder: Path, rows: List[Dict[str, str]]) -> Dict[str, Any]:
    """Checks every row with a trace: the independent checker's reached/collision verdicts must give the row's
    ``home`` count and its contacts."""
    from .events import home_and_contacts

    tdir = folder / "traces"
    checked, failures = 0, []
    for r in rows:
        if r["status"] == "skipped":
            continue
        p = tdir / trace_name(r["scene"], int(r["obstacles"]), r["arm"], int(r["trial"]))
        if not p.exists():
            continue
        home, contacts = home_and_contacts(p)
        checked += 1
        reported = sum(int(r[k]) for k in ("collision_robot", "collision_obstacle", "collision_static"))
        if home != int(r["home"]) or contacts != reported:
            failures.append(f"{p.name}: trace says {home} home and {contacts} contacts, row {r['home']} and "
                            f"{reported}")
    return {"checked": checked, "failures": failures}


def write_trace_check(folder: Path, rows: List[Dict[str, str]], notes: List[str]) -> List[Path]:
    """With ``folder/traces``: checks them (:func:`check_traces`), writes ``trace-check.md``, appends a note to
    ``notes`` and returns ``[trace-check.md]``; else ``[]``."""
    if not (folder / "traces").is_dir():
        return []
    chk = check_traces(folder, rows)
    p = folder / "trace-check.md"
    p.write_text("# Independent trace check\n\n" + f"{chk['checked']} traces checked; {len(chk['failures'])} "
                 "disagreements.\n\n" + "".join(f"- {f}\n" for f in chk["failures"]), encoding="utf-8")
    notes.append(f"Trace check (`manoa.simulate.check_trace`, independent geometry): {chk['checked']} traces, "
                 f"{len(chk['failures'])} disagreements with the rows.")
    return [p]


def _replays(folder: Path) -> List[Path]:
    from ..replay import write_replay

    out = []
    tdir = folder / "traces"
    for name in fleet_scenes.SCENE_NAMES:
        p = tdir / trace_name(name, 0, "coordinated", 0)
        if p.exists():
            out.append(write_replay(p, folder / "replays" / f"{name}.html", title=f"fleet: {name}, coordinated"))
    return out


def _report(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    header = ["scene", "obstacles", "arm", "runs", "robots home without contact", "runs all home",
              "robot–robot contacts", "robot–obstacle contacts", "robot–wall contacts", "deadlocks", "timeouts",
              "mean makespan (s)", "median CPU per robot-step (µs)", "note"]
    table = []
    for name in fleet_scenes.SCENE_NAMES:
        for setting in SETTINGS:
            for arm in ARMS:
                rs = [r for r in rows if r["scene"] == name and int(r["obstacles"]) == setting and r["arm"] == arm]
                if not rs:
                    continue
                ran = [r for r in rs if r["status"] != "skipped"]
                if not ran:
                    table.append([name, setting, arm, len(rs), "skipped", "", "", "", "", "", "", math.nan, math.nan,
                                  rs[0]["note"]])
                    continue
                robots = sum(int(r["robots"]) for r in ran)
                table.append([name, setting, arm, len(ran), f"{sum(int(r['home']) for r in ran)}/{robots}",
                              f"{sum(r['status'] == 'all_home' for r in ran)}/{len(ran)}",
                              sum(int(r["collision_robot"]) for r in ran),
                              sum(int(r["collision_obstacle"]) for r in ran),
                              sum(int(r["collision_static"]) for r in ran), sum(int(r["deadlocks"]) for r in ran),
                              sum(int(r["timeouts"]) for r in ran), mean(numeric(ran, "makespan_s")),
                              median(numeric(ran, "us_per_robot_step")), ""])
    notes = ["Arms: **coordinated** — ours: IDWA+ with prioritized planning in space–time (timed plans on a "
             "lattice, priorities by Theta* path length, start reservation, re-scheduling; the plans' order of "
             "passage kept; all plan again from where they are when one is pushed 0.5 m off its plan); IDWA+ "
             "escapes a moving obstacle that would meet it where it stands (ramped speed targets); **reactive** — IDWA+ on Theta* guides with the paper's priority and secondary "
             "departures step by step; "
             "**uncoordinated** — the same without coordination; **orca** — ORCA (RVO2 via `pyrvo`) towards the "
             "next node of the same Theta* guide, with the same static map (polygons) and the same moving "
             "obstacles (their recorded tracks; they do not yield). What each knows: the manoa arms see the "
             "obstacles within their sensing range and predict them at constant velocity; ORCA knows every "
             "obstacle's position and velocity.",
             "A robot is home when it reached its goal without touching anything; contacts are each robot's first "
             "event (a robot that touched something stops counting). Deadlock: not home at the time limit and "
             "stuck (< 5 cm in the last 10 s, not holding for a named reason). Makespan: the last arrival, in runs "
             "where every robot came home. CPU per robot-step: the simulation's wall time (one thread) over the "
             "robots stepped.",
             f"Robots r = {fleet_scenes.ROBOT_RADIUS_M} m; moving obstacles r = {OBSTACLE_RADIUS_M} m at "
             f"{OBSTACLE_SPEED_MPS[0]}–{OBSTACLE_SPEED_MPS[1]} m/s, 20 or fewer where the free space is small."]
    outputs = write_trace_check(folder, rows, notes)
    if outputs:
        outputs += _replays(folder)
    return write_table(folder, header, table, title="Fleets that share space: standard scenes",
                       notes="\n\n".join(notes), digits=3) + outputs


SUITE = Suite(name=NAME, description="standard fleet scenes (circle swaps, doorway, corridors with bays, crossing, "
              "warehouse) with and without moving obstacles: coordinated, uncoordinated and ORCA",
              columns=COLUMNS, key_columns=KEY, make_trials=_make_trials, config=_config, report=_report,
              default_runs=5, options={"trace": False, "folder": None, "scenes": None})
