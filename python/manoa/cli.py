"""The ``manoa`` command line.

Exit status: 0 success, 1 an outcome without success (``no_path``), 2 bad input (a one-line message
on stderr naming the file and line, the option or the value), 130 interrupted.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

from .exceptions import Error

EXIT_OK, EXIT_NO_PATH, EXIT_BAD_INPUT, EXIT_INTERRUPTED = 0, 1, 2, 130


class BadInput(Exception):
    """Bad command-line input, reported as one line and exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2 (argparse prints usage too)
        raise BadInput(f"{self.prog}: {message}")


def _finite(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return v


def _nonneg_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if v < 0:
        raise argparse.ArgumentTypeError(f"expected a whole number ≥ 0, got {text!r}")
    return v


def _pos_int(text: str) -> int:
    v = _nonneg_int(text)
    if v == 0:
        raise argparse.ArgumentTypeError("expected a whole number ≥ 1, got 0")
    return v


def _nonneg_float(text: str) -> float:
    v = _finite(text)
    if v < 0:
        raise argparse.ArgumentTypeError(f"expected a number ≥ 0, got {text!r}")
    return v


def _add_plan(sub) -> None:
    p = sub.add_parser("plan", help="plan one path on a map",
                       description="Plan one path on a map, in metres in the map's frame (a ROS map's "
                                   "origin applied; the lower-left corner for other formats).")
    p.add_argument("map", help="a Moving AI .map, a ROS .yaml, an image (.pgm/.png) or ASCII text")
    p.add_argument("--start", nargs=2, type=_finite, metavar=("X", "Y"), required=True, help="start in map-frame metres")
    p.add_argument("--goal", nargs=2, type=_finite, metavar=("X", "Y"), required=True, help="goal in map-frame metres")
    p.add_argument("--planner", default="astar", help="astar | theta | shortcut | optimal (default astar)")
    p.add_argument("--seed", type=_nonneg_int, default=0, help="seed of stochastic planners (default 0)")
    p.add_argument("--clearance", type=_nonneg_float, default=0.0, help="safety distance in metres (default 0)")
    p.add_argument("--population", type=_pos_int, default=None, help="population of metaheuristic planners")
    p.add_argument("--fe-budget", type=_pos_int, default=None, help="fitness-evaluation budget of metaheuristics")
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    p.add_argument("--plot", metavar="FILE.png", default=None, help="draw the map and the path")
    p.set_defaults(func=cmd_plan)


def cmd_plan(args) -> int:
    from ._outputs import FIGURE_EXTENSIONS, check_output
    from ._progress import busy
    from .planning import load_map, plan

    if args.plot:
        check_output(args.plot, "--plot", FIGURE_EXTENSIONS)
    with busy(f"loading {Path(args.map).name}"):
        m = load_map(args.map)
    options = {}
    if args.population is not None:
        options["population"] = args.population
    if args.fe_budget is not None:
        options["fe_budget"] = args.fe_budget
    with busy(f"planning ({args.planner})"):
        p = plan(m, tuple(args.start), tuple(args.goal), planner=args.planner, seed=args.seed,
                 clearance=args.clearance, **options)
    if args.plot:
        from .plots.paths import plot_paths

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


def _add_scen(sub) -> None:
    p = sub.add_parser("scen", help="run the rows of a Moving AI scenario file",
                       description="Run the rows of a Moving AI .scen file; report length against the file's optimum.")
    p.add_argument("scen", help="a Moving AI .scen file (its map is looked up beside it)")
    p.add_argument("--planner", default="astar")
    p.add_argument("--limit", type=_pos_int, default=None, help="run only the first K rows")
    p.add_argument("--map", default=None, help="the map file (default: the row's map name beside the .scen)")
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    p.set_defaults(func=cmd_scen)


def cmd_scen(args) -> int:
    from . import _native
    from ._progress import AFTER_S, bar, busy
    from .planning import load_map, plan

    rows = _native.load_scen(args.scen)
    if args.limit is not None:
        rows = rows[: args.limit]
    if not rows:
        raise BadInput(f"{args.scen}: no scenario rows")
    scen_dir = Path(args.scen).resolve().parent
    maps = {}
    out = []
    progress = bar(len(rows), f"{Path(args.scen).name} ({args.planner})", unit="row", delay=AFTER_S)
    for r in rows:
        progress.update(1)
        map_path = Path(args.map) if args.map else scen_dir / Path(r["map"]).name
        key = str(map_path)
        if key not in maps:
            with busy(f"loading {map_path.name}"):
                maps[key] = load_map(map_path)
        ox, oy = maps[key].origin  # the row's cells, in the map's frame
        start, goal = (r["start"][0] + ox, r["start"][1] + oy), (r["goal"][0] + ox, r["goal"][1] + oy)
        p = plan(maps[key], start, goal, planner=args.planner)
        opt = r["optimal_length"]
        out.append({"line": r["line"], "bucket": r["bucket"], "start": start, "goal": goal,
                    "status": p.status, "length_m": p.length_m if p.ok else None, "optimum_m": opt,
                    "ratio": (p.length_m / opt) if (p.ok and opt > 0) else None, "wall_ms": p.wall_ms})
    progress.close()
    ok = [o for o in out if o["status"] == "ok"]
    ratios = [o["ratio"] for o in ok if o["ratio"] is not None]
    total = {"rows": len(out), "ok": len(ok), "planner": args.planner,
             "mean_ratio": (sum(ratios) / len(ratios)) if ratios else None,
             "max_abs_diff_m": max((abs(o["length_m"] - o["optimum_m"]) for o in ok), default=None),
             "total_ms": sum(o["wall_ms"] for o in out)}
    if args.json:
        print(json.dumps({"rows": out, "total": total}))
    else:
        print(f"{'line':>5} {'bucket':>6} {'status':>8} {'length':>12} {'optimum':>12} {'ratio':>8} {'ms':>9}")
        for o in out:
            ln = f"{o['length_m']:.6f}" if o["length_m"] is not None else "—"
            ra = f"{o['ratio']:.5f}" if o["ratio"] is not None else "—"
            print(f"{o['line']:>5} {o['bucket']:>6} {o['status']:>8} {ln:>12} {o['optimum_m']:>12.6f} {ra:>8} "
                  f"{o['wall_ms']:>9.3f}")
        mr = f"{total['mean_ratio']:.5f}" if total["mean_ratio"] is not None else "—"
        md = f"{total['max_abs_diff_m']:.2e}" if total["max_abs_diff_m"] is not None else "—"
        print(f"total: {total['ok']}/{total['rows']} ok, mean length/optimum {mr}, max |length − optimum| {md} m, "
              f"{total['total_ms']:.1f} ms")
    return EXIT_OK if len(ok) == len(out) else EXIT_NO_PATH


def _add_experiment(sub) -> None:
    from .experiments import SUITES

    p = sub.add_parser("experiment", help="run an experiment suite",
                       description="Run (or resume) an experiment suite: " + ", ".join(
                           f"{n} ({s.description})" for n, s in SUITES.items()) + f"; {PAPER} runs "
                       + ", ".join(PAPER_SUITES) + " in turn and writes paper.md")
    p.add_argument("name", help="suite: " + " | ".join([*SUITES, PAPER]))
    p.add_argument("--runs", type=_pos_int, default=None, help="trials per configuration (default: the suite's)")
    p.add_argument("--seed", type=_nonneg_int, default=0, help="master seed (default 0)")
    p.add_argument("--out", default="results", help="output folder (default ./results)")
    p.add_argument("--jobs", type=_pos_int, default=None, help="parallel trials (default: all cores)")
    p.add_argument("--fresh", action="store_true", help="discard an earlier run in the folder and start afresh")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--trace", action="store_true", help="also write each trial's trace (suites that support it)")
    p.add_argument("--dask", default=None, metavar="ADDRESS",
                   help="run the trials on a Dask cluster: a scheduler address (tcp://host:8786) or 'local' "
                        "(a LocalCluster of --jobs workers); pip install \"manoa[dask]\"")
    p.add_argument("--scenes", default=None,
                   help="comma-separated subset of a suite's scenes (fleet); a later run without it adds the rest")
    p.set_defaults(func=cmd_experiment)


def cmd_experiment(args) -> int:
    from .experiments import SUITES
    from .experiments.runner import run_suite

    if args.name != PAPER and args.name not in SUITES:
        raise BadInput(f"experiment: unknown suite {args.name!r} (known: {', '.join(SUITES)}, {PAPER})")
    names = PAPER_SUITES if args.name == PAPER else [args.name]
    for name in names:
        opts: Dict[str, Any] = {}
        if args.trace:
            opts["trace"] = True
        if args.scenes:
            opts["scenes"] = [x.strip() for x in args.scenes.split(",") if x.strip()]
        summary = run_suite(SUITES[name], Path(args.out), runs=args.runs, seed=args.seed, jobs=args.jobs,
                            fresh=args.fresh, progress=not args.no_progress, options=opts or None,
                            dask=args.dask)
        if summary["interrupted"]:
            print(f"interrupted: {summary['completed']}/{summary['trials']} trials kept in {summary['folder']}/runs.csv; "
                  f"run the same command again to finish", file=sys.stderr)
            return EXIT_INTERRUPTED
        print(f"{summary['suite']}: {summary['completed']}/{summary['trials']} trials "
              f"({summary['ran_now']} run now, {summary['wall_s']} s) in {summary['folder']}")
        for o in summary["outputs"]:
            print(f"  {o}")
    if args.name == PAPER:
        print(f"  {_write_paper_summary(Path(args.out))}")
    return EXIT_OK


#: ``manoa experiment paper``: the paper's experiment sets, in order.
PAPER = "paper"
PAPER_SUITES = ["table2", "table3", "table4", "fig6"]
_PAPER_TITLES = {"table2": "Experiment 1 — global planning (Table 2, Figure 3)",
                 "table3": "Experiment 2 — local planning among moving obstacles (Table 3, Figure 4)",
                 "table4": "Experiment 3 — the fusion (Table 4, Figure 5)",
                 "fig6": "Experiment 4 — several robots by priority (Figure 6)"}


#: The further tables of each experiment that ``paper.md`` carries after its main one (with their notes).
_PAPER_EXTRA = {"table2": ["budget", "ablation"], "table3": ["ablation"], "table4": ["conditions"], "fig6": []}


def _write_paper_summary(out: Path) -> Path:
    """``OUT/paper.md``: each experiment's table with its notes, then its ablation and control tables, in the
    paper's order."""
    parts = ["# The paper's experiments, reproduced by `manoa experiment paper`\n",
             "The paper's methods (MANOA, IDWA, and its stacks) and ours (MANOA+, IDWA+) side by side, with the "
             "controls that separate them; see the README's \"The paper's methods and ours\".\n"]
    for name in PAPER_SUITES:
        table = out / name / "table.md"
        body = table.read_text(encoding="utf-8").split("\n", 1)[-1] if table.exists() else "(not run)\n"
        parts.append(f"## {_PAPER_TITLES[name]}\n\nFolder `{name}/` (runs, figures, manifest).\n{body}")
        for stem in _PAPER_EXTRA[name]:
            extra = out / name / f"{stem}.md"
            if extra.exists():
                text = extra.read_text(encoding="utf-8")
                title, _, rest = text.partition("\n")
                parts.append(f"### {title.lstrip('# ').strip()}\n{rest}")
    p = out / "paper.md"
    p.write_text("\n".join(parts), encoding="utf-8")
    return p


def _add_replay(sub) -> None:
    p = sub.add_parser("replay", help="write a self-contained HTML replay of a trace",
                       description="Write an HTML page that replays a trace (JSON lines from `manoa simulate "
                                   "--trace` or `manoa experiment ... --trace`): map, obstacles, robots, trails, "
                                   "guides, play/pause, slider, speed. No network needed to view it.")
    p.add_argument("trace", help="a trace file (.jsonl)")
    p.add_argument("--out", default=None, help="output .html (default: the trace's name with .html)")
    p.add_argument("--title", default=None, help="page title")
    p.set_defaults(func=cmd_replay)


def cmd_replay(args) -> int:
    from .replay import write_replay

    src = Path(args.trace)
    if not src.is_file():
        raise BadInput(f"{src}: no such trace file")
    out = Path(args.out) if args.out else src.with_suffix(".html")
    from ._outputs import check_output

    check_output(out, "--out", (".html", ".htm"))
    try:
        p = write_replay(src, out, title=args.title)
    except Error as e:
        raise BadInput(f"{src}: {e}") from None
    except (ValueError, KeyError, IndexError, TypeError) as e:  # malformed JSON the Rust reader let through
        raise BadInput(f"{src}: not a manoa trace ({type(e).__name__}: {e})") from None
    print(f"wrote {p}")
    return EXIT_OK


def _add_demo(sub) -> None:
    p = sub.add_parser("demo", help="run the best manoa can do so far and write figures and a summary",
                       description="Run manoa's showcase: figures and a summary into a folder.")
    p.add_argument("--out", default="manoa-demo", help="output folder (default ./manoa-demo)")
    p.add_argument("--seed", type=_nonneg_int, default=0)
    p.set_defaults(func=cmd_demo)


def cmd_demo(args) -> int:
    from .demo import run_demo

    folder = run_demo(Path(args.out), seed=args.seed).resolve()
    print(f"demo written to {folder} (open {folder / 'summary.md'})")
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    parser = _Parser(prog="manoa", description="manoa: fast multi-robot path planning (MANOA, A*, Theta*, "
                                                "exact optima, DWA/IDWA).")
    parser.add_argument("--version", action="version", version=f"manoa {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    _add_plan(sub)
    _add_scen(sub)
    _add_experiment(sub)
    _add_demo(sub)
    _add_replay(sub)
    from .cli_optimize import add_optimize
    add_optimize(sub)
    from .cli_simulate import add_simulate
    add_simulate(sub)
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Entry point of the ``manoa`` command; returns (and exits with) the status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        code = args.func(args)
    except (BadInput, Error) as e:
        from ._numbers import tidy  # computed floats in messages: 6 significant digits, no float noise

        print(f"manoa: error: {tidy(str(e))}", file=sys.stderr)
        code = EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("manoa: interrupted", file=sys.stderr)
        code = EXIT_INTERRUPTED
    except BrokenPipeError:
        code = EXIT_OK
    except OSError as e:  # e.g. an output folder that cannot be written
        where = e.filename if e.filename else ""
        print(f"manoa: error: {where}{': ' if where else ''}{e.strerror or e}", file=sys.stderr)
        code = EXIT_BAD_INPUT
    except BaseException as e:  # noqa: B036 - a Rust panic arrives as PanicException, a BaseException
        if type(e).__name__ != "PanicException":
            raise
        print(f"manoa: internal error (a bug, please report it): {str(e).splitlines()[0] if str(e) else e!r}",
              file=sys.stderr)
        code = 70
    return code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
