"""An HTML replay of a trace: one self-contained file (no network, no external script) with the map, the
moving obstacles, the robots with their headings, trails and guides (global paths), and controls — play /
pause, a time slider, playback speed, and keys (space: play/pause; ← / →: one step).

    manoa replay run.jsonl --out run.html
    manoa simulate scene.yaml --html run.html

The trace is validated by the Rust reader first (a malformed line is an error naming it). Positions are
rounded to 1 mm to keep the file small (a 3,000-step run with 40 obstacles is about 1–2 MB).

The page runs only its own script: the trace's data sits in a JSON data block with ``<``, ``>``, ``&``,
U+2028 and U+2029 written as ``\\u003c`` etc. (:func:`script_json`), the title is HTML-escaped, and a
Content-Security-Policy allows nothing but the page's own inline script and style sheet, by hash
(:mod:`manoa._replay_page`). The canvas is fitted to the window's width and height, with a scale bar in
metres.
"""

from __future__ import annotations

import html
import json
import os
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Union

from . import _native
from ._atomic import atomic_path
from ._frame import trace_origin
from ._replay_page import render
from .exceptions import Error

#: Largest trace file a replay reads, bytes (a 3,000-step run with 40 obstacles is about 2 MB).
MAX_TRACE_BYTES = 512 * 2 ** 20

_COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf",
            "#7f7f7f"]


def _lines(source: Union[str, os.PathLike, Iterable[str]]) -> List[str]:
    if isinstance(source, (str, os.PathLike)) and not str(source).lstrip().startswith("{"):
        p = Path(source)
        if p.exists() and p.stat().st_size > MAX_TRACE_BYTES:
            raise Error(f"{p}: {p.stat().st_size} bytes, more than the limit of {MAX_TRACE_BYTES} for a trace")
        return p.read_text(encoding="utf-8").splitlines()
    if isinstance(source, str):
        return source.splitlines()
    return list(source)


_SCRIPT_ESCAPES = {ord("<"): "\\u003c", ord(">"): "\\u003e", ord("&"): "\\u0026", 0x2028: "\\u2028",
                   0x2029: "\\u2029"}


def script_json(data: Any) -> str:
    """``data`` as compact JSON safe inside an HTML ``<script>`` element: ``<``, ``>``, ``&``, U+2028 and
    U+2029 (which can only occur inside JSON strings) are written as ``\\u003c``, ``\\u003e``,
    ``\\u0026``, ``\\u2028``, ``\\u2029``, so no ``</script>`` or ``<!--`` can end or bend the element.
    Raises :class:`manoa.Error` on a value JSON cannot hold (NaN, infinity).

    >>> script_json({"planner": "</script><script>x()</script>"})
    '{"planner":"\\\\u003c/script\\\\u003e\\\\u003cscript\\\\u003ex()\\\\u003c/script\\\\u003e"}'
    """
    try:
        text = json.dumps(data, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    except ValueError as e:
        raise Error(f"trace: {e}") from None
    return text.translate(_SCRIPT_ESCAPES)


def _r(v: float) -> float:
    return round(float(v), 3)


def replay_data(source: Union[str, os.PathLike, Iterable[str]]) -> Dict[str, Any]:
    """The compact form the page plays: header fields and per step ``[t, robots [[x, y, θ]], obstacles
    [[x, y]], active]``, positions in the map's own lower-left frame (``map.origin`` gives the map
    frame; the page shows map-frame coordinates under the pointer). Raises :class:`manoa.Error` (naming the line) on a malformed trace."""
    lines = [x for x in _lines(source) if x.strip()]
    _native.verify_trace("\n".join(lines))  # the Rust reader: errors name the line
    head = json.loads(lines[0])
    steps = []
    for x in lines[1:]:
        s = json.loads(x)
        steps.append([_r(s["t"]), [[_r(r[0]), _r(r[1]), _r(r[2])] for r in s["robots"]],
                      [[_r(o[0]), _r(o[1])] for o in s["obstacles"]], s.get("active")])
    m = head["map"]
    return {"map": {"width": m["width"], "height": m["height"], "resolution": m["resolution"], "rows": m["rows"],
                    "origin": list(trace_origin(head))},
            "robot_radius_m": head["robot_radius_m"], "obstacle_radius_m": head["obstacle_radius_m"],
            "dt_s": head["dt_s"], "planner": head.get("planner", ""), "seed": head.get("seed"),
            "goals": head.get("goals") or [], "guides": head.get("guides") or [],
            "goal_tolerance_m": head.get("goal_tolerance_m"), "steps": steps, "colours": _COLOURS}


def write_replay(source: Union[str, os.PathLike, Iterable[str]], out: Union[str, os.PathLike],
                 title: Optional[str] = None) -> Path:
    """Writes the replay page of a trace (a JSON-lines file path or its lines) to ``out`` atomically.

    Examples
    --------
    >>> import manoa
    >>> from manoa.scenario import parse_scenario
    >>> from manoa.replay import write_replay
    >>> s = parse_scenario('''
    ... map: {width: 8, height: 8, coverage: 0.0, seed: 1}
    ... robots: [{start: [1.5, 1.5, 0.785], goal: [6.5, 6.5]}]
    ... obstacles: {count: 1, radius_m: 0.3, speed_mps: 0.2, seed: 2}
    ... planner: {name: idwa}
    ... ''')
    >>> r = manoa.simulate(s, trace=True)
    >>> import tempfile, os
    >>> p = write_replay(r.trace_lines, os.path.join(tempfile.mkdtemp(), "run.html"))
    >>> p.read_text().startswith("<!DOCTYPE html>")
    True
    """
    data = replay_data(source)
    name = title or (f"{data['planner']} replay" + (f", seed {data['seed']}" if data["seed"] is not None else ""))
    page = render(html.escape(name, quote=True), script_json(data))
    out = Path(out)
    with atomic_path(out, suffix=".html") as tmp:
        Path(tmp).write_text(page, encoding="utf-8")
    return out

