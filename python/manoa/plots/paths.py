"""Maps with paths drawn on them (Figure 3 style)."""

from __future__ import annotations

from pathlib import Path
from typing import Dict, Optional, Sequence

import numpy as np

from . import pyplot


def draw_map(ax, grid) -> None:
    """Draws ``grid`` (a ``manoa.GridMap``) on ``ax`` in map-frame metres (its ``origin`` applied):
    blocked cells black."""
    from .._frame import map_extent

    arr = grid.to_array()
    w, h, res = grid.width, grid.height, grid.resolution
    x0, x1, y0, y1 = map_extent(w, h, res, grid.origin)
    ax.imshow(~arr, cmap="gray", vmin=0, vmax=1, origin="upper", extent=(x0, x1, y0, y1),
              interpolation="nearest")
    if max(w, h) <= 60:
        ax.set_xticks(x0 + np.arange(0, w * res + 1e-9, res), minor=True)
        ax.set_yticks(y0 + np.arange(0, h * res + 1e-9, res), minor=True)
        ax.grid(which="minor", color="0.8", linewidth=0.3)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")


def plot_paths(grid, plans: Dict[str, object], out: str, start: Optional[Sequence[float]] = None,
               goal: Optional[Sequence[float]] = None, title: str = "") -> Path:
    """Saves a figure of ``grid`` with one line per plan (``{label: Plan or (N, 2) array}``)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 6 * grid.height / max(grid.width, 1) + 0.4))
    draw_map(ax, grid)
    for k, (label, p) in enumerate(plans.items()):
        path = getattr(p, "path", p)
        path = np.asarray(path, dtype=float).reshape(-1, 2)
        if len(path) == 0:
            continue
        length = getattr(p, "length_m", None)
        lab = f"{label} ({length:.2f} m)" if isinstance(length, float) and length == length else label
        ax.plot(path[:, 0], path[:, 1], "-o", ms=2.5, lw=1.6, label=lab, color=f"C{k % 10}")
    if start is not None:
        ax.plot([start[0]], [start[1]], "s", color="tab:green", ms=8, label="start")
    if goal is not None:
        ax.plot([goal[0]], [goal[1]], "*", color="tab:red", ms=12, label="goal")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    if title:
        ax.set_title(title)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.tight_layout()
    out_path = Path(out)
    fig.savefig(out_path, dpi=120)
    plt.close(fig)
    return out_path
