"""Suite ``fleet``: the standard multi-robot scenes of the field (``fleet_scenes``) — circle swaps of 4 to 64
robots, a doorway, corridors with bays, a four-way crossing, the Moving AI warehouse — each without and with
moving obstacles, for four arms. The suite is the package's suite file ``suites/fleet.yaml`` (run like any suite
file, :mod:`manoa.experiments.user_suite`; this module adds the report and ``--scenes``):

- ``coordinated``: ours — IDWA+ with ``global_planner: {name: theta}`` (its paths' lengths give the priorities)
  and ``coordination: {}``, which with several robots and a global planner is prioritized planning in
  space–time (``manoa_core::fleet``: safe-interval planning in priority order, start reservation,
  re-scheduling; the timed plans are the guides and their order of passage is kept);
- ``reactive``: the same with ``coordination: {mode: reactive}`` — the paper's priority coordination as we read
  it (priority and secondary departures, step by step) on the Theta* guides;
- ``uncoordinated``: the same without coordination;
- ``orca``: ORCA (``planner: {name: orca}``: RVO2 via the optional ``pyrvo``, ``pip install "manoa[orca]"``;
  :mod:`manoa.experiments.orca`), its preferred velocity towards the next node of the same Theta* guide, the
  same static map as polygons and the same moving obstacles (their recorded tracks, non-yielding) — rows say
  ``skipped`` with the reason when it is missing.

The trial seed comes from the master seed, the scene, the obstacle setting and the trial — not the arm —
so every arm meets the same moving obstacles. Robots have radius 0.3 m (``fleet_scenes.ROBOT_RADIUS_M``),
obstacles 0.25 m at 0.2–0.4 m/s; "20 obstacles" means 20, or fewer where the free space is small (one per
4 m² of free space, ``obstacles.free_area_per_obstacle_m2``; the row's ``moving_obstacles`` says how many).

Outputs in ``DIR/fleet``: ``runs.csv`` (one row per run, the suite files' columns: robots ``reached`` without
contact, the contacts by kind, ``deadlock``, ``timeout``, makespan, ``us_per_robot_step``, every robot's first
event), ``table.md`` / ``table.csv`` and, with ``--trace``, ``traces/{scene}-{obstacles}-{arm}-{trial}.jsonl``,
``trace-check.md`` (every trace checked by the independent checker against the row) and ``replays/{scene}.html``
(trial 0, coordinated, no obstacles). ``--scenes a,b`` runs a subset (a later run without it adds the rest).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Dict, List, Optional

from ..report import mean, median, write_table
from . import fleet_scenes
from .runner import ExperimentError, Trial, numeric
from .user_suite import builtin_spec, builtin_suite, trace_name, variation_labels, write_trace_check

NAME = "fleet"
#: The suite file's scenes (table order), obstacle settings and arms.
SPEC = builtin_spec(NAME)
SCENES = variation_labels(SPEC, "scene")
SETTINGS = [int(x) for x in variation_labels(SPEC, "obstacles")]
ARMS = variation_labels(SPEC, "arm")


def _replays(folder: Path) -> List[Path]:
    from ..replay import write_replay

    out = []
    tdir = folder / "traces"
    for name in SCENES:
        p = tdir / trace_name([name, "0", "coordinated"], 0)
        if p.exists():
            out.append(write_replay(p, folder / "replays" / f"{name}.html", title=f"fleet: {name}, coordinated"))
    return out


def _report(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    header = ["scene", "obstacles", "arm", "runs", "robots home without contact", "runs all home",
              "robot–robot contacts", "robot–obstacle contacts", "robot–wall contacts", "deadlocks", "timeouts",
              "mean makespan (s)", "median CPU per robot-step (µs)", "note"]
    table = []
    for name in SCENES:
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
                robots = sum(int(r["robot_count"]) for r in ran)
                table.append([name, setting, arm, len(ran), f"{sum(int(r['reached']) for r in ran)}/{robots}",
                              f"{sum(r['status'] == 'reached' for r in ran)}/{len(ran)}",
                              sum(int(r["collision_robot"]) for r in ran),
                              sum(int(r["collision_obstacle"]) for r in ran),
                              sum(int(r["collision_static"]) for r in ran), sum(int(r["deadlock"]) for r in ran),
                              sum(int(r["timeout"]) for r in ran), mean(numeric(ran, "makespan_s")),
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
             f"Robots r = {fleet_scenes.ROBOT_RADIUS_M} m; moving obstacles r = 0.25 m at 0.2–0.4 m/s, 20 or fewer "
             "where the free space is small (one per 4 m²). The scenes, arms and seed rule are the suite file "
             "`suites/fleet.yaml`."]
    outputs = write_trace_check(SPEC, folder, rows, notes)
    if outputs:
        outputs += _replays(folder)
    return write_table(folder, header, table, title="Fleets that share space: standard scenes",
                       notes="\n\n".join(notes), digits=3) + outputs


_BASE = builtin_suite(NAME, _report)


def _make_trials(runs: int, master: int, trace: bool = False, folder: Optional[Path] = None,
                 scenes: Optional[List[str]] = None) -> List[Trial]:
    names = list(scenes or SCENES)
    bad = [n for n in names if n not in SCENES]
    if bad:
        raise ExperimentError(f"--scenes: unknown scene {bad[0]!r} (known: {', '.join(SCENES)})")
    opts = {"trace": trace, "folder": folder}  # the suite file's options
    return [t for t in _BASE.make_trials(runs, master, **opts) if t.key["scene"] in names]


SUITE = dataclasses.replace(_BASE, make_trials=_make_trials, options={**_BASE.options, "scenes": None})
