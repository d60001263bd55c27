"""Suite ``table4``: the paper's Experiment 3 (Table 4, Figure 5) — the fusion stacks among moving obstacles.

A stack is a global planner whose key nodes guide a local planner: the paper's MANOA-IDWA against NOA-DWA,
HHO-DWA, WOABAT-DWA, FHO-DWA and SO-DWA, plus our baselines Theta*-IDWA, NOA-IDWA and MANOA-DWA (which
separate what the global planner contributes from what the local one does). The scene: one 22 m × 22 m map of 2 m cells with 30 % seeded blocks, two start/goal
settings (``near`` (1, 1) → (15, 15); ``far`` (1, 1) → (21, 21)), 20 or 40 moving discs of Experiment 2
(r 0.35 m, 0.2–0.5 m/s): the package's suite file ``suites/table4.yaml``, run like any suite file
(:mod:`manoa.experiments.user_suite`); this module adds the paper's layout of the report. The trial seed is derived from the master seed, the obstacle count, the setting
and the trial index — not from the stack — so every stack of a trial meets the same obstacles.

Outputs in ``DIR/table4``: ``runs.csv`` (one row per run), ``table.md`` / ``table.csv`` (Table 4's layout:
each stack over all four conditions, the paper's five comparison stacks pooled, beside the paper's
values), ``conditions.md`` / ``conditions.csv`` (per obstacle count and setting), ``fig5-{setting}-{n}.png``
(Figure 5: the paper's six stacks' driven paths in trial 0, their global paths dashed) and, with
``--trace``, ``traces/{stack}-{obstacles}-{setting}-{trial}.jsonl`` (``*`` spelled ``star``).

Example::

    manoa experiment table4 --runs 10 --seed 1 --out results --trace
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

NAME = "table4"
#: The suite file's scene and trials.
SPEC = builtin_spec(NAME)
STACKS = variation_labels(SPEC, "stack")
PAPER_STACKS = STACKS[:6]
COMPARISON = PAPER_STACKS[1:]
COUNTS = [int(x) for x in variation_labels(SPEC, "obstacles")]
SETTINGS = variation_labels(SPEC, "setting")

#: The paper's Table 4: success rate, average moving time (s), growth rate against MANOA's path, smoothness.
PAPER = {"MANOA-IDWA": (0.75, 96.150, 0.091, 1.701), "other five (pooled)": (0.16, 169.562, 0.501, 4.126)}


def trace_name(stack: str, obstacles: int, setting: str, trial: int) -> str:
    """The trace file name of a run (``*`` spelled ``star``), e.g. ``MANOA-IDWA-20-far-3.jsonl``."""
    return f"{stack.replace('*', 'star')}-{obstacles}-{setting}-{trial}.jsonl"


def seed_of(master: int, obstacles: int, setting: str, trial: int) -> int:
    """The trial seed (shared by every stack)."""
    return trial_seed(master, NAME, obstacles, setting, trial)


def run_one(stack: str, obstacles: int, setting: str, seed: int, trace_path: Optional[Path] = None) -> Dict[str, Any]:
    """Runs one trial (the suite file's combination with the trial seed ``seed``); with ``trace_path``, writes its
    trace there atomically. Returns the row's values (NaN where a value does not exist, e.g. every driven metric
    of a ``no_path`` run)."""
    row, lines = run_labels(SPEC, {"stack": stack, "obstacles": obstacles, "setting": setting}, seed,
                            trace=trace_path is not None)
    if trace_path is not None and lines is not None:
        write_lines_atomic(trace_path, lines)
    return row


def _summary(rs: List[Dict[str, str]]) -> List[Any]:
    ok = [r for r in rs if r["status"] == "reached"]
    count = lambda s: sum(r["status"] == s for r in rs)  # noqa: E731
    return [len(rs), len(ok) / len(rs) if rs else math.nan, mean(numeric(ok, "moving_time_s")),
            mean(numeric(ok, "growth_rate")), mean(numeric(ok, "smoothness")), mean(numeric(ok, "path_length_m")),
            mean(numeric(rs, "global_length_m")), count("collision"), count("timeout") + count("deadlock"), count("no_path")]


SUMMARY_HEADER = ["runs", "obstacle avoidance success rate", "average moving time (s)",
                  "path length growth rate vs global path", "path smoothness (rad/m)", "average driven length (m)",
                  "average global length (m)", "collisions", "timeouts or deadlocks", "no global path"]

NOTES = ("Success: the robot's centre within 0.5 m of the goal within 300 s, no collision (its disc touching a "
         "block, the border or an obstacle's disc at any 0.1 s step). Moving time, growth rate "
         "(driven − global) / global and smoothness (ours: total absolute heading change per metre of driven "
         "path; the paper gives no definition, and its values are on another scale): means over the "
         "successful runs. The paper compares growth against MANOA's path for every stack; we compare each "
         "stack with its own global path (the one it follows). Every stack of a trial meets the same obstacles. "
         "Paper values: the paper's Table 4, which pools its five comparison stacks into one row. "
         "MANOA+-IDWA+refine: MANOA+-IDWA+ with coarse-to-fine sampling of "
         "the window (`planner.window.refine: true`, an option for speed, off by default).")


def _report(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    header = ["algorithm"] + SUMMARY_HEADER + ["paper success rate", "paper moving time (s)", "paper growth rate",
                                               "paper smoothness"]
    table = []
    groups = [(s, [s]) for s in STACKS[:1]] + [("other five (pooled)", COMPARISON)] + [(s, [s]) for s in STACKS[1:]]
    for label, members in groups:
        rs = [r for r in rows if r["stack"] in members]
        if rs:
            table.append([label] + _summary(rs) + list(PAPER.get(label, (math.nan,) * 4)))
    notes, checked = NOTES, []
    if (folder / "traces").is_dir():
        from .table3 import write_trace_check

        p, note = write_trace_check(folder, [r for r in rows if r["status"] != "no_path"],
                                    name_of=lambda r: trace_name(r["stack"], int(r["obstacles"]), r["setting"],
                                                                 int(r["trial"])))
        checked, notes = [p], NOTES + "\n\n" + note
    outputs = write_table(folder, header, table, title="Table 4: the fusion stacks among moving obstacles "
                          "(all four conditions)", notes=notes, digits=3) + checked
    cond = []
    for n in COUNTS:
        for setting in SETTINGS:
            for stack in STACKS:
                rs = [r for r in rows if r["stack"] == stack and int(r["obstacles"]) == n and r["setting"] == setting]
                if rs:
                    cond.append([n, setting, stack] + _summary(rs))
    outputs += write_table(folder, ["obstacles", "setting", "algorithm"] + SUMMARY_HEADER, cond, stem="conditions",
                           title="Table 4 by condition", notes=NOTES, digits=3)
    outputs += _figures(folder, rows)
    return outputs


def _figures(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    from ..plots.trajectories import plot_trajectories

    out = []
    for setting in SETTINGS:
        for n in COUNTS:
            rs = {r["stack"]: r for r in rows if int(r["obstacles"]) == n and r["setting"] == setting
                  and int(r["trial"]) == 0 and r["stack"] in PAPER_STACKS}
            traces, statuses = {}, {}
            for stack in PAPER_STACKS:
                if stack not in rs:
                    continue
                if rs[stack]["status"] == "no_path":
                    continue
                _, lines = run_labels(SPEC, {"stack": stack, "obstacles": n, "setting": setting},
                                      int(rs[stack]["seed"]), trace=True)
                if lines:
                    traces[stack] = [json.loads(x) for x in lines]
                    statuses[stack] = rs[stack]["status"]
            if traces:
                seed = next(iter(rs.values()))["seed"]
                out.append(plot_trajectories(traces, folder / f"fig5-{setting}-{n}.png", statuses=statuses,
                                             guides=True, title=f"{setting}, {n} moving obstacles, trial 0 (seed {seed})"))
    return out


SUITE = builtin_suite(NAME, _report)
