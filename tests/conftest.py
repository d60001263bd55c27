import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MOVINGAI = ROOT.parent / "shared" / "benchmarks" / "movingai"


def run_cli(*args, cwd=None, timeout=300):
    """Runs ``python -m manoa ARGS``; returns the CompletedProcess (text)."""
    env = dict(os.environ)
    env.setdefault("MPLBACKEND", "Agg")
    return subprocess.run([sys.executable, "-m", "manoa", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, timeout=timeout, env=env)


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture
def movingai():
    if not MOVINGAI.is_dir():
        pytest.skip(f"Moving AI benchmark folder {MOVINGAI} is absent")
    return MOVINGAI


@pytest.fixture
def small_map(tmp_path):
    p = tmp_path / "m.map"
    p.write_text("type octile\nheight 4\nwidth 5\nmap\n.....\n.@@@.\n...@.\n.@...\n")
    return p


def _run_losing_a_worker(suite, out, rows_before, **kwargs):
    """Runs ``suite`` into ``out`` on a LocalCluster of two single-threaded worker processes and kills one
    worker's process once ``rows_before`` rows are in ``runs.csv``; returns the run's summary and the number of
    rows written when the worker died (``kwargs`` go to ``run_suite``)."""
    import threading
    import time

    from distributed import Client, LocalCluster

    from manoa.experiments.runner import read_rows, run_suite

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        result = {}
        t = threading.Thread(target=lambda: result.update(run_suite(
            suite, out, jobs=2, progress=False, report=False, dask=cluster.scheduler_address, **kwargs)))
        t.start()
        path = out / suite.name / "runs.csv"
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and len(read_rows(path, suite.columns)) < rows_before:
            time.sleep(0.05)
        with Client(cluster.scheduler_address) as c:
            written = len(read_rows(path, suite.columns))
            victim = sorted(c.scheduler_info()["workers"])[0]
            try:
                c.run(os._exit, 1, workers=[victim])  # the worker process dies mid-run
            except Exception:  # noqa: BLE001 - the dying worker cannot answer
                pass
        t.join(timeout=300)
        assert not t.is_alive()
    return result, written


@pytest.fixture
def lose_a_worker():
    """:func:`_run_losing_a_worker` (needs Dask distributed)."""
    return _run_losing_a_worker
