"""The ``manoa`` command line.

Exit status: 0 success, 1 an outcome without success (``no_path``), 2 bad input (a one-line message
on stderr naming the file and line, the option or the value), 130 interrupted.

Each command is a module of this package (``plan``, ``scen``, ``experiment``, ``demo``, ``replay``,
``optimize``, ``simulate``) with ``add_NAME(sub)`` registering its parser and ``cmd_NAME(args)`` running it; what
they share (exit statuses, :class:`BadInput`, argument types) is in ``_args``, which imports none of them.
"""

from __future__ import annotations

import argparse
import sys
from typing import Optional, Sequence

from ..exceptions import Error
from ._args import (EXIT_BAD_INPUT, EXIT_INTERRUPTED, EXIT_NO_PATH, EXIT_OK, BadInput, _finite, _nonneg_float,
                    _nonneg_int, _Parser, _pos_int)

__all__ = ["EXIT_BAD_INPUT", "EXIT_INTERRUPTED", "EXIT_NO_PATH", "EXIT_OK", "BadInput", "build_parser", "main",
           "_finite", "_nonneg_float", "_nonneg_int", "_pos_int"]


def build_parser() -> argparse.ArgumentParser:
    """The ``manoa`` parser with every command's sub-parser."""
    from .. import __version__

    parser = _Parser(prog="manoa", description="manoa: fast multi-robot path planning (MANOA, A*, Theta*, "
                                                "exact optima, DWA/IDWA).")
    parser.add_argument("--version", action="version", version=f"manoa {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    from .demo import add_demo
    from .experiment import add_experiment
    from .optimize import add_optimize
    from .plan import add_plan
    from .replay import add_replay
    from .scen import add_scen
    from .simulate import add_simulate

    for add in (add_plan, add_scen, add_experiment, add_demo, add_replay, add_optimize, add_simulate):
        add(sub)
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Entry point of the ``manoa`` command; returns (and exits with) the status."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        code = args.func(args)
    except (BadInput, Error) as e:
        from .._numbers import tidy  # computed floats in messages: 6 significant digits, no float noise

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
