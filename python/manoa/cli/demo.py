"""``manoa demo``: the showcase, figures and a summary into a folder."""

from __future__ import annotations

from pathlib import Path

from ._args import EXIT_OK, _nonneg_int


def add_demo(sub) -> None:
    """Registers the ``demo`` sub-command on ``sub``."""
    p = sub.add_parser("demo", help="run the best manoa can do so far and write figures and a summary",
                       description="Run manoa's showcase: figures and a summary into a folder.")
    p.add_argument("--out", default="manoa-demo", help="output folder (default ./manoa-demo)")
    p.add_argument("--seed", type=_nonneg_int, default=0)
    p.set_defaults(func=cmd_demo)


def cmd_demo(args) -> int:
    """Runs ``manoa demo``; returns the exit status."""
    from ..demo import run_demo

    folder = run_demo(Path(args.out), seed=args.seed).resolve()
    print(f"demo written to {folder} (open {folder / 'summary.md'})")
    return EXIT_OK
