"""Suite files (``manoa experiment FILE.yaml``): the example runs, resume and growth keep rows, a LocalCluster gives
the rows of a local run, a lost worker loses and repeats no trial, and a bad file is exit 2 naming file and key."""

from __future__ import annotations

import csv
import importlib.util
import json
import re
from pathlib import Path

import pytest

from manoa.cli import main
from manoa.experiments.runner import read_rows, run_suite, trial_seed
from manoa.experiments.suite_file import SuiteFileError, load_suite_file
from manoa.experiments.user_suite import make_suite
from manoa.experiments.suite_file import TIMING_COLUMNS

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "suites" / "crowds.yaml"

#: A small suite (two planners × two counts, open 12 m map): fast enough to run many times.
SMALL = """\
name: small
scenario:
  map: {width: 12, height: 12, coverage: 0.1, seed: 2, max_block_cells: 2, keep_free: [[4, 4, 8, 8]]}
  robots: [{start: [1.5, 1.5, 0.785398], goal: [10.5, 10.5]}]
  obstacles: {count: 2, radius_m: 0.3, speed_mps: [0.2, 0.4], seed: 0}
  planner: {name: idwa}
  sim: {max_time_s: 60}
vary:
  planner:
    DWA: {planner.name: dwa}
    IDWA+: {planner.name: idwa-plus}
  obstacles: {key: obstacles.count, values: [2, 6]}
seeds: {from: [obstacles]}
"""


def _write(tmp_path: Path, text: str, name: str = "suite.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def _rows(folder: Path, suite) -> list:
    rows = read_rows(folder / suite.name / "runs.csv", suite.columns)
    for r in rows:
        for k in TIMING_COLUMNS:  # wall times
            r.pop(k)
    return sorted(rows, key=lambda r: tuple(r[k] for k in suite.key_columns))


def test_the_example_suite_runs_with_traces_and_checks_them(tmp_path, capsys):
    code = main(["experiment", str(EXAMPLE), "--runs", "1", "--out", str(tmp_path), "--no-progress", "--trace"])
    assert code == 0, capsys.readouterr().err
    folder = tmp_path / "crowds"
    suite = make_suite(load_suite_file(EXAMPLE))
    rows = read_rows(folder / "runs.csv", suite.columns)
    assert len(rows) == 3 * 2 * 2  # planners × counts × robot sets × 1 run
    assert {r["robot_count"] for r in rows} == {"1", "2"}
    by = {(r["planner"], r["obstacles"], r["robots"]): r for r in rows}
    for n in ("5", "15"):  # the seed rule: every planner of a trial meets the same obstacles
        assert len({by[(p, n, "one")]["seed"] for p in ("DWA", "IDWA", "IDWA+")}) == 1
    assert by[("DWA", "5", "one")]["seed"] != by[("DWA", "15", "one")]["seed"]
    assert int(by[("IDWA", "5", "one")]["seed"]) == trial_seed(0, "crowds", "obstacles=5", "robots=one", 0)
    table = (folder / "table.md").read_text(encoding="utf-8")
    assert table.count("\n| ") == 1 + 12  # header and one line per combination
    check = (folder / "trace-check.md").read_text(encoding="utf-8")
    assert "12 traces checked" in check and "0 disagreements" in check
    assert (folder / "traces" / "IDWA+-15-crossing-0.jsonl").exists()
    assert (folder / "table.csv").exists() and (folder / "manifest.json").exists()
    assert (folder / "paths-15-crossing.png").stat().st_size > 0  # the figure the file names


def test_a_row_replays_with_manoa_simulate(tmp_path, capsys):
    """A row's seed is its scenario's obstacles.seed: ``manoa simulate scenarios/{labels}.yaml --seed SEED`` gives
    the row."""
    import json

    suite = make_suite(load_suite_file(_write(tmp_path, SMALL)))
    run_suite(suite, tmp_path, runs=1, seed=3, jobs=1, progress=False, report=False)
    row = next(r for r in read_rows(tmp_path / "small" / "runs.csv", suite.columns)
               if (r["planner"], r["obstacles"]) == ("IDWA+", "6"))
    scen = tmp_path / "small" / "scenarios" / "IDWA+-6.yaml"
    assert len(list(scen.parent.glob("*.yaml"))) == 4
    code = main(["simulate", str(scen), "--seed", row["seed"], "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == (0 if row["status"] == "reached" else 1)
    assert out["robots"][0]["status"] == row["status"]
    assert repr(out["robots"][0]["path_length_m"]) == row["path_length_m"]


def test_labels_that_would_share_a_file_name_are_refused(tmp_path):
    text = SMALL.replace("DWA: {planner.name: dwa}", "a b: {planner.name: dwa}").replace(
        "IDWA+: {planner.name: idwa-plus}", "a_b: {planner.name: idwa-plus}")
    with pytest.raises(SuiteFileError, match="share the file name 'a_b-2'"):
        make_suite(load_suite_file(_write(tmp_path, text)))


def test_an_interrupted_run_resumes_keeping_its_rows_and_a_larger_runs_grows_it(tmp_path, monkeypatch):
    import sys

    sim = sys.modules["manoa.simulate"]  # the module (the package's ``manoa.simulate`` is the function)
    spec = load_suite_file(_write(tmp_path, SMALL))
    suite = make_suite(spec)
    fresh = tmp_path / "fresh"
    run_suite(suite, fresh, runs=2, seed=4, jobs=2, progress=False, report=False)
    want = _rows(fresh, suite)
    assert len(want) == 8

    real, calls = sim.simulate, []

    def interrupted(*a, **k):
        calls.append(1)
        if len(calls) == 4:
            raise KeyboardInterrupt  # as Ctrl-C in the middle of the run
        return real(*a, **k)

    monkeypatch.setattr(sim, "simulate", interrupted)
    out = tmp_path / "out"
    s = run_suite(suite, out, runs=1, seed=4, jobs=1, progress=False)
    assert s["interrupted"] and 2 <= s["completed"] <= 3  # a trial finished beside the interrupted one may be lost
    kept = read_rows(out / "small" / "runs.csv", suite.columns)
    assert len(kept) == s["completed"]
    with open(out / "small" / "runs.csv", "a", encoding="utf-8") as f:
        f.write("IDWA+,6,0,123,reach")  # a line cut short by a kill
    monkeypatch.setattr(sim, "simulate", real)
    s = run_suite(suite, out, runs=1, seed=4, jobs=2, progress=False)
    assert s["ran_now"] == 4 - len(kept) and s["completed"] == 4 and not s["interrupted"]
    assert read_rows(out / "small" / "runs.csv", suite.columns)[:len(kept)] == kept  # kept as they were
    s = run_suite(suite, out, runs=2, seed=4, jobs=2, progress=False)  # grows: adds trial 1 of each
    assert s["ran_now"] == 4 and s["completed"] == 8
    assert _rows(out, suite) == want  # the rows of a fresh run of that size
    assert (out / "small" / "table.md").exists()


def test_a_figure_without_a_compared_variation_draws_one_run(tmp_path):
    text = SMALL + "figures: [{name: one, at: {planner: IDWA+, obstacles: 6}, trial: 1}]\n"
    suite = make_suite(load_suite_file(_write(tmp_path, text)))
    s = run_suite(suite, tmp_path, runs=1, seed=0, jobs=2, progress=False)
    assert not (tmp_path / "small" / "one.png").exists()  # trial 1 has not run
    s = run_suite(suite, tmp_path, runs=2, seed=0, jobs=2, progress=False)
    assert str(tmp_path / "small" / "one.png") in s["outputs"]


def test_a_changed_file_is_refused_unless_fresh(tmp_path):
    from manoa.experiments.runner import ExperimentError

    suite = make_suite(load_suite_file(_write(tmp_path, SMALL)))
    run_suite(suite, tmp_path, runs=1, seed=0, jobs=2, progress=False, report=False)
    changed = make_suite(load_suite_file(_write(tmp_path, SMALL.replace("values: [2, 6]", "values: [2, 7]"))))
    with pytest.raises(ExperimentError, match="configuration"):
        run_suite(changed, tmp_path, runs=1, seed=0, jobs=2, progress=False, report=False)
    s = run_suite(changed, tmp_path, runs=1, seed=0, jobs=2, progress=False, report=False, fresh=True)
    assert s["completed"] == 4


def test_a_template_file_and_a_second_seeded_key(tmp_path):
    """``scenario:`` may name a scenario file; a second key path in ``seeds.set`` gets a seed of its own."""
    from manoa import _native

    (tmp_path / "scen.yaml").write_text(
        "map: {width: 12, height: 12, coverage: 0.15, seed: 1}\n"
        "robots: [{start: [1.5, 1.5, 0.785398], goal: [10.5, 10.5]}]\n"
        "obstacles: {count: 2, radius_m: 0.3, speed_mps: 0.3, seed: 9}\n"
        "planner: {name: idwa}\nsim: {max_time_s: 40}\n", encoding="utf-8")
    spec = load_suite_file(_write(tmp_path, "scenario: scen.yaml\nruns: 2\nseeds: {set: [obstacles.seed, map.seed]}\n"))
    assert spec.name == "suite" and spec.variations == [] and len(spec.combinations) == 1
    suite = make_suite(spec)
    trials = suite.make_trials(2, 5)
    assert [t.key for t in trials] == [{"trial": 0}, {"trial": 1}]
    from manoa.experiments.user_suite import _seeded

    assert spec.seed_rule() == [("obstacles.seed", None), ("map.seed", None)]
    data = _seeded({"obstacles": {}, "map": {}}, spec.seed_rule(), trials[0].seed)
    assert data["obstacles"]["seed"] == trials[0].seed
    assert data["map"]["seed"] == int(_native.derive_seed(trials[0].seed, ["map.seed"])) != trials[0].seed
    s = run_suite(suite, tmp_path / "out", runs=2, seed=5, jobs=2, progress=False)
    assert s["completed"] == 2


def test_the_seed_rule_names_labels_derives_per_key_and_per_robot(tmp_path):
    """``seeds.names: labels`` names a trial by its labels alone; ``{PATH: [NAMES]}`` gives ``derive_seed(seed,
    NAMES)``; ``robots[*].global_seed`` gives every robot its own seed, ``*`` in the names its index."""
    from manoa import _native
    from manoa.experiments.runner import trial_seed
    from manoa.experiments.user_suite import _seeded

    body = ("scenario:\n  map: {width: 12, height: 12, coverage: 0.1, seed: 1}\n"
            "  robots: [{start: [1.5, 1.5], goal: [10.5, 10.5]}, {start: [10.5, 1.5], goal: [1.5, 10.5]}]\n"
            "  global_planner: {name: astar}\n  planner: {name: idwa}\n  obstacles: {count: 2}\n"
            "vary:\n  obstacles: {key: obstacles.count, values: [1, 2]}\n"
            "seeds:\n  names: labels\n"
            "  set: [{obstacles.seed: [obs]}, {\"robots[*].global_seed\": [g, \"*\"]}, {map.seed: []}]\n")
    spec = load_suite_file(_write(tmp_path, body))
    t = make_suite(spec).make_trials(1, 7)
    assert t[1].key == {"obstacles": "2", "trial": 0} and t[1].seed == trial_seed(7, "suite", "2", 0)
    data = _seeded(json.loads(spec.combinations[1].scenario.to_json()), spec.seed_rule(), t[1].seed)
    assert data["obstacles"]["seed"] == int(_native.derive_seed(t[1].seed, ["obs"]))
    assert [r["global_seed"] for r in data["robots"]] == [int(_native.derive_seed(t[1].seed, ["g", str(i)]))
                                                          for i in range(2)]
    assert data["map"]["seed"] == t[1].seed
    s = run_suite(make_suite(spec), tmp_path / "out", runs=1, seed=7, jobs=1, progress=False)
    assert s["completed"] == 2
    with open(tmp_path / "out" / "suite" / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    # two robots with global paths: growth and deviation against them (over the robots that arrive, so NaN
    # exactly where none does), the failure classes
    assert all(json.loads(r["events"]) for r in rows)
    assert all((r["global_length_m"] not in ("", "nan")) == (int(r["reached"]) > 0) for r in rows)
    assert any(int(r["reached"]) > 0 for r in rows)
    for bad, why in [("names: column", "seeds.names"), ("set: [{\"robots[*].global_seed\": 3}]", "a list of names"),
                     ("set: [\"robots[*].global_seed\"]", "needs its derivation names")]:
        text = body.replace("  names: labels\n", "  " + bad + "\n" if bad.startswith("names") else "")
        if not bad.startswith("names"):
            text = text.replace("  set: [{obstacles.seed: [obs]}, {\"robots[*].global_seed\": [g, \"*\"]}, "
                                "{map.seed: []}]\n", "  " + bad + "\n")
        with pytest.raises(SuiteFileError, match=re.escape(why)):
            load_suite_file(_write(tmp_path, text))


BAD = [
    ("colour: red\n" + SMALL, "suite.yaml:1: colour: unknown key"),
    (SMALL.replace("DWA: {planner.name: dwa}", "DWA: {planner.name: teb}"), "suite.yaml:10: planner.name = teb"),
    (SMALL.replace("DWA: {planner.name: dwa}", "DWA: {planner..name: dwa}"), "suite.yaml:10: vary.planner.DWA.planner..name"),
    (SMALL.replace("DWA: {planner.name: dwa}", "DWA: {\"robots[2].radius_m\": 0.2}"), "suite.yaml:10: vary.planner.DWA: robots[2]"),
    (SMALL.replace("values: [2, 6]", "values: [2, -6]"), "suite.yaml:12: obstacles.count"),
    (SMALL.replace("values: [2, 6]", "values: []"), "suite.yaml:12: vary.obstacles.values: expected a non-empty list"),
    (SMALL.replace("seeds: {from: [obstacles]}", "seeds: {from: [planners]}"), "suite.yaml:13: seeds.from"),
    (SMALL.replace("name: small", "name: ../up"), "suite.yaml:1: name"),
    (SMALL.replace("  obstacles: {key", "  trial: {key"), "suite.yaml:12: vary.trial"),
    (SMALL.replace("coverage: 0.1,", "coverage: 0.1, max_block_cells: 0,").replace("max_block_cells: 2, ", ""),
     "suite.yaml:3: map.max_block_cells = 0"),
    ("runs: 0\n" + SMALL, "suite.yaml:1: runs: 0"),
    (SMALL + "figures: [{name: f, compare: planner}]\n", "suite.yaml:14: figures[0].at: obstacles: missing"),
    (SMALL + "figures: [{name: f, compare: planner, at: {obstacles: 3}}]\n",
     "suite.yaml:14: figures[0].at.obstacles: 3: not a label of obstacles (2, 6)"),
    ("name: x\nvary: {}\n", "suite.yaml:1: scenario: missing key"),
    ("scenario: nowhere.yaml\n", "suite.yaml:1: scenario: \"nowhere.yaml\": no such scenario file"),
    ("scenario: {map: [\n", "suite.yaml:2: not valid YAML"),
]


@pytest.mark.parametrize("text,message", BAD, ids=[m.split(": ", 1)[1][:40] for _, m in BAD])
def test_a_bad_suite_file_is_exit_2_naming_the_file_and_key(tmp_path, capsys, text, message):
    p = _write(tmp_path, text)
    code = main(["experiment", str(p), "--out", str(tmp_path / "out"), "--no-progress"])
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.startswith("manoa: error: ") and message in err, err
    assert "Traceback" not in err and not (tmp_path / "out").exists()


def test_a_missing_suite_file_is_exit_2(tmp_path, capsys):
    code = main(["experiment", str(tmp_path / "none.yaml"), "--out", str(tmp_path)])
    assert code == 2 and "none.yaml: no such suite file" in capsys.readouterr().err


def test_errors_name_the_patch_line(tmp_path):
    with pytest.raises(SuiteFileError, match=r"suite\.yaml:11: planner\.name = teb.*\(in planner=IDWA\+, obstacles=2\)"):
        load_suite_file(_write(tmp_path, SMALL.replace("IDWA+: {planner.name: idwa-plus}", "IDWA+: {planner.name: teb}")))


needs_dask = pytest.mark.skipif(importlib.util.find_spec("distributed") is None,
                                reason='Dask distributed not installed (pip install "manoa[dask]")')


@pytest.fixture(scope="module")
def dask_case(tmp_path_factory):
    d = tmp_path_factory.mktemp("dask")
    suite = make_suite(load_suite_file(_write(d, SMALL)))
    run_suite(suite, d / "local", runs=3, seed=11, jobs=2, progress=False, report=False)
    return suite, _rows(d / "local", suite)


@needs_dask
def test_a_local_cluster_gives_the_rows_of_a_local_run(tmp_path, dask_case):
    suite, want = dask_case
    s = run_suite(suite, tmp_path, runs=3, seed=11, jobs=2, progress=False, report=False, dask="local")
    assert s["completed"] == len(want) == 12 and not s["interrupted"]
    assert _rows(tmp_path, suite) == want


@needs_dask
def test_a_lost_worker_loses_and_repeats_no_trial(tmp_path, dask_case, lose_a_worker):
    suite, want = dask_case
    result, written = lose_a_worker(suite, tmp_path, 2, runs=3, seed=11)
    assert written < len(want)  # the worker died while trials were left
    rows = _rows(tmp_path, suite)
    keys = [tuple(r[k] for k in suite.key_columns) for r in rows]
    assert len(keys) == len(set(keys))  # none twice
    assert result["completed"] == len(want) and rows == want  # none lost, the same values
