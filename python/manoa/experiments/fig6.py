"""Suite ``fig6``: the paper's Experiment 4 (Figure 6) — several robots by priority among moving obstacles.

NOA-DWA against MANOA-IDWA with priority coordination (priorities by global path length; secondary and
priority departures, ``manoa_core::sim::coordination``), and our baseline MANOA-IDWA-uncoordinated (the
robots only see each other as moving obstacles). The scene, the package's suite file ``suites/fig6.yaml`` (run
like any suite file, :mod:`manoa.experiments.user_suite`; this module adds the report): a 22 m × 22 m map of
2 m cells with 30 % blocks; 4 robots swapping along the diagonals, 8 adding the two axes; 20 moving discs of
Experiments 2–3. The trial seed comes from the master seed, the robot count and the trial index,
so every stack of a trial meets the same obstacles.

Outputs in ``DIR/fig6``: ``runs.csv`` (one row per run), ``table.md`` / ``table.csv`` (per robot count and
stack: run success — every robot reached — robot success rate beside the paper's ≈ 0.75, collisions,
growth against the global paths, deviation from them, holds and waiting time), ``fig6-4.png`` /
``fig6-8.png`` (Figure 6: MANOA-IDWA's robots in trial 0, their global paths dashed) and, with ``--trace``,
``traces/{stack}-{robots}-{trial}.jsonl``.

Example::

    manoa experiment fig6 --runs 10 --seed 1 --out results
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Dict, List, Optional

from ..report import mean, write_table
from ..simulate import write_lines_atomic
from .runner import numeric, trial_seed
from .user_suite import builtin_spec, builtin_suite, run_labels, variation_labels

NAME = "fig6"
#: The suite file's scene and trials.
SPEC = builtin_spec(NAME)
STACKS = variation_labels(SPEC, "stack")
COUNTS = [int(x) for x in variation_labels(SPEC, "robots")]
#: The contact classes counted per run (each robot's first event, ``events``).
EVENTS = ["collision_obstacle", "collision_robot", "collision_static"]
PAPER_ROBOT_SUCCESS = {"MANOA-IDWA": 0.75}


def trace_name(stack: str, robots: int, trial: int) -> str:
    """The trace file name of a run, e.g. ``MANOA-IDWA-8-3.jsonl``."""
    return f"{stack}-{robots}-{trial}.jsonl"


def seed_of(master: int, robots: int, trial: int) -> int:
    """The trial seed (shared by every stack)."""
    return trial_seed(master, NAME, robots, trial)


def run_one(stack: str, robots: int, seed: int, trace_path: Optional[Path] = None) -> Dict[str, Any]:
    """Runs one trial (the suite file's combination with the trial seed ``seed``); with ``trace_path``, writes its
    trace there atomically. Returns the row's values, with each robot's first event (``events``, from the trace:
    :mod:`manoa.experiments.events`) and its counts."""
    row, lines = run_labels(SPEC, {"stack": stack, "robots": robots}, seed, trace=trace_path is not None)
    if trace_path is not None and lines is not None:
        write_lines_atomic(trace_path, lines)
    return row


NOTES = ("Run success: every robot reached its goal. Robot success rate: the mean over runs of the fraction of "
         "robots that reached (the paper's ≈ 75 % for MANOA-IDWA is read as this). A robot fails by a collision "
         "(its disc touching a block, the border, an obstacle or another robot), a timeout (300 s) or no global "
         "path. Growth (driven − global) / global and the deviation (mean distance of a robot's logged positions "
         "from its global path) are over the robots that reached; makespan is the last arrival of a run in which "
         "every robot reached. Holds: secondary departures (a lower-priority robot braking before a conflict "
         "zone until the higher-priority one has passed); waiting: the time spent holding; both summed over a "
         "run's robots. MANOA+-IDWA+refine: MANOA+-IDWA+ with coarse-to-fine sampling of "
         "the window (`planner.window.refine: true`, an option for speed, off by default).")


def _report(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    header = ["robots", "algorithm", "runs", "run success", "robot success rate", "paper robot success",
              "collisions per run", "timeouts per run", "growth rate", "mean deviation (m)", "max deviation (m)",
              "makespan (s)", "holds per run", "waiting per run (s)", "robot–obstacle contacts per run",
              "robot–robot contacts per run", "robot–wall contacts per run", "deadlocks per run"]
    table = []
    for n in COUNTS:
        for stack in STACKS:
            rs = [r for r in rows if r["stack"] == stack and int(r["robots"]) == n]
            if not rs:
                continue
            table.append([n, stack, len(rs), sum(r["status"] == "reached" for r in rs) / len(rs),
                          mean(numeric(rs, "robot_success_rate")), PAPER_ROBOT_SUCCESS.get(stack, math.nan),
                          mean(numeric(rs, "collision")), mean(numeric(rs, "timeout")),
                          mean(numeric(rs, "growth_rate")), mean(numeric(rs, "mean_deviation_m")),
                          max(numeric(rs, "max_deviation_m"), default=math.nan), mean(numeric(rs, "makespan_s")),
                          mean(numeric(rs, "yields")), mean(numeric(rs, "wait_time_s")),
                          *[mean(numeric(rs, k)) for k in EVENTS], mean(numeric(rs, "deadlock"))])
    notes = NOTES + ("\n\nFailure classes: each robot's first event, read off the trace "
                     "(`manoa.experiments.events`): a contact with a moving obstacle, another robot or a wall, or, "
                     "for a robot that never touched anything and did not arrive, deadlock (< 5 cm moved in the "
                     "last 10 s) or timeout; `events` in `runs.csv` also says when and whether the robot was "
                     "moving.")
    checked: List[Path] = []
    if (folder / "traces").is_dir():
        p, note = _check_traces(folder, rows)
        checked.append(p)
        notes += "\n\n" + note
    outputs = write_table(folder, header, table, title="Experiment 4: several robots by priority among 20 moving "
                          "obstacles (paper Figure 6)", notes=notes, digits=3)
    return outputs + checked + _figures(folder, rows)


def _check_traces(folder: Path, rows: List[Dict[str, str]]):
    """Every trace against its row by the independent checker: the robots that reached, and those that
    collided."""
    from .events import home_and_contacts

    n, bad = 0, []
    for r in rows:
        p = folder / "traces" / trace_name(r["stack"], int(r["robots"]), int(r["trial"]))
        if not p.exists():
            continue
        reached, hit = home_and_contacts(p)
        n += 1
        if reached != int(r["reached"]) or hit != int(r["collision"]):
            bad.append(f"- {p.name}: trace {reached} reached, {hit} collided; row {r['reached']}, {r['collision']}")
    out = folder / "trace-check.md"
    out.write_text(f"# Independent trace check\n\n{n} traces checked; {len(bad)} disagreements.\n\n"
                   + "\n".join(bad) + "\n", encoding="utf-8")
    return out, (f"Trace check (`manoa.simulate.check_trace`, independent geometry): {n} traces, {len(bad)} "
                 "disagreements with the reported robots reached and collided.")


def _figures(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    from ..plots.trajectories import plot_trajectories

    out = []
    for n in COUNTS:
        rs = [r for r in rows if r["stack"] == STACKS[0] and int(r["robots"]) == n and int(r["trial"]) == 0]
        if not rs:
            continue
        _, lines = run_labels(SPEC, {"stack": STACKS[0], "robots": n}, int(rs[0]["seed"]), trace=True)
        trace = [json.loads(x) for x in lines]
        out.append(plot_trajectories({STACKS[0]: trace}, folder / f"fig6-{n}.png", guides=True, per_robot=True,
                                     title=f"{STACKS[0]}, {n} robots, trial 0: {rs[0]['reached']}/{n} reached "
                                           f"(seed {rs[0]['seed']})"))
    return out


SUITE = builtin_suite(NAME, _report)
