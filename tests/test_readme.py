"""The README's snippets run as written from a clone and print what the README shows.

Python blocks run whole, in a fresh interpreter; a ``print(...)  # TEXT`` line promises that it prints
TEXT (``...`` matches anything, as in doctest). Shell blocks: each ``manoa ...`` line without placeholders
(``MAP``, ``X``, ``[--opt]``) runs and must exit 0. YAML blocks must be valid scenarios (or suite files). Every snippet runs
in a folder that mirrors the repository root (a link to each of its entries), so files the snippets write
(``run.jsonl``, ``curves.png``) do not land in the work tree.
"""

import doctest
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
FENCE = re.compile(r"^```(\w*)\n(.*?)^```", re.M | re.S)
PLACEHOLDER = re.compile(r"\b[A-Z][A-Z_]*\b|\[|\||\.\.\.")


def blocks(lang):
    """``(line, text)`` of each fenced block in ``lang`` (``""``: unlabelled)."""
    text = README.read_text(encoding="utf-8")
    return [(text[: m.start()].count("\n") + 1, m.group(2)) for m in FENCE.finditer(text) if m.group(1) == lang]


def expected_prints(code):
    """The TEXT of each ``print(...)  # TEXT`` line, in order."""
    return [m.group(1).strip() for m in re.finditer(r"^\s*print\(.*\)\s*#\s*(.+)$", code, re.M)]


def commands():
    """The runnable ``manoa`` lines of the shell blocks (no placeholders)."""
    out = []
    for line, text in blocks(""):
        for k, cmd in enumerate(text.splitlines()):
            if cmd.startswith("manoa ") and not PLACEHOLDER.search(cmd[len("manoa "):]):
                out.append(pytest.param(cmd, id=f"README.md:{line + 1 + k}"))
    return out


@pytest.fixture
def clone(tmp_path):
    """A folder that looks like the repository root: one link per top-level entry."""
    for entry in ROOT.iterdir():
        if entry.name not in (".git", "target"):
            (tmp_path / entry.name).symlink_to(entry)
    return tmp_path


def run(args, cwd):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=120, env=env)


def test_the_readme_has_snippets():
    assert len(blocks("python")) >= 3 and len(commands()) >= 2
    assert all(expected_prints(code) for _, code in blocks("python") if "print(" in code)


@pytest.mark.parametrize("line, code", [pytest.param(*b, id=f"README.md:{b[0]}") for b in blocks("python")])
def test_python_snippet_runs_and_prints_what_it_shows(line, code, clone):
    r = run([sys.executable, "-c", code], clone)
    assert r.returncode == 0, f"README.md:{line}: {r.stderr}"
    got = [x for x in r.stdout.splitlines() if x.strip()]
    want = expected_prints(code)
    assert len(got) == len(want), f"README.md:{line}: printed {got}, the README shows {want}"
    check = doctest.OutputChecker()
    for g, w in zip(got, want):
        assert check.check_output(w + "\n", g + "\n", doctest.ELLIPSIS), f"README.md:{line}: printed {g!r}, shows {w!r}"


@pytest.mark.parametrize("cmd", commands())
def test_shell_example_runs(cmd, clone):
    r = run([sys.executable, "-m", "manoa", *shlex.split(cmd)[1:]], clone)
    assert r.returncode == 0, f"{cmd}: exit {r.returncode}: {r.stderr}"
    assert "Traceback" not in r.stderr


def test_scen_example_prints_the_total_shown(clone):
    cmd = next(c.values[0] for c in commands() if c.values[0].startswith("manoa scen"))
    r = run([sys.executable, "-m", "manoa", *shlex.split(cmd)[1:]], clone)
    shown = re.search(r"\(here `(total: [^`]*)…`\)", README.read_text(encoding="utf-8")).group(1)
    assert shown in r.stdout


@pytest.mark.parametrize("line, text", [pytest.param(*b, id=f"README.md:{b[0]}") for b in blocks("yaml")])
def test_yaml_snippet_is_a_valid_scenario(line, text, tmp_path):
    """A YAML block is a scenario, or a suite file (it has a ``scenario`` template) that loads as written."""
    import yaml

    from manoa.scenario import parse_scenario

    if "scenario" in (yaml.safe_load(text) or {}):
        from manoa.experiments.suite_file import load_suite_file

        (tmp_path / "suite.yaml").write_text(text, encoding="utf-8")
        load_suite_file(tmp_path / "suite.yaml")
    else:
        parse_scenario(text)
