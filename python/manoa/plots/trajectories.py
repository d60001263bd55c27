"""Driven paths from traces on their map (Figure 4 style): robots' paths bold, obstacles' tracks faint; axes
in metres, the legend outside the axes."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np

from . import pyplot

__all__ = ["draw_trace_map", "plot_trajectories"]


def draw_trace_map(ax, header: Dict[str, Any]) -> None:
    """Draws a trace header's raw map (rows top first, ``@`` blocked) on ``ax`` in map-frame metres
    (the header's ``map.origin`` applied)."""
    from .._frame import map_extent, trace_origin

    mp = header["map"]
    w, h, res = mp["width"], mp["height"], mp["resolution"]
    arr = np.array([[c != "." for c in row] for row in mp["rows"]], dtype=bool).reshape(h, w)
    x0, x1, y0, y1 = map_extent(w, h, res, trace_origin(header))
    ax.imshow(~arr, cmap="gray", vmin=0, vmax=1, origin="upper", extent=(x0, x1, y0, y1),
              interpolation="nearest")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")


def plot_trajectories(traces: Dict[str, Sequence[Dict[str, Any]]], out: Union[str, Path], title: str = "",
                      obstacle_tracks: bool = True, statuses: Optional[Dict[str, str]] = None,
                      guides: bool = False, per_robot: bool = False) -> Path:
    """Saves a figure of several runs on one map: ``{label: parsed trace (header first)}``.

    The first trace's map and moving obstacles are drawn (the runs of one trial share them: the
    obstacles do not react to robots); each run's robot paths are lines in their own colour, with
    a cross where a run ended in a collision. With ``guides``, each run's guide polylines (its global
    path's key nodes, from the trace header) are drawn dashed in the run's colour. With ``per_robot``,
    each robot of a run gets its own colour (for one run of several robots).

    Examples
    --------
    >>> from manoa.plots.trajectories import plot_trajectories
    >>> # plot_trajectories({"DWA": dwa_trace, "IDWA": idwa_trace}, "fig4-40.png")
    """
    from .._frame import trace_in_map_frame

    plt = pyplot()
    traces = {k: trace_in_map_frame(v) for k, v in traces.items()}
    labels = list(traces)
    first = traces[labels[0]]
    head = first[0]
    mp = head["map"]
    fig, ax = plt.subplots(figsize=(6, 6 * mp["height"] / max(mp["width"], 1) + 0.4))
    draw_trace_map(ax, head)
    if obstacle_tracks:
        longest = max((traces[k] for k in labels), key=len)
        obs = [np.asarray(s["obstacles"], dtype=float).reshape(-1, 2) for s in longest[1:]]
        if obs and obs[0].size:
            tracks = np.stack(obs)  # (steps, n, 2)
            for j in range(tracks.shape[1]):
                ax.plot(tracks[:, j, 0], tracks[:, j, 1], color="tab:gray", alpha=0.25, linewidth=0.7)
            ax.scatter(tracks[0, :, 0], tracks[0, :, 1], s=8, color="tab:gray", alpha=0.5, label="obstacles (start)")
    colours = ["tab:red", "tab:blue", "tab:green", "tab:orange", "tab:purple", "tab:brown", "tab:pink",
               "tab:olive", "tab:cyan", "tab:gray"]
    for k, label in enumerate(labels):
        tr = traces[label]
        steps = tr[1:]
        colour = (lambda i: colours[(k + i) % len(colours)]) if per_robot else (lambda i: colours[k % len(colours)])
        if guides:
            for i, g in enumerate(tr[0].get("guides") or []):
                g = np.asarray(g, dtype=float).reshape(-1, 2)
                ax.plot(g[:, 0], g[:, 1], "--", color=colour(i), linewidth=1.0, alpha=0.8)
        pos = np.array([[r[:2] for r in s["robots"]] for s in steps], dtype=float)
        for i in range(pos.shape[1]):
            act = np.array([(s.get("active") or [True] * pos.shape[1])[i] for s in steps], dtype=bool)
            p = pos[act, i, :]
            lab = f"{label} ({(statuses or {}).get(label)})" if statuses and label in statuses else label
            ax.plot(p[:, 0], p[:, 1], color=colour(i), linewidth=1.8,
                    label=(f"{label} robot {i}" if per_robot else lab) if (per_robot or i == 0) else None)
            status = (statuses or {}).get(label)
            if status == "collision" and len(p):
                ax.plot(p[-1, 0], p[-1, 1], "x", color=colour(i), markersize=9, mew=2)
    for g in head.get("goals") or []:
        ax.plot(g[0], g[1], "*", color="gold", markersize=14, markeredgecolor="k")
    if steps:
        s0 = np.asarray(first[1]["robots"], dtype=float)
        ax.plot(s0[:, 0], s0[:, 1], "o", color="k", markersize=6)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    # outside the axes, on the right: never over a path, a block or an obstacle
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=8)
    if title:
        ax.set_title(title)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return out
