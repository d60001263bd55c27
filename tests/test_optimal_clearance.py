"""``optimal`` with a clearance (issue 12, item 3): the exact length with ``exact: true`` in the API and in
``manoa plan --json``, never longer than ``theta`` or ``astar`` at the same clearance, the path from start to
goal keeping the clearance (every segment exactly, and every 5 mm against the distance to the obstacles)."""

import json
import math

import numpy as np

import manoa

ROWS = "..........\n..##......\n..##...#..\n.......#..\n....#.....\n....#..##.\n.........."


def test_exact_with_clearance_api():
    m = manoa.GridMap.from_ascii(ROWS, resolution=0.5, origin=(-1.0, 2.0))
    s, g, d = (-0.75, 2.25), (3.75, 5.25), 0.2
    o = manoa.plan(m, s, g, planner="optimal", clearance=d)
    th = manoa.plan(m, s, g, planner="theta", clearance=d)
    a = manoa.plan(m, s, g, planner="astar", clearance=d)
    assert o.ok and o.exact
    assert o.length_m <= th.length_m + 1e-9 <= a.length_m + 2e-9
    assert o.length_m < th.length_m - 1e-6  # the arcs beat the cell-centre paths here
    assert o.path[0].tolist() == list(s) and o.path[-1].tolist() == list(g)
    poly = float(np.sum(np.linalg.norm(np.diff(o.path, axis=0), axis=1)))
    assert o.length_m - 1e-9 <= poly <= o.length_m + 0.005  # arcs drawn as polygons within 1 mm
    for p, q in zip(o.path, o.path[1:]):
        assert manoa._native.segment_valid(m, tuple(p), tuple(q), d)
        n = max(1, math.ceil(math.dist(p, q) / 0.005))
        for t in np.linspace(0.0, 1.0, n + 1):
            x, y = p + t * (q - p)
            assert m.clearance(x, y) >= d


def test_exact_with_clearance_cli(cli, tmp_path):
    f = tmp_path / "m.txt"
    f.write_text(ROWS + "\n")
    r = cli("plan", f, "--start", 0.5, 0.5, "--goal", 9.5, 6.5, "--planner", "optimal", "--clearance", 0.4,
            "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["status"] == "ok" and d["exact"] is True
    assert d["path"][0] == [0.5, 0.5] and d["path"][-1] == [9.5, 6.5]
    t = cli("plan", f, "--start", 0.5, 0.5, "--goal", 9.5, 6.5, "--planner", "theta", "--clearance", 0.4, "--json")
    assert d["length_m"] <= json.loads(t.stdout)["length_m"] + 1e-9
