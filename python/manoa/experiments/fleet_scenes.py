"""The standard fleet scenes of the field, as data: a map (a boolean array, row 0 the top row, ``True``
blocked, at a resolution) and robots (start ``[x, y, θ]``, goal ``[x, y]``, world metres).

- ``circle-N``: N robots on a circle swapping to the antipodal points (an open map; the circle's radius grows
  with N so that neighbours start 0.9 m or more apart).
- ``doorway``: a 0.2 m wall across a 12 m × 8 m room with a 1.2 m door; 4 robots on each side swap.
- ``corridor-bay``: a 1.4 m corridor, 12 m long, with one bay (1.2 m deep, 1.6 m wide) half way; 1 + 1
  head-on.
- ``corridor-2bays``: a 1.4 m corridor, 18 m long, with two bays at a third and two thirds; 2 + 2 head-on.
- ``crossing``: two 2 m corridors crossing in a 16 m × 16 m plus; 4 robots, one at each arm's end, to the
  opposite end.
- ``rooms-N`` (Experiment 4's conflict scene, suite ``fig6-conflict``; not in the ``fleet`` suite): a 22 m × 22 m
  map split by a 2 m thick cross wall into four rooms, each wall arm with a 1.2 m passage half way; N = 4 robots,
  one in each room's outer corner, or N = 8, two, each to the diagonally opposite room, so every path goes
  through two passages and every passage is shared by robots going both ways (the suite file
  ``suites/fig6-conflict.yaml`` holds the same map and robots; a test keeps them equal).
- ``warehouse-N``: the Moving AI map ``warehouse-10-20-10-2-1`` (1 m cells, read from
  ``../shared/benchmarks/movingai``), N robots from the first rows of its ``even`` scenario file whose
  starts and goals are distinct; its 1 m aisles leave 0.2 m beside a robot, so its robots keep a safety
  distance of 0.1 m (the default 0.2 m makes every move inadmissible).

Every scene is deterministic (no seed); the moving obstacles come from the trial seed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Optional, Tuple

import numpy as np

#: Robot radius of every fleet scene, m (the issue's measurements: r = 0.3 m).
ROBOT_RADIUS_M = 0.3


@dataclass
class Scene:
    """A map and the robots' starts and goals."""

    name: str
    blocked: np.ndarray  # (height, width), row 0 the top row
    resolution_m: float
    robots: List[Tuple[List[float], List[float]]] = field(default_factory=list)
    note: str = ""
    #: The robots' safety distance, m (``None``: the default, 0.2 m).
    safety_m: Optional[float] = None

    @property
    def size_m(self) -> Tuple[float, float]:
        """(width, height) in metres."""
        return self.blocked.shape[1] * self.resolution_m, self.blocked.shape[0] * self.resolution_m


def _heading(s: Tuple[float, float], g: Tuple[float, float]) -> float:
    return math.atan2(g[1] - s[1], g[0] - s[0])


def _robot(s: Tuple[float, float], g: Tuple[float, float]) -> Tuple[List[float], List[float]]:
    return [round(s[0], 6), round(s[1], 6), round(_heading(s, g), 6)], [round(g[0], 6), round(g[1], 6)]


def _empty(w_m: float, h_m: float, res: float) -> np.ndarray:
    return np.zeros((int(round(h_m / res)), int(round(w_m / res))), dtype=bool)


def _block(a: np.ndarray, res: float, x0: float, y0: float, x1: float, y1: float, value: bool = True) -> None:
    """Sets the cells whose centres lie in ``[x0, x1] × [y0, y1]`` (world metres)."""
    h, w = a.shape

    def cells(v: float) -> float:  # v / res, snapped to a whole number of cells when it is one
        c = v / res
        return round(c) if abs(c - round(c)) < 1e-6 else c

    i0, i1 = int(math.floor(cells(x0))), int(math.ceil(cells(x1)))
    j0, j1 = int(math.floor(cells(y0))), int(math.ceil(cells(y1)))
    i0, i1, j0, j1 = max(i0, 0), min(i1, w), max(j0, 0), min(j1, h)
    if i0 < i1 and j0 < j1:
        a[h - j1:h - j0, i0:i1] = value


def circle(n: int) -> Scene:
    """``circle-N``."""
    radius = max(4.0, n * 0.9 / (2 * math.pi))
    side = 2 * radius + 4.0
    res = 0.5
    side = math.ceil(side / res) * res
    c = side / 2
    robots = []
    for k in range(n):
        a = 2 * math.pi * k / n
        s = (c + radius * math.cos(a), c + radius * math.sin(a))
        g = (c - radius * math.cos(a), c - radius * math.sin(a))
        robots.append(_robot(s, g))
    return Scene(f"circle-{n}", _empty(side, side, res), res, robots, f"circle of radius {radius:.2f} m")


def doorway() -> Scene:
    """``doorway``: 4 + 4 swap through a 1.2 m door."""
    res = 0.1
    a = _empty(12.0, 8.0, res)
    _block(a, res, 5.9, 0.0, 6.1, 8.0)
    _block(a, res, 5.9, 3.4, 6.1, 4.6, value=False)  # the door, 1.2 m
    ys = [2.5, 3.5, 4.5, 5.5]
    robots = [_robot((2.0, y), (10.0, y)) for y in ys] + [_robot((10.0, y), (2.0, y)) for y in ys]
    return Scene("doorway", a, res, robots, "1.2 m door in a 0.2 m wall")


def _corridor(length: float, bays: List[float]) -> np.ndarray:
    res = 0.1
    a = np.ones((int(round(4.0 / res)), int(round(length / res))), dtype=bool)
    _block(a, res, 0.0, 1.0, length, 2.4, value=False)  # the corridor, 1.4 m
    for x in bays:
        _block(a, res, x - 0.8, 2.4, x + 0.8, 3.6, value=False)  # a bay, 1.6 m × 1.2 m
    return a


def corridor_bay() -> Scene:
    """``corridor-bay``: 1 + 1 head-on in a 1.4 m corridor with one bay."""
    a = _corridor(12.0, [6.0])
    return Scene("corridor-bay", a, 0.1, [_robot((1.0, 1.7), (11.0, 1.7)), _robot((11.0, 1.7), (1.0, 1.7))],
                 "1.4 m corridor, one bay")


def corridor_two_bays() -> Scene:
    """``corridor-2bays``: 2 + 2 head-on in a 1.4 m corridor with two bays."""
    a = _corridor(18.0, [6.0, 12.0])
    robots = [_robot((1.0, 1.7), (15.5, 1.7)), _robot((2.5, 1.7), (17.0, 1.7)),
              _robot((17.0, 1.7), (2.5, 1.7)), _robot((15.5, 1.7), (1.0, 1.7))]
    return Scene("corridor-2bays", a, 0.1, robots, "1.4 m corridor, two bays")


def crossing() -> Scene:
    """``crossing``: four robots through a crossing of two 2 m corridors."""
    res = 0.1
    a = np.ones((160, 160), dtype=bool)
    _block(a, res, 7.0, 0.0, 9.0, 16.0, value=False)
    _block(a, res, 0.0, 7.0, 16.0, 9.0, value=False)
    ends = [(8.0, 1.0), (15.0, 8.0), (8.0, 15.0), (1.0, 8.0)]
    robots = [_robot(ends[k], ends[(k + 2) % 4]) for k in range(4)]
    return Scene("crossing", a, res, robots, "two 2 m corridors crossing")


#: ``rooms-N``: the cross wall's thickness, m (a passage is a corridor this long).
WALL_M = 2.0
#: ``rooms-N``: a passage's width, m (two robots of r = 0.3 m cannot pass each other in it).
PASSAGE_M = 1.2


def rooms(n: int) -> Scene:
    """``rooms-N``: N = 4 or 8 robots across four rooms joined by 1.2 m passages (see the module docs)."""
    if n not in (4, 8):
        raise ValueError(f"rooms-{n}: 4 or 8 robots")
    res, side, c = 0.2, 22.0, 11.0
    a = _empty(side, side, res)
    half, door = WALL_M / 2, PASSAGE_M
    _block(a, res, c - half, 0.0, c + half, side)
    _block(a, res, 0.0, c - half, side, c + half)
    for mid in (c / 2, c + c / 2):  # a passage half way along each wall arm
        lo = mid - door / 2
        _block(a, res, c - half, lo, c + half, lo + door, value=False)
        _block(a, res, lo, c - half, lo + door, c + half, value=False)
    corners = [(2.0, 2.0), (side - 2.0, 2.0), (side - 2.0, side - 2.0), (2.0, side - 2.0)]
    robots = [_robot(p, corners[(k + 2) % 4]) for k, p in enumerate(corners)]
    if n == 8:  # a second robot in each room, 3 m along its wall from the first
        seconds = [(5.0, 2.0), (side - 2.0, 5.0), (side - 5.0, side - 2.0), (2.0, side - 5.0)]
        robots += [_robot(p, seconds[(k + 2) % 4]) for k, p in enumerate(seconds)]
    return Scene(f"rooms-{n}", a, res, robots, "four rooms joined by 1.2 m passages")


def movingai_dir() -> Path:
    """The Moving AI benchmark folder (``MANOA_MOVINGAI`` or ``../shared/benchmarks/movingai``)."""
    from .table2 import movingai_dir as d

    return d()


def warehouse(n: int) -> Optional[Scene]:
    """``warehouse-N``, or ``None`` when the benchmark folder is absent."""
    folder = movingai_dir()
    mp, sc = folder / "warehouse-10-20-10-2-1.map", folder / "warehouse-10-20-10-2-1-even-1.scen"
    if not (mp.exists() and sc.exists()):
        return None
    lines = mp.read_text().splitlines()
    h = int(lines[1].split()[1])
    rows = lines[4:4 + h]
    a = np.array([[c not in ".G" for c in r] for r in rows], dtype=bool)
    used, robots = set(), []
    for line in sc.read_text().splitlines()[1:]:
        f = line.split()
        if len(f) < 9:
            continue
        s = (int(f[4]) + 0.5, h - int(f[5]) - 0.5)
        g = (int(f[6]) + 0.5, h - int(f[7]) - 0.5)
        if s in used or g in used or math.dist(s, g) < 20:
            continue
        if any(math.dist(s, u) < 1.5 for u in used) or any(math.dist(g, u) < 1.5 for u in used):
            continue
        used.update([s, g])
        robots.append(_robot(s, g))
        if len(robots) == n:
            break
    # its 1 m aisles leave 0.2 m beside a 0.3 m robot: the default 0.2 m safety distance would make every
    # move inadmissible, so the robots keep 0.1 m
    return Scene(f"warehouse-{n}", a, 1.0, robots, "Moving AI warehouse-10-20-10-2-1 (1 m cells; safety 0.1 m)",
                 safety_m=0.1)


#: The suite's scenes, in table order.
SCENE_NAMES = ["circle-4", "circle-8", "circle-16", "circle-32", "circle-64", "doorway", "corridor-bay",
               "corridor-2bays", "crossing", "warehouse-8", "warehouse-16"]


def scene(name: str) -> Optional[Scene]:
    """The scene called ``name`` (``None`` for a benchmark scene whose files are absent)."""
    if name.startswith("circle-"):
        return circle(int(name.split("-")[1]))
    if name in ("rooms-4", "rooms-8"):
        return rooms(int(name.split("-")[1]))
    if name.startswith("warehouse-"):
        return warehouse(int(name.split("-")[1]))
    return {"doorway": doorway, "corridor-bay": corridor_bay, "corridor-2bays": corridor_two_bays,
            "crossing": crossing}[name]()
