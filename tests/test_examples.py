"""The examples are true: every scenario loads, each comment's ``Run:`` line names its own file, and every
file a comment cites exists."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = sorted((ROOT / "examples" / "scenarios").glob("*.yaml"))
CITED = re.compile(r"[\w./-]+\.(?:yaml|map|scen|jsonl|png|pgm)\b")


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.name)
def test_scenario_loads_and_its_comments_are_true(path):
    from manoa.scenario import load_scenario

    load_scenario(path)
    comments = [line.split("#", 1)[1] for line in path.read_text(encoding="utf-8").splitlines() if "#" in line]
    for c in comments:
        if "Run:" in c:
            assert f"examples/scenarios/{path.name}" in c, f"{path.name}: {c.strip()}"
        for name in CITED.findall(c):
            if name.startswith(("run.", "examples/")) and not (ROOT / name).exists():
                assert name.startswith("run."), f"{path.name}: cites {name}, which does not exist"
            elif not name.startswith("run."):
                assert (path.parent / name).exists() or (ROOT / name).exists(), f"{path.name}: cites {name}"


def test_shipped_maze_map_and_scen_agree():
    from manoa import _native
    from manoa.planning import load_map, plan

    m = load_map(ROOT / "examples" / "maps" / "maze-32.map")
    rows = _native.load_scen(str(ROOT / "examples" / "maps" / "maze-32.scen"))
    assert len(rows) == 10
    for r in rows:
        p = plan(m, r["start"], r["goal"], planner="astar")
        assert p.ok and abs(p.length_m - r["optimal_length"]) < 1e-6
