"""The experiment runner: a suite is scenarios × planner configurations × trials.

Every trial has a name (its key columns) and a seed derived from the master seed and that name, so
adding a configuration never shifts another's seeds, and the same seed gives the same row on any
thread count. Trials run in parallel threads (the native calls release the GIL); each finished
trial is appended at once, as one complete line, to ``DIR/NAME/runs.csv``. Started again, a run
reads the rows already there and redoes none of them; a trailing partial line (a run killed while
writing) is dropped. ``manifest.json`` records the version, git revision, master seed and the
resolved configuration; rerunning into a folder whose manifest differs is refused unless asked to
start afresh.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import platform
import subprocess
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence

from .. import _native
from ..exceptions import Error


class ExperimentError(Error):
    """A run that cannot start: a conflicting manifest, an unknown suite, a bad option."""


@dataclass(frozen=True)
class Trial:
    """One trial: its key columns (which, with the suite name, make its name) and its seed."""

    key: Dict[str, Any]
    seed: int
    run: Callable[["Trial"], Dict[str, Any]]

    def name(self) -> str:
        return "/".join(f"{k}={v}" for k, v in self.key.items())


@dataclass
class Suite:
    """A named experiment: how to list its trials, the columns of ``runs.csv``, and the report."""

    name: str
    description: str
    columns: Sequence[str]
    key_columns: Sequence[str]
    make_trials: Callable[[int, int], List[Trial]]  # (runs, master seed) -> trials
    config: Callable[[int], Dict[str, Any]]  # (runs) -> the resolved configuration, for the manifest
    report: Optional[Callable[[Path, List[Dict[str, str]]], List[Path]]] = None
    default_runs: int = 20
    options: Dict[str, Any] = field(default_factory=dict)  # option → default; passed to make_trials as keywords


#: Most trials per configuration (``--runs``): the largest suite runs ~50 configurations, so 10,000 runs is
#: already half a million trials.
MAX_RUNS = 10_000


#: The ``status`` of a row whose trial could not run on this machine; a later run of the folder tries it again.
SKIPPED = "skipped"


def trial_seed(master: int, suite: str, *names: Any) -> int:
    """The seed of a trial named ``names`` in ``suite`` (see ``manoa_optim::derive_seed``)."""
    return int(_native.derive_seed(int(master), [suite, *[str(n) for n in names]]))


def git_revision() -> str:
    """The git revision of the source: the checkout this package runs from (an editable install), else the
    one the native module was built from (``_native.__git_revision__``, ``-dirty`` when the tree had
    uncommitted changes), else ``"unknown"``."""
    try:
        here = Path(__file__).resolve().parent
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=5, check=False
        )
        rev = out.stdout.strip()
        if out.returncode == 0 and rev:
            return rev
    except (OSError, subprocess.SubprocessError):
        pass
    return str(getattr(_native, "__git_revision__", "unknown"))


def _key_of(row: Dict[str, Any], key_columns: Sequence[str]) -> tuple:
    return tuple(str(row[k]) for k in key_columns)


def read_rows(path: Path, columns: Sequence[str]) -> List[Dict[str, str]]:
    """The complete rows of a ``runs.csv`` (a trailing partial line is dropped)."""
    if not path.exists():
        return []
    text = path.read_text(encoding="utf-8")
    if text and not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]  # a line cut short by an interruption
    rows = []
    reader = csv.DictReader(io.StringIO(text))
    if reader.fieldnames is not None and list(reader.fieldnames) != list(columns):
        raise ExperimentError(f"{path}: columns {reader.fieldnames} differ from this suite's {list(columns)}")
    for row in reader:
        if None in row.values() or None in row:
            continue
        rows.append(row)
    return rows


def _rewrite_clean(path: Path, columns: Sequence[str], rows: List[Dict[str, str]]) -> None:
    tmp = path.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(columns), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow(r)
    os.replace(tmp, path)


def _format_row(columns: Sequence[str], row: Dict[str, Any]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(columns), lineterminator="\n", extrasaction="ignore")
    w.writerow({k: _fmt(row.get(k, "")) for k in columns})
    return buf.getvalue()


def _fmt(v: Any) -> Any:
    if isinstance(v, float):
        return repr(v)
    return v


def _progress(total: int, initial: int, desc: str, enabled: bool):
    if not enabled:
        return None
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        return None
    return tqdm(total=total, initial=initial, desc=desc, unit="trial", file=sys.stderr, dynamic_ncols=True)


def run_suite(
    suite: Suite,
    out_dir: Path,
    runs: Optional[int] = None,
    seed: int = 0,
    jobs: Optional[int] = None,
    fresh: bool = False,
    progress: bool = True,
    report: bool = True,
    options: Optional[Dict[str, Any]] = None,
    dask: Optional[str] = None,
) -> Dict[str, Any]:
    """Runs (or resumes) ``suite`` into ``out_dir/suite.name`` and returns a summary dict.

    ``options`` (e.g. ``{"trace": True}``) are passed as keywords to the suite's ``make_trials`` when the
    suite declares them in ``Suite.options``; a suite without that option ignores it.

    ``dask``: run the trials on a Dask distributed cluster instead of local threads — a scheduler address
    (``tcp://host:8786``) or ``"local"`` (a ``LocalCluster`` of ``jobs`` single-threaded worker processes). The
    client appends each row as its trial finishes, so resuming works the same; a trial on a worker that is lost
    is run again elsewhere by the scheduler and written once. Trials whose files (traces) go to ``out_dir``
    need that folder on a file system the workers share.
    """
    opts = dict(suite.options)
    opts.update({k: v for k, v in (options or {}).items() if k in suite.options})
    runs = suite.default_runs if runs is None else int(runs)
    if runs > MAX_RUNS:
        raise ExperimentError(f"--runs = {runs}: at most the limit of {MAX_RUNS} trials per configuration")
    if runs < 1:
        raise ExperimentError(f"--runs = {runs}: must be ≥ 1")
    jobs = jobs or os.cpu_count() or 1
    if jobs < 1:
        raise ExperimentError(f"--jobs = {jobs}: must be ≥ 1")
    folder = Path(out_dir) / suite.name
    folder.mkdir(parents=True, exist_ok=True)
    manifest_path = folder / "manifest.json"
    runs_path = folder / "runs.csv"
    config = suite.config(runs)
    manifest = {
        "suite": suite.name,
        "description": suite.description,
        "version": _native.__version__,
        "git_revision": git_revision(),
        "seed": int(seed),
        "runs": runs,
        "configuration": config,
        "options": {k: v for k, v in opts.items() if k != "folder"},
        "python": platform.python_version(),
        "platform": platform.platform(),
    }
    if manifest_path.exists() and not fresh:
        try:
            old = json.loads(manifest_path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as e:
            raise ExperimentError(f"{manifest_path}: unreadable manifest ({e}); use --fresh to start afresh") from None
        if old.get("seed") == manifest["seed"] and old.get("configuration") == manifest["configuration"]:
            # growing (or re-reporting) a run: every trial's seed comes from its name, so the trials of
            # the larger run include the finished ones; the manifest records the largest --runs asked for
            manifest["runs"] = max(int(old.get("runs") or 0), runs)
        for k in ("seed", "configuration"):
            if old.get(k) != manifest[k]:
                raise ExperimentError(
                    f"{manifest_path}: this folder holds a run with {k} = {json.dumps(old.get(k))[:80]}, "
                    f"not {json.dumps(manifest[k])[:80]}; use another --out, or --fresh to start afresh"
                )
        manifest["started"] = old.get("started")
    if fresh:
        for p in (runs_path, manifest_path):
            if p.exists():
                p.unlink()
    manifest.setdefault("started", None)
    manifest["started"] = manifest["started"] or time.strftime("%Y-%m-%dT%H:%M:%S%z")
    tmp = manifest_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
    os.replace(tmp, manifest_path)

    if "folder" in suite.options:  # a suite that writes files beside runs.csv asks for its folder
        opts["folder"] = folder
    trials = suite.make_trials(runs, int(seed), **opts) if opts else suite.make_trials(runs, int(seed))
    done_rows = read_rows(runs_path, suite.columns)
    if any(r.get("status") == SKIPPED for r in done_rows):
        # a trial that could not run here before (a peer's package or a benchmark map absent) is tried again
        done_rows = [r for r in done_rows if r.get("status") != SKIPPED]
        _rewrite_clean(runs_path, suite.columns, done_rows)
    done = {_key_of(r, suite.key_columns) for r in done_rows}
    if not runs_path.exists() or (runs_path.stat().st_size and not runs_path.read_text(encoding="utf-8").endswith("\n")):
        _rewrite_clean(runs_path, suite.columns, done_rows)
    todo = [t for t in trials if _key_of(t.key, suite.key_columns) not in done]
    bar = _progress(len(trials), len(trials) - len(todo), suite.name, progress)
    interrupted = False
    started = time.perf_counter()
    if dask is not None:
        interrupted = _run_on_dask(dask, jobs, suite, todo, runs_path, bar)
        todo = []
    pool = ThreadPoolExecutor(max_workers=jobs)
    try:
        with open(runs_path, "a", encoding="utf-8", newline="") as out:
            pending = set()
            it = iter(todo)

            def submit_next() -> bool:
                t = next(it, None)
                if t is None:
                    return False
                fut = pool.submit(t.run, t)
                fut.trial = t  # type: ignore[attr-defined]
                pending.add(fut)
                return True

            for _ in range(2 * jobs):
                if not submit_next():
                    break
            while pending:
                finished, _ = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    pending.discard(fut)
                    t = fut.trial  # type: ignore[attr-defined]
                    row = dict(t.key)
                    row["seed"] = t.seed
                    row.update(fut.result())
                    out.write(_format_row(suite.columns, row))
                    out.flush()
                    if bar is not None:
                        bar.update(1)
                    submit_next()
    except KeyboardInterrupt:
        interrupted = True
    finally:
        # Trials not yet started are dropped; running ones finish but are not written, so the
        # file holds complete rows only and a rerun redoes exactly the missing trials.
        pool.shutdown(wait=True, cancel_futures=True)
        if bar is not None:
            bar.close()
    rows = read_rows(runs_path, suite.columns)
    summary: Dict[str, Any] = {
        "suite": suite.name,
        "folder": str(folder),
        "trials": len(trials),
        "completed": len(rows),
        "ran_now": len(rows) - len(done_rows),
        "wall_s": round(time.perf_counter() - started, 3),
        "interrupted": interrupted,
        "outputs": [],
    }
    if interrupted:
        return summary
    if report and suite.report is not None:
        summary["outputs"] = [str(p) for p in suite.report(folder, rows)]
    return summary


def _run_trial(trial: Trial) -> Dict[str, Any]:
    """A trial's row (its key, seed and values), as a Dask task computes it."""
    row = dict(trial.key)
    row["seed"] = trial.seed
    row.update(trial.run(trial))
    return row


def _run_on_dask(address: str, jobs: int, suite: Suite, todo: List[Trial], runs_path: Path, bar) -> bool:
    """Runs ``todo`` on a Dask cluster, appending each row to ``runs_path`` as it arrives; returns whether it
    was interrupted."""
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ExperimentError('--dask needs Dask distributed: pip install "manoa[dask]"') from None
    cluster = None
    try:
        if address == "local":
            cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True, dashboard_address=None)
            client = Client(cluster)
        else:
            client = Client(address, timeout="10s")
    except (OSError, TimeoutError, ValueError) as e:
        raise ExperimentError(f"--dask {address}: cannot reach the scheduler ({e})") from None
    futures = []
    try:
        for t in todo:
            name = "-".join(str(t.key[k]) for k in suite.key_columns)
            futures.append(client.submit(_run_trial, t, key=f"{suite.name}-{name}-{t.seed}", pure=False))
        with open(runs_path, "a", encoding="utf-8", newline="") as out:
            for fut in as_completed(futures):
                out.write(_format_row(suite.columns, fut.result()))
                out.flush()
                if bar is not None:
                    bar.update(1)
        return False
    except KeyboardInterrupt:
        return True
    finally:
        for f in futures:
            f.cancel()
        client.close()
        if cluster is not None:
            cluster.close()


def numeric(rows: Iterable[Dict[str, str]], column: str) -> List[float]:
    """The finite float values of ``column`` in ``rows``."""
    out = []
    for r in rows:
        try:
            v = float(r[column])
        except (KeyError, TypeError, ValueError):
            continue
        if v == v and v not in (float("inf"), float("-inf")):
            out.append(v)
    return out
