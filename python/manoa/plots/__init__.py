"""Figures (matplotlib, imported lazily; the Agg backend unless one is already chosen)."""


def pyplot():
    """matplotlib.pyplot with a non-interactive backend when none has been selected."""
    import matplotlib

    if matplotlib.get_backend().lower() not in ("agg",) and not _interactive_requested():
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _interactive_requested() -> bool:
    import os

    return bool(os.environ.get("MPLBACKEND"))
