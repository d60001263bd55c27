"""The experiment runner: seeds from names, resumable runs.csv, manifest checks, interruption."""

import csv
import json

import pytest

from manoa.experiments.runner import ExperimentError, Suite, Trial, read_rows, run_suite, trial_seed


def toy_suite(calls, fail_at=None):
    def make(runs, master):
        out = []
        for cfg in ["a", "b"]:
            for t in range(runs):
                def run(tr, cfg=cfg, t=t):
                    if fail_at is not None and (cfg, t) == fail_at:
                        raise KeyboardInterrupt
                    calls.append((cfg, t))
                    return {"value": (tr.seed % 1000) / 7.0}

                out.append(Trial(key={"config": cfg, "trial": t}, seed=trial_seed(master, "toy", cfg, t), run=run))
        return out

    return Suite(name="toy", description="toy", columns=["config", "trial", "seed", "value"],
                 key_columns=["config", "trial"], make_trials=make, config=lambda runs: {"configs": ["a", "b"]})


def test_seeds_depend_on_names_only():
    assert trial_seed(0, "s", "a", 1) == trial_seed(0, "s", "a", 1)
    assert trial_seed(0, "s", "a", 1) != trial_seed(0, "s", "b", 1)
    assert trial_seed(0, "s", "a", 1) != trial_seed(1, "s", "a", 1)


def test_resume_redoes_nothing(tmp_path):
    calls = []
    run_suite(toy_suite(calls), tmp_path, runs=3, seed=5, jobs=2, progress=False)
    assert len(calls) == 6
    rows = read_rows(tmp_path / "toy" / "runs.csv", ["config", "trial", "seed", "value"])
    assert len(rows) == 6
    calls.clear()
    s = run_suite(toy_suite(calls), tmp_path, runs=3, seed=5, jobs=1, progress=False)
    assert calls == [] and s["completed"] == 6
    m = json.loads((tmp_path / "toy" / "manifest.json").read_text())
    assert m["seed"] == 5 and m["runs"] == 3 and "git_revision" in m and "version" in m


def test_same_rows_on_any_thread_count(tmp_path):
    run_suite(toy_suite([]), tmp_path / "one", runs=4, seed=2, jobs=1, progress=False)
    run_suite(toy_suite([]), tmp_path / "two", runs=4, seed=2, jobs=2, progress=False)
    key = lambda r: (r["config"], r["trial"])  # noqa: E731
    a = sorted(read_rows(tmp_path / "one" / "toy" / "runs.csv", ["config", "trial", "seed", "value"]), key=key)
    b = sorted(read_rows(tmp_path / "two" / "toy" / "runs.csv", ["config", "trial", "seed", "value"]), key=key)
    assert a == b


def test_other_seed_is_refused_unless_fresh(tmp_path):
    run_suite(toy_suite([]), tmp_path, runs=2, seed=1, progress=False)
    with pytest.raises(ExperimentError, match="seed"):
        run_suite(toy_suite([]), tmp_path, runs=2, seed=2, progress=False)
    s = run_suite(toy_suite([]), tmp_path, runs=2, seed=2, fresh=True, progress=False)
    assert s["completed"] == 4


def test_a_larger_runs_grows_the_run_and_keeps_the_finished_trials(tmp_path):
    run_suite(toy_suite([]), tmp_path, runs=2, seed=1, progress=False)
    path = tmp_path / "toy" / "runs.csv"
    before = read_rows(path, ["config", "trial", "seed", "value"])
    calls = []
    s = run_suite(toy_suite(calls), tmp_path, runs=5, seed=1, jobs=1, progress=False)
    assert s["completed"] == 10 and s["ran_now"] == 6 and len(calls) == 6
    after = read_rows(path, ["config", "trial", "seed", "value"])
    assert after[:4] == before  # kept as they were, the new trials appended
    assert json.loads((tmp_path / "toy" / "manifest.json").read_text())["runs"] == 5
    fresh = run_suite(toy_suite([]), tmp_path / "fresh", runs=5, seed=1, jobs=2, progress=False)
    key = lambda r: (r["config"], r["trial"])  # noqa: E731
    assert sorted(after, key=key) == sorted(read_rows(tmp_path / "fresh" / "toy" / "runs.csv",
                                                     ["config", "trial", "seed", "value"]), key=key)
    assert fresh["completed"] == 10
    s = run_suite(toy_suite([]), tmp_path, runs=3, seed=1, progress=False)  # smaller: nothing to run
    assert s["ran_now"] == 0 and s["completed"] == 10


def test_interrupted_run_keeps_complete_rows_and_resumes(tmp_path):
    calls = []
    s = run_suite(toy_suite(calls, fail_at=("b", 0)), tmp_path, runs=3, seed=0, jobs=1, progress=False)
    assert s["interrupted"]
    runs_csv = tmp_path / "toy" / "runs.csv"
    kept = read_rows(runs_csv, ["config", "trial", "seed", "value"])
    assert 1 <= len(kept) < 6
    # a half-written last line (a kill during the write) is dropped on resume
    with open(runs_csv, "a") as f:
        f.write("b,2,123")
    calls.clear()
    s = run_suite(toy_suite(calls), tmp_path, runs=3, seed=0, jobs=2, progress=False)
    assert not s["interrupted"] and s["completed"] == 6
    assert len(calls) == 6 - len(kept)
    with open(runs_csv) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 6 and all(r["value"] for r in rows)


def test_planners_suite_smoke(cli, tmp_path):
    r = cli("experiment", "planners", "--runs", "1", "--out", tmp_path, "--no-progress", timeout=600)
    assert r.returncode == 0, r.stderr
    folder = tmp_path / "planners"
    for name in ["runs.csv", "manifest.json", "table.md", "table.csv"]:
        assert (folder / name).exists(), name
    rows = list(csv.DictReader(open(folder / "runs.csv")))
    assert len(rows) == 32
    for row in rows:
        assert row["status"] == "ok"
        assert float(row["ratio"]) >= 1 - 1e-9
        if row["planner"] == "optimal":
            assert abs(float(row["ratio"]) - 1) < 1e-12
    r2 = cli("experiment", "planners", "--runs", "1", "--out", tmp_path, "--seed", "9", "--no-progress")
    assert r2.returncode == 2 and "seed" in r2.stderr
