"""The map frame of traces: a trace stores positions in its map's own lower-left frame and the
map-frame position of that corner in its header (``map.origin``, ``[0, 0]`` when absent); plots
and replays show the map frame.
"""

from __future__ import annotations

from typing import Any, Dict, List, Sequence, Tuple


def trace_origin(header: Dict[str, Any]) -> Tuple[float, float]:
    """The map-frame origin ``(x, y)`` of a trace header, metres (``(0, 0)`` for older traces)."""
    o = (header.get("map") or {}).get("origin") or [0.0, 0.0]
    return float(o[0]), float(o[1])


def trace_in_map_frame(objs: Sequence[Dict[str, Any]]) -> List[Dict[str, Any]]:
    """A parsed trace (header first) with goals, guides, robots and obstacles moved to the map
    frame (the header origin added); the same objects when the origin is ``(0, 0)``."""
    objs = list(objs)
    if not objs:
        return objs
    ox, oy = trace_origin(objs[0])
    if ox == 0.0 and oy == 0.0:
        return objs
    move = lambda p: [p[0] + ox, p[1] + oy, *p[2:]]  # noqa: E731
    head = dict(objs[0])
    head["goals"] = [move(g) for g in head.get("goals") or []]
    head["guides"] = [[move(p) for p in g] for g in head.get("guides") or []]
    out = [head]
    for s in objs[1:]:
        s = dict(s)
        s["robots"] = [move(r) for r in s.get("robots") or []]
        s["obstacles"] = [move(o) for o in s.get("obstacles") or []]
        out.append(s)
    return out


def map_extent(width: int, height: int, resolution: float, origin: Sequence[float]) -> Tuple[float, float, float, float]:
    """``(x_min, x_max, y_min, y_max)`` of a map in the map frame, metres (matplotlib's ``extent``)."""
    ox, oy = float(origin[0]), float(origin[1])
    return ox, ox + width * resolution, oy, oy + height * resolution
