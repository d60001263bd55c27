"""The ``simulate`` command's former module path; the command lives in :mod:`manoa.cli.simulate`."""

from .cli.simulate import add_simulate, cmd_simulate  # noqa: F401
