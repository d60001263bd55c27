"""Progress on a terminal: tqdm on stderr, only when stderr is a terminal (silent in pipes, logs and tests).

``bar`` counts known work (frames, stages); ``busy`` shows the elapsed time of one long call (a native
simulation or plan that releases the GIL) once it has taken more than a second.
"""

from __future__ import annotations

import contextlib
import sys
import threading
from typing import Any, Iterator, Optional

__all__ = ["enabled", "bar", "busy", "AFTER_S"]

#: Seconds a call runs before ``busy`` shows it (and ``bar(..., delay=AFTER_S)`` appears).
AFTER_S = 1.0


def enabled() -> bool:
    """Whether progress is shown: stderr is a terminal."""
    try:
        return bool(sys.stderr.isatty())
    except (AttributeError, ValueError):  # replaced or closed stderr
        return False


class _Silent:
    """A stand-in for a tqdm bar that does nothing."""

    def update(self, n: int = 1) -> None:
        """Does nothing."""

    def set_postfix_str(self, s: str = "", refresh: bool = True) -> None:
        """Does nothing."""

    def close(self) -> None:
        """Does nothing."""

    def __enter__(self) -> "_Silent":
        return self

    def __exit__(self, *exc: Any) -> None:
        return None


def bar(total: int, desc: str, unit: str = "it", delay: float = 0.0) -> Any:
    """A tqdm bar of ``total`` units on stderr when it is a terminal, else a silent stand-in with the
    same ``update`` / ``set_postfix_str`` / ``close`` methods (and usable as a context manager). With
    ``delay`` the bar appears only once it has run that many seconds."""
    if not enabled():
        return _Silent()
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False, dynamic_ncols=True, delay=delay)


@contextlib.contextmanager
def busy(desc: str, after_s: Optional[float] = None) -> Iterator[None]:
    """While the body runs, shows ``desc: <elapsed>`` on a terminal once it has run longer than
    ``after_s`` seconds (default :data:`AFTER_S`; the body must release the GIL for the clock to tick, as
    manoa's native calls do)."""
    if after_s is None:
        after_s = AFTER_S
    if not enabled():
        yield
        return
    done = threading.Event()

    def tick() -> None:
        if done.wait(after_s):
            return
        from tqdm import tqdm

        with tqdm(total=None, desc=desc, file=sys.stderr, leave=False, bar_format="{desc}: {elapsed}") as t:
            while not done.wait(0.25):
                t.refresh()

    th = threading.Thread(target=tick, daemon=True)
    th.start()
    try:
        yield
    finally:
        done.set()
        th.join(timeout=2.0)
