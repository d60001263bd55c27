"""``manoa replay TRACE.jsonl``: a self-contained HTML replay of a trace."""

from __future__ import annotations

from pathlib import Path

from ..exceptions import Error
from ._args import EXIT_OK, BadInput


def add_replay(sub) -> None:
    """Registers the ``replay`` sub-command on ``sub``."""
    p = sub.add_parser("replay", help="write a self-contained HTML replay of a trace",
                       description="Write an HTML page that replays a trace (JSON lines from `manoa simulate "
                                   "--trace` or `manoa experiment ... --trace`): map, obstacles, robots, trails, "
                                   "guides, play/pause, slider, speed. No network needed to view it.")
    p.add_argument("trace", help="a trace file (.jsonl)")
    p.add_argument("--out", default=None, help="output .html (default: the trace's name with .html)")
    p.add_argument("--title", default=None, help="page title")
    p.set_defaults(func=cmd_replay)


def cmd_replay(args) -> int:
    """Runs ``manoa replay``; returns the exit status."""
    from ..replay import write_replay

    src = Path(args.trace)
    if not src.is_file():
        raise BadInput(f"{src}: no such trace file")
    out = Path(args.out) if args.out else src.with_suffix(".html")
    from .._outputs import check_output

    check_output(out, "--out", (".html", ".htm"))
    try:
        p = write_replay(src, out, title=args.title)
    except Error as e:
        raise BadInput(f"{src}: {e}") from None
    except (ValueError, KeyError, IndexError, TypeError) as e:  # malformed JSON the Rust reader let through
        raise BadInput(f"{src}: not a manoa trace ({type(e).__name__}: {e})") from None
    print(f"wrote {p}")
    return EXIT_OK
