"""A suite file as a runnable :class:`~manoa.experiments.runner.Suite`: its trials, their rows, the table.

Each trial runs one combination's scenario with :func:`manoa.simulate` (the code ``manoa simulate`` runs). Its
seed is ``trial_seed(master, NAME, NAMES…, trial)``, the names ``COLUMN=LABEL`` for each variation of the seed
rule's ``from`` (or the labels alone with ``seeds.names: labels``, the built-in suites' rule); the first key path
of ``seeds.set`` takes that seed, each further one ``derive_seed(seed, [PATH])`` (so the map and the obstacles
never draw from one stream), and a path given as ``{PATH: [NAMES…]}`` ``derive_seed(seed, NAMES)``. The row (one
per trial, ``runs.csv``) — every per-trial metric of every suite, built-in or not, is computed here:

* the variation columns, ``trial``, ``seed``;
* ``status``: ``reached`` when every robot reached its goal, else the first of ``collision``, ``no_path``,
  ``deadlock``, ``timeout`` that some robot has; ``robot_count`` and, per status, how many robots ended so;
  ``robot_success_rate`` = reached / robots;
* ``path_length_m``, ``moving_time_s``, ``smoothness``: means over the robots that drove (not ``no_path``; NaN
  when none did); ``min_clearance_m``: the least over them; ``makespan_s``: when the last robot arrived (NaN
  unless every robot reached its goal);
* against the global paths (robots whose guide a ``global_planner`` planned): ``global_length_m``,
  ``growth_rate`` (driven − global) / global, ``mean_deviation_m`` (of each robot's mean distance from its
  path) and ``max_deviation_m`` (the largest distance of any): over the robots that reached, or for a
  one-robot trial its robot's own values whatever its status; NaN where there is none;
* ``yields``, ``wait_time_s``, ``recoveries``: sums over the robots;
* failure classes: each robot's first event (:mod:`manoa.experiments.events`, from the trial's trace by the
  independent checker when some robot collided; else each robot's status) as JSON in ``events``, and how many robots first touched a moving obstacle, another
  robot or a static one (``collision_obstacle``, ``collision_robot``, ``collision_static``);
* ``robot_steps`` (see :mod:`manoa.simulate`); ``global_ms``: the global planning's wall time; ``wall_ms``: the
  trial's wall time (building the world, planning, simulating).
"""

from __future__ import annotations

import functools
import json
import math
import re
import statistics
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

from .. import _native
from .._atomic import atomic_path
from ..report import mean, write_table
from ..scenario import Scenario, _key_text
from .runner import Suite, Trial, numeric, trial_seed
from .suite_file import (EVERY, RESULT_COLUMNS, SuiteFile, SuiteFileError, apply_patch, expand_seed_path,
                         parse_seed_path)

#: A row's ``status`` when some robot did not reach its goal: the first of these that some robot has.
FAILURES = ["collision", "no_path", "deadlock", "timeout"]
#: The contact classes of the robots' first events.
CONTACTS = ["collision_obstacle", "collision_robot", "collision_static"]
_UNSAFE = re.compile(r"[^A-Za-z0-9+._=-]")


def file_stem(parts: List[Any]) -> str:
    """``parts`` joined by ``-`` for a file name, other characters than letters, digits and ``+ . _ = -`` spelled
    ``_`` (``*`` as ``star``); ``template`` for none."""
    return "-".join(_UNSAFE.sub("_", str(x).replace("*", "star")) for x in parts) or "template"


def trace_name(labels: List[str], trial: int) -> str:
    """A trial's trace file: its labels and trial index, e.g. ``IDWA+-20-3.jsonl`` (see :func:`file_stem`)."""
    return file_stem([*labels, trial]) + ".jsonl"


def _mean(xs: List[float]) -> float:
    """The plain mean (left-to-right sum over the count, as the core sums), NaN for none."""
    return sum(xs) / len(xs) if xs else math.nan


def _over_global(rs: List[Any], key: str, pool) -> float:
    """``pool`` of the robots' ``key`` (values against the global path) over the robots that reached, or the
    robot's own value in a one-robot trial; NaN where none has one."""
    pick = rs if len(rs) == 1 else [r for r in rs if r.status == "reached"]
    xs = [getattr(r, key) for r in pick if getattr(r, key) is not None]
    return pool(xs) if xs else math.nan


def row_values(result: Any, trace_lines: Optional[List[str]] = None) -> Dict[str, Any]:
    """The result columns of a :class:`~manoa.simulate.SimulationResult` (see the module docs); the failure
    classes from ``trace_lines`` (the run's trace), else left empty."""
    from .events import count, first_events

    rs = result.robots
    counts = {s: sum(r.status == s for r in rs) for s in ["reached", *FAILURES]}
    status = "reached" if counts["reached"] == len(rs) else next(
        (s for s in FAILURES if counts[s]), rs[0].status)
    drove = [r for r in rs if r.status != "no_path"]
    statuses = [r.status for r in rs]
    if "collision" not in statuses:
        # no contact to classify: each robot's first event is its status (the checker's pass is the cost of a
        # third of a trial; the trace check still runs on every written trace)
        events: Optional[List[Dict[str, Any]]] = [{"robot": k, "event": st, "t_s": None, "moving": None}
                                                  for k, st in enumerate(statuses)]
    else:
        events = first_events(trace_lines, statuses) if trace_lines else None
    return {"status": status, "robot_count": len(rs), **counts,
            "robot_success_rate": counts["reached"] / len(rs),
            "path_length_m": statistics.fmean(r.path_length_m for r in drove) if drove else math.nan,
            "moving_time_s": statistics.fmean(r.moving_time_s for r in drove) if drove else math.nan,
            "smoothness": statistics.fmean(r.smoothness for r in drove) if drove else math.nan,
            "min_clearance_m": min(r.min_clearance_m for r in drove) if drove else math.nan,
            "makespan_s": max(r.moving_time_s for r in rs) if counts["reached"] == len(rs) else math.nan,
            "global_length_m": _over_global(rs, "global_length_m", _mean),
            "growth_rate": _over_global(rs, "growth_rate", _mean),
            "mean_deviation_m": _over_global(rs, "mean_deviation_m", _mean),
            "max_deviation_m": _over_global(rs, "max_deviation_m", max),
            "yields": sum(r.yields for r in rs), "wait_time_s": sum(r.wait_time_s for r in rs),
            "recoveries": sum(r.recoveries for r in rs),
            **{c: (count(events, c) if events is not None else "") for c in CONTACTS},
            "events": json.dumps(events, separators=(",", ":")) if events is not None else "",
            "moving_obstacles": _obstacle_count(trace_lines),
            "robot_steps": result.robot_steps,
            "us_per_robot_step": round(1e3 * result.wall_ms / result.robot_steps, 3) if result.robot_steps else math.nan,
            "global_ms": round(result.global_ms, 6), "note": ""}


def _obstacle_count(trace_lines: Optional[List[str]]) -> Any:
    """The moving obstacles of a run (its trace's first step), or ``""`` without a trace."""
    if not trace_lines or len(trace_lines) < 2:
        return ""
    return len(json.loads(trace_lines[1]).get("obstacles") or [])


def _seeded(data: Dict[str, Any], seed_rule: List[Tuple[str, Optional[List[str]]]], seed: int) -> Dict[str, Any]:
    for k, (text, derive) in enumerate(seed_rule):
        key = parse_seed_path(text)
        assert key is not None  # checked when the file loaded
        for concrete, idx in expand_seed_path(data, key):
            if derive is not None:
                it = iter(idx)
                names = [str(next(it)) if n == EVERY else n for n in derive]
                value = int(_native.derive_seed(seed, names)) if names else seed
            else:
                value = seed if k == 0 else int(_native.derive_seed(seed, [text]))
            why = apply_patch(data, concrete, value)
            assert why is None, why
    return data


def _simulate(scenario_json: str, source: str, base_dir: str, seed_rule: List[Tuple[str, Optional[List[str]]]],
              seed: int, trace: bool):
    """The simulation of a combination's scenario with a trial's seed (see :func:`_seeded`)."""
    from ..simulate import simulate

    data = _seeded(json.loads(scenario_json), seed_rule, seed)
    return simulate(Scenario(data, source, Path(base_dir)), trace=trace)


def run_trial(trial: Trial, scenario_json: str, source: str, base_dir: str,
              seed_rule: List[Tuple[str, Optional[List[str]]]], trace_path: Optional[str]) -> Dict[str, Any]:
    """Runs one trial of a suite file (on this machine or a Dask worker): the combination's scenario with the
    trial's seeds; with ``trace_path``, writes the trace there atomically. Returns the row's result columns (the
    failure classes from the trace, which is always kept in memory)."""
    from ..simulate import write_lines_atomic

    out, lines = _row_and_trace(scenario_json, source, base_dir, seed_rule, trial.seed)
    if trace_path is not None and lines is not None:
        write_lines_atomic(trace_path, tag_trace(lines, trial))
    return out


def _row_and_trace(scenario_json: str, source: str, base_dir: str,
                   seed_rule: List[Tuple[str, Optional[List[str]]]], seed: int):
    """A trial's row values (``wall_ms``: the simulation with its set-up and planning, not the metrics) and its
    trace lines (always kept: the failure classes read them)."""
    from ..scenario import BenchmarkMapMissing
    from .orca import PeerUnavailable

    t0 = time.perf_counter()
    try:
        result = _simulate(scenario_json, source, base_dir, seed_rule, seed, trace=True)
    except (BenchmarkMapMissing, PeerUnavailable) as e:
        return skipped_row(len(json.loads(scenario_json).get("robots") or []), str(e)), None
    wall_ms = (time.perf_counter() - t0) * 1e3
    out = row_values(result, result.trace_lines)
    out["wall_ms"] = round(wall_ms, 3)
    return out, result.trace_lines


def skipped_row(robots: int, note: str) -> Dict[str, Any]:
    """The row of a trial that could not run here — a peer's optional package or a benchmark map is absent:
    ``status`` ``skipped``, the reason in ``note``, no values."""
    return {"status": "skipped", "robot_count": robots, "note": note}


def tag_trace(lines: List[str], trial: Trial) -> List[str]:
    """The trace ``lines`` with the trial named in the header: ``trial`` (its key: the variation labels and the
    trial index) and ``trial_seed`` (the header's ``seed`` is the obstacles' seed, derived from it or equal)."""
    head = json.loads(lines[0])
    head["trial"] = {k: v for k, v in trial.key.items()}
    head["trial_seed"] = int(trial.seed)
    return [json.dumps(head, separators=(",", ":")), *lines[1:]]


def _seed_names(spec: SuiteFile, labels: Dict[str, str], t: int) -> List[Any]:
    if spec.seed_names == "labels":
        return [*[labels[n] for n in spec.seed_from], t]
    return [*[f"{n}={labels[n]}" for n in spec.seed_from], t]


def make_suite(spec: SuiteFile) -> Suite:
    """The :class:`Suite` of a loaded suite file (resume, growing, manifest, ``--jobs``, ``--dask``, ``--trace``
    come from :func:`~manoa.experiments.runner.run_suite`)."""
    names = [v.name for v in spec.variations]
    seed_rule = spec.seed_rule()
    combos = [(c.labels, c.scenario.to_json(), c.scenario.source, str(c.scenario.base_dir)) for c in spec.combinations]
    stems: Dict[str, Dict[str, str]] = {}
    for c in spec.combinations:
        other = stems.setdefault(file_stem(list(c.labels.values())), c.labels)
        if other is not c.labels:
            raise SuiteFileError(f"{spec.path}: vary: the combinations {other} and {c.labels} would share the file "
                                 f"name {file_stem(list(c.labels.values()))!r} (labels differ only in characters "
                                 f"other than letters, digits and + . _ = -)")

    def make_trials(runs: int, master: int, trace: bool = False, folder: Optional[Path] = None) -> List[Trial]:
        # absolute: a Dask worker writes the trace wherever its working folder is
        tdir = Path(folder).resolve() / "traces" if (trace and folder is not None) else None
        if tdir is not None:
            tdir.mkdir(parents=True, exist_ok=True)
        if folder is not None:
            write_scenarios(Path(folder) / "scenarios", combos)
        trials = []
        for labels, text, source, base in combos:
            for t in range(runs):
                seed = trial_seed(master, spec.name, *_seed_names(spec, labels, t))
                tp = str(tdir / trace_name(list(labels.values()), t)) if tdir is not None else None
                run = functools.partial(run_trial, scenario_json=text, source=source, base_dir=base,
                                        seed_rule=seed_rule, trace_path=tp)
                trials.append(Trial(key={**labels, "trial": t}, seed=seed, run=run))
        return trials

    def report(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
        return write_report(spec, folder, rows)

    return Suite(name=spec.name, description=spec.description, columns=[*names, *RESULT_COLUMNS],
                 key_columns=[*names, "trial"], make_trials=make_trials, config=lambda runs: spec.config(),
                 report=report, default_runs=spec.runs, options={"trace": False, "folder": None})


def write_scenarios(sdir: Path, combos: List[tuple]) -> None:
    """Each combination's scenario as ``sdir/{labels}.yaml`` (a map file by its absolute path), so that
    ``manoa simulate sdir/{labels}.yaml --seed SEED`` replays a row (with the default seed rule)."""
    import yaml

    sdir.mkdir(parents=True, exist_ok=True)
    for labels, text, _source, base in combos:
        data = json.loads(text)
        if isinstance(data.get("map"), str) and not Path(data["map"]).is_absolute():
            data["map"] = str(Path(base) / data["map"])
        body = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, allow_unicode=True)
        with atomic_path(sdir / (file_stem(list(labels.values())) + ".yaml")) as tmp:
            Path(tmp).write_text(f"# {', '.join(f'{k}={v}' for k, v in labels.items()) or 'the template'}\n{body}",
                           encoding="utf-8")


#: The table's metric columns: (column of runs.csv, over which rows its mean is taken).
TABLE_MEANS = [("path_length_m", "reached"), ("moving_time_s", "reached"), ("smoothness", "reached"),
               ("makespan_s", "reached"), ("min_clearance_m", "all"), ("recoveries", "all"), ("wall_ms", "all")]


def table_rows(spec: SuiteFile, rows: List[Dict[str, str]]) -> List[list]:
    """One line per combination (in the grid's order) that has rows: its labels, runs, runs reached, success
    rate, runs per failure status, robots reached / robots, and the means of :data:`TABLE_MEANS`."""
    names = [v.name for v in spec.variations]
    groups: Dict[tuple, List[Dict[str, str]]] = {}
    for r in rows:
        groups.setdefault(tuple(r[n] for n in names), []).append(r)
    out = []
    for c in spec.combinations:
        rs = groups.get(tuple(c.labels[n] for n in names))
        if not rs:
            continue
        ok = [r for r in rs if r["status"] == "reached"]
        robots = sum(int(r["robot_count"]) for r in rs)
        line: List[Any] = [*[c.labels[n] for n in names], len(rs), len(ok), len(ok) / len(rs)]
        line += [sum(r["status"] == s for r in rs) for s in FAILURES]
        line.append(sum(int(r["reached"]) for r in rs) / robots if robots else math.nan)
        line += [mean(numeric(ok if over == "reached" else rs, col)) for col, over in TABLE_MEANS]
        out.append(line)
    return out


def check_traces(spec: SuiteFile, folder: Path, rows: List[Dict[str, str]], tol_m: float = 1e-6) -> Dict[str, Any]:
    """Checks every row that has a trace with the independent checker (:func:`manoa.simulate.check_trace`): the
    robots it finds at their goals without contact are the row's ``reached``, those it finds in contact its
    ``collision``, and its mean driven length is the row's ``path_length_m`` within ``tol_m``."""
    from ..simulate import check_trace

    names = [v.name for v in spec.variations]
    checked, missing, failures = 0, 0, []
    for r in rows:
        p = folder / "traces" / trace_name([r[n] for n in names], int(r["trial"]))
        if not p.exists():
            missing += 1
            continue
        verdicts = check_trace(p)
        checked += 1
        problems = []
        reached = sum(bool(v["reached"]) for v in verdicts)
        collided = sum(v["first_collision_step"] is not None for v in verdicts)
        if reached != int(r["reached"]):
            problems.append(f"{r['reached']} robots reported reached, {reached} in the trace")
        if collided != int(r["collision"]):
            problems.append(f"{r['collision']} robots reported in collision, {collided} in the trace")
        length = statistics.fmean(v["path_length_m"] for v in verdicts)
        if abs(length - float(r["path_length_m"])) > tol_m:
            problems.append(f"mean length {float(r['path_length_m']):.9f} m reported, {length:.9f} m in the trace")
        if problems:
            failures.append({"run": p.name, "problems": problems})
    return {"checked": checked, "missing": missing, "failures": failures}


def write_trace_check(spec: SuiteFile, folder: Path, rows: List[Dict[str, str]], notes: List[str]) -> List[Path]:
    """With ``folder/traces``: checks every trace against its row (:func:`check_traces`), writes
    ``trace-check.md``, appends a note to ``notes`` and returns ``[trace-check.md]``; else ``[]`` (the built-in
    suites' reports)."""
    if not (folder / "traces").is_dir():
        return []
    chk = check_traces(spec, folder, rows)
    p = folder / "trace-check.md"
    p.write_text("# Independent trace check\n\n" + f"{chk['checked']} traces checked; {len(chk['failures'])} "
                 "disagreements.\n\n" + "".join(f"- {f['run']}: {'; '.join(f['problems'])}\n"
                                                  for f in chk["failures"]), encoding="utf-8")
    notes.append(f"Trace check (`manoa.simulate.check_trace`, independent geometry): {chk['checked']} traces, "
                 f"{len(chk['failures'])} disagreements with the rows.")
    return [p]


def write_report(spec: SuiteFile, folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    """``table.md`` / ``table.csv`` (grouped by the variation columns) and, when traces were written,
    ``trace-check.md``; returns the paths."""
    names = [v.name for v in spec.variations]
    header = [*names, "runs", "reached", "success rate", *FAILURES, "robots reached (share)",
              *[f"mean {col}" + (" (reached)" if over == "reached" else "") for col, over in TABLE_MEANS]]
    notes = [f"Suite file `{spec.path.name}`: {spec.description}. One line per combination of the variations "
             f"({', '.join(names) or 'none'}); `reached` counts runs where every robot reached its goal, the failure "
             f"columns the runs by their status (the first of {', '.join(FAILURES)} that some robot has). Means "
             f"marked (reached) are over those runs; the others over every run. Per run, lengths, times and "
             f"smoothness are means over its robots and `min_clearance_m` the least (see `runs.csv`). Seeds: from "
             f"{', '.join(spec.seed_from) + ' and ' if spec.seed_from else ''}the trial index, into "
             f"{', '.join(t for t, _ in spec.seed_rule())}."]
    outputs: List[Path] = []
    if (folder / "traces").is_dir():
        chk = check_traces(spec, folder, rows)
        lines = ["# Independent trace check\n",
                 f"{chk['checked']} traces checked ({chk['missing']} rows without a trace) by "
                 f"`manoa.simulate.check_trace`; {len(chk['failures'])} disagreements with the rows.\n"]
        lines += [f"- {f['run']}: {'; '.join(f['problems'])}" for f in chk["failures"]]
        p = folder / "trace-check.md"
        p.write_text("\n".join(lines) + "\n", encoding="utf-8")
        outputs.append(p)
        notes.append(f"Trace check: {chk['checked']} traces, {len(chk['failures'])} disagreements (`trace-check.md`).")
    outputs += write_figures(spec, folder, rows)
    return write_table(folder, header, table_rows(spec, rows), title=spec.name, notes="\n\n".join(notes),
                       digits=3) + outputs


def write_figures(spec: SuiteFile, folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    """Each of the suite's ``figures`` as ``NAME.png``: the driven paths of its trial (read from ``traces/`` when
    ``--trace`` wrote them, else the trials run again with their stored seeds), the map and moving obstacles of
    the first line's run drawn. A figure whose trials have no rows yet is left out."""
    from ..plots.trajectories import plot_trajectories
    from ..simulate import read_trace

    names = [v.name for v in spec.variations]
    by_key = {tuple(r[n] for n in names) + (r["trial"],): r for r in rows}
    out = []
    for fig in spec.figures:
        lines = ([{**fig.at, fig.compare: lab} for lab in next(v.labels for v in spec.variations
                                                                if v.name == fig.compare)]
                 if fig.compare is not None else [dict(fig.at)])
        picked = [(labels, by_key.get(tuple(labels[n] for n in names) + (str(fig.trial),))) for labels in lines]
        if any(r is None for _, r in picked):
            continue
        traces, statuses = {}, {}
        for labels, r in picked:
            assert r is not None
            line = labels[fig.compare] if fig.compare is not None else spec.name
            stored = folder / "traces" / trace_name([labels[n] for n in names], fig.trial)
            if stored.exists():
                traces[line] = read_trace(stored)
            else:
                _, lines = run_labels(spec, labels, int(r["seed"]), trace=True)
                traces[line] = [json.loads(x) for x in lines]
            statuses[line] = r["status"]
        fixed = ", ".join(f"{k}={v}" for k, v in fig.at.items())
        title = f"{spec.name}: trial {fig.trial}" + (f", {fixed}" if fixed else "")
        out.append(plot_trajectories(traces, folder / f"{fig.name}.png", title=title, statuses=statuses,
                                     guides=True, per_robot=fig.compare is None))
    return out


#: The package's suite files: the built-in suites ``table3``, ``table4`` and ``fig6`` are these files, each with the
#: paper's report layout of its module (``manoa experiment FILE.yaml`` on a copy gives the generic table).
SUITES_DIR = Path(__file__).resolve().parent / "suites"


@functools.lru_cache(maxsize=None)
def builtin_spec(name: str) -> SuiteFile:
    """The package's suite file ``suites/NAME.yaml``, loaded (its scenarios validated and their worlds built by the
    tests and when a trial runs, not at every import)."""
    from .suite_file import load_suite_file

    return load_suite_file(SUITES_DIR / f"{name}.yaml", validate=False)


def builtin_suite(name: str, report) -> Suite:
    """The :class:`Suite` of the package's suite file ``NAME.yaml`` with ``report`` (``(folder, rows) -> paths``)
    in place of the generic table."""
    import dataclasses

    return dataclasses.replace(make_suite(builtin_spec(name)), report=report)


def variation_labels(spec: SuiteFile, name: str) -> List[str]:
    """The labels of the suite's variation ``name``, in the file's order."""
    return next(v.labels for v in spec.variations if v.name == name)


def run_labels(spec: SuiteFile, labels: Dict[str, Any], seed: int, trace: bool = False):
    """One trial of the combination ``labels`` (variation → label; numbers may be given as numbers) with the trial
    seed ``seed``: ``(row values, trace lines or None)`` — what a figure or a test re-runs from a stored row."""
    want = {k: str(v) for k, v in labels.items()}
    combo = next((c for c in spec.combinations if c.labels == want), None)
    if combo is None:
        raise SuiteFileError(f"{spec.path}: no combination {want} (variations: "
                             + "; ".join(f"{v.name}: {', '.join(v.labels)}" for v in spec.variations) + ")")
    out, lines = _row_and_trace(combo.scenario.to_json(), combo.scenario.source, str(combo.scenario.base_dir),
                                spec.seed_rule(), int(seed))
    return out, (lines if trace else None)
