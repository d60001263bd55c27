"""The built-in suites ``table3``, ``table4`` and ``fig6`` are the package's suite files (``suites/*.yaml``) and give
the rows of the Rust scenes they replaced: ``tests/data/golden/*.csv`` are those scenes' rows (master seed 0, one
run of every combination, written by ``manoa experiment NAME --runs 1 --seed 0`` before the change, wall times
left out), compared here value for value.

IDWA+ has since sampled its window coarse to fine (``planner.window.refine``, on by default for IDWA+ only): the
golden rows are IDWA+'s with the full lattice, so the suites run here with ``refine: false`` in their scenario
template (every arm then gives its old rows), and each suite's ``-refine`` control arm — IDWA+ with the full
lattice — gives the old rows of the arm it controls."""

import csv
from pathlib import Path

import pytest
import yaml

from manoa.experiments import SUITES
from manoa.experiments.runner import run_suite
from manoa.experiments.suite_file import load_suite_file
from manoa.experiments.user_suite import SUITES_DIR

GOLDEN = Path(__file__).parent / "data" / "golden"
#: The old rows' names of the columns the suite files spell otherwise.
RENAMED = {"fig6": {"collisions": "collision", "timeouts": "timeout", "deadlocks": "deadlock"}}
KEYS = {"table3": ["planner", "obstacles", "trial"], "table4": ["stack", "obstacles", "setting", "trial"],
        "fig6": ["stack", "robots", "trial"]}


#: Each suite's control arm for coarse-to-fine sampling and the arm whose old rows it gives.
CONTROLS = {"table3": ("IDWA+-refine", "IDWA+"), "table4": ("MANOA+-IDWA+-refine", "MANOA+-IDWA+"),
            "fig6": ("MANOA+-IDWA+-refine", "MANOA+-IDWA+")}


def _golden(name):
    with open(GOLDEN / f"{name}-seed0-runs1.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("name", ["table3", "table4", "fig6"])
def test_a_builtin_suite_gives_the_rows_of_the_scene_it_replaced(name, tmp_path):
    from manoa.experiments.user_suite import make_suite

    old = _golden(name)
    data = yaml.safe_load((SUITES_DIR / f"{name}.yaml").read_text())
    data["scenario"]["planner"]["window"] = {"refine": False}  # every IDWA+ arm on the full lattice
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    s = run_suite(make_suite(load_suite_file(path)), tmp_path, runs=1, seed=0, jobs=2, progress=False)
    assert not s["interrupted"]
    with open(tmp_path / name / "runs.csv", newline="") as f:
        new = {tuple(r[k] for k in KEYS[name]): r for r in csv.DictReader(f)}
    control = CONTROLS[name][0]
    assert s["completed"] == len(new) == len(old) + sum(k[0] == control for k in new)
    ren = RENAMED.get(name, {})
    for o in old:
        n = new[tuple(o[k] for k in KEYS[name])]
        for col, value in o.items():
            assert n[ren.get(col, col)] == value, (name, {k: o[k] for k in KEYS[name]}, col)


@pytest.mark.parametrize("name", ["table3", "table4", "fig6"])
def test_the_refine_control_arm_is_the_old_idwa_plus(name):
    """In the package's own suite file (IDWA+ refining by default), the control arm gives the rows IDWA+ gave
    before coarse-to-fine sampling."""
    from manoa.experiments.runner import _fmt
    from manoa.experiments.user_suite import builtin_spec, run_labels

    spec = builtin_spec(name)
    control, base = CONTROLS[name]
    keys = KEYS[name]
    ren = RENAMED.get(name, {})
    rows = [o for o in _golden(name) if o[keys[0]] == base]
    assert rows
    for o in rows:
        labels = {keys[0]: control, **{k: o[k] for k in keys[1:-1]}}
        got, _ = run_labels(spec, labels, int(o["seed"]))
        for col, value in o.items():
            if col in keys or col == "seed":
                continue
            v = got.get(ren.get(col, col), "")
            assert str(_fmt(v) if v is not None else "") == value, (name, labels, col, v, value)


@pytest.mark.parametrize("name", ["table3", "table4", "fig6"])
def test_every_combination_of_a_builtin_suite_file_builds_its_world(name):
    spec = load_suite_file(SUITES_DIR / f"{name}.yaml", check_world=True)
    assert spec.name == name and SUITES[name].name == name
    assert SUITES[name].default_runs == spec.runs == 20
