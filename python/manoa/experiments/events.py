"""Failure classes from a trace, computed in one place: each robot's first event.

A robot's first event is ``reached``, or the first of ``collision_obstacle`` (its disc touched a moving
obstacle's), ``collision_robot`` (another robot's), ``collision_static`` (a blocked cell or the map border),
or, when it never touched anything and did not arrive, its final status (``deadlock``, ``timeout`` or
``no_path``). Contacts are found by the independent trace checker (:func:`manoa.simulate.check_trace`);
their kind is read off the geometry of that step; ``moving`` says whether the robot's speed was above
1 cm/s then.
"""

from __future__ import annotations

import json
import math
from typing import Any, Dict, List, Optional, Sequence, Tuple

from .. import _native

#: Tolerance of the contact geometry, m (the trace stores positions to about 1e-9 m).
TOL_M = 1e-6


#: The simulator's stuck rule: less than this many metres moved ...
STUCK_M = 0.05
#: ... in the last this many seconds.
STUCK_S = 10.0


def statuses_from_trace(lines: Sequence[str]) -> List[str]:
    """Each robot's status read off a trace alone: ``reached``, ``collision`` or ``deadlock`` (less than 5 cm in
    the last 10 s, not holding) by the independent checker, else ``timeout``."""
    from ..simulate import check_trace

    verdicts = check_trace(list(lines))
    head = json.loads(lines[0])
    window = int(round(STUCK_S / float(head["dt_s"])))
    last = json.loads(lines[-1])["robots"]
    back = json.loads(lines[max(1, len(lines) - 1 - window)])["robots"]
    out = []
    for k, v in enumerate(verdicts):
        if v["first_collision_step"] is not None:
            out.append("collision")
        elif v["reached"]:
            out.append("reached")
        elif v.get("deadlocked", False) or (
                "deadlocked" not in v and len(lines) - 1 > window
                and math.hypot(last[k][0] - back[k][0], last[k][1] - back[k][1]) < STUCK_M):
            out.append("deadlock")  # the checker's verdict (holding flags respected), else the plain rule
        else:
            out.append("timeout")
    return out


def first_events(lines: Sequence[str], statuses: Optional[Sequence[str]] = None) -> List[Dict[str, Any]]:
    """Each robot's first event from the trace ``lines`` and the robots' reported ``statuses`` (read off the
    trace by :func:`statuses_from_trace` when not given): ``{"robot", "event", "t_s", "moving"}``."""
    from ..simulate import check_trace

    if statuses is None:
        statuses = statuses_from_trace(lines)
    verdicts = check_trace(list(lines))
    head = json.loads(lines[0])
    m = head["map"]
    grid = _native.GridMap.from_ascii("\n".join(m["rows"]) + "\n", resolution=float(m["resolution"]))
    r, ro = float(head["robot_radius_m"]), float(head["obstacle_radius_m"])
    out = []
    for k, (v, status) in enumerate(zip(verdicts, statuses)):
        step = v.get("first_collision_step")
        if step is None:
            out.append({"robot": k, "event": "reached" if status == "reached" else status, "t_s": None,
                        "moving": None})
            continue
        s = json.loads(lines[1 + step])
        x, y = s["robots"][k][0], s["robots"][k][1]
        speed = abs(s["robots"][k][3]) if len(s["robots"][k]) > 3 else 0.0
        gaps = {"collision_static": grid.clearance(x, y) - r,
                "collision_obstacle": min((math.hypot(o[0] - x, o[1] - y) - r - ro for o in s["obstacles"]),
                                          default=math.inf),
                "collision_robot": min((math.hypot(q[0] - x, q[1] - y) - 2 * r
                                        for j, q in enumerate(s["robots"]) if j != k), default=math.inf)}
        event = min(gaps, key=lambda e: gaps[e])
        out.append({"robot": k, "event": event, "t_s": round(float(s["t"]), 3), "moving": speed > 0.01})
    return out


def home_and_contacts(trace: Any) -> Tuple[int, int]:
    """The independent checker's count of robots home without contact, and of robots that touched
    something, in a trace (a path or its lines)."""
    from ..simulate import check_trace

    v = check_trace(trace)
    home = sum(1 for x in v if x["reached"] and x["first_collision_step"] is None)
    return home, sum(1 for x in v if x["first_collision_step"] is not None)


def count(events: Sequence[Dict[str, Any]], name: str) -> int:
    """How many robots had first event ``name``."""
    return sum(e["event"] == name for e in events)
