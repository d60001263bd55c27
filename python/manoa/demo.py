"""``manoa demo``: the best manoa can do so far, as figures and a summary in one folder."""

from __future__ import annotations

import json
import time
from pathlib import Path

from . import _native, __version__, _progress
from .planning import plan
from .plots.paths import plot_paths
from .report import markdown_table


def _planners():
    """The global planners to show: the classical ones and, once they exist, the metaheuristic ones."""
    names = ["astar", "theta", "shortcut", "optimal"]
    extra = [n for n in getattr(_native, "planner_names", lambda: [])() if n not in names]
    return names + extra


def _scene_trial(suite: str, labels: dict, seed: int):
    """One trial of a built-in suite's scene (``suites/SUITE.yaml``): its row's values (NaN as ``None``, for the
    JSON results) and its trace lines."""
    from .experiments.user_suite import builtin_spec, run_labels

    row, lines = run_labels(builtin_spec(suite), labels, seed, trace=True)
    keep = ["status", "path_length_m", "moving_time_s", "smoothness", "min_clearance_m", "global_length_m",
            "growth_rate", "global_ms"]
    return {k: (None if isinstance(row[k], float) and row[k] != row[k] else row[k]) for k in keep}, lines


def _local_demo(out: Path, seed: int, results: dict, bar=_progress._Silent()) -> str:
    """DWA and IDWA (the paper's) and IDWA+ (ours) among 40 moving obstacles (the scene of Experiment 2), same
    seed for all."""
    from .plots.animation import animate_trace
    from .plots.trajectories import plot_trajectories
    from .simulate import read_trace

    trial_seed = int(_native.derive_seed(seed, ["demo", "table3", "40"]))
    traces, rows = {}, []
    for planner in ["DWA", "IDWA", "IDWA+"]:
        bar.set_postfix_str(f"{planner} among 40 moving obstacles")
        rec, lines = _scene_trial("table3", {"planner": planner, "obstacles": 40}, trial_seed)
        bar.update(1)
        traces[planner] = read_trace(lines)
        rows.append([planner, rec["status"], rec["path_length_m"], rec["moving_time_s"], rec["smoothness"],
                     rec["min_clearance_m"]])
        results[f"local-{planner}"] = rec
    fig = plot_trajectories(traces, out / "local-40-obstacles.png", title="DWA, IDWA and IDWA+, 40 moving obstacles",
                            statuses={r[0]: r[1] for r in rows})
    bar.set_postfix_str("animation")
    gif = animate_trace(traces["IDWA+"], out / "idwa-plus-40-obstacles.gif", title="IDWA+, 40 moving obstacles")
    bar.update(1)
    return (f"## Local planning among 40 moving obstacles\n\nThe scene of Experiment 2 (seed {trial_seed}); "
            f"figure `{Path(fig).name}`, animation `{Path(gif).name}`.\n\n"
            + markdown_table(["planner", "status", "driven length (m)", "moving time (s)", "smoothness (rad/m)",
                              "min clearance (m)"], rows, digits=3))


def _fusion_demo(out: Path, seed: int, results: dict, bar=_progress._Silent()) -> str:
    """The fusion (Experiment 3's scene, far setting, 20 moving obstacles): ours (MANOA+-IDWA+, the fusion's
    default) beside the paper's MANOA-IDWA and NOA-DWA."""
    from .plots.trajectories import plot_trajectories
    from .simulate import read_trace

    trial_seed = int(_native.derive_seed(seed, ["demo", "table4", "20", "far"]))
    traces, rows = {}, []
    for stack in ["MANOA+-IDWA+", "MANOA-IDWA", "NOA-DWA"]:
        bar.set_postfix_str(f"fusion {stack}")
        rec, lines = _scene_trial("table4", {"stack": stack, "obstacles": 20, "setting": "far"}, trial_seed)
        bar.update(1)
        if lines and rec["status"] != "no_path":
            traces[stack] = read_trace(lines)
        growth = rec["growth_rate"] if rec["status"] == "reached" else None  # a partial drive has no growth
        rows.append([stack, rec["status"], rec["global_length_m"], rec["path_length_m"], growth,
                     rec["moving_time_s"], rec["global_ms"]])
        results[f"fusion-{stack}"] = rec
    rows = [[float("nan") if v is None else v for v in r] for r in rows]
    fig = plot_trajectories(traces, out / "fusion-20-obstacles.png", guides=True, statuses={r[0]: r[1] for r in rows},
                            title="The fusion: global path (dashed) followed among 20 moving obstacles")
    return ("## The fusion: MANOA+-IDWA+ (ours) beside the paper's MANOA-IDWA and NOA-DWA\n\n"
            f"The scene of Experiment 3 (far setting, seed {trial_seed}): "
            f"each global planner plans on the static map, the local planner follows its key nodes. Figure "
            f"`{Path(fig).name}`.\n\n"
            + markdown_table(["stack", "status", "global length (m)", "driven length (m)", "growth rate",
                              "moving time (s)", "global planning (ms)"], rows, digits=3))


def run_demo(out: Path, seed: int = 0) -> Path:
    """Writes the demo into ``out`` and returns the folder (a progress bar on stderr when it is a terminal)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    sections = [f"# manoa {__version__} demo\n"]
    results = {}
    scenes = [
        ("blocks-40x40", _native.GridMap.random(40, 40, 0.35, seed=seed, style="blocks"), (0.5, 0.5), (39.5, 39.5)),
        ("cells-30x30", _native.GridMap.random(30, 30, 0.40, seed=seed + 1, style="cells"), (0.5, 0.5), (29.5, 29.5)),
    ]
    planners = _planners()
    bar = _progress.bar(len(scenes) * len(planners) + 7, desc="demo", unit="step")
    for name, grid, start, goal in scenes:
        grid.save(str(out / f"{name}.map"))
        plans = {}
        for p in planners:
            bar.set_postfix_str(f"{name}: {p}")
            plans[p] = plan(grid, start, goal, planner=p, seed=seed)
            bar.update(1)
        fig = plot_paths(grid, plans, str(out / f"{name}.png"), start=start, goal=goal,
                         title=f"{name}, {grid.coverage:.0%} coverage")
        best = plans["optimal"].length_m
        rows = [[p, pl.status, pl.length_m, pl.length_m / best if pl.ok else float("nan"), pl.nodes, pl.turns,
                 pl.wall_ms] for p, pl in plans.items()]
        sections.append(f"## {name}\n\nStart {start}, goal {goal} (metres). Figure: `{fig.name}`; map: `{name}.map`.\n")
        sections.append(markdown_table(["planner", "status", "length (m)", "length/optimum", "nodes", "turns", "ms"],
                                       rows, digits=3))
        results[name] = {p: pl.to_dict() for p, pl in plans.items()}
    with bar:
        sections.append(_local_demo(out, seed, results, bar))
        sections.append(_fusion_demo(out, seed, results, bar))
    sections.append(f"\nTotal demo time {time.perf_counter() - t0:.2f} s. Lengths obey the no-squeezing rule; "
                    "`optimal` is the exact any-angle shortest path.\n")
    (out / "summary.md").write_text("\n".join(sections), encoding="utf-8")
    (out / "summary.json").write_text(json.dumps(results), encoding="utf-8")
    return out
