"""Random inputs through every classical planner: a Plan or a manoa.Error, never anything else."""

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import manoa

coords = st.one_of(st.floats(min_value=-2, max_value=12, allow_nan=False), st.sampled_from([0.0, 0.5, 1.0, 5.0]),
                   st.just(float("nan")), st.just(float("inf")))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    cells=st.lists(st.booleans(), min_size=1, max_size=64),
    width=st.integers(1, 8),
    sx=coords, sy=coords, gx=coords, gy=coords,
    planner=st.sampled_from(["astar", "theta", "shortcut", "optimal"]),
    clearance=st.sampled_from([0.0, 0.0, 0.2, 0.45]),
)
def test_planners_never_raise_anything_but_manoa_errors(cells, width, sx, sy, gx, gy, planner, clearance):
    height = max(1, len(cells) // width)
    arr = np.array((cells * 64)[: width * height], dtype=bool).reshape(height, width)
    m = manoa.GridMap.from_array(arr)
    try:
        p = manoa.plan(m, (sx, sy), (gx, gy), planner=planner, clearance=clearance)
    except manoa.Error:
        return
    assert p.status in ("ok", "no_path")
    if p.ok:
        assert p.path.shape[1] == 2 and np.isfinite(p.length_m)
        for a, b in zip(p.path, p.path[1:]):
            assert manoa._native.segment_valid(m, tuple(a), tuple(b), max(0.0, clearance - 1e-9))
