"""Convergence curves: mean best fitness against FEs (Figure 3's fitness curves)."""

from __future__ import annotations

from pathlib import Path
from typing import Dict, Sequence

import numpy as np

from . import pyplot


def mean_curve(curves: Sequence[np.ndarray], grid: np.ndarray) -> np.ndarray:
    """The mean over ``curves`` (each a ``(K, 2)`` array of FEs and best fitness) of the best
    fitness reached at each FE count of ``grid`` (step interpolation; NaN before a curve starts)."""
    vals = []
    for c in curves:
        c = np.asarray(c, dtype=float).reshape(-1, 2)
        if len(c) == 0:
            continue
        idx = np.searchsorted(c[:, 0], grid, side="right") - 1
        v = np.where(idx >= 0, c[np.clip(idx, 0, None), 1], np.nan)
        vals.append(v)
    if not vals:
        return np.full(len(grid), np.nan)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", category=RuntimeWarning)
        return np.nanmean(np.vstack(vals), axis=0)


def plot_convergence(curves: Dict[str, Sequence[np.ndarray]], out: str, title: str = "",
                     points: int = 200) -> Path:
    """Saves the mean convergence curve of each label (``{label: [curve, ...]}``) against FEs."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    fe_max = max((float(np.asarray(c).reshape(-1, 2)[-1, 0]) for cs in curves.values() for c in cs
                  if len(np.asarray(c).reshape(-1, 2))), default=1.0)
    grid = np.linspace(0.0, fe_max, points)
    for k, (label, cs) in enumerate(curves.items()):
        y = mean_curve(cs, grid)
        ax.plot(grid, y, lw=1.6, label=f"{label} ({len(cs)} runs)", color=f"C{k % 10}")
    ax.set_xlabel("function evaluations (FEs)")
    ax.set_ylabel("mean best fitness")
    if title:
        ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", framealpha=0.85, fontsize=8)
    fig.tight_layout()
    out_path = Path(out)
    fig.savefig(out_path, dpi=120)
    plt.close(fig)
    return out_path
