"""``--dask``: trials on a Dask distributed cluster give the rows of a local run, resume the same way, and
survive a lost worker (skipped when Dask distributed is not installed: ``pip install "manoa[dask]"``)."""

from __future__ import annotations

import pytest

distributed = pytest.importorskip("distributed", reason='Dask distributed not installed (pip install "manoa[dask]")')

from manoa.experiments import SUITES  # noqa: E402
from manoa.experiments.runner import read_rows, run_suite  # noqa: E402
from manoa.experiments.suite_file import TIMING_COLUMNS  # noqa: E402

SUITE = SUITES["table3"]


def _rows(folder):
    rows = read_rows(folder / "table3" / "runs.csv", SUITE.columns)
    for r in rows:
        for k in TIMING_COLUMNS:  # wall times
            r.pop(k)
    return sorted(rows, key=lambda r: (r["planner"], r["obstacles"], r["trial"]))


@pytest.fixture(scope="module")
def local_rows(tmp_path_factory):
    out = tmp_path_factory.mktemp("local")
    run_suite(SUITE, out, runs=1, seed=21, jobs=2, progress=False, report=False)
    return _rows(out)


def test_local_cluster_gives_the_rows_of_a_local_run(tmp_path, local_rows):
    s = run_suite(SUITE, tmp_path, runs=1, seed=21, jobs=2, progress=False, report=False, dask="local")
    assert s["completed"] == len(local_rows) and not s["interrupted"]
    assert _rows(tmp_path) == local_rows
    again = run_suite(SUITE, tmp_path, runs=1, seed=21, jobs=2, progress=False, report=False, dask="local")
    assert again["ran_now"] == 0  # resumed: nothing left


def test_a_lost_worker_loses_and_repeats_no_trial(tmp_path, local_rows, lose_a_worker):
    result, _ = lose_a_worker(SUITE, tmp_path, 3, runs=1, seed=21)
    assert result["completed"] == len(local_rows)
    rows = _rows(tmp_path)
    keys = [(r["planner"], r["obstacles"], r["trial"]) for r in rows]
    assert len(keys) == len(set(keys))  # none twice
    assert rows == local_rows  # none lost, the same values


def test_an_unreachable_scheduler_is_a_clear_error(tmp_path):
    from manoa.experiments.runner import ExperimentError

    with pytest.raises(ExperimentError, match="--dask"):
        run_suite(SUITE, tmp_path, runs=1, seed=21, jobs=1, progress=False, report=False,
                  dask="tcp://127.0.0.1:9")
