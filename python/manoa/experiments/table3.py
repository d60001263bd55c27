"""Suite ``table3``: the paper's Experiment 2 (Table 3, Figure 4) — DWA against IDWA among moving obstacles.

The trials are the package's suite file ``suites/table3.yaml`` (the scene, the planners as labelled variations,
the seed rule), run like any suite file (:mod:`manoa.experiments.user_suite`); this module adds the paper's
layout of the report. The scene: an open 22 m × 22 m map, one robot from (1.5, 1.5) to (20.5, 20.5), ``n`` ∈
{20, 40, 60} moving discs of radius 0.35 m at 0.2–0.5 m/s, reflecting off the border. The trial seed is derived
from the master seed, the obstacle count and the trial index — not from the planner — so DWA and IDWA meet
exactly the same obstacles in a trial.

Outputs in ``DIR/table3``: ``runs.csv`` (one row per run, the suite files' columns), ``table.md`` /
``table.csv`` (Table 3's layout beside the paper's values), ``ablation.md``, ``fig4-40.png`` / ``fig4-60.png``
(Figure 4: both planners' driven paths of trial 0, the obstacles' tracks faint) and, with ``--trace``,
``traces/{planner}-{obstacles}-{trial}.jsonl`` (each written atomically) plus ``trace-check.md``, an
independent check of every trace (:func:`manoa.simulate.check_trace`).

Example::

    manoa experiment table3 --runs 10 --seed 1 --out results --trace
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional

from ..report import mean, write_table
from ..simulate import check_trace, write_lines_atomic
from .runner import numeric, trial_seed
from .user_suite import builtin_spec, builtin_suite, run_labels, variation_labels

NAME = "table3"
#: The suite file's scene and trials.
SPEC = builtin_spec(NAME)
#: Every row: the paper's DWA and IDWA, the control DWA+pred (DWA with IDWA's constant-velocity prediction), ours
#: IDWA+ and IDWA+reflect (its oracle option), and the ablation of IDWA+'s parts.
PLANNERS = variation_labels(SPEC, "planner")
#: The rows of ``table.md`` (the rest go to ``ablation.md`` with IDWA+).
MAIN = ["DWA", "DWA+pred", "IDWA", "IDWA+", "IDWA+reflect", "IDWA+refine"]
ABLATION = ["IDWA", "IDWA+"] + [p for p in PLANNERS if p not in MAIN]
#: The planners of Figure 4.
FIGURE = ["DWA", "IDWA", "IDWA+"]
#: What each row knows and does (the notes under the tables).
KNOWS = {
    "DWA": "the paper's DWA (Eq. 22): moving obstacles seen where they are now",
    "DWA+pred": "DWA predicting the obstacles at constant velocity (the control for IDWA's three terms)",
    "IDWA": "the paper's IDWA (Eq. 47): DWA + path following, goal distance, danger zone; constant-velocity "
            "prediction; the classic admissibility rule",
    "IDWA+": "ours: IDWA + our clearance gate (time-to-contact tiers, obstacles checked 2 s past the rollout) and "
             "the escape (ramped speed targets when the window holds nothing free of contact); constant-velocity "
             "prediction, what a robot with a tracker knows",
    "IDWA+refine": "IDWA+ sampling its window coarse to fine (`planner.window.refine: true`, an option for speed, "
                   "off by default): 0.03 m/s × 5°/s, then the full 0.01 m/s × 1°/s lattice near the winner, about "
                   "60 candidates instead of about 450 (the full lattice when nothing coarse is free of contact)",
    "IDWA+reflect": "IDWA+ predicting the obstacles' reflections off the map with the simulator's own rule: an "
                    "oracle, reported for comparison, never a default",
    "IDWA+-tiers": "IDWA+ without the time-to-contact tiers",
    "IDWA+-extension": "IDWA+ without the 2 s extension past the rollout",
    "IDWA+-escape": "IDWA+ without the escape (when nothing in the one-step window is free of contact, ramped speed "
                    "targets across the whole speed range)",
    "IDWA-floor": "the paper's IDWA with plain min–max normalization of the clearance column (no span floor, our "
                  "reading of Eq. 47's normalization that IDWA and IDWA+ use): a robot at rest near a wall may never "
                  "start",
}
COUNTS = [int(x) for x in variation_labels(SPEC, "obstacles")]

#: The paper's Table 3: (obstacles, planner) → (success rate, mean length m, moving time s, smoothness).
PAPER = {
    (20, "DWA"): (0.39, 30.996, 76.274, 0.656),
    (20, "IDWA"): (0.80, 26.125, 65.791, 0.402),
    (40, "DWA"): (0.15, 36.476, 260.123, 1.56),
    (40, "IDWA"): (0.74, 28.952, 148.241, 0.720),
}

SMOOTHNESS = ("Smoothness (ours; the paper gives no definition): total absolute heading change, in radians, per "
              "metre of driven path, the heading taken between consecutive logged positions (0.1 s apart).")


def trace_name(planner: str, obstacles: int, trial: int) -> str:
    """The trace file name of a run, spelled as in ``runs.csv`` (e.g. ``IDWA-20-3.jsonl``)."""
    return f"{planner}-{obstacles}-{trial}.jsonl"


def seed_of(master: int, obstacles: int, trial: int) -> int:
    """The trial seed (shared by both planners)."""
    return trial_seed(master, NAME, obstacles, trial)


def run_one(planner: str, obstacles: int, seed: int, trace_path: Optional[Path] = None) -> Dict[str, Any]:
    """Runs one trial (the suite file's combination ``planner``, ``obstacles`` with the trial seed ``seed``); with
    ``trace_path``, writes its trace there atomically. Returns the row's values."""
    row, lines = run_labels(SPEC, {"planner": planner, "obstacles": obstacles}, seed, trace=trace_path is not None)
    if trace_path is not None and lines is not None:
        write_lines_atomic(trace_path, lines)
    return row


def _row_trace_name(r: Dict[str, str]) -> str:
    return trace_name(r["planner"], int(r["obstacles"]), int(r["trial"]))


def check_traces(folder: Path, rows: List[Dict[str, str]], tol_m: float = 1e-6,
                 name_of: Callable[[Dict[str, str]], str] = _row_trace_name) -> Dict[str, Any]:
    """Checks every row that has a trace in ``folder/traces`` (file name ``name_of(row)``) with
    :func:`manoa.simulate.check_trace`.

    A row passes when the trace's verdict agrees with its status (``reached`` ⇔ collision-free and
    within the goal tolerance at the end; ``collision`` ⇔ a collision found) and its length is the
    reported ``path_length_m`` within ``tol_m``. Returns counts and the failures.
    """
    tdir = folder / "traces"
    checked, failures, missing = 0, [], 0
    for r in rows:
        p = tdir / name_of(r)
        if not p.exists():
            missing += 1
            continue
        v = check_trace(p)[0]
        checked += 1
        problems = []
        if r["status"] == "reached" and not v["reached"]:
            problems.append(f"reported reached, trace says collision at step {v['first_collision_step']} "
                            f"or not at the goal")
        if r["status"] == "collision" and v["first_collision_step"] is None:
            problems.append("reported collision, no collision in the trace")
        if r["status"] in ("timeout", "deadlock") and (v["first_collision_step"] is not None or v["reached"]):
            problems.append("reported timeout, trace disagrees")
        if abs(v["path_length_m"] - float(r["path_length_m"])) > tol_m:
            problems.append(f"length {float(r['path_length_m']):.9f} m reported, {v['path_length_m']:.9f} m in trace")
        if problems:
            failures.append({"run": p.name, "problems": problems})
    return {"checked": checked, "missing": missing, "failures": failures,
            "reached_checked": sum(1 for r in rows if r["status"] == "reached" and (tdir / name_of(r)).exists())}


def write_trace_check(folder: Path, rows: List[Dict[str, str]],
                      name_of: Callable[[Dict[str, str]], str] = _row_trace_name):
    """Runs :func:`check_traces` and writes ``trace-check.md``; returns its path and a one-line note."""
    chk = check_traces(folder, rows, name_of=name_of)
    lines = [f"# Independent trace check\n", f"{chk['checked']} traces checked ({chk['missing']} rows without a "
             f"trace), {chk['reached_checked']} of them reported `reached`; {len(chk['failures'])} disagreements.\n"]
    for f in chk["failures"]:
        lines.append(f"- {f['run']}: {'; '.join(f['problems'])}")
    p = folder / "trace-check.md"
    p.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return p, (f"Trace check (`manoa.simulate.check_trace`, independent geometry): {chk['checked']} traces, "
               f"{len(chk['failures'])} disagreements with the reported status or length.")


def _rows(rows: List[Dict[str, str]], planners: List[str]) -> List[list]:
    table = []
    for n in COUNTS:
        for planner in planners:
            rs = [r for r in rows if r["planner"] == planner and int(r["obstacles"]) == n]
            if not rs:
                continue
            ok = [r for r in rs if r["status"] == "reached"]
            paper = PAPER.get((n, planner), (math.nan,) * 4)
            table.append([n, planner, len(rs), len(ok) / len(rs), paper[0], mean(numeric(ok, "path_length_m")),
                          paper[1], mean(numeric(ok, "moving_time_s")), paper[2], mean(numeric(ok, "smoothness")),
                          paper[3], sum(r["status"] == "collision" for r in rs),
                          sum(r["status"] in ("timeout", "deadlock") for r in rs), mean(numeric(rs, "wall_ms"))])
    return table


def _report(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    header = ["obstacles", "algorithm", "runs", "obstacle avoidance success rate", "paper success rate",
              "average length of feasible paths (m)", "paper length (m)", "average moving time (s)",
              "paper moving time (s)", "path smoothness (rad/m)", "paper smoothness", "collisions", "timeouts or deadlocks",
              "wall ms per run"]
    table = _rows(rows, MAIN)
    knows = "What each row knows and does: " + "; ".join(f"**{p}** — {KNOWS[p]}" for p in MAIN) + "."
    notes = [knows, SMOOTHNESS,
             "Success: the robot's centre within 0.5 m of the goal within 300 s, no collision (its disc touching the "
             "border or an obstacle's disc at any 0.1 s step). Length, moving time and smoothness: means over the "
             "successful runs. Both planners meet the same obstacles in a trial (the seed comes from the obstacle "
             "count and trial). Paper values: the paper's Table 3 (it gives no 60-obstacle row)."]
    outputs: List[Path] = []
    if (folder / "traces").is_dir():
        p, note = write_trace_check(folder, rows)
        outputs.append(p)
        notes.append(note)
    outputs = write_table(folder, header, table, title="Table 3: DWA and IDWA among moving obstacles",
                          notes="\n\n".join(notes), digits=3) + outputs
    abl = _rows(rows, ABLATION)
    if abl:
        outputs += write_table(folder, header, abl, stem="ablation", title="Ablation of IDWA+'s parts",
                               notes="Each row removes one part of IDWA+'s clearance gate, or IDWA's span floor: "
                               + "; ".join(
                                   f"**{p}** — {KNOWS[p]}" for p in ABLATION) + ". Same trials as Table 3.",
                               digits=3)
    outputs += _figures(folder, rows)
    return outputs


def _figures(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    from ..plots.trajectories import plot_trajectories

    out = []
    for n in (40, 60):
        rs = {r["planner"]: r for r in rows if int(r["obstacles"]) == n and int(r["trial"]) == 0}
        if not set(FIGURE) <= set(rs):
            continue
        traces, statuses = {}, {}
        for planner in FIGURE:
            _, lines = run_labels(SPEC, {"planner": planner, "obstacles": n}, int(rs[planner]["seed"]), trace=True)
            traces[planner] = [json.loads(x) for x in lines]
            statuses[planner] = rs[planner]["status"]
        out.append(plot_trajectories(traces, folder / f"fig4-{n}.png", statuses=statuses,
                                     title=f"{n} moving obstacles, trial 0 (seed {rs['DWA']['seed']})"))
    return out


SUITE = builtin_suite(NAME, _report)
