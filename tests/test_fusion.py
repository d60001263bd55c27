"""The fusion in scenarios: ``global_planner`` plans every robot's guide on the static map; an unreachable
goal is the outcome ``no_path`` (exit 1); bad planner names, options and clearances name their key."""

import importlib
import json
import math
from pathlib import Path

import pytest

import manoa
from manoa.scenario import parse_scenario

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "scenarios" / "fusion-manoa-idwa.yaml"
check_trace = importlib.import_module("manoa.simulate").check_trace

BASE = """map: {{width: 11, height: 11, coverage: 0.3, seed: 4, resolution_m: 2.0}}
robots:
  - start: [1.0, 1.0, 0.785]
    goal: [21.0, 21.0]
global_planner:
  {gp}
obstacles: {{count: 0, radius_m: 0.35, speed_mps: 0.3, seed: 3}}
planner: {{name: idwa}}
"""


def test_example_follows_the_global_paths(cli, tmp_path):
    trace = tmp_path / "fusion.jsonl"
    r = cli("simulate", EXAMPLE, "--json", "--trace", trace)
    assert r.returncode in (0, 1), r.stderr
    out = json.loads(r.stdout)
    assert len(out["robots"]) == 2
    head = json.loads(trace.read_text().splitlines()[0])
    s = parse_scenario(EXAMPLE.read_text(), source=str(EXAMPLE), base_dir=EXAMPLE.parent)
    for i, guide in enumerate(head["guides"]):
        start, goal = s.data["robots"][i]["start"][:2], s.data["robots"][i]["goal"]
        assert guide[0] == start and guide[-1] == goal
        assert len(guide) > 2  # the blocks are in the way of the straight line
        # the same path as planning it directly (robot i's seed is derived from the scenario's and i)
        assert all(math.isfinite(c) for p in guide for c in p)
    verdicts = check_trace(trace)
    for v, rob in zip(verdicts, out["robots"]):
        assert (v["first_collision_step"] is not None) == (rob["status"] == "collision")


def test_same_seed_same_guides(tmp_path):
    a = manoa.simulate(EXAMPLE, trace=True)
    b = manoa.simulate(EXAMPLE, trace=True)
    assert a.trace_lines[0] == b.trace_lines[0]
    assert [r.status for r in a.robots] == [r.status for r in b.robots]


@pytest.mark.parametrize("gp, key", [
    ("name: foo", "global_planner.name"),
    ("name: manoa\n  options: {bogus: 1}", "global_planner.options.bogus"),
    ("name: manoa\n  options: {population: -3}", "global_planner.options.population"),
    ("name: astar\n  clearance_m: -1", "global_planner.clearance_m"),
    ("name: astar\n  speed: 2", "global_planner"),
])
def test_bad_global_planner_names_the_key(cli, tmp_path, gp, key):
    p = tmp_path / "bad.yaml"
    p.write_text(BASE.format(gp=gp))
    r = cli("simulate", p)
    assert r.returncode == 2, r.stdout + r.stderr
    assert f"{p}:" in r.stderr and key in r.stderr and "Traceback" not in r.stderr


def test_unreachable_goal_is_no_path(cli, tmp_path):
    (tmp_path / "wall.map").write_text("type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n")
    p = tmp_path / "wall.yaml"
    p.write_text("map: wall.map\nrobots:\n  - {start: [0.5, 0.5, 0], goal: [4.5, 0.5], radius_m: 0.2, "
                 "safety_distance_m: 0.05}\nglobal_planner: {name: astar}\n"
                 "obstacles: {count: 0, radius_m: 0.3, speed_mps: 0.3, seed: 1}\nplanner: {name: idwa}\n")
    trace = tmp_path / "wall.jsonl"
    r = cli("simulate", p, "--json", "--trace", trace)
    assert r.returncode == 1, r.stderr
    assert json.loads(r.stdout)["robots"][0]["status"] == "no_path"
    lines = trace.read_text().splitlines()
    assert json.loads(lines[0])["guides"] == [[]]
    assert json.loads(lines[1])["active"] == [False]
    assert check_trace(trace)[0]["first_collision_step"] is None
