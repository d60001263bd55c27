"""``manoa demo``: the best manoa can do so far, as figures and a summary in one folder."""

from __future__ import annotations

import json
import time
from pathlib import Path

from . import _native, __version__
from .planning import plan
from .plots.paths import plot_paths
from .report import markdown_table


def _planners():
    """The global planners to show: the classical ones and, once they exist, the metaheuristic ones."""
    names = ["astar", "theta", "shortcut", "optimal"]
    extra = [n for n in getattr(_native, "planner_names", lambda: [])() if n not in names]
    return names + extra


def run_demo(out: Path, seed: int = 0) -> Path:
    """Writes the demo into ``out`` and returns the folder."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    sections = [f"# manoa {__version__} demo\n"]
    results = {}
    scenes = [
        ("blocks-40x40", _native.GridMap.random(40, 40, 0.35, seed=seed, style="blocks"), (0.5, 0.5), (39.5, 39.5)),
        ("cells-30x30", _native.GridMap.random(30, 30, 0.40, seed=seed + 1, style="cells"), (0.5, 0.5), (29.5, 29.5)),
    ]
    for name, grid, start, goal in scenes:
        grid.save(str(out / f"{name}.map"))
        plans = {p: plan(grid, start, goal, planner=p, seed=seed) for p in _planners()}
        fig = plot_paths(grid, plans, str(out / f"{name}.png"), start=start, goal=goal,
                         title=f"{name}, {grid.coverage:.0%} coverage")
        best = plans["optimal"].length_m
        rows = [[p, pl.status, pl.length_m, pl.length_m / best if pl.ok else float("nan"), pl.nodes, pl.turns,
                 pl.wall_ms] for p, pl in plans.items()]
        sections.append(f"## {name}\n\nStart {start}, goal {goal} (metres). Figure: `{fig.name}`; map: `{name}.map`.\n")
        sections.append(markdown_table(["planner", "status", "length (m)", "length/optimum", "nodes", "turns", "ms"],
                                       rows, digits=3))
        results[name] = {p: pl.to_dict() for p, pl in plans.items()}
    sections.append(f"\nTotal demo time {time.perf_counter() - t0:.2f} s. Lengths obey the no-squeezing rule; "
                    "`optimal` is the exact any-angle shortest path.\n")
    (out / "summary.md").write_text("\n".join(sections), encoding="utf-8")
    (out / "summary.json").write_text(json.dumps(results), encoding="utf-8")
    return out
