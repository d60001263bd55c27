"""``manoa experiment table4`` (Experiment 3, the fusion): files, exact columns, every stack of a trial on
the same obstacles, the global path as the guide, traces checked independently, bad stacks rejected."""

import csv
import json
import math

import pytest

import manoa
from manoa.experiments import SUITES, table4
from manoa.experiments.suite_file import RESULT_COLUMNS, SuiteFileError
from manoa.experiments.suite_file import TIMING_COLUMNS

COLUMNS = ["stack", "obstacles", "setting", *RESULT_COLUMNS]
PAPER_SIX = ["MANOA-IDWA", "NOA-DWA", "HHO-DWA", "WOABAT-DWA", "FHO-DWA", "SO-DWA"]


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    from conftest import run_cli

    out = tmp_path_factory.mktemp("t4")
    r = run_cli("experiment", "table4", "--runs", "1", "--seed", "5", "--out", out, "--trace", "--no-progress")
    assert r.returncode == 0, r.stderr
    return out / "table4"


def rows_of(folder):
    with open(folder / "runs.csv", newline="") as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == COLUMNS
        return list(reader)


def test_registered_with_the_paper_stacks_first():
    assert "table4" in SUITES
    assert table4.STACKS[:6] == PAPER_SIX
    stack = next(v for v in table4.SPEC.variations if v.name == "stack")
    assert [(p[("global_planner", "name")], p[("planner", "name")]) for p in stack.patches][:2] == [
        ("manoa", "idwa"), ("noa", "dwa")]


def test_smoke_files_columns_and_shared_seeds(smoke):
    for name in ("runs.csv", "table.md", "table.csv", "conditions.md", "conditions.csv", "manifest.json",
                 "trace-check.md", "fig5-near-20.png", "fig5-far-40.png"):
        assert (smoke / name).exists(), name
    rows = rows_of(smoke)
    assert len(rows) == len(table4.STACKS) * 2 * 2
    assert {r["stack"] for r in rows} == set(table4.STACKS)
    assert all(r["status"] in ("reached", "collision", "timeout", "deadlock", "no_path") for r in rows)
    for n in (20, 40):
        for setting in ("near", "far"):
            assert len({r["seed"] for r in rows if int(r["obstacles"]) == n and r["setting"] == setting}) == 1
    for r in rows:
        if r["status"] == "reached":
            g, d = float(r["global_length_m"]), float(r["path_length_m"])
            assert math.isclose(float(r["growth_rate"]), (d - g) / g, rel_tol=1e-9)
    table = (smoke / "table.md").read_text()
    assert "| MANOA-IDWA |" in table and "| other five (pooled) |" in table and "96.150" in table
    assert "0 disagreements" in (smoke / "trace-check.md").read_text()


def test_smoke_traces_follow_the_global_path_and_share_obstacles(smoke):
    rows = [r for r in rows_of(smoke) if r["status"] != "no_path"]
    first_obstacles = {}
    for r in rows:
        p = smoke / "traces" / table4.trace_name(r["stack"], int(r["obstacles"]), r["setting"], int(r["trial"]))
        lines = p.read_text().splitlines()
        head, step0 = json.loads(lines[0]), json.loads(lines[1])
        assert head["trial"]["stack"] == r["stack"] and head["trial_seed"] == int(r["seed"])
        guide = head["guides"][0]
        length = sum(math.dist(a, b) for a, b in zip(guide, guide[1:]))
        assert math.isclose(length, float(r["global_length_m"]), rel_tol=1e-9)  # the guide is the global path
        first_obstacles.setdefault((r["obstacles"], r["setting"]), []).append(step0["obstacles"])
    for obs in first_obstacles.values():
        assert all(o == obs[0] for o in obs)


def test_trial_is_deterministic_and_bad_stacks_are_errors():
    a = table4.run_one("SO-DWA", 20, "near", 11)
    b = table4.run_one("SO-DWA", 20, "near", 11)
    for k in TIMING_COLUMNS:  # wall times
        a.pop(k), b.pop(k)
    assert json.dumps(a) == json.dumps(b)  # NaN included
    with pytest.raises(SuiteFileError, match="stack: MANOA-IDWA"):
        table4.run_one("A*-DWA", 20, "near", 1)
    with pytest.raises(SuiteFileError, match="setting: near, far"):
        table4.run_one("MANOA-IDWA", 20, "middle", 1)
