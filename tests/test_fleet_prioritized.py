"""Prioritized coordination (``coordination: {}`` with a global planner) on held-out scenes written by hand in
the scenario schema — geometries the fleet suite does not use: every robot home without contact."""

from __future__ import annotations

import math

import numpy as np
import pytest

import manoa
from manoa import _native
from manoa.scenario import parse_scenario


def _save(tmp_path, name, blocked, res):
    p = tmp_path / f"{name}.yaml"
    _native.GridMap.from_array(blocked, resolution=res).save(str(p))
    return p


def _run(tmp_path, name, blocked, res, robots, max_time_s, planner="idwa-plus", obstacles=True, coordination="",
         makespan=False):
    mp = _save(tmp_path, name, blocked, res)
    rows = "\n".join(f"  - {{start: [{s[0]}, {s[1]}, {s[2]}], goal: [{g[0]}, {g[1]}], radius_m: 0.3}}"
                     for s, g in robots)
    # without `obstacles` the scenario has none (the block is optional)
    text = (f"map: {mp.name}\nrobots:\n{rows}\nplanner: {{name: {planner}}}\n"
            + ("obstacles: {count: 0, radius_m: 0.25, speed_mps: [0.2, 0.4], seed: 1}\n" if obstacles else "")
            + f"global_planner: {{name: theta}}\ncoordination: {{{coordination}}}\nsim: {{max_time_s: {max_time_s}}}\n")
    r = manoa.simulate(parse_scenario(text, source=name, base_dir=tmp_path))
    out = [x.status for x in r.robots], [x.min_clearance_m for x in r.robots]
    return (*out, max(x.moving_time_s for x in r.robots)) if makespan else out


def _room(w_m, h_m, res):
    return np.zeros((int(round(h_m / res)), int(round(w_m / res))), dtype=bool)


def test_doorway_three_and_three_swap(tmp_path):
    res = 0.1
    a = _room(10.0, 7.0, res)
    a[:, 49:51] = True  # a 0.2 m wall at x = 4.9 … 5.1
    a[70 - 42:70 - 28, 49:51] = False  # a 1.4 m door, y = 2.8 … 4.2
    ys = [2.0, 3.5, 5.0]
    robots = [((1.5, y, 0.0), (8.5, y)) for y in ys] + [((8.5, y, math.pi), (1.5, y)) for y in ys]
    statuses, clear = _run(tmp_path, "door", a, res, robots, 200)
    assert statuses == ["reached"] * 6, statuses
    assert min(clear) > 0


@pytest.mark.parametrize("planner", ["idwa", "idwa-plus"])
def test_a_wide_room_door_swap_breaks_a_cycle_of_holds(tmp_path, planner):
    """Robots that hold for each other in a cycle (each waits for one that stands still, holding in turn) are
    released: such a hold is no named reason. Without that, all six stood by the door to the time limit."""
    res = 0.1
    a = _room(14.0, 8.0, res)
    a[:, 69:71] = True  # a 0.2 m wall at x = 6.9 … 7.1
    a[80 - 49:80 - 35, 69:71] = False  # a 1.4 m door, y = 3.5 … 4.9
    starts = [2.5, 4.0, 5.5]
    goals = [(2.746513, 4.130049, 5.519964), (2.473826, 3.805043, 5.610981)]
    robots = ([((1.5, y, 0.0), (12.5, g)) for y, g in zip(starts, goals[0])]
              + [((12.5, y, math.pi), (1.5, g)) for y, g in zip(starts, goals[1])])
    statuses, clear = _run(tmp_path, "wide-door", a, res, robots, 170, planner=planner, obstacles=False)
    assert statuses == ["reached"] * 6, statuses
    assert min(clear) > 0


def test_corridor_with_an_off_centre_bay_head_on(tmp_path):
    res = 0.1
    a = np.ones((35, 100), dtype=bool)  # 10 m × 3.5 m
    a[35 - 25:35 - 10, :] = False  # a 1.5 m corridor, y = 1.0 … 2.5
    a[35 - 34:35 - 25, 30:47] = False  # a bay x = 3.0 … 4.7, y = 2.5 … 3.4
    robots = [((0.8, 1.75, 0.0), (9.2, 1.75)), ((9.2, 1.75, math.pi), (0.8, 1.75))]
    statuses, clear = _run(tmp_path, "bay", a, res, robots, 200)
    assert statuses == ["reached"] * 2, statuses
    assert min(clear) > 0


@pytest.mark.parametrize("n", [6])
def test_circle_swap(tmp_path, n):
    res = 0.5
    a = _room(13.0, 13.0, res)
    c, radius = 6.5, 4.5
    robots = []
    for k in range(n):
        t = 2 * math.pi * k / n + 0.3
        robots.append(((c + radius * math.cos(t), c + radius * math.sin(t), t + math.pi),
                       (c - radius * math.cos(t), c - radius * math.sin(t))))
    statuses, clear = _run(tmp_path, "circle", a, res, robots, 150)
    assert statuses == ["reached"] * n, statuses
    assert min(clear) > 0


def _circle(n, radius, side, res=0.5, turn=0.3):
    c = side / 2
    robots = []
    for k in range(n):
        t = 2 * math.pi * k / n + turn
        robots.append(((c + radius * math.cos(t), c + radius * math.sin(t), t + math.pi),
                       (c - radius * math.cos(t), c - radius * math.sin(t))))
    return _room(side, side, res), res, robots


def test_the_lag_allowance_lets_a_dense_circle_move_together(tmp_path):
    """Neighbours 1.1 m apart depend on each other's progress at every step: with session 6's allowance
    (`plan_lag_m: 0.25`) they creep behind their plans, with the default (0.5) they keep closer to them."""
    a, res, robots = _circle(14, 2.5, 9.0)
    old, clear_old, t_old = _run(tmp_path, "dense", a, res, robots, 200, obstacles=False,
                                 coordination="plan_lag_m: 0.25", makespan=True)
    new, clear_new, t_new = _run(tmp_path, "dense", a, res, robots, 200, obstacles=False, makespan=True)
    assert old == new == ["reached"] * 14, (old, new)
    assert min(clear_old) > 0 and min(clear_new) > 0
    assert t_new < 0.9 * t_old, (t_new, t_old)


def test_a_negative_lag_allowance_is_refused_by_name(tmp_path):
    a, res, robots = _circle(2, 2.5, 9.0)
    with pytest.raises(manoa.ScenarioError, match="coordination.plan_lag_m"):
        _run(tmp_path, "neg", a, res, robots, 50, obstacles=False, coordination="plan_lag_m: -1")
