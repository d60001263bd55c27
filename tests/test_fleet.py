"""Suite ``fleet``: the standard scenes as data (the suite file ``suites/fleet.yaml`` holds them), failure classes
from traces, the ORCA arm (``planner: {name: orca}``), benchmark maps that are absent, one smoke run. The rows of the
suite file are those of the Python suite it replaced, value for value (compared on every scene, master seed 0, one
run, when it was written; here on ``circle-4`` against ``tests/data/golden/fleet-circle-4-seed0-runs1.csv``)."""

from __future__ import annotations

import csv
import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

import manoa
from manoa import _native
from manoa.experiments import SUITES, fleet, fleet_scenes, orca
from manoa.experiments.runner import run_suite
from manoa.experiments.suite_file import load_suite_file
from manoa.experiments.user_suite import SUITES_DIR
from manoa.scenario import parse_scenario
from manoa.simulate import check_trace

GOLDEN = Path(__file__).parent / "data" / "golden" / "fleet-circle-4-seed0-runs1.csv"


def test_scenes_have_the_documented_geometry():
    d = fleet_scenes.doorway()
    g = _native.GridMap.from_array(d.blocked, resolution=d.resolution_m)
    assert d.size_m == pytest.approx((12.0, 8.0)) and len(d.robots) == 8
    # the door: free from y = 3.4 to 4.6 at the wall, blocked just outside it
    assert not g.is_blocked(5.95, 3.45) and not g.is_blocked(5.95, 4.55)
    assert g.is_blocked(5.95, 3.35) and g.is_blocked(5.95, 4.65) and g.is_blocked(6.05, 1.0)
    c = fleet_scenes.corridor_bay()
    assert (~c.blocked[:, 5]).sum() * c.resolution_m == pytest.approx(1.4)  # the corridor's width
    assert (~c.blocked[:, 60]).sum() * c.resolution_m == pytest.approx(2.6)  # with the bay
    for n in (4, 8, 16, 32, 64):
        s = fleet_scenes.circle(n)
        starts = np.array([r[0][:2] for r in s.robots])
        gaps = [np.linalg.norm(a - b) for i, a in enumerate(starts) for b in starts[i + 1:]]
        assert len(s.robots) == n and min(gaps) >= 0.89
        for st, goal in s.robots:  # antipodal goals, heading at the goal
            assert math.isclose(math.atan2(goal[1] - st[1], goal[0] - st[0]), st[2], abs_tol=1e-5)
    x = fleet_scenes.crossing()
    assert len(x.robots) == 4
    for sc in (x, d, c, fleet_scenes.corridor_two_bays()):
        m = _native.GridMap.from_array(sc.blocked, resolution=sc.resolution_m)
        for st, goal in sc.robots:
            for p in (st[:2], goal):
                assert m.clearance(p[0], p[1]) >= 0.5, (sc.name, p)


def test_warehouse_scene_reads_the_benchmark_or_is_absent():
    w = fleet_scenes.warehouse(8)
    if w is None:
        pytest.skip(f"the Moving AI maps are not in {fleet_scenes.movingai_dir()}")
    assert len(w.robots) == 8 and w.resolution_m == 1.0


def _max_time_s(scene) -> float:
    longest = max(math.dist(st[:2], g) for st, g in scene.robots)
    return min(600.0, round(longest / 0.1 + 60.0))


def test_the_suite_file_holds_the_standard_scenes():
    spec = load_suite_file(SUITES_DIR / "fleet.yaml")  # every combination validated, each distinct world built
    assert fleet.SCENES == fleet_scenes.SCENE_NAMES and fleet.SETTINGS == [0, 20]
    assert fleet.ARMS == ["coordinated", "reactive", "uncoordinated", "orca"] and spec.runs == 5
    for c in spec.combinations:
        scene = fleet_scenes.scene(c.labels["scene"])
        d = c.scenario.data
        assert d["sim"]["max_time_s"] == _max_time_s(scene or fleet_scenes.circle(4)) or scene is None
        if scene is None:  # the warehouse without the benchmark folder
            assert d["map"].startswith("movingai:")
            continue
        m = c.scenario.map
        assert np.array_equal(m.to_array(), scene.blocked) and m.resolution == scene.resolution_m
        assert [(r["start"], r["goal"]) for r in d["robots"]] == [(list(a), list(b)) for a, b in scene.robots]
        assert all(r["radius_m"] == fleet_scenes.ROBOT_RADIUS_M and r.get("safety_distance_m") == scene.safety_m
                   for r in d["robots"])
        assert d["obstacles"]["count"] == int(c.labels["obstacles"]) and d["obstacles"]["radius_m"] == 0.25
        arm = c.labels["arm"]
        assert d["planner"]["name"] == ("orca" if arm == "orca" else "idwa-plus")
        assert d.get("coordination") == {"coordinated": {}, "reactive": {"mode": "reactive"}}.get(arm)


def test_obstacles_are_capped_by_the_free_area():
    corridor = fleet_scenes.corridor_bay()
    free_m2 = float((~corridor.blocked).sum()) * corridor.resolution_m ** 2
    text = (SUITES_DIR / "fleet.yaml").read_text()
    assert "free_area_per_obstacle_m2: 4" in text
    s = parse_scenario(f"""
map: maps/corridor-bay.yaml
robots: [{{start: [1.0, 1.7, 0.0], goal: [11.0, 1.7], radius_m: 0.3}}]
obstacles: {{count: 20, radius_m: 0.25, speed_mps: 0.3, seed: 2, min_spawn_distance_m: 1.5,
            free_area_per_obstacle_m2: 4}}
planner: {{name: idwa-plus}}
sim: {{max_time_s: 1}}
""", base_dir=SUITES_DIR)
    r = manoa.simulate(s, trace=True)
    assert len(r.trace()[1]["obstacles"]) == int(free_m2 // 4) < 20
    with pytest.raises(manoa.Error, match="free_area_per_obstacle_m2"):
        parse_scenario("""
map: {width: 10, height: 10, coverage: 0, seed: 1}
robots: [{start: [1.5, 1.5, 0.0], goal: [8.5, 8.5]}]
obstacles: {count: 2, free_area_per_obstacle_m2: 0}
planner: {name: idwa}
""")


def test_orca_is_a_planner_of_any_scenario():
    pytest.importorskip("pyrvo", reason='pyrvo not installed (pip install "manoa[orca]")')
    s = parse_scenario("""
map: maps/doorway.yaml
robots:
  - {start: [2.0, 4.0, 0.0], goal: [10.0, 4.0], radius_m: 0.3}
  - {start: [10.0, 3.0, 3.14159], goal: [2.0, 3.0], radius_m: 0.3}
obstacles: {count: 0}
planner: {name: orca}
global_planner: {name: theta}
coordination: {}
sim: {max_time_s: 60}
""", base_dir=SUITES_DIR)
    assert s.is_orca and s.planner == "orca"
    r = manoa.simulate(s, trace=True)
    assert r.planner == "ORCA" and r.robot_steps > 0 and r.trace()[0]["planner"] == "ORCA"
    v = manoa.simulate(s, trace=True)
    assert [x.to_dict() for x in v.robots] == [x.to_dict() for x in r.robots]  # deterministic
    verdicts = check_trace(r.trace_lines)
    assert [x.status == "reached" for x in r.robots] == [bool(x["reached"]) for x in verdicts]
    # the clearance is measured as for manoa's robots: positive without contact, below 0.7 m through the 1.2 m door
    assert all(0 < x.min_clearance_m <= 0.7 for x in r.robots if x.status == "reached")
    with pytest.raises(manoa.Error, match="planner.weights: the planner orca takes no other keys"):
        parse_scenario("""
map: {width: 10, height: 10, coverage: 0, seed: 1}
robots: [{start: [1.5, 1.5, 0.0], goal: [8.5, 8.5]}]
planner: {name: orca, weights: {heading: 1}}
""")


def test_rows_say_skipped_without_pyrvo_or_the_benchmark_maps(tmp_path, monkeypatch):
    monkeypatch.setattr(orca, "available", lambda: "pyrvo not installed (test); pip install \"manoa[orca]\"")
    monkeypatch.setenv("MANOA_MOVINGAI", str(tmp_path / "absent"))
    s = run_suite(SUITES["fleet"], tmp_path, runs=1, seed=0, jobs=1, progress=False,
                  options={"scenes": ["warehouse-8"]})
    assert s["completed"] == s["trials"] == 8
    with open(tmp_path / "fleet" / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert all(r["status"] == "skipped" and r["robot_count"] == "8" for r in rows)
    for r in rows:  # ORCA's own reason comes first
        assert ("pyrvo not installed (test)" if r["arm"] == "orca" else "benchmark map is absent") in r["note"]
    assert "skipped" in (tmp_path / "fleet" / "table.md").read_text()


def test_a_skipped_trial_runs_when_its_peer_is_installed(tmp_path, monkeypatch):
    pytest.importorskip("pyrvo", reason='pyrvo not installed (pip install "manoa[orca]")')
    real = orca.available
    monkeypatch.setattr(orca, "available", lambda: "pyrvo not installed (test)")
    s = run_suite(SUITES["fleet"], tmp_path, runs=1, seed=0, jobs=2, progress=False,
                  options={"scenes": ["corridor-bay"]})
    path = tmp_path / "fleet" / "runs.csv"
    with open(path, newline="") as f:
        first = list(csv.DictReader(f))
    assert s["completed"] == 8 and sum(r["status"] == "skipped" for r in first) == 2
    monkeypatch.setattr(orca, "available", real)
    s = run_suite(SUITES["fleet"], tmp_path, runs=1, seed=0, jobs=2, progress=False,
                  options={"scenes": ["corridor-bay"]})
    with open(path, newline="") as f:
        second = list(csv.DictReader(f))
    assert s["ran_now"] == 2 and s["completed"] == len(second) == 8  # the two ORCA trials, once each
    assert not any(r["status"] == "skipped" for r in second)
    assert [r for r in first if r["arm"] != "orca"] == [r for r in second if r["arm"] != "orca"]


def test_the_suite_gives_the_rows_of_the_suite_it_replaced(tmp_path):
    """As in ``test_fig6_conflict``: the ``coordinated`` rows with IDWA+ on the full lattice (as when the golden rows
    were written), the others as the built-in suite runs them."""
    from manoa.experiments.user_suite import make_suite
    from test_fig6_conflict import assert_golden, full_lattice_copy

    pytest.importorskip("pyrvo", reason='pyrvo not installed (pip install "manoa[orca]")')
    with open(GOLDEN, newline="") as f:
        old = list(csv.DictReader(f))
    s = run_suite(SUITES["fleet"], tmp_path / "a", runs=1, seed=0, jobs=2, progress=False,
                  options={"scenes": ["circle-4"]})
    assert s["completed"] == s["trials"] == len(old) == 8
    base = make_suite(load_suite_file(full_lattice_copy("fleet", tmp_path), check_world=False))
    full = dataclasses.replace(base, make_trials=lambda runs, master, **o: [
        t for t in base.make_trials(runs, master, **o) if t.key["scene"] == "circle-4" and t.key["arm"] == "coordinated"])
    assert run_suite(full, tmp_path / "b", runs=1, seed=0, jobs=2, progress=False)["completed"] == 2
    assert_golden(old, tmp_path, "fleet")


def test_an_unknown_scene_is_refused(tmp_path):
    with pytest.raises(manoa.Error, match="--scenes: unknown scene 'circle-5'"):
        run_suite(SUITES["fleet"], tmp_path, runs=1, seed=0, progress=False, options={"scenes": ["circle-5"]})


def test_smoke_run_rows_traces_and_replays(tmp_path):
    s = run_suite(SUITES["fleet"], tmp_path, runs=1, seed=3, jobs=2, progress=False,
                  options={"trace": True, "scenes": ["circle-4"]})
    assert s["completed"] == s["trials"] == 2 * len(fleet.ARMS)
    folder = tmp_path / "fleet"
    with open(folder / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert {r["arm"] for r in rows} == set(fleet.ARMS)
    for r in rows:
        if r["status"] == "skipped":
            assert r["arm"] == "orca" and "pyrvo" in r["note"]
            continue
        events = json.loads(r["events"])
        assert len(events) == int(r["robot_count"]) == 4
        kinds = {"reached", "collision_obstacle", "collision_robot", "collision_static", "deadlock", "timeout",
                 "no_path"}
        assert all(e["event"] in kinds for e in events)
        assert int(r["reached"]) == sum(e["event"] == "reached" for e in events)
        assert (r["status"] == "reached") == (int(r["reached"]) == 4)
    # the same obstacles for every arm of a trial
    for setting in ("0", "20"):
        assert len({r["seed"] for r in rows if r["obstacles"] == setting}) == 1
    assert "0 disagreements" in (folder / "trace-check.md").read_text()
    assert (folder / "replays" / "circle-4.html").exists()
    table = (folder / "table.md").read_text()
    assert "robots home without contact" in table and "| circle-4 | 0 | coordinated |" in table
