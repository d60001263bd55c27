"""``manoa simulate SCENARIO.yaml``: run one scenario; summary or JSON, trace, animation.

Exit status: 0 every robot reached its goal, 1 some robot collided or timed out (outcomes, not
errors), 2 bad input (one line naming the file, the line and the key).
"""

from __future__ import annotations

import json
from pathlib import Path


def add_simulate(sub) -> None:
    """Registers the ``simulate`` sub-command on ``sub`` (an argparse sub-parsers object)."""
    from ._args import _nonneg_int

    p = sub.add_parser("simulate", help="run a YAML scenario with DWA/IDWA among moving obstacles",
                       description="Run a YAML scenario (map, robots, moving obstacles, planner). Exit 0 if "
                                   "every robot reached its goal, 1 otherwise, 2 on bad input.")
    p.add_argument("scenario", help="a YAML scenario file (see examples/scenarios)")
    p.add_argument("--seed", type=_nonneg_int, default=None, help="obstacle seed (default: the scenario's)")
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    p.add_argument("--trace", metavar="FILE.jsonl", default=None, help="write the trace (JSON lines)")
    p.add_argument("--html", metavar="FILE.html", default=None, help="write a self-contained HTML replay")
    p.add_argument("--gif", metavar="FILE.gif", default=None,
                   help="write an animation (.gif; .mp4 where ffmpeg exists)")
    p.set_defaults(func=cmd_simulate)


def cmd_simulate(args) -> int:
    """Runs ``manoa simulate``; returns the exit status."""
    from .._outputs import check_output
    from .._progress import busy
    from ._args import EXIT_NO_PATH, EXIT_OK, BadInput
    from ..plots.animation import check_animation_target
    from ..scenario import load_scenario
    from ..simulate import simulate

    if args.gif:
        check_output(args.gif, "--gif", (".gif", ".mp4"))
        try:
            check_animation_target(args.gif)
        except ValueError as e:
            raise BadInput(f"--gif {args.gif}: {e}") from None
    if args.html:
        check_output(args.html, "--html", (".html", ".htm"))
    if args.trace:
        check_output(args.trace, "--trace")
    with busy(f"loading {Path(args.scenario).name}"):
        scenario = load_scenario(args.scenario)
    with busy(f"simulating {Path(args.scenario).name}"):
        res = simulate(scenario, seed=args.seed, trace=bool(args.trace or args.gif or args.html))
    outputs = []
    if args.trace:
        outputs.append(str(res.write_trace(args.trace)))
    if args.html:
        from ..replay import write_replay

        outputs.append(str(write_replay(res.trace_lines, args.html, title=f"{Path(args.scenario).name} "
                                                                          f"({res.planner}, seed {res.seed})")))
    if args.gif:
        from ..plots.animation import animate_trace

        outputs.append(str(animate_trace(res.trace_lines, args.gif, title=f"{Path(args.scenario).name} "
                                                                         f"({res.planner}, seed {res.seed})")))
    if args.json:
        d = res.to_dict()
        d["scenario"] = str(args.scenario)
        if outputs:
            d["outputs"] = outputs
        print(json.dumps(d))
    else:
        print(f"{Path(args.scenario).name}: {res.planner}, seed {res.seed}, {res.steps} steps ({res.time_s:.1f} s)")
        for i, r in enumerate(res.robots):
            print(f"  robot {i}: {r.status}, moving time {r.moving_time_s:.1f} s, length {r.path_length_m:.3f} m, "
                  f"smoothness {r.smoothness:.3f} rad/m, min clearance {r.min_clearance_m:.3f} m")
        for o in outputs:
            print(f"  wrote {o}")
    return EXIT_OK if res.all_reached else EXIT_NO_PATH
