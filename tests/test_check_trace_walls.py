"""The trace checker measures only the blocked region's boundary near each chunk of steps; its wall contacts
are those of every blocked square (the dense reference below), on random maps and random positions, some
inside blocked cells and some on the border."""

import json
import random

import numpy as np

from manoa.simulate import check_trace


def dense_wall_hits(rows, res, p, r):
    h, w = len(rows), len(rows[0])
    blocked = [(i, h - 1 - jt) for jt, row in enumerate(rows) for i, c in enumerate(row) if c != "."]
    cells = np.array(blocked, dtype=float).reshape(-1, 2) * res
    hit = (p[:, 0] - r <= 0) | (p[:, 1] - r <= 0) | (p[:, 0] + r >= w * res) | (p[:, 1] + r >= h * res)
    if len(cells):
        dx = np.maximum(np.maximum(cells[None, :, 0] - p[:, None, 0], 0.0), p[:, None, 0] - cells[None, :, 0] - res)
        dy = np.maximum(np.maximum(cells[None, :, 1] - p[:, None, 1], 0.0), p[:, None, 1] - cells[None, :, 1] - res)
        hit |= (np.hypot(dx, dy) <= r).any(axis=1)
    return hit


def test_wall_contacts_equal_the_dense_check_over_every_blocked_square():
    rng = random.Random(3)
    for trial in range(40):
        w, h = rng.randint(1, 30), rng.randint(1, 30)
        res = rng.choice([0.05, 0.1, 1.0])
        fill = rng.choice([0.05, 0.3, 0.7])
        rows = ["".join("#" if rng.random() < fill else "." for _ in range(w)) for _ in range(h)]
        r = rng.choice([0.01, 0.3, 0.5 * res, 2 * res])
        steps = rng.randint(1, 600)
        # a walk of one robot, sometimes on cell lines, in and out of the map
        pts = []
        x, y = rng.uniform(0, w * res), rng.uniform(0, h * res)
        for _ in range(steps):
            x += rng.uniform(-0.7, 0.7) * res
            y += rng.uniform(-0.7, 0.7) * res
            if rng.random() < 0.1:
                x = round(x / res) * res
            pts.append([x, y, 0.0, 0.0, 0.0])
        head = {"map": {"width": w, "height": h, "resolution": res, "rows": rows},
                "robot_radius_m": r, "obstacle_radius_m": 0.0, "dt_s": 0.1}
        lines = [json.dumps(head)] + [json.dumps({"t": 0.1 * k, "robots": [pt], "obstacles": []})
                                      for k, pt in enumerate(pts)]
        want = dense_wall_hits(rows, res, np.array([q[:2] for q in pts]), r)
        first = int(np.argmax(want)) if want.any() else None
        assert check_trace(lines)[0]["first_collision_step"] == first, f"trial {trial}"
        # and pose by pose (a trace of one step each): every contact, not only the first
        for k in rng.sample(range(steps), min(steps, 25)):
            one = [lines[0], json.dumps({"t": 0.0, "robots": [pts[k]], "obstacles": []})]
            got = check_trace(one)[0]["first_collision_step"] == 0
            assert got == bool(want[k]), f"trial {trial}, pose {pts[k][:2]}"
