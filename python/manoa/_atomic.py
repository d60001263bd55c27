"""Atomic file output: write to a temporary name beside the target, then rename.

A failed or interrupted write leaves nothing at the target (and removes the temporary file), so no
half-written file can pass for a result.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path
from typing import Iterator, Union


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: Read once at import (``os.umask`` can only be read by setting it).
_UMASK = _umask()


@contextlib.contextmanager
def atomic_path(target: Union[str, "os.PathLike[str]"], suffix: str = ".tmp") -> Iterator[str]:
    """Yields a temporary path beside ``target``; renames it onto ``target`` when the block succeeds."""
    out = Path(target)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=suffix, dir=out.parent)
    os.close(fd)
    try:
        yield tmp
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600; a result file gets the usual permissions
        os.replace(tmp, out)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
