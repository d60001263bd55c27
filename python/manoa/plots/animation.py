"""Animation of a run from its trace: GIF through Pillow, MP4 where ffmpeg exists.

The static part (map, axes, labels) is drawn once and each frame only redraws the moving artists on a
copy of it (blitting), about ten times faster than redrawing the whole figure; a progress bar shows on a
terminal (stderr).
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Sequence, Union

import numpy as np

from . import pyplot
from .. import _progress
from .._atomic import atomic_path

__all__ = ["animate_trace", "check_animation_target"]


def check_animation_target(path: Union[str, os.PathLike]) -> str:
    """The writer for ``path`` (``"pillow"`` for .gif, ``"ffmpeg"`` for .mp4); raises ``ValueError``
    for another extension, or for .mp4 without ffmpeg on the PATH."""
    ext = Path(path).suffix.lower()
    if ext == ".gif":
        return "pillow"
    if ext == ".mp4":
        if shutil.which("ffmpeg") is None:
            raise ValueError("MP4 needs ffmpeg, which is not on the PATH; write a .gif instead")
        return "ffmpeg"
    raise ValueError(f"unsupported animation format {ext or '(none)'!r}: use .gif (or .mp4 with ffmpeg)")


def _frames(n_steps: int, max_frames: int) -> List[int]:
    if n_steps <= max_frames:
        return list(range(n_steps))
    idx = np.linspace(0, n_steps - 1, max_frames).round().astype(int)
    return sorted(set(idx.tolist()))


def animate_trace(trace: Union[Sequence[str], Sequence[Dict[str, Any]], str, os.PathLike],
                  out: Union[str, os.PathLike], fps: int = 10, max_frames: int = 150, title: str = "") -> Path:
    """Writes an animation of a run (robots as discs with heading, obstacles as discs, driven paths).

    Parameters
    ----------
    trace : the trace as JSON lines, parsed objects, or a ``.jsonl`` file path.
    out : ``.gif`` (matplotlib + Pillow) or ``.mp4`` (needs ffmpeg).
    fps : frames per second.
    max_frames : long runs are subsampled evenly to at most this many frames (the last step kept).

    The file is written to a temporary name and renamed, so a failure leaves nothing behind.

    Examples
    --------
    >>> import manoa
    >>> r = manoa.simulate("examples/scenarios/idwa-20.yaml", trace=True)   # doctest: +SKIP
    >>> animate_trace(r.trace_lines, "run.gif")                               # doctest: +SKIP
    """
    from matplotlib.patches import Circle

    from ..simulate import read_trace
    from .trajectories import draw_trace_map

    writer_name = check_animation_target(out)
    if isinstance(trace, (str, os.PathLike)):
        objs = read_trace(trace)
    else:
        items = list(trace)
        objs = [__import__("json").loads(x) if isinstance(x, str) else x for x in items]
    from .._frame import trace_in_map_frame

    objs = trace_in_map_frame(objs)  # drawn in the map frame (the header's origin applied)
    head, steps = objs[0], objs[1:]
    if not steps:
        raise ValueError("the trace has no steps")
    plt = pyplot()
    mp = head["map"]
    fig, ax = plt.subplots(figsize=(5, 5 * mp["height"] / max(mp["width"], 1) + 0.3))
    draw_trace_map(ax, head)
    rr = head["robot_radius_m"]
    orad = head["obstacle_radius_m"]
    n = len(steps[0]["robots"])
    m = len(steps[0]["obstacles"])
    rad = lambda v, i: float(v[i]) if isinstance(v, list) else float(v)  # noqa: E731
    colours = ["tab:blue", "tab:red", "tab:green", "tab:orange", "tab:purple"]
    robots = [ax.add_patch(Circle((0, 0), rad(rr, i), color=colours[i % 5], zorder=3)) for i in range(n)]
    headings = [ax.plot([], [], color="k", linewidth=1.2, zorder=4)[0] for _ in range(n)]
    paths = [ax.plot([], [], color=colours[i % 5], linewidth=1.0, zorder=2)[0] for i in range(n)]
    obstacles = [ax.add_patch(Circle((0, 0), rad(orad, j), color="tab:gray", alpha=0.7, zorder=2)) for j in range(m)]
    for g in head.get("goals") or []:
        ax.plot(g[0], g[1], "*", color="gold", markersize=12, markeredgecolor="k", zorder=5)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    label = ax.set_title(title)
    pos = np.array([[r[:3] for r in s["robots"]] for s in steps], dtype=float)

    def draw(k: int):
        s = steps[k]
        for i in range(n):
            x, y, th = pos[k, i]
            robots[i].center = (x, y)
            r = rad(rr, i)
            headings[i].set_data([x, x + 1.5 * r * np.cos(th)], [y, y + 1.5 * r * np.sin(th)])
            paths[i].set_data(pos[: k + 1, i, 0], pos[: k + 1, i, 1])
        for j, o in enumerate(s["obstacles"]):
            obstacles[j].center = (o[0], o[1])
        label.set_text(f"{title}  t = {s['t']:.1f} s" if title else f"t = {s['t']:.1f} s")
        return robots + headings + paths + obstacles

    frames = _frames(len(steps), max_frames)
    moving = robots + headings + paths + obstacles + [label]
    for a in moving:
        a.set_animated(True)
    label.set_text(f"{title}  t = {steps[-1]['t']:.1f} s" if title else f"t = {steps[-1]['t']:.1f} s")
    fig.tight_layout()
    out = Path(out)
    try:
        with atomic_path(out, suffix=out.suffix) as tmp:
            _write(fig, moving, draw, frames, tmp, writer_name, fps)
    finally:
        plt.close(fig)
    return out


def _write(fig, moving: list, draw, frames: List[int], path, writer_name: str, fps: int) -> None:
    """Renders ``frames`` (blitting ``moving`` over the static figure) into ``path`` (GIF or MP4)."""
    fig.set_dpi(80)
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    with _progress.bar(len(frames), desc="animation", unit="frame") as bar:
        def images():
            for k in frames:
                canvas.restore_region(background)
                draw(k)
                for a in moving:
                    fig.draw_artist(a)
                yield np.asarray(canvas.buffer_rgba())[..., :3].copy()
                bar.update(1)

        if writer_name == "pillow":
            from PIL import Image

            pics = [Image.fromarray(a).quantize(colors=64, method=Image.Quantize.MEDIANCUT) for a in images()]
            pics[0].save(path, format="GIF", save_all=True, append_images=pics[1:], duration=round(1000 / fps),
                         loop=0)
        else:
            _write_mp4(fig, moving, draw, frames, path, fps, bar)


def _write_mp4(fig, moving: list, draw, frames: List[int], path, fps: int, bar) -> None:
    """Writes ``frames`` to ``path`` through ffmpeg (matplotlib's writer; whole frames, no blitting)."""
    from matplotlib.animation import FFMpegWriter

    for a in moving:
        a.set_animated(False)
    w = FFMpegWriter(fps=fps)
    with w.saving(fig, str(path), dpi=80):
        for k in frames:
            draw(k)
            w.grab_frame()
            bar.update(1)
