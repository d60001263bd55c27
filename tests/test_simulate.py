"""Scenarios (errors naming file, line and key), ``manoa simulate`` (JSON contract, exit codes), traces
(format, an independent checker), determinism."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

import manoa
from manoa import _native
from manoa.scenario import ScenarioError, load_scenario, parse_scenario
from manoa.simulate import check_trace, read_trace, write_lines_atomic

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples" / "scenarios"

BASE = """\
map: {width: 12, height: 12, coverage: 0.0, seed: 1}
robots:
  - start: [1.5, 1.5, 0.785398]
    goal: [10.5, 10.5]
    radius_m: 0.3
obstacles: {count: 3, radius_m: 0.3, speed_mps: 0.3, seed: 4}
planner: {name: idwa}
"""


def write(tmp_path, text, name="scene.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


# ------------------------------------------------------------------------------------------
# independent trace checker (pure Python, no numpy vectorization tricks shared with the module)

def _disc_hits_map(rows, res, x, y, r):
    h, w = len(rows), len(rows[0])
    if x - r <= 0 or y - r <= 0 or x + r >= w * res or y + r >= h * res:
        return True
    for jt, row in enumerate(rows):
        j = h - 1 - jt
        for i, c in enumerate(row):
            if c == ".":
                continue
            x0, y0 = i * res, j * res
            dx = max(x0 - x, 0.0, x - x0 - res)
            dy = max(y0 - y, 0.0, y - y0 - res)
            if math.hypot(dx, dy) <= r:
                return True
    return False


def independent_check(lines):
    """Recomputes collisions and path lengths from a trace alone (plain Python)."""
    objs = [json.loads(x) for x in lines if x.strip()]
    head, steps = objs[0], objs[1:]
    rows, res = head["map"]["rows"], head["map"]["resolution"]
    rad = lambda v, i: v[i] if isinstance(v, list) else v  # noqa: E731
    n = len(steps[0]["robots"])
    out = []
    for i in range(n):
        r = rad(head["robot_radius_m"], i)
        length, first, last = 0.0, None, None
        for k, s in enumerate(steps):
            act = (s.get("active") or [True] * n)[i]
            if not act:
                continue
            x, y = s["robots"][i][:2]
            if k > 0:
                px, py = steps[k - 1]["robots"][i][:2]
                length += math.hypot(x - px, y - py)
            hit = _disc_hits_map(rows, res, x, y, r)
            hit = hit or any(math.hypot(x - o[0], y - o[1]) <= r + rad(head["obstacle_radius_m"], j)
                             for j, o in enumerate(s["obstacles"]))
            hit = hit or any(j != i and math.hypot(x - q[0], y - q[1]) <= r + rad(head["robot_radius_m"], j)
                             for j, q in enumerate(s["robots"]))
            if hit and first is None:
                first = k
            last = (x, y)
        g = head["goals"][i]
        reached = first is None and math.hypot(last[0] - g[0], last[1] - g[1]) <= head["goal_tolerance_m"]
        out.append({"first_collision_step": first, "path_length_m": length, "reached": reached})
    return out


def assert_trace_consistent(lines, robots):
    """The trace checker agrees with the reported statuses and lengths (both checkers)."""
    mine = independent_check(lines)
    module = check_trace(lines)
    rust = _native.verify_trace("\n".join(lines))["robots"]
    for i, r in enumerate(robots):
        status = r["status"] if isinstance(r, dict) else r.status
        length = r["path_length_m"] if isinstance(r, dict) else r.path_length_m
        for v in (mine[i], module[i], rust[i]):
            assert v["first_collision_step"] == mine[i]["first_collision_step"]
            assert abs(v["path_length_m"] - length) < 1e-6
            assert v["reached"] == (status == "reached")
        if status == "collision":
            assert mine[i]["first_collision_step"] is not None
        if status == "reached":
            assert mine[i]["first_collision_step"] is None


# ------------------------------------------------------------------------------------------
# scenario errors

@pytest.mark.parametrize("edit, line, expected", [
    (lambda t: t.replace("    goal: [10.5, 10.5]\n", ""), 3, "robots[0].goal: missing key"),
    (lambda t: t.replace("radius_m: 0.3\n", "radiuss: 0.3\n"), 5, "robots[0].radiuss: unknown key"),
    (lambda t: t.replace("seed: 4}", "seed: 4, colour: red}"), 6, "obstacles.colour: unknown key"),
    (lambda t: t.replace("radius_m: 0.3\n", "radius_m: abc\n"), 5, 'robots[0].radius_m = "abc": invalid type'),
    (lambda t: t.replace("radius_m: 0.3\n", "radius_m: -1\n"), 5, "robots[0].radius_m = -1: must be ≥ 0"),
    (lambda t: t.replace("    radius_m: 0.3\n", "    max_speed_mps: -0.5\n"), 5,
     "robots[0].max_speed_mps = -0.5: must be > 0"),
    (lambda t: t.replace("speed_mps: 0.3", "speed_mps: -0.3"), 6, "obstacles.speed_mps"),
    (lambda t: t.replace("[1.5, 1.5, 0.785398]", "[0.2, 1.5, 0.0]"), 3, "robots[0].start (0.2, 1.5): inside an obstacle"),
    (lambda t: t.replace("count: 3", "count: 400"), 6, "obstacles.count = 400"),
    (lambda t: t.replace("coverage: 0.0", "coverage: 0.0, colour: 1"), 1, "map.colour: unknown key"),
    (lambda t: t.replace("{name: idwa}", "{name: idwa, weights: {foo: 1}}"), 7, "planner.weights.foo = 1"),
    (lambda t: t.replace("{name: idwa}", "{name: astar}"), 7, "planner.name"),
    (lambda t: t.replace("planner: {name: idwa}\n", ""), 1, "planner: missing key"),
    (lambda t: t.replace("{name: idwa}", "{name: idwa, gate: {extension_s: -1}}"), 7,
     "planner.gate.extension_s = -1: must be finite and ≥ 0"),
    (lambda t: t.replace("{name: idwa}", "{name: idwa, gate: {reflekt: true}}"), 7, "planner.gate.reflekt: unknown key"),
])
def test_scenario_errors_name_file_line_and_key(tmp_path, edit, line, expected):
    p = write(tmp_path, edit(BASE))
    with pytest.raises(ScenarioError) as e:
        load_scenario(p)
    msg = str(e.value)
    assert msg.startswith(f"{p}:{line}: "), msg
    assert expected in msg, msg
    assert isinstance(e.value, manoa.Error) and "\n" not in msg


def test_scenario_error_cli_exit_2_one_line(tmp_path, cli):
    p = write(tmp_path, BASE.replace("radius_m: 0.3\n", "radius_m: -1\n"))
    r = cli("simulate", p, "--json")
    assert r.returncode == 2
    assert r.stdout == ""
    assert r.stderr.strip().count("\n") == 0 and "Traceback" not in r.stderr and "panic" not in r.stderr
    assert r.stderr.strip() == f"manoa: error: {p}:5: robots[0].radius_m = -1: must be ≥ 0"


def test_yaml_syntax_error_and_missing_file(tmp_path, cli):
    p = write(tmp_path, BASE + "robots: [\n")
    r = cli("simulate", p)
    assert r.returncode == 2 and f"{p}:" in r.stderr and "Traceback" not in r.stderr
    r = cli("simulate", tmp_path / "nope.yaml")
    assert r.returncode == 2 and "no such file" in r.stderr


def test_map_file_relative_to_yaml(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "m.map").write_text("type octile\nheight 6\nwidth 8\nmap\n" + "........\n" * 6)
    p = write(tmp_path / "sub", BASE.replace("map: {width: 12, height: 12, coverage: 0.0, seed: 1}", "map: m.map")
              .replace("[10.5, 10.5]", "[6.5, 4.5]").replace("count: 3", "count: 1"))
    s = load_scenario(p)
    assert (s.map.width, s.map.height) == (8, 6)
    p2 = write(tmp_path, BASE.replace("map: {width: 12, height: 12, coverage: 0.0, seed: 1}", "map: missing.map"))
    with pytest.raises(ScenarioError, match=r"scene.yaml:1: map = \"missing.map\": no such file"):
        load_scenario(p2)


# ------------------------------------------------------------------------------------------
# simulate: JSON contract, exit codes, trace, determinism

def test_simulate_json_contract_and_trace(tmp_path, cli):
    p = write(tmp_path, BASE)
    tr = tmp_path / "run.jsonl"
    r = cli("simulate", p, "--seed", "5", "--json", "--trace", tr)
    assert r.returncode in (0, 1), r.stderr
    d = json.loads(r.stdout)
    assert d["seed"] == 5 and len(d["robots"]) == 1
    rob = d["robots"][0]
    assert set(rob) >= {"status", "moving_time_s", "path_length_m", "smoothness", "min_clearance_m"}
    assert rob["status"] in ("reached", "collision", "timeout")
    assert r.returncode == (0 if rob["status"] == "reached" else 1)
    lines = tr.read_text().splitlines()
    head = json.loads(lines[0])
    assert set(head) >= {"map", "robot_radius_m", "obstacle_radius_m", "dt_s"}
    assert set(head["map"]) >= {"width", "height", "resolution", "rows"}
    assert len(head["map"]["rows"]) == head["map"]["height"] == 12
    assert all(set(row) <= {".", "@"} and len(row) == 12 for row in head["map"]["rows"])
    steps = [json.loads(x) for x in lines[1:]]
    assert steps[0]["t"] == 0.0
    assert steps[0]["robots"][0][:3] == pytest.approx([1.5, 1.5, 0.785398])
    assert steps[0]["robots"][0][3:] == [0.0, 0.0]  # at rest
    assert len(steps) == round(steps[-1]["t"] / head["dt_s"]) + 1  # initial state + one line per step
    assert all(len(s["robots"][0]) == 5 and len(s["obstacles"]) == 3 for s in steps)
    assert np.allclose(np.diff([s["t"] for s in steps]), head["dt_s"])
    assert_trace_consistent(lines, d["robots"])


def test_same_seed_same_run(tmp_path):
    p = write(tmp_path, BASE)
    a = manoa.simulate(p, seed=11, trace=True)
    b = manoa.simulate(p, seed=11, trace=True)
    c = manoa.simulate(p, seed=12, trace=True)
    same = lambda r: {k: v for k, v in r.to_dict().items() if k != "wall_ms"}  # noqa: E731 (a timing)
    assert same(a) == same(b) and a.trace_lines == b.trace_lines
    assert a.trace_lines[1] != c.trace_lines[1]  # other obstacles


def test_exit_1_on_collision_or_timeout(tmp_path, cli):
    # a robot that cannot reach its goal in 3 s: timeout is an outcome, exit 1
    p = write(tmp_path, BASE + "sim: {max_time_s: 3.0}\n")
    r = cli("simulate", p, "--json")
    assert r.returncode == 1
    assert json.loads(r.stdout)["robots"][0]["status"] == "timeout"


def test_collision_detected_and_trace_agrees(tmp_path):
    # many fast obstacles, plain DWA: find a seed with a collision and check it independently
    text = BASE.replace("count: 3", "count: 25").replace("speed_mps: 0.3", "speed_mps: 0.5").replace(
        "{name: idwa}", "{name: dwa}")
    s = parse_scenario(text, check_world=False)
    for seed in range(20):
        res = manoa.simulate(s, seed=seed, trace=True)
        if res.robots[0].status == "collision":
            assert_trace_consistent(res.trace_lines, res.robots)
            v = independent_check(res.trace_lines)[0]
            assert v["first_collision_step"] == len(res.trace_lines) - 2  # the episode ends at the contact
            return
    pytest.fail("no collision in 20 seeds")


def test_two_robots_generated_blocks(tmp_path):
    res = manoa.simulate(EXAMPLES / "blocks-two-robots.yaml", trace=True)
    assert len(res.robots) == 2
    head = json.loads(res.trace_lines[0])
    assert any("@" in row for row in head["map"]["rows"])  # the raw generated map
    assert_trace_consistent(res.trace_lines, res.robots)


def test_examples_load():
    for p in sorted(EXAMPLES.glob("*.yaml")):
        s = load_scenario(p)
        assert s.planner in ("dwa", "idwa", "idwa-plus")


def test_checker_finds_planted_collisions():
    head = {"map": {"width": 4, "height": 3, "resolution": 1.0, "rows": ["....", ".@..", "...."]},
            "robot_radius_m": 0.3, "obstacle_radius_m": 0.2, "dt_s": 0.1, "goals": [[3.5, 2.5]],
            "goal_tolerance_m": 0.5}
    def step(t, x, y, obs):
        return json.dumps({"t": t, "robots": [[x, y, 0, 0, 0]], "obstacles": obs})
    ok = [json.dumps(head), step(0, 0.5, 0.5, [[3.5, 0.5]]), step(0.1, 2.5, 2.5, [[3.5, 0.5]]),
          step(0.2, 3.4, 2.4, [[3.5, 0.5]])]
    assert check_trace(ok)[0] == {"first_collision_step": None, "path_length_m": pytest.approx(
        math.hypot(2, 2) + math.hypot(0.9, 0.1)), "reached": True, "deadlocked": False, "steps": 3}
    near_cell = ok[:2] + [step(0.1, 1.5, 0.75, [[3.5, 0.5]])]  # 0.25 m below the blocked cell (1, 1)
    assert check_trace(near_cell)[0]["first_collision_step"] == 1
    near_obs = ok[:2] + [step(0.1, 3.0, 0.5, [[3.5, 0.5]])]
    assert check_trace(near_obs)[0]["first_collision_step"] == 1
    border = ok[:2] + [step(0.1, 0.25, 2.0, [[3.5, 0.5]])]
    assert check_trace(border)[0]["first_collision_step"] == 1
    for lines in (ok, near_cell, near_obs, border):
        assert [v["first_collision_step"] for v in independent_check(lines)] == [
            v["first_collision_step"] for v in check_trace(lines)]


def test_write_lines_atomic_leaves_nothing_on_failure(tmp_path):
    target = tmp_path / "t.jsonl"

    def lines():
        yield "{}"
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        write_lines_atomic(target, lines())
    assert list(tmp_path.iterdir()) == []


def test_gif_and_mp4(tmp_path, cli):
    p = write(tmp_path, BASE.replace("count: 3", "count: 2") + "sim: {max_time_s: 2.0}\n")
    gif = tmp_path / "run.gif"
    r = cli("simulate", p, "--gif", gif)
    assert r.returncode == 1 and gif.exists() and gif.read_bytes()[:3] == b"GIF"
    import shutil

    if shutil.which("ffmpeg") is None:
        r = cli("simulate", p, "--gif", tmp_path / "run.mp4")
        assert r.returncode == 2 and "ffmpeg" in r.stderr
    r = cli("simulate", p, "--gif", tmp_path / "run.avi")
    assert r.returncode == 2 and "unsupported" in r.stderr


def test_gate_options_from_yaml_change_the_planner(tmp_path):
    """IDWA+'s clearance gate can be set from the scenario; IDWA+ without its gate is another planner."""
    crowded = BASE.replace("count: 3", "count: 12").replace("seed: 4}", "seed: 8}").replace("{name: idwa}",
                                                                                          "{name: idwa-plus}")
    default = manoa.simulate(load_scenario(write(tmp_path, crowded, "a.yaml")), trace=True)
    off = crowded.replace("{name: idwa-plus}", "{name: idwa-plus, gate: {tiered: false, extension_s: 0, "
                          "span_floor: 0}}")
    plain = manoa.simulate(load_scenario(write(tmp_path, off, "b.yaml")), trace=True)
    same = crowded.replace("{name: idwa-plus}", "{name: idwa-plus, predict: constant_velocity, "
                           "gate: {tiered: true, extension_s: 2.0, reflect: false, span_floor: 1}}")
    explicit = manoa.simulate(load_scenario(write(tmp_path, same, "c.yaml")), trace=True)
    assert explicit.trace_lines == default.trace_lines  # the defaults spelled out: the same run
    assert plain.trace_lines != default.trace_lines


def test_obstacles_block_is_optional(tmp_path):
    """Without `obstacles` a scenario has no moving obstacles; `{count: 0}` alone is enough too."""
    import manoa
    from manoa.scenario import load_scenario

    text = BASE.replace("obstacles: {count: 3, radius_m: 0.3, speed_mps: 0.3, seed: 4}\n", "")
    for t in (text, text + "obstacles: {count: 0}\n"):
        r = manoa.simulate(load_scenario(write(tmp_path, t)))
        assert [x.status for x in r.robots] == ["reached"]
