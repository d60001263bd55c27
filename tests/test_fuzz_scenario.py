"""Random edits of a valid scenario (keys, values, types) through parsing and a short simulation: a result
or a ``manoa.Error`` naming the problem, never another exception or a panic."""

import copy
import json

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import manoa
from manoa.scenario import parse_scenario

BASE = {
    "map": {"width": 10, "height": 10, "coverage": 0.1, "seed": 2, "resolution_m": 1.0},
    "robots": [{"start": [1.5, 1.5, 0.7], "goal": [8.5, 8.5]}, {"start": [8.5, 1.5, 2.3], "goal": [1.5, 8.5]}],
    "obstacles": {"count": 2, "radius_m": 0.3, "speed_mps": [0.2, 0.4], "seed": 1},
    "planner": {"name": "idwa", "weights": {"danger_zone": 2.0}, "gate": {"extension_s": 1.0}},
    "global_planner": {"name": "astar", "seed": 0, "options": {}},
    "coordination": {"horizon_s": 5.0},
    "sim": {"max_time_s": 3.0},
}

PATHS = [("map", "width"), ("map", "coverage"), ("map", "resolution_m"), ("robots", 0, "start"),
         ("robots", 0, "goal"), ("robots", 1, "radius_m"), ("robots", 0, "max_speed_mps"), ("obstacles", "count"),
         ("obstacles", "radius_m"), ("obstacles", "speed_mps"), ("planner", "name"), ("planner", "weights"),
         ("planner", "gate"), ("planner", "gate", "span_floor"), ("global_planner", "name"),
         ("global_planner", "clearance_m"), ("global_planner", "options"), ("coordination", "tau_s"),
         ("coordination", "comm_range_m"), ("sim", "dt_s"), ("sim", "max_time_s"), ("robots",), ("bogus",)]

values = st.one_of(
    st.none(), st.booleans(), st.integers(-5, 50), st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["", "idwa", "dwa", "manoa", "theta", "x", "0.5"]),
    st.lists(st.floats(-5, 30, allow_nan=False), max_size=4),
    st.dictionaries(st.sampled_from(["population", "refine", "heading", "foo", "tiered"]),
                    st.one_of(st.floats(-3, 3, allow_nan=False), st.booleans()), max_size=2),
)


def _set(d, path, value):
    for k in path[:-1]:
        d = d[k]
    if isinstance(d, list):
        d[path[-1]] = value
    else:
        d[path[-1]] = value


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(edits=st.lists(st.tuples(st.sampled_from(PATHS), values), min_size=1, max_size=3),
       drop=st.sampled_from([None, "global_planner", "coordination", "sim", "planner"]))
def test_scenario_edits_give_a_result_or_a_manoa_error(edits, drop):
    data = copy.deepcopy(BASE)
    if drop:
        data.pop(drop)
    for path, value in edits:
        try:
            _set(data, path, value)
        except (KeyError, IndexError, TypeError):
            pass  # an edit below a replaced value: skip it
    text = json.dumps(data)  # JSON is YAML
    try:
        s = parse_scenario(text, source="fuzz.yaml")
        r = manoa.simulate(s)
    except manoa.Error as e:
        msg = str(e)
        assert msg.startswith("fuzz.yaml") and "\n" not in msg, msg
        return
    assert len(r.robots) == len(data["robots"])
    assert all(x.status in ("reached", "collision", "timeout", "deadlock", "no_path") for x in r.robots)
