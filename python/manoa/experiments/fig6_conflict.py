"""Suite ``fig6-conflict``: Experiment 4 where coordination can show — robots whose paths really conflict.

The paper's Experiment 4 scene (suite ``fig6``) is kept as it is; there, every first contact is with a moving
obstacle and none is between robots, so it cannot show what coordination does. This suite is the package's suite
file ``suites/fig6-conflict.yaml`` (run like any suite file, :mod:`manoa.experiments.user_suite`; this module adds
the report). Its scene, ``rooms-N`` (the map ``suites/maps/rooms.yaml``, equal to
:func:`manoa.experiments.fleet_scenes.rooms`), is a 22 m × 22 m map split by a 2 m thick cross wall into four rooms
joined by 1.2 m passages (2 m long: two robots of r = 0.3 m cannot pass each other in one); 4 or 8 robots each
cross to the diagonally opposite room, through two passages that robots use both ways; without and among 20
moving obstacles.

Arms (IDWA+ on Theta* guides, as in the ``fleet`` suite):

* ``coordinated`` — ours: prioritized planning in space–time (``coordination: {}``);
* ``reactive`` — the paper's priority coordination (priorities by path length, secondary and priority
  departures; ``coordination: {mode: reactive}``);
* ``uncoordinated`` — the same robots, each seeing the others only as moving discs.

Every arm of a trial meets the same moving obstacles (the seed comes from the master seed, the scene, the
obstacle count and the trial index). Outputs in ``DIR/fig6-conflict``: ``runs.csv`` (the suite files' columns:
``reached`` robots, contacts by class, ``deadlock``, ``timeout``, ``makespan_s``, each robot's first event),
``table.md`` / ``table.csv`` (per scene, obstacles and arm: the all-home rate — runs with every robot home without
contact — with its 95 % Wilson interval, robots home per run as mean ± standard deviation, each robot's first
event by class, makespan) and, with ``--trace``, ``traces/*.jsonl`` checked independently.

Example::

    manoa experiment fig6-conflict --runs 10 --seed 1 --out results
"""

from __future__ import annotations

import math
import statistics
from pathlib import Path
from typing import Dict, List

from ..report import mean, write_table
from .runner import numeric
from .user_suite import builtin_spec, builtin_suite, variation_labels, write_trace_check

NAME = "fig6-conflict"
#: The suite file's scenes, obstacle counts and arms.
SPEC = builtin_spec(NAME)
SCENES = variation_labels(SPEC, "scene")
SETTINGS = [int(x) for x in variation_labels(SPEC, "obstacles")]
ARMS = variation_labels(SPEC, "arm")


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
                all_home = sum(r["status"] == "reached" for r in rs)
                lo, hi = wilson_interval(all_home, n)
                homes = [int(r["reached"]) for r in rs]
                sd = statistics.stdev(homes) if n > 1 else 0.0
                out.append([name, setting, arm, n, f"{all_home}/{n}", all_home / n, f"[{lo:.2f}, {hi:.2f}]",
                            f"{statistics.fmean(homes):.2f} ± {sd:.2f} of {rs[0]['robot_count']}",
                            sum(int(r["collision_robot"]) for r in rs), sum(int(r["collision_obstacle"]) for r in rs),
                            sum(int(r["collision_static"]) for r in rs), sum(int(r["deadlock"]) for r in rs),
                            sum(int(r["timeout"]) for r in rs), mean(numeric(rs, "makespan_s"))])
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
             "Moving obstacles r = 0.25 m at 0.2–0.4 m/s, 1.5 m from every start and goal; they do not yield. The "
             "scene, the arms and the seed rule are the suite file `suites/fig6-conflict.yaml`."]
    outputs = write_trace_check(SPEC, folder, rows, notes)
    return write_table(folder, header, table_rows(rows), title="Experiment 4 where coordination can show",
                       notes="\n\n".join(notes), digits=3) + outputs


SUITE = builtin_suite(NAME, _report)
