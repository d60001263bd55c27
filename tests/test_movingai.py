"""A* against the optima of the public Moving AI scenario files (skipped when the folder is absent)."""

import json

import pytest


def test_astar_matches_scen_optima(cli, movingai):
    scens = sorted(movingai.glob("*.scen"))
    assert scens
    checked = 0
    for scen in scens:
        r = cli("scen", scen, "--planner", "astar", "--limit", 40, "--json")
        assert r.returncode == 0, r.stderr
        d = json.loads(r.stdout)
        for row in d["rows"]:
            assert row["status"] == "ok"
            assert abs(row["length_m"] - row["optimum_m"]) < 1e-6, (scen.name, row)
            checked += 1
    assert checked >= 40 * len(scens) // 2


def test_optimal_never_longer_than_scen_optimum(cli, movingai):
    scen = movingai / "room-32-32-4-random-1.scen"
    if not scen.exists():
        pytest.skip(f"{scen} absent")
    r = cli("scen", scen, "--planner", "optimal", "--limit", 30, "--json")
    assert r.returncode == 0, r.stderr
    for row in json.loads(r.stdout)["rows"]:
        assert row["length_m"] <= row["optimum_m"] + 1e-8  # the file rounds to 8 decimals


def test_scen_text_report(cli, movingai):
    r = cli("scen", movingai / "maze-32-32-2-even-1.scen", "--limit", 5)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1].startswith("total: 5/5 ok")
