"""The built-in suites ``table3``, ``table4`` and ``fig6`` are the package's suite files (``suites/*.yaml``) and give
the rows of the Rust scenes they replaced: ``tests/data/golden/*.csv`` are those scenes' rows (master seed 0, one
run of every combination, written by ``manoa experiment NAME --runs 1 --seed 0`` before the change, wall times
left out), compared here value for value.

Arms added since (the option rows ``IDWA+refine`` / ``MANOA+-IDWA+refine``: coarse-to-fine sampling of the window)
have no golden rows; every other row is compared."""

import csv
from pathlib import Path

import pytest

from manoa.experiments import SUITES
from manoa.experiments.runner import run_suite
from manoa.experiments.suite_file import load_suite_file
from manoa.experiments.user_suite import SUITES_DIR

GOLDEN = Path(__file__).parent / "data" / "golden"
#: The old rows' names of the columns the suite files spell otherwise.
RENAMED = {"fig6": {"collisions": "collision", "timeouts": "timeout", "deadlocks": "deadlock"}}
KEYS = {"table3": ["planner", "obstacles", "trial"], "table4": ["stack", "obstacles", "setting", "trial"],
        "fig6": ["stack", "robots", "trial"]}


#: Each suite's arm added after the golden rows were written (coarse-to-fine sampling, an option).
ADDED = {"table3": "IDWA+refine", "table4": "MANOA+-IDWA+refine", "fig6": "MANOA+-IDWA+refine"}


@pytest.mark.parametrize("name", ["table3", "table4", "fig6"])
def test_a_builtin_suite_gives_the_rows_of_the_scene_it_replaced(name, tmp_path):
    with open(GOLDEN / f"{name}-seed0-runs1.csv", newline="") as f:
        old = list(csv.DictReader(f))
    s = run_suite(SUITES[name], tmp_path, runs=1, seed=0, jobs=2, progress=False)
    assert not s["interrupted"]
    with open(tmp_path / name / "runs.csv", newline="") as f:
        new = {tuple(r[k] for k in KEYS[name]): r for r in csv.DictReader(f)}
    added = [k for k in new if k[0] == ADDED[name]]
    assert added and s["completed"] == len(new) == len(old) + len(added)
    ren = RENAMED.get(name, {})
    for o in old:
        n = new[tuple(o[k] for k in KEYS[name])]
        for col, value in o.items():
            assert n[ren.get(col, col)] == value, (name, {k: o[k] for k in KEYS[name]}, col)


@pytest.mark.parametrize("name", ["table3", "table4", "fig6"])
def test_every_combination_of_a_builtin_suite_file_builds_its_world(name):
    spec = load_suite_file(SUITES_DIR / f"{name}.yaml", check_world=True)
    assert spec.name == name and SUITES[name].name == name
    assert SUITES[name].default_runs == spec.runs == 20
