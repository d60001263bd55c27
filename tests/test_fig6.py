"""``manoa experiment fig6`` (Experiment 4): exact columns, shared seeds, counts that add up, holds only in
the coordinated stack; and the scenario key ``coordination``."""

import csv
import json

import pytest

import manoa
from manoa.experiments import SUITES, fig6
from manoa.experiments.suite_file import RESULT_COLUMNS, SuiteFileError
from manoa.scenario import parse_scenario

COLUMNS = ["stack", "robots", *RESULT_COLUMNS]


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    from conftest import run_cli

    out = tmp_path_factory.mktemp("f6")
    r = run_cli("experiment", "fig6", "--runs", "1", "--seed", "4", "--out", out, "--trace", "--no-progress")
    assert r.returncode == 0, r.stderr
    return out / "fig6"


def test_smoke_files_columns_and_counts(smoke):
    assert "fig6" in SUITES and fig6.STACKS[:2] == ["MANOA-IDWA", "NOA-DWA"]
    for name in ("runs.csv", "table.md", "table.csv", "manifest.json", "fig6-4.png", "fig6-8.png"):
        assert (smoke / name).exists(), name
    with open(smoke / "runs.csv", newline="") as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == COLUMNS
        rows = list(reader)
    assert len(rows) == len(fig6.STACKS) * 2
    stack = next(v for v in fig6.SPEC.variations if v.name == "stack")
    coordinated = {lab for lab, p in zip(stack.labels, stack.patches) if ("coordination",) in p}
    assert coordinated == {"MANOA-IDWA", "MANOA+-IDWA+", "MANOA+-IDWA+refine"}
    for r in rows:
        n = int(r["robots"])
        assert int(r["reached"]) + int(r["collision"]) + int(r["timeout"]) + int(r["no_path"]) + int(
            r["deadlock"]) == n == int(r["robot_count"])
        assert float(r["robot_success_rate"]) == int(r["reached"]) / n
        assert (r["status"] == "reached") == (int(r["reached"]) == n)
        if r["stack"] not in coordinated:
            assert int(r["yields"]) == 0 and float(r["wait_time_s"]) == 0.0
    for n in (4, 8):
        assert len({r["seed"] for r in rows if int(r["robots"]) == n}) == 1
    assert "paper robot success" in (smoke / "table.md").read_text()


def test_smoke_failure_classes_and_trace_check(smoke):
    assert "0 disagreements" in (smoke / "trace-check.md").read_text()
    with open(smoke / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        events = json.loads(r["events"])
        assert len(events) == int(r["robots"])
        assert sum(e["event"] == "reached" for e in events) == int(r["reached"])
        assert sum(int(r[k]) for k in ("collision_obstacle", "collision_robot", "collision_static")) == int(
            r["collision"])
        assert sum(e["event"] == "deadlock" for e in events) == int(r["deadlock"])
    assert "robot–robot contacts per run" in (smoke / "table.md").read_text()


def test_smoke_traces_have_every_robot_and_their_guides(smoke):
    p = smoke / "traces" / fig6.trace_name("MANOA-IDWA", 8, 0)
    lines = p.read_text().splitlines()
    head, step0 = json.loads(lines[0]), json.loads(lines[1])
    assert len(head["guides"]) == 8 and len(step0["robots"]) == 8
    held = [json.loads(x).get("holding") for x in lines[1:]]
    assert any(h and any(h) for h in held)  # 8 robots swapping across the centre: someone holds


def test_bad_arguments_are_errors():
    with pytest.raises(SuiteFileError, match="robots: 4, 8"):
        fig6.run_one("MANOA-IDWA", 5, 1)
    with pytest.raises(SuiteFileError, match="stack: MANOA-IDWA"):
        fig6.run_one("A*-DWA", 4, 1)


SCENE = """map: {{width: 11, height: 11, coverage: 0.0, seed: 1, resolution_m: 2.0}}
robots:
  - {{start: [1.0, 11.0, 0.0], goal: [21.0, 11.0]}}
  - {{start: [11.0, 1.0, 1.5708], goal: [11.0, 21.0]}}
obstacles: {{count: 0, radius_m: 0.3, speed_mps: 0.3, seed: 1}}
planner: {{name: idwa}}
{extra}
"""


def test_scenario_coordination_key():
    base = manoa.simulate(parse_scenario(SCENE.format(extra="")), trace=True)
    coord = manoa.simulate(parse_scenario(SCENE.format(extra="coordination: {}")), trace=True)
    assert all(r.status == "reached" for r in coord.robots)
    assert base.robots[0].yields == 0 and sum(r.yields for r in coord.robots) >= 1  # crossing at the centre
    assert sum(r.wait_time_s for r in coord.robots) > 0
    with pytest.raises(manoa.Error, match="coordination.horizon_s"):
        parse_scenario(SCENE.format(extra="coordination: {horizon_s: 0}")).validate()
    with pytest.raises(manoa.Error, match="coordination"):
        parse_scenario(SCENE.format(extra="coordination: {bogus: 1}")).validate()
