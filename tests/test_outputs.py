"""Output files are checked before any work: an unsupported extension or a missing directory for
``--plot`` / ``--gif`` / ``--html`` / ``--trace`` / ``--out`` is one line naming the option (exit 2, no
traceback); progress shows only on a terminal."""

import pytest

from manoa import _progress

SCENE = "examples/scenarios/idwa-20.yaml"


@pytest.mark.parametrize("args, option, supported", [
    (["plan", "M", "--start", "0.5", "0.5", "--goal", "3.5", "0.5", "--plot", "x.xyz"], "--plot", ".png"),
    (["plan", "M", "--start", "0.5", "0.5", "--goal", "3.5", "0.5", "--plot", "/no-such-dir/x.png"], "--plot", None),
    (["optimize", "--function", "sphere", "--plot", "c.bmp"], "--plot", ".svg"),
    (["simulate", SCENE, "--gif", "run.avi"], "--gif", ".gif"),
    (["simulate", SCENE, "--html", "run.txt"], "--html", ".html"),
    (["simulate", SCENE, "--html", "/no-such-dir/run.html"], "--html", None),
    (["simulate", SCENE, "--trace", "/no-such-dir/run.jsonl"], "--trace", None),
])
def test_bad_output_is_one_line_naming_the_option(args, option, supported, cli, small_map):
    from conftest import ROOT

    args = [str(small_map) if a == "M" else a for a in args]
    r = cli(*args, cwd=ROOT)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr and option in lines[0]
    assert (supported in lines[0]) if supported else ("no such directory" in lines[0])


def test_replay_out_extension(cli, tmp_path):
    trace = tmp_path / "t.jsonl"
    trace.write_text("{}\n")
    r = cli("replay", trace, "--out", tmp_path / "x.png")
    assert r.returncode == 2 and "--out" in r.stderr and ".html" in r.stderr


def test_progress_is_silent_off_a_terminal(capsys):
    assert not _progress.enabled()  # pytest captures stderr
    with _progress.bar(3, "x") as b:
        b.update(1)
        b.set_postfix_str("y")
    with _progress.busy("z", after_s=0.0):
        pass
    assert capsys.readouterr().err == ""
