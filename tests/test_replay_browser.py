"""The replay page in a real headless browser (Debian's ``chromium``): it draws, its console is clean,
it fits a 1280 × 900 window, and a hostile trace or title runs nothing. Plus fast checks without a
browser: the escaping of the embedded data and the title, and the Content-Security-Policy's hashes."""

import base64
import hashlib
import html
import json
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from manoa.replay import script_json, write_replay

HOSTILE = "</script><script>document.title='pwned'</script>"
HOSTILE_TITLE = "</title><script>document.title='pwned'</script><!--\u2028\u2029&amp;"
SCENE = """
map: {width: 12, height: 9, coverage: 0.15, seed: 4}
robots: [{start: [1.5, 1.5, 0.6], goal: [10.5, 7.5]}, {start: [1.5, 7.5, -0.6], goal: [10.5, 1.5]}]
obstacles: {count: 3, radius_m: 0.3, speed_mps: 0.3, seed: 2}
planner: {name: idwa}
"""
CHROMIUM = shutil.which("chromium")
needs_browser = pytest.mark.skipif(CHROMIUM is None, reason="chromium is not on PATH (Debian: apt-get install "
                                                            "chromium): the page is not run in a browser")


@pytest.fixture(scope="module")
def lines():
    import manoa
    from manoa.scenario import parse_scenario

    return list(manoa.simulate(parse_scenario(SCENE), trace=True).trace_lines)


def hostile(lines):
    head = json.loads(lines[0])
    head["planner"] = HOSTILE
    return [json.dumps(head), *lines[1:]]


def sha256(text):
    return "'sha256-" + base64.b64encode(hashlib.sha256(text.encode()).digest()).decode() + "'"


def test_script_json_escapes_the_script_context():
    text = script_json({"a": "</script><!--<script>&\u2028\u2029", "b": [1.5, None]})
    assert not set(text) & {"<", ">", "&", "\u2028", "\u2029"}
    assert "\\u003c/script\\u003e" in text and "\\u0026" in text and "\\u2028" in text and "\\u2029" in text
    assert json.loads(text) == {"a": "</script><!--<script>&\u2028\u2029", "b": [1.5, None]}


def test_hostile_trace_and_title_are_inert_text(lines, tmp_path):
    for title in (None, HOSTILE_TITLE):
        page = write_replay(hostile(lines), tmp_path / "h.html", title=title).read_text(encoding="utf-8")
        assert "</script><script>" not in page and "pwned'</script>" not in page
        assert page.count("<script") == 2 and page.count("</script>") == 2  # the data block and our script
        data = json.loads(re.search(r'<script type="application/json" id="trace">(.*?)</script>', page, re.S)[1])
        assert data["planner"] == HOSTILE
        name = title or f"{HOSTILE} replay, seed {data['seed']}"
        assert f"<title>{html.escape(name)}</title>" in page and f"<h3>{html.escape(name)}</h3>" in page


def test_policy_allows_exactly_the_inline_script_and_style(lines, tmp_path):
    page = write_replay(lines, tmp_path / "p.html").read_text(encoding="utf-8")
    csp = re.search(r'<meta http-equiv="Content-Security-Policy" content="([^"]*)">', page)[1]
    script = re.search(r"<script>(.*?)</script>", page, re.S)[1]
    style = re.search(r"<style>(.*?)</style>", page, re.S)[1]
    rules = dict(r.strip().split(" ", 1) for r in csp.split(";"))
    assert rules["default-src"] == "'none'"
    assert rules["script-src"] == sha256(script) and rules["style-src"] == sha256(style)
    assert page.index("Content-Security-Policy") < page.index("<title>")  # before anything from the input


def chromium(page: Path, *args: str, timeout: float = 20):
    """Runs headless chromium on ``page`` in a 1280 × 900 window, with a profile of its own (beside the
    page, so runs never share one); returns (stdout, console lines)."""
    profile = tempfile.mkdtemp(prefix="chromium-", dir=page.parent)
    r = subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--window-size=1280,900",
                        f"--user-data-dir={profile}", "--no-first-run", "--virtual-time-budget=3000",
                        "--enable-logging=stderr", "--v=0", *args, page.resolve().as_uri()],
                       capture_output=True, text=True, timeout=timeout)
    assert r.returncode == 0, r.stderr[-2000:]
    return r.stdout, [x for x in r.stderr.splitlines() if ":CONSOLE" in x]


@needs_browser
def test_page_draws_fits_the_window_and_has_a_clean_console(lines, tmp_path):
    from PIL import Image

    page = write_replay(lines, tmp_path / "run.html")
    dom, console = chromium(page, "--dump-dom")
    assert console == []
    assert 'data-replay="ready"' in dom and 'data-fits="true"' in dom
    bar = re.search(r'id="scalebar"><span style="width: (\d+)px;"></span><b>([\d.]+) m</b>', dom)
    assert bar and int(bar[1]) > 20 and float(bar[2]) > 0, dom[-1500:]  # a scale bar in metres
    _, console = chromium(page, f"--screenshot={tmp_path / 'shot.png'}")
    assert console == []
    img = Image.open(tmp_path / "shot.png").convert("RGB")
    assert img.size == (1280, 900)
    px = img.load()
    count = {"block": 0, "robot0": 0, "robot1": 0}
    for x in range(0, 1280, 2):
        for y in range(0, 900, 2):
            p = px[x, y]
            count["block"] += p == (0x22, 0x22, 0x22)
            count["robot0"] += abs(p[0] - 0xd6) + abs(p[1] - 0x27) + abs(p[2] - 0x28) < 30
            count["robot1"] += abs(p[0] - 0x1f) + abs(p[1] - 0x77) + abs(p[2] - 0xb4) < 30
    assert all(v > 20 for v in count.values()), count  # blocked cells, both robots (and their legend) drawn


@needs_browser
def test_hostile_trace_runs_nothing_in_the_browser(lines, tmp_path):
    page = write_replay(hostile(lines), tmp_path / "h.html", title=HOSTILE_TITLE)
    dom, console = chromium(page, "--dump-dom")
    assert console == []
    assert 'data-replay="ready"' in dom  # our script ran ...
    title = re.search(r"<title>(.*?)</title>", dom, re.S)[1]
    assert html.unescape(title) == HOSTILE_TITLE  # ... and theirs did not: the title is still the text given
    assert dom.count("<script") == 2


@needs_browser
def test_policy_blocks_a_script_smuggled_into_the_page(lines, tmp_path):
    """Defence in depth: even a script that got into the page raw would be refused by the policy."""
    page = write_replay(lines, tmp_path / "s.html").read_text(encoding="utf-8")
    bad = tmp_path / "smuggled.html"
    bad.write_text(page.replace("<div id=\"legend\"></div>", "<div id=\"legend\"></div><script>document.title="
                                "'pwned'</script>"), encoding="utf-8")
    dom, console = chromium(bad, "--dump-dom")
    assert "<title>pwned</title>" not in dom and 'data-replay="ready"' in dom
    assert len(console) == 1 and "Content Security Policy" in console[0]


def test_manoa_replay_cli_writes_an_inert_page_from_a_hostile_trace(lines, tmp_path, cli):
    trace = tmp_path / "hostile.jsonl"
    trace.write_text("\n".join(hostile(lines)) + "\n", encoding="utf-8")
    r = cli("replay", trace, "--out", tmp_path / "h.html", "--title", HOSTILE_TITLE)
    assert r.returncode == 0, r.stderr
    page = (tmp_path / "h.html").read_text(encoding="utf-8")
    assert page.count("<script") == 2 and "</script><script>" not in page and "<!--" not in page
