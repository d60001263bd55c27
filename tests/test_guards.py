"""Issue 12 item 4: the cell limit is derived from planning memory and named with it, ``MANOA_MAX_CELLS``
changes it (a bad value is exit 2 naming the variable), maps are refused before they are copied, planning
and ``inflate`` check the limit in force; loads and plans show progress on a terminal only, never in
``--json`` output. The metaheuristic planners on Nav2's depot report their coarse grid."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

import manoa
from manoa import _progress, cli as manoa_cli
from test_limits import refused

ROS = Path(__file__).resolve().parent.parent.parent / "shared" / "benchmarks" / "ros"


def test_the_cell_limit_names_the_memory_and_the_variable(cli, tmp_path):
    p = tmp_path / "big.map"
    p.write_text("type octile\nheight 20000\nwidth 20000\nmap\n.\n")
    msg = refused(cli, "plan", p, "--start", 0.5, 0.5, "--goal", 1.5, 1.5, names=["big.map:", "20000×20000"],
                  limit=16777216)
    assert "400 M cells need about 17.9 GiB to plan on" in msg and "MANOA_MAX_CELLS" in msg, msg


def test_manoa_max_cells_lowers_and_raises_the_limit(cli, tmp_path, monkeypatch):
    small = tmp_path / "s.map"
    small.write_text("type octile\nheight 4\nwidth 5\nmap\n" + ".....\n" * 4)
    monkeypatch.setenv("MANOA_MAX_CELLS", "10")
    refused(cli, "plan", small, "--start", 0.5, 0.5, "--goal", 1.5, 1.5, names=["s.map", "5×4", "MANOA_MAX_CELLS"],
            limit=10)
    # raised: the 20000 × 20000 header passes the size check and the missing rows are reported instead
    big = tmp_path / "big.map"
    big.write_text("type octile\nheight 20000\nwidth 20000\nmap\n.\n")
    monkeypatch.setenv("MANOA_MAX_CELLS", "500_000_000")
    msg = refused(cli, "plan", big, "--start", 0.5, 0.5, "--goal", 1.5, 1.5, names=["big.map"])
    assert "limit" not in msg, msg
    monkeypatch.setenv("MANOA_MAX_CELLS", "lots")
    refused(cli, "plan", small, "--start", 0.5, 0.5, "--goal", 1.5, 1.5, names=["MANOA_MAX_CELLS = lots"])


def test_from_array_is_refused_before_its_copy():
    view = np.broadcast_to(np.zeros((1, 1), dtype=bool), (20000, 20000))  # no memory behind it
    with pytest.raises(manoa.ParameterError, match=r"array = 20000×20000 cells: 400 M cells need about"):
        manoa.GridMap.from_array(view)


def test_planning_and_inflate_check_the_limit_in_force(monkeypatch):
    m = manoa.GridMap.from_ascii("..........\n" * 10)
    assert manoa.plan(m, (0.5, 0.5), (9.5, 9.5)).ok
    monkeypatch.setenv("MANOA_MAX_CELLS", "50")
    with pytest.raises(manoa.ParameterError, match=r"map = 10×10 cells: 100 cells .* limit of 50 cells"):
        manoa.plan(m, (0.5, 0.5), (9.5, 9.5))
    with pytest.raises(manoa.ParameterError, match="MANOA_MAX_CELLS"):
        m.inflate(0.5)


def test_progress_shows_on_a_terminal_only_and_never_in_json(capsys, monkeypatch, small_map):
    monkeypatch.setattr(_progress, "enabled", lambda: True)
    monkeypatch.setattr(_progress, "AFTER_S", 0.0)
    code = manoa_cli.main(["plan", str(small_map), "--start", "0.5", "0.5", "--goal", "4.5", "0.5", "--json"])
    out = capsys.readouterr()
    assert code == 0
    assert json.loads(out.out)["status"] == "ok"  # stdout is the JSON object alone
    assert "loading m.map" in out.err and "planning (astar)" in out.err, out.err
    monkeypatch.setattr(_progress, "enabled", lambda: False)
    manoa_cli.main(["plan", str(small_map), "--start", "0.5", "0.5", "--goal", "4.5", "0.5", "--json"])
    assert capsys.readouterr().err == ""


@pytest.mark.skipif(not (ROS / "depot.yaml").is_file(), reason="the ROS benchmark folder is absent")
def test_manoa_on_the_depot_runs_on_a_coarse_grid(cli):
    r = cli("plan", ROS / "depot.yaml", "--start", 14, 1.5, "--goal", 28.5, 10.5, "--planner", "manoa", "--json",
            timeout=120)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["coarse_factor"] == 7 and d["fallback"] is False and d["evaluations"] == 2000
    assert d["path"][0] == [14, 1.5] and d["path"][-1] == [28.5, 10.5]
    m = manoa.GridMap.load(str(ROS / "depot.yaml"))
    theta = manoa.plan(m, (14, 1.5), (28.5, 10.5), planner="theta")
    assert theta.length_m <= d["length_m"] < 1.2 * theta.length_m
    assert math.isclose(d["length_m"], float(np.sum(np.linalg.norm(np.diff(np.array(d["path"]), axis=0), axis=1))))


@pytest.mark.skipif(not (ROS / "depot.yaml").is_file(), reason="the ROS benchmark folder is absent")
def test_the_papers_method_at_full_size_on_the_depot_is_refused_not_ground():
    m = manoa.GridMap.load(str(ROS / "depot.yaml"))
    with pytest.raises(manoa.ParameterError, match=r"fe_budget = 2000: on a grid of 604 cells a side"):
        manoa.plan(m, (14, 1.5), (28.5, 10.5), planner="manoa", coarse_side=0)


def test_scen_progress_on_a_terminal_keeps_json_clean(capsys, monkeypatch):
    from conftest import ROOT

    monkeypatch.setattr(_progress, "enabled", lambda: True)
    monkeypatch.setattr(_progress, "AFTER_S", 0.0)
    code = manoa_cli.main(["scen", str(ROOT / "examples/maps/maze-32.scen"), "--limit", "3", "--json"])
    out = capsys.readouterr()
    assert code == 0
    assert json.loads(out.out)["total"]["rows"] == 3
    assert "maze-32.scen (astar)" in out.err and "loading maze-32.map" in out.err, out.err
