"""The status ``deadlock`` in the independent trace checker (``check_trace``), on synthetic traces."""

import json

from manoa.simulate import check_trace

HEAD = {"map": {"width": 10, "height": 3, "resolution": 1.0, "rows": [".........."] * 3},
        "robot_radius_m": 0.3, "obstacle_radius_m": 0.2, "dt_s": 0.1, "goals": [[9.0, 1.5]],
        "goal_tolerance_m": 0.5}


def trace(xs, holding=None):
    lines = [json.dumps(HEAD)]
    for k, x in enumerate(xs):
        step = {"t": round(0.1 * k, 6), "robots": [[x, 1.5, 0.0, 0.0, 0.0]], "obstacles": []}
        if holding and holding[k]:
            step["holding"] = [True]
        lines.append(json.dumps(step))
    return lines


def test_still_for_ten_seconds_at_the_end_is_a_deadlock():
    xs = [1.0 + 0.01 * k for k in range(100)] + [2.0] * 101  # drives 1 m, then stands 10 s
    assert check_trace(trace(xs))[0]["deadlocked"] is True


def test_moving_holding_or_short_runs_are_not():
    assert check_trace(trace([2.0] * 60))[0]["deadlocked"] is False  # 6 s only
    moving = [1.0 + 0.01 * k for k in range(200)]
    assert check_trace(trace(moving))[0]["deadlocked"] is False
    still = [2.0] * 201
    held = [k > 150 for k in range(201)]  # a named hold in the window
    assert check_trace(trace(still, held))[0]["deadlocked"] is False
    assert check_trace(trace(still))[0]["deadlocked"] is True
