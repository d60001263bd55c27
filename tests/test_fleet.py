"""Suite ``fleet``: the standard scenes as data, failure classes from traces, the ORCA arm, one smoke run."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from manoa import _native
from manoa.experiments import SUITES, fleet, fleet_scenes
from manoa.experiments.runner import run_suite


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


def test_obstacle_count_follows_the_free_space():
    assert fleet.obstacle_count(fleet_scenes.circle(4), 20) == 20
    assert fleet.obstacle_count(fleet_scenes.corridor_bay(), 20) < 20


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
        assert len(events) == int(r["robots"]) == 4
        kinds = {"reached", "collision_obstacle", "collision_robot", "collision_static", "deadlock", "timeout",
                 "no_path"}
        assert all(e["event"] in kinds for e in events)
        assert int(r["home"]) == sum(e["event"] == "reached" for e in events)
        assert (r["status"] == "all_home") == (int(r["home"]) == 4)
    # the same obstacles for every arm of a trial
    for setting in ("0", "20"):
        assert len({r["seed"] for r in rows if r["obstacles"] == setting}) == 1
    assert "0 disagreements" in (folder / "trace-check.md").read_text()
    assert (folder / "replays" / "circle-4.html").exists()
    table = (folder / "table.md").read_text()
    assert "robots home without contact" in table and "| circle-4 | 0 | coordinated |" in table
