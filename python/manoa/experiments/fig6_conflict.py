"""Suite ``fig6-conflict``: Experiment 4 where coordination can show — robots whose paths really conflict.

The paper's Experiment 4 scene (suite ``fig6``) is kept as it is; there, every first contact is with a moving
obstacle and none is between robots, so it cannot show what coordination does. This suite's scene,
``rooms-N`` (:func:`manoa.experiments.fleet_scenes.rooms`), is a 22 m × 22 m map split by a 2 m thick cross
wall into four rooms joined by 1.2 m passages (2 m long: two robots of r = 0.3 m cannot pass each other in
one); 4 or 8 robots each cross to the diagonally opposite room, through two passages that robots use both
ways; without and among 20 moving obstacles.

Arms (IDWA+ on Theta* guides, as in the ``fleet`` suite, whose trial code this suite runs):

* ``coordinated`` — ours: prioritized planning in space–time (``coordination: {}``);
* ``reactive`` — the paper's priority coordination (priorities by path length, secondary and priority
  departures; ``coordination: {mode: reactive}``);
* ``uncoordinated`` — the same robots, each seeing the others only as moving discs.

Every arm of a trial meets the same moving obstacles (the seed comes from the master seed, the scene, the
obstacle count and the trial index). Outputs in ``DIR/fig6-conflict``: ``runs.csv`` (the ``fleet`` suite's
columns), ``table.md`` / ``table.csv`` (per scene, obstacles and arm: the all-home rate — runs with every robot
home without contact — with its 95 % Wilson interval, robots home per run as mean ± standard deviation, each
robot's first event by class, makespan) and, with ``--trace``, ``traces/*.jsonl`` checked independently.

Example::

    manoa experiment fig6-conflict --runs 10 --seed 1 --out results
"""

from __future__ import annotations

import math
import statistics
from pathlib import Path
from typing import Any, Dict, List, Optional

from ..report import mean, write_table
from . import fleet
from .runner import Suite, Trial, numeric

NAME = "fig6-conflict"
SCENES = ["rooms-4", "rooms-8"]
SETTINGS = [0, 20]
ARMS = ["coordinated", "reactive", "uncoordinated"]


def wilson_interval(successes: int, n: int, z: float = 1.96) -> tuple:
    """The Wilson score interval of a rate ``successes / n`` (95 % for ``z`` = 1.96); ``(nan, nan)`` for n = 0.

    >>> [round(x, 3) for x in wilson_interval(8, 10)]
    [0.49, 0.943]
    """
    if n <= 0:
        return math.nan, math.nan
    p = successes / n
    d = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, centre - half), min(1.0, centre + half)


def _make_trials(runs: int, master: int, trace: bool = False, folder: Optional[Path] = None) -> List[Trial]:
    return fleet.scene_trials(NAME, SCENES, SETTINGS, ARMS, runs, master, trace, folder)


def _config(runs: int) -> Dict[str, Any]:
    from . import fleet_scenes

    return {"scenes": SCENES, "obstacles": SETTINGS, "arms": ARMS, "robot_radius_m": fleet_scenes.ROBOT_RADIUS_M,
            "wall_m": fleet_scenes.WALL_M, "passage_m": fleet_scenes.PASSAGE_M,
            "obstacle_radius_m": fleet.OBSTACLE_RADIUS_M, "obstacle_speed_mps": list(fleet.OBSTACLE_SPEED_MPS),
            "local_planner": "idwa-plus", "global_planner": "theta", "seed_from": ["scene", "obstacles", "trial"]}


def table_rows(rows: List[Dict[str, str]]) -> List[list]:
    """The table's rows (see the module docs)."""
    out = []
    for name in SCENES:
        for setting in SETTINGS:
            for arm in ARMS:
                rs = [r for r in rows if r["scene"] == name and int(r["obstacles"]) == setting and r["arm"] == arm]
                if not rs:
                    continue
                n = len(rs)
                all_home = sum(r["status"] == "all_home" for r in rs)
                lo, hi = wilson_interval(all_home, n)
                homes = [int(r["home"]) for r in rs]
                sd = statistics.stdev(homes) if n > 1 else 0.0
                out.append([name, setting, arm, n, f"{all_home}/{n}", all_home / n, f"[{lo:.2f}, {hi:.2f}]",
                            f"{statistics.fmean(homes):.2f} ± {sd:.2f} of {rs[0]['robots']}",
                            sum(int(r["collision_robot"]) for r in rs), sum(int(r["collision_obstacle"]) for r in rs),
                            sum(int(r["collision_static"]) for r in rs), sum(int(r["deadlocks"]) for r in rs),
                            sum(int(r["timeouts"]) for r in rs), mean(numeric(rs, "makespan_s"))])
    return out


def _report(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    header = ["scene", "obstacles", "arm", "runs", "runs all home", "all-home rate", "95 % interval",
              "robots home per run (mean ± sd)", "robot–robot", "robot–obstacle", "robot–wall", "deadlocks",
              "timeouts", "mean makespan (s)"]
    notes = ["Experiment 4 where coordination can show (ours; the paper's scene is the `fig6` suite). Scene "
             "`rooms-N`: four rooms of a 22 m × 22 m map joined by 1.2 m passages through a 2 m wall; each robot "
             "crosses to the diagonally opposite room. Arms: **coordinated** — prioritized planning in space–time; "
             "**reactive** — the paper's priority coordination; **uncoordinated** — none. All run IDWA+ on Theta* "
             "guides and see the moving obstacles within their sensing range at constant velocity.",
             "A run is all home when every robot reached its goal without touching anything; the interval is the "
             "95 % Wilson score interval of the all-home rate over the runs. Contacts are each robot's first event.",
             f"Moving obstacles r = {fleet.OBSTACLE_RADIUS_M} m at {fleet.OBSTACLE_SPEED_MPS[0]}–"
             f"{fleet.OBSTACLE_SPEED_MPS[1]} m/s; they do not yield."]
    outputs = fleet.write_trace_check(folder, rows, notes)
    return write_table(folder, header, table_rows(rows), title="Experiment 4 where coordination can show",
                       notes="\n\n".join(notes), digits=3) + outputs


SUITE = Suite(name=NAME, description="Experiment 4 where coordination can show: four rooms joined by 1.2 m "
              "passages, 4 and 8 robots, coordinated against reactive and uncoordinated",
              columns=fleet.COLUMNS, key_columns=fleet.KEY, make_trials=_make_trials, config=_config,
              report=_report, default_runs=10, options={"trace": False, "folder": None})
