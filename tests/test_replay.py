"""``manoa replay`` / ``simulate --html``: a self-contained page with the trace's data; bad traces exit 2;
the page's script runs (under node with a stub DOM, when node is installed)."""

import json
import os
import re
import shutil
import stat
import subprocess
from pathlib import Path

import pytest

from manoa.replay import replay_data, write_replay

SCENE = Path(__file__).resolve().parents[1] / "examples" / "scenarios" / "blocks-two-robots.yaml"


@pytest.fixture(scope="module")
def trace(tmp_path_factory):
    from conftest import run_cli

    d = tmp_path_factory.mktemp("replay")
    r = run_cli("simulate", SCENE, "--trace", d / "run.jsonl", "--html", d / "run.html")
    assert r.returncode in (0, 1), r.stderr
    return d


def embedded(page: str):
    m = re.search(r'<script type="application/json" id="trace">(.*?)</script>', page, re.S)
    return json.loads(m.group(1))


def test_page_is_self_contained_and_holds_the_trace(trace):
    page = (trace / "run.html").read_text()
    assert page.startswith("<!DOCTYPE html>") and "http://" not in page and "https://" not in page
    data = embedded(page)
    lines = (trace / "run.jsonl").read_text().splitlines()
    assert len(data["steps"]) == len(lines) - 1
    first = json.loads(lines[1])
    assert data["steps"][0][1][0][:2] == [round(v, 3) for v in first["robots"][0][:2]]
    assert data["map"]["rows"] == json.loads(lines[0])["map"]["rows"]
    assert len(data["guides"]) == 2 and len(data["goals"]) == 2
    mask = os.umask(0)
    os.umask(mask)
    # the usual permissions of a new file, not the 0600 of a temporary one
    assert stat.S_IMODE(os.stat(trace / "run.html").st_mode) == 0o666 & ~mask


def test_replay_cli_and_bad_traces(trace, cli, tmp_path):
    r = cli("replay", trace / "run.jsonl", "--out", tmp_path / "again.html", "--title", "x")
    assert r.returncode == 0, r.stderr
    assert embedded((tmp_path / "again.html").read_text()) == embedded((trace / "run.html").read_text())
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"a": 1}\n')
    for path in (bad, tmp_path / "missing.jsonl"):
        r = cli("replay", path)
        assert r.returncode == 2 and str(path) in r.stderr and "Traceback" not in r.stderr


def test_replay_data_names_the_bad_line():
    import manoa

    with pytest.raises(manoa.Error, match="trace:1"):
        replay_data(['{"map": 1}'])
    with pytest.raises(manoa.Error):
        write_replay(["not json"], "/nonexistent-dir-never/x.html")


@pytest.mark.skipif(shutil.which("node") is None, reason="node is not installed: the page's script is not run")
def test_page_script_runs(trace):
    js = Path(__file__).with_name("replay_smoke.js")
    r = subprocess.run(["node", str(js), str(trace / "run.html")], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["calls"]["arc"] > 0 and out["steps"] > 1
