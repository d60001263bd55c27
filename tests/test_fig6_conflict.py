"""Suite ``fig6-conflict``: Experiment 4's conflict scene (four rooms joined by 1.2 m passages), its table and
the all-home rate's interval. The suite is the package's suite file ``suites/fig6-conflict.yaml``; it gives the
rows of the Python suite it replaced (``tests/data/golden/fig6-conflict-seed0-runs1.csv``: master seed 0, one run of
every combination, written by ``manoa experiment fig6-conflict --runs 1 --seed 0`` before the change, in the suite
files' column names, timings left out), compared value for value."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from manoa import _native
from manoa.experiments import SUITES, fig6_conflict, fleet_scenes
from manoa.experiments.runner import run_suite
from manoa.experiments.suite_file import load_suite_file
from manoa.experiments.user_suite import SUITES_DIR

GOLDEN = Path(__file__).parent / "data" / "golden" / "fig6-conflict-seed0-runs1.csv"


def test_rooms_have_the_documented_geometry():
    for n in (4, 8):
        s = fleet_scenes.rooms(n)
        g = _native.GridMap.from_array(s.blocked, resolution=s.resolution_m)
        assert s.size_m == pytest.approx((22.0, 22.0)) and len(s.robots) == n
        # the wall: 2 m thick, blocked between the passages
        assert g.is_blocked(11.0, 1.0) and g.is_blocked(10.1, 8.0) and g.is_blocked(11.9, 8.0)
        assert not g.is_blocked(9.9, 1.0) and not g.is_blocked(12.1, 1.0)
        # a passage half way along each wall arm, 1.2 m wide (x = 4.9 … 6.1 through the horizontal arm)
        for x, y in [(11.0, 5.5), (11.0, 16.5), (5.5, 11.0), (16.5, 11.0)]:
            assert not g.is_blocked(x, y)
        assert not g.is_blocked(5.0, 11.0) and not g.is_blocked(6.0, 11.0)
        assert g.is_blocked(4.8, 11.0) and g.is_blocked(6.2, 11.0)
        for st, goal in s.robots:  # every robot crosses to the diagonally opposite room
            assert (st[0] < 11) != (goal[0] < 11) and (st[1] < 11) != (goal[1] < 11)
            for p in (st[:2], goal):
                assert g.clearance(p[0], p[1]) >= 0.5
    with pytest.raises(ValueError):
        fleet_scenes.rooms(5)


def test_wilson_interval():
    lo, hi = fig6_conflict.wilson_interval(0, 10)
    assert lo == 0.0 and 0.2 < hi < 0.35
    lo, hi = fig6_conflict.wilson_interval(10, 10)
    assert hi == 1.0 and 0.65 < lo < 0.8
    assert all(np.isnan(fig6_conflict.wilson_interval(0, 0)))


def test_table_rows_count_runs_and_spread():
    base = {"scene": "rooms-8", "obstacles": "20", "arm": "coordinated", "robot_count": "8", "collision_robot": "0",
            "collision_obstacle": "1", "collision_static": "0", "deadlock": "0", "timeout": "0", "makespan_s": "nan"}
    rows = [dict(base, status="reached", reached="8", collision_obstacle="0", makespan_s="100"),
            dict(base, status="collision", reached="6")]
    (row,) = fig6_conflict.table_rows(rows)
    assert row[:6] == ["rooms-8", 20, "coordinated", 2, "1/2", 0.5]
    assert row[7] == "7.00 ± 1.41 of 8" and row[9] == 1 and row[13] == 100.0


def test_the_suite_file_holds_the_rooms_scenes():
    spec = load_suite_file(SUITES_DIR / "fig6-conflict.yaml", check_world=True)
    assert SUITES["fig6-conflict"].default_runs == spec.runs == 10
    assert fig6_conflict.SCENES == ["rooms-4", "rooms-8"] and fig6_conflict.SETTINGS == [0, 20]
    assert fig6_conflict.ARMS == ["coordinated", "reactive", "uncoordinated"]
    shipped = _native.GridMap.load(str(SUITES_DIR / "maps" / "rooms.yaml"))
    for c in spec.combinations:
        scene = fleet_scenes.rooms(int(c.labels["scene"].split("-")[1]))
        assert np.array_equal(shipped.to_array(), scene.blocked) and shipped.resolution == scene.resolution_m
        robots = c.scenario.data["robots"]
        assert [(r["start"], r["goal"]) for r in robots] == [(list(s), list(g)) for s, g in scene.robots]
        assert all(r["radius_m"] == fleet_scenes.ROBOT_RADIUS_M for r in robots)
        assert ("coordination" in c.scenario.data) == (c.labels["arm"] != "uncoordinated")


def full_lattice_copy(name: str, tmp_path: Path) -> Path:
    """A copy of the package's suite file ``NAME.yaml`` (and its maps) whose ``coordinated`` arm scores the window's
    full lattice (``planner.window.refine: false``): IDWA+ as it was when the golden rows were written, before it
    refined on timed plans (``refine: auto``, its default since)."""
    import shutil

    d = tmp_path / "copy"
    shutil.copytree(SUITES_DIR / "maps", d / "maps")
    text = (SUITES_DIR / f"{name}.yaml").read_text()
    arm = "coordinated: {coordination: {}}"
    assert text.count(arm) == 1
    (d / f"{name}.yaml").write_text(text.replace(arm, "coordinated: {coordination: {}, planner.window.refine: false}"))
    return d / f"{name}.yaml"


def assert_golden(old: list, tmp_path: Path, name: str) -> None:
    """Every golden row ``old`` equals, column by column, its row in ``tmp_path/b`` (the full-lattice copy) for the
    ``coordinated`` arm and in ``tmp_path/a`` (the built-in suite) for the others."""
    rows = {}
    for sub in ("a", "b"):
        with open(tmp_path / sub / name / "runs.csv", newline="") as f:
            rows[sub] = {(r["scene"], r["obstacles"], r["arm"], r["trial"]): r for r in csv.DictReader(f)}
    for o in old:
        key = (o["scene"], o["obstacles"], o["arm"], o["trial"])
        n = rows["b" if o["arm"] == "coordinated" else "a"][key]
        for col, value in o.items():
            assert n[col] == value, ({k: o[k] for k in ("scene", "obstacles", "arm")}, col)


def test_the_suite_gives_the_rows_of_the_suite_it_replaced(tmp_path):
    """Every arm but ``coordinated`` as the built-in suite runs it; ``coordinated`` (the only arm whose robots drive
    timed plans, where IDWA+ now refines) with the full lattice, as when the golden rows were written."""
    from manoa.experiments.user_suite import make_suite

    with open(GOLDEN, newline="") as f:
        old = list(csv.DictReader(f))
    s = run_suite(SUITES["fig6-conflict"], tmp_path / "a", runs=1, seed=0, jobs=2, progress=False,
                  options={"trace": True})
    assert not s["interrupted"] and s["completed"] == s["trials"] == len(old) == 12
    full = make_suite(load_suite_file(full_lattice_copy("fig6-conflict", tmp_path)))
    assert run_suite(full, tmp_path / "b", runs=1, seed=0, jobs=2, progress=False)["completed"] == 12
    assert_golden(old, tmp_path, "fig6-conflict")
    folder = tmp_path / "a" / "fig6-conflict"
    assert "12 traces checked; 0 disagreements" in (folder / "trace-check.md").read_text()
    assert "95 % interval" in (folder / "table.md").read_text()
