"""``manoa scen FILE.scen``: the rows of a Moving AI scenario file against their optima."""

from __future__ import annotations

import json
from pathlib import Path

from ._args import EXIT_NO_PATH, EXIT_OK, BadInput, _pos_int
from .plan import planner_help


def add_scen(sub) -> None:
    """Registers the ``scen`` sub-command on ``sub``."""
    p = sub.add_parser("scen", help="run the rows of a Moving AI scenario file",
                       description="Run the rows of a Moving AI .scen file; report length against the file's optimum.")
    p.add_argument("scen", help="a Moving AI .scen file (its map is looked up beside it)")
    p.add_argument("--planner", default="astar", help=planner_help())
    p.add_argument("--limit", type=_pos_int, default=None, help="run only the first K rows")
    p.add_argument("--map", default=None, help="the map file (default: the row's map name beside the .scen)")
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    p.set_defaults(func=cmd_scen)


def cmd_scen(args) -> int:
    """Runs ``manoa scen``; returns the exit status."""
    from .. import _native
    from .._progress import AFTER_S, bar, busy
    from ..planning import load_map, plan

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
