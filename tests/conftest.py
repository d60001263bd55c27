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
