"""Checks of the CLI's output files before any work is done: a supported extension and a directory that
exists and can be written; a bad one is one line naming the option, the file and what is supported (exit 2)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Sequence, Union

__all__ = ["FIGURE_EXTENSIONS", "check_output"]

#: Figure formats ``--plot`` writes (those of matplotlib's Agg-based canvas).
FIGURE_EXTENSIONS = (".png", ".pdf", ".svg", ".jpg", ".jpeg", ".webp", ".tif", ".tiff", ".eps", ".ps")


def check_output(path: Union[str, os.PathLike], option: str, extensions: Sequence[str] = ()) -> Path:
    """``path`` as a ``Path`` if it ends in one of ``extensions`` (any, when empty) and its directory exists
    and is writable; else raises the CLI's ``BadInput``: ``--plot x.xyz: unsupported extension '.xyz'
    (supported: .png, .pdf, …)``."""
    from .cli._args import BadInput

    p = Path(path)
    ext = p.suffix.lower()
    if extensions and ext not in extensions:
        raise BadInput(f"{option} {path}: unsupported extension {ext or '(none)'!r} "
                       f"(supported: {', '.join(extensions)})")
    parent = p.parent
    if p.is_dir():
        raise BadInput(f"{option} {path}: is a directory")
    if not parent.is_dir():
        raise BadInput(f"{option} {path}: no such directory {str(parent)!r}")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise BadInput(f"{option} {path}: directory {str(parent)!r} is not writable")
    return p
