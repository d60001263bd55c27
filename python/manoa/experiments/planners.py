"""Suite ``planners``: the classical planners on seeded, solvable random maps.

Two map families at 20, 30, 50 and 100 cells a side:

* ``cells40-N`` — uniform random single cells at 40 % coverage (made solvable), start and goal in
  opposite corners: the hardest case for cell-centre planners.
* ``blocks35-N`` — random rectangles of 1–3 cells at 35 % coverage, random start and goal at least
  half the side apart.

Every planner sees the same map and query in a trial (the map's seed is derived from the scenario
and trial, not the planner). Lengths are reported against the exact any-angle optimum of that map.
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any, Dict, List

from .. import _native
from ..planning import plan
from ..report import mean, median, write_table
from .runner import Suite, Trial, numeric, trial_seed

NAME = "planners"
PLANNERS = ["astar", "theta", "shortcut", "optimal"]
SIZES = [20, 30, 50, 100]
FAMILIES = {"cells40": ("cells", 0.40, "corners"), "blocks35": ("blocks", 0.35, "random")}
COLUMNS = ["scenario", "size", "planner", "trial", "seed", "map_seed", "status", "length_m", "optimal_m",
           "ratio", "nodes", "turns", "wall_ms"]
KEY = ["scenario", "planner", "trial"]

_cache: Dict[tuple, Any] = {}
_lock = threading.Lock()


def _scenarios() -> List[tuple]:
    return [(f"{fam}-{n}", fam, n) for fam in FAMILIES for n in SIZES]


def _instance(master: int, scenario: str, family: str, size: int, trial: int):
    """The map and query of a trial (cached: every planner of the trial shares them)."""
    key = (master, scenario, trial)
    with _lock:
        if key in _cache:
            return _cache[key]
    style, coverage, query = FAMILIES[family]
    map_seed = trial_seed(master, NAME, scenario, "map", trial)
    if query == "corners":
        grid = _native.GridMap.random(size, size, coverage, seed=map_seed, style=style)
        start, goal = (0.5, 0.5), (size - 0.5, size - 0.5)
    else:
        grid = _native.GridMap.random(size, size, coverage, seed=map_seed, style=style, keep_free=[])
        start, goal = _native.random_query(grid, map_seed, 0.5 * size)
    best = plan(grid, start, goal, planner="optimal")
    inst = (grid, start, goal, map_seed, best.length_m)
    with _lock:
        _cache[key] = inst
        if len(_cache) > 256:
            _cache.pop(next(iter(_cache)))
    return inst


def _make_trials(runs: int, master: int) -> List[Trial]:
    trials = []
    for scenario, family, size in _scenarios():
        for planner in PLANNERS:
            for t in range(runs):
                def run(tr: Trial, family=family, size=size, scenario=scenario, planner=planner, t=t) -> Dict[str, Any]:
                    grid, start, goal, map_seed, opt = _instance(master, scenario, family, size, t)
                    p = plan(grid, start, goal, planner=planner, seed=tr.seed)
                    return {"size": size, "map_seed": map_seed, "status": p.status,
                            "length_m": p.length_m if p.ok else "", "optimal_m": opt,
                            "ratio": (p.length_m / opt) if p.ok and opt > 0 else "",
                            "nodes": p.nodes, "turns": p.turns, "wall_ms": p.wall_ms}

                key = {"scenario": scenario, "size": size, "planner": planner, "trial": t}
                trials.append(Trial(key=key, seed=trial_seed(master, NAME, scenario, planner, t), run=run))
    return trials


def _config(runs: int) -> Dict[str, Any]:
    return {"planners": PLANNERS, "sizes": SIZES,
            "families": {k: {"style": v[0], "coverage": v[1], "query": v[2]} for k, v in FAMILIES.items()}}


def _report(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    header = ["scenario", "planner", "runs", "success", "median length/optimum", "mean length/optimum",
              "mean nodes", "mean turns", "median ms"]
    table = []
    for scenario, _, _ in _scenarios():
        for planner in PLANNERS:
            rs = [r for r in rows if r["scenario"] == scenario and r["planner"] == planner]
            if not rs:
                continue
            ok = [r for r in rs if r["status"] == "ok"]
            ratios = numeric(ok, "ratio")
            table.append([scenario, planner, len(rs), len(ok) / len(rs), median(ratios), mean(ratios),
                          mean(numeric(ok, "nodes")), mean(numeric(ok, "turns")), median(numeric(rs, "wall_ms"))])
    notes = ("Lengths under the no-squeezing rule, against the exact any-angle optimum of the same map and query. "
             "`cells40-N`: uniform random cells at 40 % coverage (made solvable), corner to corner; "
             "`blocks35-N`: 1–3-cell blocks at 35 % coverage, random start and goal ≥ N/2 apart.")
    outputs = write_table(folder, header, table, title="Classical planners on seeded random maps", notes=notes, digits=4)
    outputs += _figure(folder, rows)
    return outputs


def _figure(folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
    from ..plots.paths import plot_paths

    out = []
    master = None
    manifest = folder / "manifest.json"
    if manifest.exists():
        import json

        master = json.loads(manifest.read_text()).get("seed", 0)
    for scenario, family, size in _scenarios():
        if size not in (30, 100) or not any(r["scenario"] == scenario for r in rows):
            continue
        grid, start, goal, _, _ = _instance(master or 0, scenario, family, size, 0)
        plans = {p: plan(grid, start, goal, planner=p) for p in PLANNERS}
        path = folder / f"paths-{scenario}.png"
        plot_paths(grid, plans, str(path), start=start, goal=goal, title=f"{scenario}, trial 0")
        out.append(path)
    return out


SUITE = Suite(name=NAME, description="classical planners on seeded random maps", columns=COLUMNS, key_columns=KEY,
              make_trials=_make_trials, config=_config, report=_report, default_runs=20)
