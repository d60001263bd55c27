"""Global planning from Python: ``manoa.plan(map, start, goal, planner=..., **options)``."""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import GridMap
from .exceptions import ParameterError

MapLike = Union[GridMap, str, "os.PathLike[str]"]


@dataclass(frozen=True)
class Plan:
    """The outcome of one global plan. ``status`` is ``"ok"`` or ``"no_path"`` (an outcome, not an error).

    Attributes
    ----------
    planner : the planner's name.
    status : ``"ok"`` or ``"no_path"``.
    path : an ``(N, 2)`` float array of map-frame points in metres, start first, goal last (``(0, 2)`` for no path).
    length_m : path length in metres (``nan`` for no path).
    nodes, turns : number of path points, and of interior points where the heading changes.
    smoothness : total absolute heading change per metre of path (rad/m).
    wall_ms : planning time in milliseconds.
    seed : the seed used (deterministic planners ignore it).
    convergence : ``(K, 2)`` array of (FEs used, best fitness) for metaheuristic planners, else empty.
    evaluations : fitness evaluations (metaheuristics) or node expansions (graph search).
    exact : whether the planner's guarantee holds exactly (``optimal``: ``length_m`` is the proven optimum, with
        a clearance the exact length of its segments and arcs; the path draws each arc as a polygon ≤ 1 mm
        outside it).
    searches : metaheuristic planners: graph searches beyond the FEs (the A* individual, A* repairs of joins,
        the corridor step's visibility searches); 0 for graph searches.
    repairs : metaheuristic planners: joins of consecutive must-pass cells computed by the Table-1 insertion
        (cached joins counted once); 0 for graph searches.
    extra : further keys of the native result, also in ``to_dict()``. Metaheuristic planners add
        ``coarse_factor`` (k: the optimizer ran on a grid of k × k blocks of the map; 1 = the map itself, as on
        every map within the planner's ``coarse_side``) and ``fallback`` (True when that coarse grid had no path
        and the path is the grid A* path, simplified, instead of the optimizer's).
    """

    planner: str
    status: str
    path: np.ndarray
    length_m: float
    nodes: int
    turns: int
    smoothness: float
    wall_ms: float
    seed: int
    convergence: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    evaluations: int = 0
    exact: bool = True
    searches: int = 0
    repairs: int = 0
    extra: Dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """Whether a path was found."""
        return self.status == "ok"

    def to_dict(self) -> Dict[str, Any]:
        """A JSON-ready dict (the ``--json`` output of ``manoa plan``)."""
        d: Dict[str, Any] = {
            "planner": self.planner,
            "status": self.status,
            "length_m": None if math.isnan(self.length_m) else self.length_m,
            "nodes": self.nodes,
            "turns": self.turns,
            "smoothness": None if math.isnan(self.smoothness) else self.smoothness,
            "path": self.path.tolist(),
            "wall_ms": self.wall_ms,
            "seed": self.seed,
            "evaluations": self.evaluations,
            "exact": self.exact,
            "searches": self.searches,
            "repairs": self.repairs,
        }
        if len(self.convergence):
            d["convergence"] = self.convergence.tolist()
        d.update(self.extra)
        return d


def load_map(map: MapLike) -> GridMap:
    """A ``GridMap`` from a map object or a file path."""
    if isinstance(map, GridMap):
        return map
    if isinstance(map, (str, os.PathLike)):
        return GridMap.load(os.fspath(map))
    raise ParameterError(f"map = {map!r}: expected a manoa.GridMap or a path to a map file")


def _point(name: str, p: Sequence[float]) -> Tuple[float, float]:
    try:
        x, y = (float(v) for v in p)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} = {p!r}: expected two numbers (x, y) in metres") from None
    return x, y


def plan(map: MapLike, start: Sequence[float], goal: Sequence[float], planner: str = "astar",
         seed: int = 0, clearance: float = 0.0, **options: Any) -> Plan:
    """Plans a path on ``map`` from ``start`` to ``goal`` (metres in the map's frame).

    Parameters
    ----------
    map : a ``manoa.GridMap`` or the path of a map file (``.map``, ROS ``.yaml``, image, ASCII).
    start, goal : ``(x, y)`` in metres in the map frame (x right, y up; the map's lower-left corner is at
        ``map.origin``: a ROS map's YAML ``origin``, ``(0, 0)`` for other formats unless given). The path is in
        the same frame; a point outside the map raises ``manoa.Error`` naming the map-frame bounds.
    planner : ``"astar"``, ``"theta"``, ``"shortcut"``, ``"optimal"`` (and the metaheuristic planners).
    seed : seed of stochastic planners.
    clearance : safety distance in metres the path keeps from obstacles (0: pure geometry).
    **options : planner options (e.g. ``population``, ``fe_budget``); unknown ones raise ``manoa.ParameterError``.

    Returns
    -------
    Plan
        ``status == "no_path"`` when the goal cannot be reached (not an exception).

    Examples
    --------
    >>> import manoa
    >>> m = manoa.GridMap.from_ascii("....\\n.##.\\n....\\n")
    >>> p = manoa.plan(m, (0.5, 0.5), (3.5, 2.5), planner="astar")
    >>> p.status, round(p.length_m, 6)
    ('ok', 5.0)
    >>> p.path[0].tolist(), p.path[-1].tolist()
    ([0.5, 0.5], [3.5, 2.5])
    """
    m = load_map(map)
    s = _point("start", start)
    g = _point("goal", goal)
    if not isinstance(seed, (int, np.integer)) or isinstance(seed, bool) or seed < 0:
        raise ParameterError(f"seed = {seed!r}: expected a whole number ≥ 0")
    opts: Dict[str, Any] = {}
    for k, v in options.items():
        if isinstance(v, (bool, np.bool_)):
            opts[k] = bool(v)
        elif isinstance(v, (int, float, np.integer, np.floating)):
            opts[k] = float(v)
        else:
            raise ParameterError(f"{k} = {v!r}: expected a number or a bool")
    raw = _native.plan(m, s, g, str(planner), int(seed), float(clearance), opts)
    path = np.asarray(raw.pop("path"), dtype=float).reshape(-1, 2)
    conv = np.asarray(raw.pop("convergence", []), dtype=float).reshape(-1, 2)
    known = {f for f in Plan.__dataclass_fields__}
    extra = {k: raw.pop(k) for k in list(raw) if k not in known}
    length = raw.pop("length_m")
    smooth = raw.pop("smoothness")
    return Plan(path=path, convergence=conv, extra=extra,
                length_m=float("nan") if length is None else float(length),
                smoothness=float("nan") if smooth is None else float(smooth), **raw)
