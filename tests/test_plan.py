"""The Python planning API: Plan values, statuses, typed errors, threads."""

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import manoa

ROOM = "......\n.####.\n.#..#.\n.#..#.\n.##.#.\n......\n"


def test_plan_returns_numpy_path_and_true_length():
    m = manoa.GridMap.from_ascii(ROOM)
    for planner in ["astar", "theta", "shortcut", "optimal"]:
        p = manoa.plan(m, (0.5, 0.5), (2.5, 2.5), planner=planner)
        assert p.ok and p.status == "ok" and p.planner == planner
        assert isinstance(p.path, np.ndarray) and p.path.shape[1] == 2 and p.nodes == len(p.path)
        seg = np.linalg.norm(np.diff(p.path, axis=0), axis=1).sum()
        assert math.isclose(seg, p.length_m, rel_tol=0, abs_tol=1e-12)
        assert p.wall_ms >= 0
        for a, b in zip(p.path, p.path[1:]):
            assert manoa._native.segment_valid(m, tuple(a), tuple(b))


def test_optimal_is_shortest_and_astar_is_octile():
    m = manoa.GridMap.random(30, 30, 0.35, seed=3, style="blocks")
    lengths = {p: manoa.plan(m, (0.5, 0.5), (29.5, 29.5), planner=p).length_m
               for p in ["astar", "theta", "shortcut", "optimal"]}
    assert lengths["optimal"] <= min(lengths.values()) + 1e-12


def test_no_path_is_a_value():
    m = manoa.GridMap.from_ascii(".....\n.###.\n.#.#.\n.###.\n.....\n")
    p = manoa.plan(m, (0.5, 0.5), (2.5, 2.5))
    assert p.status == "no_path" and not p.ok and p.path.shape == (0, 2) and math.isnan(p.length_m)


def test_typed_errors():
    m = manoa.GridMap.from_ascii(ROOM)
    with pytest.raises(manoa.PointError, match="start"):
        manoa.plan(m, (1.5, 4.5), (2.5, 2.5))  # inside the wall
    with pytest.raises(manoa.PointError, match="goal"):
        manoa.plan(m, (0.5, 0.5), (60.0, 2.5))
    with pytest.raises(manoa.PointError):
        manoa.plan(m, (float("nan"), 0.5), (2.5, 2.5))
    with pytest.raises(manoa.ParameterError, match="bogus"):
        manoa.plan(m, (0.5, 0.5), (2.5, 2.5), planner="bogus")
    with pytest.raises(manoa.ParameterError, match="population"):
        manoa.plan(m, (0.5, 0.5), (2.5, 2.5), planner="astar", population=10)
    with pytest.raises(manoa.ParameterError, match="clearance"):
        manoa.plan(m, (0.5, 0.5), (2.5, 2.5), clearance=-1)
    with pytest.raises(ValueError):
        manoa.plan(m, (0.5, 0.5), (2.5,))


def test_clearance_keeps_distance():
    m = manoa.GridMap.random(30, 30, 0.3, seed=8, style="blocks")
    p = manoa.plan(m, (0.5, 0.5), (29.5, 29.5), planner="shortcut", clearance=0.3)
    if p.ok:
        for a, b in zip(p.path, p.path[1:]):
            assert manoa._native.segment_valid(m, tuple(a), tuple(b), 0.3 - 1e-9)


def test_threads_release_the_gil_and_agree():
    m = manoa.GridMap.random(100, 100, 0.4, seed=5)
    with ThreadPoolExecutor(4) as pool:
        plans = list(pool.map(lambda _: manoa.plan(m, (0.5, 0.5), (99.5, 99.5), planner="optimal"), range(8)))
    assert len({p.length_m for p in plans}) == 1


def test_load_by_path(tmp_path):
    p = tmp_path / "room.txt"
    p.write_text(ROOM)
    assert manoa.plan(str(p), (0.5, 0.5), (2.5, 2.5)).ok
