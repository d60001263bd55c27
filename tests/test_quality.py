"""Planning quality guarded in CI (fast, not ignored): length / exact optimum of `theta`, `manoa-plus` and the
paper's `manoa` on a few fixed 40 % maps, and IDWA+'s success on a few seeded Table 3 scenes.

The maps and seeds are fixed; the bounds are the documented quality with a margin, so a regression fails.
"""

from __future__ import annotations

import statistics

import manoa
from manoa import _native
from manoa.experiments import table3


def _maps():
    for seed, n in [(1, 20), (2, 30), (3, 30), (4, 40)]:
        g = _native.GridMap.random(n, n, 0.40, seed=seed, style="blocks")
        yield g, (0.5, 0.5), (n - 0.5, n - 0.5)


def test_global_planners_against_the_exact_optimum():
    ratios = {"theta": [], "manoa-plus": [], "manoa": []}
    for g, s, goal in _maps():
        opt = manoa.plan(g, s, goal, planner="optimal")
        assert opt.ok and opt.exact
        for name in ratios:
            for seed in (0, 1):
                p = manoa.plan(g, s, goal, planner=name, seed=seed)
                assert p.ok
                pts = p.path
                for a, b in zip(pts, pts[1:]):
                    assert _native.segment_valid(g, tuple(a), tuple(b), 0.0)
                assert p.length_m >= opt.length_m - 1e-9
                ratios[name].append(p.length_m / opt.length_m)
    assert max(ratios["theta"]) <= 1.02, ratios["theta"]
    assert statistics.median(ratios["manoa-plus"]) <= 1.01, ratios["manoa-plus"]
    assert max(ratios["manoa-plus"]) <= 1.05, ratios["manoa-plus"]
    assert max(ratios["manoa"]) <= 1.35, ratios["manoa"]


def test_idwa_plus_reaches_the_goal_among_moving_obstacles():
    seeds = [int(_native.derive_seed(k, ["quality", "table3"])) for k in range(6)]
    reached = sum(table3.run_one("IDWA+", 20, s)["status"] == "reached" for s in seeds)
    assert reached >= 5, reached
    assert "IDWA+" in table3.PLANNERS
