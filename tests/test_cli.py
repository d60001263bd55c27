"""The command line: JSON contract, exit codes, and the bad-input corpus (one line on stderr, exit 2)."""

import json
import math

import pytest

PLANNERS = ["astar", "theta", "shortcut", "optimal"]


@pytest.mark.parametrize("planner", PLANNERS)
def test_plan_json_contract(cli, small_map, planner):
    r = cli("plan", small_map, "--start", 0.5, 0.5, "--goal", 4.5, 3.5, "--planner", planner, "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    for key in ["planner", "status", "length_m", "nodes", "turns", "path", "wall_ms", "seed"]:
        assert key in d
    assert d["planner"] == planner and d["status"] == "ok"
    assert d["path"][0] == [0.5, 0.5] and d["path"][-1] == [4.5, 3.5]
    length = sum(math.dist(a, b) for a, b in zip(d["path"], d["path"][1:]))
    assert abs(length - d["length_m"]) < 1e-9
    assert d["nodes"] == len(d["path"])


def test_plan_no_path_is_exit_1(cli, tmp_path):
    p = tmp_path / "enclosed.txt"
    p.write_text(".....\n.###.\n.#.#.\n.###.\n.....\n")
    r = cli("plan", p, "--start", 0.5, 0.5, "--goal", 2.5, 2.5, "--json")
    assert r.returncode == 1, r.stderr
    d = json.loads(r.stdout)
    assert d["status"] == "no_path" and d["path"] == []


def test_plan_options_reach_the_planner_and_bad_ones_exit_2(cli, tmp_path):
    # a diagonal step beside a cell that touches an obstacle: the clearance space forbids it at 0.6 cells,
    # the exact steps (option exact_steps) allow it
    p = tmp_path / "corner.txt"
    p.write_text("........\n........\n........\n...#....\n........\n........\n........\n........\n")
    args = ("plan", p, "--start", 1.5, 6.5, "--goal", 6.5, 1.5, "--clearance", 0.6, "--json")
    space = json.loads(cli(*args).stdout)
    exact = json.loads(cli(*args, "--option", "exact_steps=true").stdout)
    assert space["status"] == exact["status"] == "ok"
    assert exact["length_m"] <= space["length_m"] + 1e-9
    for bad, needle in [("bogus=1", "bogus"), ("exact_steps", "KEY=VALUE"), ("exact_steps=maybe", "true, false")]:
        r = cli("plan", p, "--start", 1.5, 6.5, "--goal", 6.5, 1.5, "--option", bad)
        assert r.returncode == 2 and needle in r.stderr, (bad, r.stderr)
        assert "Traceback" not in r.stderr


def test_plan_plot(cli, small_map, tmp_path):
    out = tmp_path / "p.png"
    r = cli("plan", small_map, "--start", 0.5, 0.5, "--goal", 4.5, 3.5, "--plot", out)
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 1000


BAD = [
    (["plan", "{missing}", "--start", "0.5", "0.5", "--goal", "1.5", "1.5"], "no such file"),
    (["plan", "{header}", "--start", "0.5", "0.5", "--goal", "1.5", "1.5"], "header.map:2"),
    (["plan", "{ragged}", "--start", "0.5", "0.5", "--goal", "1.5", "1.5"], "ragged.map:6"),
    (["plan", "{short}", "--start", "0.5", "0.5", "--goal", "1.5", "1.5"], "short.map"),
    (["plan", "{garbage}", "--start", "0.5", "0.5", "--goal", "1.5", "1.5"], "garbage.map"),
    (["plan", "{good}", "--start", "1.5", "2.5", "--goal", "4.5", "3.5"], "start"),
    (["plan", "{good}", "--start", "0.5", "0.5", "--goal", "9.5", "3.5"], "goal"),
    (["plan", "{good}", "--start", "nan", "0.5", "--goal", "4.5", "3.5"], "--start"),
    (["plan", "{good}", "--start", "0.5", "inf", "--goal", "4.5", "3.5"], "--start"),
    (["plan", "{good}", "--start", "0.5", "0.5", "--goal", "4.5", "3.5", "--clearance", "-1"], "--clearance"),
    (["plan", "{good}", "--start", "0.5", "0.5", "--goal", "4.5", "3.5", "--planner", "bogus"], "bogus"),
    (["plan", "{good}", "--start", "0.5", "0.5", "--goal", "4.5", "3.5", "--population", "0"], "--population"),
    (["plan", "{good}", "--start", "0.5", "--goal", "4.5", "3.5"], "--start"),
    (["plan", "{good}", "--start", "0.5", "0.5", "--goal", "4.5", "3.5", "--bogus"], "--bogus"),
    (["experiment", "nope"], "nope"),
]


@pytest.mark.parametrize("argv,needle", BAD)
def test_bad_input(cli, tmp_path, small_map, argv, needle):
    files = {
        "missing": tmp_path / "missing.map",
        "header": tmp_path / "header.map",
        "ragged": tmp_path / "ragged.map",
        "short": tmp_path / "short.map",
        "garbage": tmp_path / "garbage.map",
        "good": small_map,
    }
    files["header"].write_text("type octile\nheight two\nwidth 3\nmap\n...\n...\n")
    files["ragged"].write_text("type octile\nheight 2\nwidth 3\nmap\n...\n....\n")
    files["short"].write_text("type octile\nheight 3\nwidth 3\nmap\n...\n")
    files["garbage"].write_bytes(bytes(range(256)) * 4)
    argv = [a.format(**files) for a in argv]
    r = cli(*argv)
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert needle in lines[0], lines[0]
    assert "Traceback" not in r.stderr and "panicked" not in r.stderr


def test_experiment_paper_runs_the_four_experiments(cli, tmp_path):
    r = cli("experiment", "paper", "--runs", "1", "--seed", "2", "--out", tmp_path, "--no-progress")
    assert r.returncode == 0, r.stderr
    for suite in ("table2", "table3", "table4", "fig6"):
        assert (tmp_path / suite / "runs.csv").exists() and (tmp_path / suite / "table.md").exists()
    text = (tmp_path / "paper.md").read_text()
    assert "Experiment 1" in text and "Experiment 3" in text and "| MANOA-IDWA |" in text
    assert "Experiment 4" in text and "MANOA+-IDWA+-uncoordinated" in text
    assert "### Ablation of IDWA+'s parts" in text and "earn its budget" in text and "| MANOA+ |" in text
    assert "What each row knows" in text and "An FE is one decode" in text
    again = cli("experiment", "paper", "--runs", "1", "--seed", "2", "--out", tmp_path, "--no-progress")
    assert again.returncode == 0 and "0 run now" in again.stdout  # resumed: nothing left to run


def test_planner_help_lists_every_registry_planner(cli):
    from manoa import _native

    for command in ("plan", "scen"):
        r = cli(command, "--help")
        assert r.returncode == 0
        text = " ".join(r.stdout.split()).replace("- ", "-")  # argparse wraps at hyphens
        for name in _native.planner_names():
            assert f" {name} " in text.replace("|", " "), (command, name, text)
