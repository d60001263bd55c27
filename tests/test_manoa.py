"""MANOA planner from Python and the CLI: the JSON contract, reproducibility, the table2 suite."""

import json
import math

import numpy as np
import pytest

import manoa
from manoa.experiments import SUITES, run_suite
from manoa.experiments import table2

OPT = ["manoa", "noa", "hho", "woabat", "fho", "so"]


def test_registered():
    names = manoa._native.planner_names()
    for n in OPT:
        assert n in names
    assert "table2" in SUITES and "table2-movingai" in SUITES


def test_cli_json_contract(cli, tmp_path):
    m = manoa.GridMap.random(20, 20, 0.35, seed=3, style="blocks")
    path = tmp_path / "m.map"
    m.save(str(path))
    r = cli("plan", path, "--start", 0.5, 0.5, "--goal", 19.5, 19.5, "--planner", "manoa", "--seed", 7, "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["planner"] == "manoa" and d["status"] == "ok"
    conv = d["convergence"]
    assert len(conv) >= 2 and all(len(row) == 2 for row in conv)
    fes = [row[0] for row in conv]
    best = [row[1] for row in conv]
    assert fes == sorted(fes) and fes[-1] <= d["evaluations"]
    assert all(b2 <= b1 for b1, b2 in zip(best, best[1:]))
    pts = np.asarray(d["path"])
    assert pts[0].tolist() == [0.5, 0.5] and pts[-1].tolist() == [19.5, 19.5]
    assert math.isclose(float(np.sum(np.hypot(*np.diff(pts, axis=0).T))), d["length_m"], rel_tol=1e-9)
    for a, b in zip(pts, pts[1:]):
        assert manoa._native.segment_valid(m, tuple(a), tuple(b), 0.0)
    r2 = cli("plan", path, "--start", 0.5, 0.5, "--goal", 19.5, 19.5, "--planner", "noa", "--seed", 7, "--json",
             "--population", 10, "--fe-budget", 200)
    d2 = json.loads(r2.stdout)
    assert d2["evaluations"] == 200 and d2["status"] == "ok"


def test_seeds_reproducible_and_options():
    m = manoa.GridMap.random(25, 25, 0.4, seed=11, style="cells")
    a = manoa.plan(m, (0.5, 0.5), (24.5, 24.5), planner="manoa", seed=5)
    b = manoa.plan(m, (0.5, 0.5), (24.5, 24.5), planner="manoa", seed=5)
    assert np.array_equal(a.path, b.path) and np.array_equal(a.convergence, b.convergence)
    assert a.convergence.shape[1] == 2
    opt = manoa.plan(m, (0.5, 0.5), (24.5, 24.5), planner="optimal")
    assert a.length_m >= opt.length_m - 1e-9
    for name in OPT:
        p = manoa.plan(m, (0.5, 0.5), (24.5, 24.5), planner=name, seed=1, fe_budget=150, population=10)
        assert p.ok and p.evaluations == 150
    plus = manoa.plan(m, (0.5, 0.5), (24.5, 24.5), planner="manoa-plus", seed=5)
    assert plus.ok and plus.length_m <= a.length_m + 1e-9 and plus.searches >= 1 and plus.repairs >= 1
    same = manoa.plan(m, (0.5, 0.5), (24.5, 24.5), planner="manoa-plus", seed=5, refine=False, seed_astar=False,
                      corridor=0)
    assert np.array_equal(same.path, a.path)  # MANOA+ without its additions is the paper's MANOA
    with pytest.raises(manoa.ParameterError):
        manoa.plan(m, (0.5, 0.5), (24.5, 24.5), planner="manoa", population=1)
    with pytest.raises(manoa.ParameterError):
        manoa.plan(m, (0.5, 0.5), (24.5, 24.5), planner="hho", inertia=True)


def test_table2_smoke(tmp_path):
    suite = table2.make_suite(fe_budget=60, population=6)
    s = run_suite(suite, tmp_path, runs=1, jobs=2, progress=False)
    assert s["completed"] == s["trials"] > 0
    folder = tmp_path / "table2"
    for f in ["runs.csv", "table.md", "table.csv", "ablation.md", "ablation.csv", "paths-blocks40-30.png",
              "convergence-blocks40-20.png"]:
        assert (folder / f).exists(), f
    text = (folder / "table.md").read_text()
    for n in ["MANOA", "MANOA+", "MANOA+ initial population alone", "NOA", "HHO", "WOABAT", "FHO", "SO", "A*",
              "Theta*", "A* + shortcut", "optimum"]:
        assert f"| {n} |" in text, n
    assert "An FE is one decode" in text and "Wilcoxon" in text
    abl = (folder / "ablation.md").read_text()
    assert "NOA+init" in abl and "MANOA+ -corridor" in abl
    budget = (folder / "budget.md").read_text()
    assert "Wilcoxon p" in budget and "MANOA+" in budget
