"""The ``optimize`` command's former module path; the command lives in :mod:`manoa.cli.optimize`."""

from .cli.optimize import MAX_COMMAND_COORDS, MAX_SEED, add_optimize, cmd_optimize  # noqa: F401
