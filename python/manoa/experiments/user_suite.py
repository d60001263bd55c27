"""A suite file as a runnable :class:`~manoa.experiments.runner.Suite`: its trials, their rows, the table.

Each trial runs one combination's scenario with :func:`manoa.simulate` (the code ``manoa simulate`` runs). Its
seed is ``trial_seed(master, NAME, "COLUMN=LABEL" for each variation of the seed rule's ``from``, trial)``; the
first key path of ``seeds.set`` takes that seed, each further one ``derive_seed(seed, [PATH])`` (so the map and
the obstacles never draw from one stream). The row (one per trial, ``runs.csv``):

* the variation columns, ``trial``, ``seed``;
* ``status``: ``reached`` when every robot reached its goal, else the first of ``collision``, ``deadlock``,
  ``timeout``, ``no_path`` that some robot has; ``robots`` and, per status, how many robots ended so
  (``reached``, ``collision``, ``deadlock``, ``timeout``, ``no_path``);
* ``path_length_m``, ``moving_time_s``, ``smoothness``: means over the robots; ``min_clearance_m``: the least
  over the robots; ``makespan_s``: when the last robot arrived (NaN unless every robot reached its goal);
  ``yields``, ``wait_time_s``, ``recoveries``: sums over the robots; ``robot_steps`` (see
  :mod:`manoa.simulate`); ``wall_ms``: the trial's wall time (building the world, planning, simulating).
"""

from __future__ import annotations

import functools
import json
import math
import re
import statistics
import time
from pathlib import Path
from typing import Any, Dict, List, Optional

from .. import _native
from .._atomic import atomic_path
from ..report import mean, write_table
from ..scenario import Scenario, _key_text
from .runner import Suite, Trial, numeric, trial_seed
from .suite_file import RESULT_COLUMNS, SuiteFile, SuiteFileError, apply_patch, parse_key_path

#: A row's ``status`` when some robot did not reach its goal: the first of these that some robot has.
FAILURES = ["collision", "deadlock", "timeout", "no_path"]
_UNSAFE = re.compile(r"[^A-Za-z0-9+._=-]")


def file_stem(parts: List[Any]) -> str:
    """``parts`` joined by ``-`` for a file name, other characters than letters, digits and ``+ . _ = -`` spelled
    ``_`` (``*`` as ``star``); ``template`` for none."""
    return "-".join(_UNSAFE.sub("_", str(x).replace("*", "star")) for x in parts) or "template"


def trace_name(labels: List[str], trial: int) -> str:
    """A trial's trace file: its labels and trial index, e.g. ``IDWA+-20-3.jsonl`` (see :func:`file_stem`)."""
    return file_stem([*labels, trial]) + ".jsonl"


def row_values(result: Any) -> Dict[str, Any]:
    """The result columns of a :class:`~manoa.simulate.SimulationResult` (see the module docs)."""
    rs = result.robots
    counts = {s: sum(r.status == s for r in rs) for s in ["reached", *FAILURES]}
    status = "reached" if counts["reached"] == len(rs) else next(
        (s for s in FAILURES if counts[s]), rs[0].status)
    return {"status": status, "robot_count": len(rs), **counts,
            "path_length_m": statistics.fmean(r.path_length_m for r in rs),
            "moving_time_s": statistics.fmean(r.moving_time_s for r in rs),
            "smoothness": statistics.fmean(r.smoothness for r in rs),
            "min_clearance_m": min(r.min_clearance_m for r in rs),
            "makespan_s": max(r.moving_time_s for r in rs) if counts["reached"] == len(rs) else math.nan,
            "yields": sum(r.yields for r in rs), "wait_time_s": sum(r.wait_time_s for r in rs),
            "recoveries": sum(r.recoveries for r in rs), "robot_steps": result.robot_steps}


def _seeded(data: Dict[str, Any], seed_set: List[str], seed: int) -> Dict[str, Any]:
    for k, text in enumerate(seed_set):
        key = parse_key_path(text)
        assert key is not None  # checked when the file loaded
        value = seed if k == 0 else int(_native.derive_seed(seed, [text]))
        why = apply_patch(data, key, value)
        assert why is None, why
    return data


def _simulate(scenario_json: str, source: str, base_dir: str, seed_set: List[str], seed: int, trace: bool):
    """The simulation of a combination's scenario with a trial's seed (see :func:`_seeded`)."""
    from ..simulate import simulate

    data = _seeded(json.loads(scenario_json), seed_set, seed)
    return simulate(Scenario(data, source, Path(base_dir)), trace=trace)


def run_trial(trial: Trial, scenario_json: str, source: str, base_dir: str, seed_set: List[str],
              trace_path: Optional[str]) -> Dict[str, Any]:
    """Runs one trial of a suite file (on this machine or a Dask worker): the combination's scenario with the
    trial's seeds; with ``trace_path``, writes the trace there atomically. Returns the row's result columns."""
    from ..simulate import write_lines_atomic

    t0 = time.perf_counter()
    result = _simulate(scenario_json, source, base_dir, seed_set, trial.seed, trace=trace_path is not None)
    wall_ms = (time.perf_counter() - t0) * 1e3
    if trace_path is not None and result.trace_lines is not None:
        write_lines_atomic(trace_path, result.trace_lines)
    out = row_values(result)
    out["wall_ms"] = round(wall_ms, 3)
    return out


def _seed_names(spec: SuiteFile, labels: Dict[str, str], t: int) -> List[Any]:
    return [*[f"{n}={labels[n]}" for n in spec.seed_from], t]


def make_suite(spec: SuiteFile) -> Suite:
    """The :class:`Suite` of a loaded suite file (resume, growing, manifest, ``--jobs``, ``--dask``, ``--trace``
    come from :func:`~manoa.experiments.runner.run_suite`)."""
    names = [v.name for v in spec.variations]
    seed_set = [_key_text(p) for p in spec.seed_set]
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
                                        seed_set=seed_set, trace_path=tp)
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
             f"{', '.join(_key_text(p) for p in spec.seed_set)}."]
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
                combo = next(c for c in spec.combinations if c.labels == labels)
                result = _simulate(combo.scenario.to_json(), combo.scenario.source, str(combo.scenario.base_dir),
                                   [_key_text(p) for p in spec.seed_set], int(r["seed"]), trace=True)
                traces[line] = [json.loads(x) for x in result.trace_lines]
            statuses[line] = r["status"]
        fixed = ", ".join(f"{k}={v}" for k, v in fig.at.items())
        title = f"{spec.name}: trial {fig.trial}" + (f", {fixed}" if fixed else "")
        out.append(plot_trajectories(traces, folder / f"{fig.name}.png", title=title, statuses=statuses,
                                     guides=True, per_robot=fig.compare is None))
    return out
