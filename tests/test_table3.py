"""``manoa experiment table3``: files, exact columns, shared seeds, traces checked independently,
interrupted runs leave only complete rows and files."""

import csv
import json

import pytest

from manoa.experiments import SUITES
from manoa.experiments import table3
from manoa.experiments.runner import run_suite
from manoa.experiments import user_suite
from manoa.experiments.suite_file import RESULT_COLUMNS
from manoa.experiments.table3 import PLANNERS

from test_simulate import assert_trace_consistent

COLUMNS = ["planner", "obstacles", *RESULT_COLUMNS]


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    from conftest import run_cli

    out = tmp_path_factory.mktemp("t3")
    r = run_cli("experiment", "table3", "--runs", "1", "--seed", "9", "--out", out, "--trace", "--no-progress")
    assert r.returncode == 0, r.stderr
    return out / "table3"


def test_smoke_files_and_columns(smoke):
    for name in ("runs.csv", "table.md", "table.csv", "manifest.json", "fig4-40.png", "fig4-60.png",
                 "trace-check.md"):
        assert (smoke / name).exists(), name
    with open(smoke / "runs.csv", newline="") as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == COLUMNS
        rows = list(reader)
    assert len(rows) == 3 * len(PLANNERS)
    assert {r["planner"] for r in rows} == set(PLANNERS) >= {"DWA", "DWA+pred", "IDWA", "IDWA+", "IDWA+reflect"}
    assert sorted({int(r["obstacles"]) for r in rows}) == [20, 40, 60]
    assert all(r["status"] in ("reached", "collision", "timeout", "deadlock") for r in rows)
    # the same seed for both planners in a trial
    for n in (20, 40, 60):
        seeds = {r["seed"] for r in rows if int(r["obstacles"]) == n}
        assert len(seeds) == 1
    table = (smoke / "table.md").read_text()
    assert "Smoothness" in table and "paper success rate" in table and "0.390" in table
    with open(smoke / "table.csv", newline="") as f:
        head = next(csv.reader(f))
    assert head[:4] == ["obstacles", "algorithm", "runs", "obstacle avoidance success rate"]
    assert "0 disagreements" in (smoke / "trace-check.md").read_text()


def test_smoke_traces_checked_independently(smoke):
    with open(smoke / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        p = smoke / "traces" / f"{r['planner']}-{r['obstacles']}-{r['trial']}.jsonl"
        lines = p.read_text().splitlines()
        head = json.loads(lines[0])
        assert head["trial"]["planner"] == r["planner"] and head["trial_seed"] == head["seed"] == int(r["seed"])
        assert_trace_consistent(lines, [{"status": r["status"], "path_length_m": float(r["path_length_m"])}])
    assert not list((smoke / "traces").glob("*.tmp")) and not list((smoke / "traces").glob(".*"))


def test_interrupted_run_leaves_complete_rows_and_traces(tmp_path, monkeypatch):
    real = user_suite.run_trial
    calls = []

    def flaky(trial, **kw):
        calls.append(1)
        if len(calls) == 4:
            raise KeyboardInterrupt
        return real(trial, **kw)

    monkeypatch.setattr(user_suite, "run_trial", flaky)
    s = run_suite(SUITES["table3"], tmp_path, runs=1, seed=3, jobs=1, progress=False, options={"trace": True})
    assert s["interrupted"]
    folder = tmp_path / "table3"
    text = (folder / "runs.csv").read_text()
    assert text.endswith("\n")
    rows = list(csv.DictReader(text.splitlines()))
    assert 0 < len(rows) < 3 * len(PLANNERS) and all(None not in r.values() and r["status"] for r in rows)
    traces = sorted(p.name for p in (folder / "traces").iterdir())
    assert all(t.endswith(".jsonl") and not t.startswith(".") for t in traces)
    for t in traces:  # every file is a complete trace
        lines = (folder / "traces" / t).read_text().splitlines()
        assert json.loads(lines[0])["map"]["width"] == 22 and all(json.loads(x) for x in lines[1:])
    assert not (folder / "table.md").exists()
    # resume: only the missing trials run
    monkeypatch.setattr(user_suite, "run_trial", real)
    s = run_suite(SUITES["table3"], tmp_path, runs=1, seed=3, jobs=1, progress=False, options={"trace": True})
    assert s["completed"] == 3 * len(PLANNERS) and s["ran_now"] == 3 * len(PLANNERS) - len(rows)


def test_other_suites_ignore_trace(tmp_path):
    from test_runner import toy_suite

    s = run_suite(toy_suite([]), tmp_path, runs=1, seed=1, jobs=1, progress=False, options={"trace": True})
    assert s["completed"] == 2


def test_seed_depends_on_obstacles_and_trial_only():
    trials = SUITES["table3"].make_trials(2, 5)
    by = {}
    for t in trials:
        by.setdefault((t.key["obstacles"], t.key["trial"]), set()).add(t.seed)
    assert all(len(v) == 1 for v in by.values())
    assert len({next(iter(v)) for v in by.values()}) == 6
