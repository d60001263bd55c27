"""The map frame: a ROS map's ``origin`` applies wherever a coordinate goes in or out (plan, CLI, scen,
simulate, traces, plots, replays); out-of-map points name the map-frame bounds; a rotated frame is refused.

The check is held-out style: a ROS map with a non-zero origin, start and goal given in the map frame, the
path starts and ends there and keeps its clearance (sampled every 5 mm); a point outside exits 2 naming
the bounds. The real SLAM map (``../shared/benchmarks/ros/depot.*``) is read from there when present.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest

import manoa
from manoa.scenario import parse_scenario

ROS = Path(__file__).resolve().parent.parent.parent / "shared" / "benchmarks" / "ros"
ORIGIN = (-15.1, -25.0)


def write_ros(folder: Path, rows, resolution=0.05, origin=(-15.1, -25.0, 0.0), name="m") -> Path:
    """A map_server map (trinary PGM + YAML) from ASCII rows, top first ('#' occupied, '?' unknown)."""
    h, w = len(rows), len(rows[0])
    grey = {".": 254, "#": 0, "?": 205}
    pix = bytes(grey[c] for row in rows for c in row)
    (folder / f"{name}.pgm").write_bytes(f"P5\n{w} {h}\n255\n".encode() + pix)
    y = folder / f"{name}.yaml"
    y.write_text(f"image: {name}.pgm\nmode: trinary\nresolution: {resolution}\norigin: [{origin[0]}, {origin[1]}, "
                 f"{origin[2]}]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n")
    return y


def rooms(w=80, h=60):
    """Two rooms joined by a door, unknown space on the right."""
    rows = [["."] * w for _ in range(h)]
    for j in range(h):
        rows[j][40] = "#"
        for i in range(70, w):
            rows[j][i] = "?"
    for j in range(20, 40):
        rows[j][40] = "."
    for i in range(10, 20):
        rows[45][i] = "#"
    return ["".join(r) for r in rows]


def samples(path, step=0.005):
    path = np.asarray(path, dtype=float)
    for a, b in zip(path, path[1:]):
        n = max(1, int(math.ceil(np.linalg.norm(b - a) / step)))
        for t in np.linspace(0.0, 1.0, n + 1):
            yield a + t * (b - a)


def check_clear(m, path, clearance):
    worst = min(m.clearance(float(p[0]), float(p[1])) for p in samples(path))
    assert worst >= clearance - 1e-9, worst


@pytest.fixture
def ros_map(tmp_path):
    return write_ros(tmp_path, rooms())


def test_origin_loaded_and_bounds(ros_map):
    m = manoa.GridMap.load(str(ros_map))
    assert m.origin == pytest.approx(ORIGIN)
    (x0, x1), (y0, y1) = m.bounds
    assert (x0, y0) == pytest.approx(ORIGIN) and x1 == pytest.approx(-15.1 + 4.0) and y1 == pytest.approx(-22.0)
    assert not m.is_blocked(-15.0, -24.9)  # the lower-left cell, in the map frame
    assert m.is_blocked(0.05, 0.05)  # the lower-left corner's local coordinates are outside


@pytest.mark.parametrize("planner", ["astar", "theta", "shortcut", "optimal"])
@pytest.mark.parametrize("clearance", [0.0, 0.2])
def test_plan_in_the_map_frame(ros_map, planner, clearance):
    m = manoa.GridMap.load(str(ros_map))
    s, g = (-14.5, -24.5), (-12.2, -22.6)
    p = manoa.plan(m, s, g, planner=planner, clearance=clearance)
    assert p.ok
    assert tuple(p.path[0]) == s and tuple(p.path[-1]) == g
    drawn = np.sum(np.linalg.norm(np.diff(p.path, axis=0), axis=1))
    if planner == "optimal" and clearance > 0:
        # the exact length of segments and arcs; the arcs are drawn as tangent polygons just outside them
        assert p.exact and p.length_m - 1e-9 <= drawn <= p.length_m + 1e-3
    else:
        assert abs(drawn - p.length_m) < 1e-9
    check_clear(m, p.path, clearance)


def test_outside_names_the_map_frame_bounds(ros_map):
    m = manoa.GridMap.load(str(ros_map))
    with pytest.raises(manoa.Error, match=r"start \(0\.5, 0\.5\): outside the map \[-15\.1, -11\.1\] × \[-25, -22\] m"):
        manoa.plan(m, (0.5, 0.5), (-12.2, -22.6))


def test_cli_plan_map_frame_and_exit_2(cli, ros_map, tmp_path):
    r = cli("plan", ros_map, "--start", -14.5, -24.5, "--goal", -12.2, -22.6, "--clearance", 0.2, "--json",
            "--plot", tmp_path / "p.png")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["path"][0] == [-14.5, -24.5] and d["path"][-1] == [-12.2, -22.6]
    check_clear(manoa.GridMap.load(str(ros_map)), d["path"], 0.2)
    r = cli("plan", ros_map, "--start", 1.0, 1.0, "--goal", -12.2, -22.6)
    assert r.returncode == 2
    assert "outside the map [-15.1, -11.1] × [-25, -22] m" in r.stderr and "Traceback" not in r.stderr


def test_rotated_origin_refused(cli, tmp_path):
    y = write_ros(tmp_path, rooms(), origin=(1.0, 2.0, 0.3))
    r = cli("plan", y, "--start", 1.5, 2.5, "--goal", 2.5, 3.5)
    assert r.returncode == 2 and "origin" in r.stderr and "yaw" in r.stderr, r.stderr
    with pytest.raises(manoa.Error, match="origin"):
        manoa.GridMap.load(str(y))


def test_save_writes_the_origin(tmp_path):
    a = np.zeros((4, 6), dtype=bool)
    a[1, 2] = True
    m = manoa.GridMap.from_array(a, resolution=0.5, origin=(-3.25, 7.0))
    assert m.origin == (-3.25, 7.0)
    m.save(str(tmp_path / "o.yaml"))
    assert "origin: [-3.25, 7, 0]" in (tmp_path / "o.yaml").read_text()
    back = manoa.GridMap.load(str(tmp_path / "o.yaml"))
    assert back == m and back.origin == (-3.25, 7.0)
    assert manoa.GridMap.from_array(a).origin == (0.0, 0.0)
    assert manoa.GridMap.from_ascii("..\n..\n", origin=(1.0, 2.0)).inflate(0.3).origin == (1.0, 2.0)
    with pytest.raises(manoa.Error, match="origin"):
        manoa.GridMap.from_array(a, origin=(float("nan"), 0.0))


def scenario_text(yaml_path: Path, start, goal) -> str:
    return f"""
map: {yaml_path}
robots: [{{start: [{start[0]}, {start[1]}, 0.0], goal: [{goal[0]}, {goal[1]}], radius_m: 0.15}}]
obstacles: {{count: 0, radius_m: 0.2, speed_mps: 0.2, seed: 1}}
planner: {{name: idwa}}
global_planner: {{name: astar}}
sim: {{max_time_s: 60}}
"""


def test_simulate_trace_and_replay_in_the_map_frame(ros_map, tmp_path):
    s = parse_scenario(scenario_text(ros_map, (-13.9, -23.9), (-12.4, -23.5)), base_dir=str(tmp_path))
    r = manoa.simulate(s, trace=True)
    assert r.robots[0].status == "reached"
    trace = r.trace()
    assert trace[0]["map"]["origin"] == pytest.approx(list(ORIGIN))
    # positions in the trace are relative to the lower-left corner; origin + position is the map frame
    first = trace[1]["robots"][0]
    assert (first[0] + ORIGIN[0], first[1] + ORIGIN[1]) == pytest.approx((-13.9, -23.9))
    goal = trace[0]["goals"][0]
    assert (goal[0] + ORIGIN[0], goal[1] + ORIGIN[1]) == pytest.approx((-12.4, -23.5))
    from manoa._frame import trace_in_map_frame
    from manoa.replay import replay_data

    moved = trace_in_map_frame(trace)
    assert moved[1]["robots"][0][:2] == pytest.approx([-13.9, -23.9])
    assert replay_data(r.trace_lines)["map"]["origin"] == pytest.approx(list(ORIGIN))
    from manoa.plots.trajectories import plot_trajectories

    assert plot_trajectories({"IDWA": trace}, tmp_path / "t.png").stat().st_size > 1000


def test_scenario_point_outside_names_bounds(ros_map, tmp_path):
    with pytest.raises(manoa.scenario.ScenarioError, match=r"outside the map \[-15\.1, -11\.1\] × \[-25, -22\] m"):
        parse_scenario(scenario_text(ros_map, (1.0, 1.0), (-12.4, -23.5)), base_dir=str(tmp_path))


def test_depot_with_a_shifted_origin():
    if not (ROS / "depot.yaml").is_file():
        pytest.skip(f"the ROS benchmark folder {ROS} is absent")
    depot = manoa.GridMap.load(str(ROS / "depot.yaml"))
    m = depot.with_origin((-7.5, 12.25))
    assert m.origin == (-7.5, 12.25) and (m.width, m.height) == (depot.width, depot.height)
    rng = np.random.default_rng(3)
    done = 0
    while done < 3:
        (x0, x1), (y0, y1) = m.bounds
        s = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)))
        g = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)))
        if m.clearance(*s) < 0.3 or m.clearance(*g) < 0.3 or math.dist(s, g) < 5:
            continue
        p = manoa.plan(m, s, g, planner="astar", clearance=0.25)
        if not p.ok:
            continue
        assert tuple(p.path[0]) == s and tuple(p.path[-1]) == g
        check_clear(m, p.path, 0.25)
        local = manoa.plan(depot, (s[0] + 7.5, s[1] - 12.25), (g[0] + 7.5, g[1] - 12.25), planner="astar",
                           clearance=0.25)
        assert abs(local.length_m - p.length_m) < 1e-6
        done += 1
