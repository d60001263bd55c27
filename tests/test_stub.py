"""``python/manoa/_native.pyi`` matches the native module: mypy's ``stubtest`` finds every binding, parameter and
default in the stub as at runtime (skipped without mypy: ``pip install "manoa[test]"``)."""

import importlib.util
import subprocess
import sys

import pytest


@pytest.mark.skipif(importlib.util.find_spec("mypy") is None, reason='mypy not installed (pip install "manoa[test]")')
def test_the_stub_matches_the_native_module(tmp_path):
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "manoa._native"],  # its cache in tmp_path
                       cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]
    assert "Success" in r.stdout
