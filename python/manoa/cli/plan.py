"""``manoa plan MAP``: one path on a map."""

from __future__ import annotations

import json
from pathlib import Path

from ._args import EXIT_NO_PATH, EXIT_OK, _finite, _nonneg_float, _nonneg_int, _pos_int


def planner_help() -> str:
    """``--planner``'s help: every name of the global-planner registry (``manoa_core::global::registry``)."""
    from .. import _native

    return " | ".join(_native.planner_names()) + " (default astar)"


def add_plan(sub) -> None:
    """Registers the ``plan`` sub-command on ``sub`` (an argparse sub-parsers object)."""
    p = sub.add_parser("plan", help="plan one path on a map",
                       description="Plan one path on a map, in metres in the map's frame (a ROS map's "
                                   "origin applied; the lower-left corner for other formats).")
    p.add_argument("map", help="a Moving AI .map, a ROS .yaml, an image (.pgm/.png) or ASCII text")
    p.add_argument("--start", nargs=2, type=_finite, metavar=("X", "Y"), required=True, help="start in map-frame metres")
    p.add_argument("--goal", nargs=2, type=_finite, metavar=("X", "Y"), required=True, help="goal in map-frame metres")
    p.add_argument("--planner", default="astar", help=planner_help())
    p.add_argument("--seed", type=_nonneg_int, default=0, help="seed of stochastic planners (default 0)")
    p.add_argument("--clearance", type=_nonneg_float, default=0.0, help="safety distance in metres (default 0)")
    p.add_argument("--population", type=_pos_int, default=None, help="population of metaheuristic planners")
    p.add_argument("--fe-budget", type=_pos_int, default=None, help="fitness-evaluation budget of metaheuristics")
    p.add_argument("--option", action="append", type=_option, default=[], metavar="KEY=VALUE",
                   help="a planner option, e.g. exact_steps=true (astar), both_ways=false (theta), coarse_side=64 "
                        "(metaheuristics); repeatable; unknown keys are refused by name")
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    p.add_argument("--plot", metavar="FILE.png", default=None, help="draw the map and the path")
    p.set_defaults(func=cmd_plan)


def _option(text: str):
    """``--option KEY=VALUE``: ``(key, value)`` with ``true`` / ``false`` as bools, else a number."""
    import argparse

    key, sep, raw = text.partition("=")
    key, raw = key.strip(), raw.strip()
    if not sep or not key or not raw:
        raise argparse.ArgumentTypeError(f"{text!r}: expected KEY=VALUE, e.g. exact_steps=true")
    if raw.lower() in ("true", "false"):
        return key, raw.lower() == "true"
    try:
        value = _finite(raw)
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(f"{text!r}: the value must be true, false or a finite number") from None
    return key, int(value) if value.is_integer() and "." not in raw and "e" not in raw.lower() else value


def cmd_plan(args) -> int:
    """Runs ``manoa plan``; returns the exit status."""
    from .._outputs import FIGURE_EXTENSIONS, check_output
    from .._progress import busy
    from ..planning import load_map, plan

    if args.plot:
        check_output(args.plot, "--plot", FIGURE_EXTENSIONS)
    with busy(f"loading {Path(args.map).name}"):
        m = load_map(args.map)
    options = dict(args.option)
    if args.population is not None:
        options["population"] = args.population
    if args.fe_budget is not None:
        options["fe_budget"] = args.fe_budget
    with busy(f"planning ({args.planner})"):
        p = plan(m, tuple(args.start), tuple(args.goal), planner=args.planner, seed=args.seed,
                 clearance=args.clearance, **options)
    if args.plot:
        from ..plots.paths import plot_paths

        plot_paths(m, {p.planner: p}, args.plot, start=args.start, goal=args.goal, title=Path(args.map).name)
    if args.json:
        print(json.dumps(p.to_dict()))
    else:
        if p.ok:
            print(f"{p.planner}: ok, length {p.length_m:.6f} m, {p.nodes} nodes, {p.turns} turns, "
                  f"{p.wall_ms:.3f} ms")
        else:
            print(f"{p.planner}: no_path ({p.wall_ms:.3f} ms)")
        if args.plot:
            print(f"plot: {args.plot}")
    return EXIT_OK if p.ok else EXIT_NO_PATH
