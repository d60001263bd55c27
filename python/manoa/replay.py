"""An HTML replay of a trace: one self-contained file (no network, no external script) with the map, the
moving obstacles, the robots with their headings, trails and guides (global paths), and controls — play /
pause, a time slider, playback speed, and keys (space: play/pause; ← / →: one step).

    manoa replay run.jsonl --out run.html
    manoa simulate scene.yaml --html run.html

The trace is validated by the Rust reader first (a malformed line is an error naming it). Positions are
rounded to 1 mm to keep the file small (a 3,000-step run with 40 obstacles is about 1–2 MB).
"""

from __future__ import annotations

import html
import json
import os
from pathlib import Path
from typing import Any, Dict, Iterable, List, Optional, Union

from . import _native
from ._atomic import atomic_path

_COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#bcbd22", "#17becf",
            "#7f7f7f"]


def _lines(source: Union[str, os.PathLike, Iterable[str]]) -> List[str]:
    if isinstance(source, (str, os.PathLike)) and not str(source).lstrip().startswith("{"):
        return Path(source).read_text(encoding="utf-8").splitlines()
    if isinstance(source, str):
        return source.splitlines()
    return list(source)


def _r(v: float) -> float:
    return round(float(v), 3)


def replay_data(source: Union[str, os.PathLike, Iterable[str]]) -> Dict[str, Any]:
    """The compact form the page plays: header fields and per step ``[t, robots [[x, y, θ]], obstacles
    [[x, y]], active]``. Raises :class:`manoa.Error` (naming the line) on a malformed trace."""
    lines = [x for x in _lines(source) if x.strip()]
    _native.verify_trace("\n".join(lines))  # the Rust reader: errors name the line
    head = json.loads(lines[0])
    steps = []
    for x in lines[1:]:
        s = json.loads(x)
        steps.append([_r(s["t"]), [[_r(r[0]), _r(r[1]), _r(r[2])] for r in s["robots"]],
                      [[_r(o[0]), _r(o[1])] for o in s["obstacles"]], s.get("active")])
    m = head["map"]
    return {"map": {"width": m["width"], "height": m["height"], "resolution": m["resolution"], "rows": m["rows"]},
            "robot_radius_m": head["robot_radius_m"], "obstacle_radius_m": head["obstacle_radius_m"],
            "dt_s": head["dt_s"], "planner": head.get("planner", ""), "seed": head.get("seed"),
            "goals": head.get("goals") or [], "guides": head.get("guides") or [],
            "goal_tolerance_m": head.get("goal_tolerance_m"), "steps": steps, "colours": _COLOURS}


def write_replay(source: Union[str, os.PathLike, Iterable[str]], out: Union[str, os.PathLike],
                 title: Optional[str] = None) -> Path:
    """Writes the replay page of a trace (a JSON-lines file path or its lines) to ``out`` atomically.

    Examples
    --------
    >>> import manoa
    >>> from manoa.scenario import parse_scenario
    >>> from manoa.replay import write_replay
    >>> s = parse_scenario('''
    ... map: {width: 8, height: 8, coverage: 0.0, seed: 1}
    ... robots: [{start: [1.5, 1.5, 0.785], goal: [6.5, 6.5]}]
    ... obstacles: {count: 1, radius_m: 0.3, speed_mps: 0.2, seed: 2}
    ... planner: {name: idwa}
    ... ''')
    >>> r = manoa.simulate(s, trace=True)
    >>> import tempfile, os
    >>> p = write_replay(r.trace_lines, os.path.join(tempfile.mkdtemp(), "run.html"))
    >>> p.read_text().startswith("<!DOCTYPE html>")
    True
    """
    data = replay_data(source)
    name = title or (f"{data['planner']} replay" + (f", seed {data['seed']}" if data["seed"] is not None else ""))
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    page = _PAGE.replace("__TITLE__", html.escape(name)).replace("__DATA__", payload)
    out = Path(out)
    with atomic_path(out, suffix=".html") as tmp:
        Path(tmp).write_text(page, encoding="utf-8")
    return out


_PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>__TITLE__</title>
<style>
body{font-family:system-ui,sans-serif;margin:12px;color:#222}
#bar{display:flex;gap:10px;align-items:center;margin:8px 0;flex-wrap:wrap}
#t{font-variant-numeric:tabular-nums;min-width:16em}
canvas{border:1px solid #999;max-width:100%}
#slider{flex:1;min-width:200px}
.legend span{display:inline-block;margin-right:12px}
</style></head><body>
<h3>__TITLE__</h3>
<div id="bar"><button id="play">▶ play</button>
<input id="slider" type="range" min="0" value="0">
<label>speed <select id="speed"><option>0.5</option><option selected>1</option><option>2</option>
<option>4</option><option>8</option><option>16</option></select>×</label>
<label><input id="trails" type="checkbox" checked> trails</label>
<label><input id="guides" type="checkbox" checked> guides</label>
<span id="t"></span></div>
<canvas id="c"></canvas>
<div class="legend" id="legend"></div>
<script type="application/json" id="trace">__DATA__</script>
<script>
"use strict";
const D = JSON.parse(document.getElementById("trace").textContent);
const M = D.map, res = M.resolution, W = M.width * res, H = M.height * res;
const cv = document.getElementById("c"), ctx = cv.getContext("2d");
const side = Math.min(900, Math.max(400, window.innerWidth - 40));
const s = side / Math.max(W, H);
cv.width = Math.round(W * s); cv.height = Math.round(H * s);
const X = x => x * s, Y = y => cv.height - y * s;
const rad = (v, i) => Array.isArray(v) ? v[i] : v;
const col = i => D.colours[i % D.colours.length];
const n = D.steps.length, slider = document.getElementById("slider");
slider.max = Math.max(0, n - 1);
let k = 0, playing = false, last = null, acc = 0;
const map = document.createElement("canvas"); map.width = cv.width; map.height = cv.height;
(function () {
  const m = map.getContext("2d"); m.fillStyle = "#fff"; m.fillRect(0, 0, map.width, map.height);
  m.fillStyle = "#222";
  M.rows.forEach((row, r) => { for (let c = 0; c < row.length; c++) if (row[c] !== ".")
    m.fillRect(X(c * res), Y((M.height - r) * res), Math.ceil(res * s), Math.ceil(res * s)); });
})();
const nRobots = n ? D.steps[0][1].length : 0;
document.getElementById("legend").innerHTML = Array.from({length: nRobots}, (_, i) =>
  `<span style="color:${col(i)}">● robot ${i}</span>`).join("") + `<span style="color:#888">● moving obstacles</span>`;
function active(step, i) { return !step[3] || step[3][i]; }
function draw() {
  ctx.drawImage(map, 0, 0);
  const st = D.steps[k];
  if (!st) return;
  if (document.getElementById("guides").checked) {
    D.guides.forEach((g, i) => { if (!g.length) return; ctx.setLineDash([6, 4]); ctx.strokeStyle = col(i);
      ctx.lineWidth = 1.2; ctx.beginPath(); g.forEach((p, j) => j ? ctx.lineTo(X(p[0]), Y(p[1])) : ctx.moveTo(X(p[0]), Y(p[1])));
      ctx.stroke(); ctx.setLineDash([]); });
  }
  D.goals.forEach((g, i) => { ctx.fillStyle = col(i); ctx.font = `${Math.max(12, 0.8 * s)}px sans-serif`;
    ctx.textAlign = "center"; ctx.textBaseline = "middle"; ctx.fillText("★", X(g[0]), Y(g[1])); });
  if (document.getElementById("trails").checked) {
    for (let i = 0; i < nRobots; i++) { ctx.strokeStyle = col(i); ctx.lineWidth = 2; ctx.beginPath();
      for (let j = 0; j <= k; j++) { const p = D.steps[j][1][i]; j ? ctx.lineTo(X(p[0]), Y(p[1])) : ctx.moveTo(X(p[0]), Y(p[1])); }
      ctx.stroke(); }
  }
  st[2].forEach((o, j) => { ctx.fillStyle = "rgba(120,120,120,0.75)"; ctx.beginPath();
    ctx.arc(X(o[0]), Y(o[1]), rad(D.obstacle_radius_m, j) * s, 0, 2 * Math.PI); ctx.fill(); });
  st[1].forEach((p, i) => { const r = rad(D.robot_radius_m, i) * s; ctx.globalAlpha = active(st, i) ? 1 : 0.45;
    ctx.fillStyle = col(i); ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), r, 0, 2 * Math.PI); ctx.fill();
    ctx.strokeStyle = "#fff"; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(X(p[0]), Y(p[1]));
    ctx.lineTo(X(p[0]) + r * Math.cos(p[2]), Y(p[1]) - r * Math.sin(p[2])); ctx.stroke(); ctx.globalAlpha = 1; });
  const parked = st[3] ? st[3].filter(a => !a).length : 0;
  document.getElementById("t").textContent = `t = ${st[0].toFixed(1)} s · step ${k}/${n - 1}` +
    (parked ? ` · ${parked} robot(s) done` : "");
  slider.value = k;
}
function tick(ts) {
  if (!playing) return;
  if (last !== null) acc += (ts - last) / 1000 * parseFloat(document.getElementById("speed").value);
  last = ts;
  while (acc >= D.dt_s && k < n - 1) { acc -= D.dt_s; k++; }
  draw();
  if (k >= n - 1) { toggle(false); return; }
  requestAnimationFrame(tick);
}
function toggle(on) {
  playing = on === undefined ? !playing : on;
  document.getElementById("play").textContent = playing ? "❚❚ pause" : "▶ play";
  if (playing) { if (k >= n - 1) k = 0; last = null; acc = 0; requestAnimationFrame(tick); }
}
document.getElementById("play").onclick = () => toggle();
slider.oninput = () => { k = parseInt(slider.value, 10); draw(); };
["trails", "guides"].forEach(id => document.getElementById(id).onchange = draw);
document.addEventListener("keydown", e => {
  if (e.key === " ") { toggle(); e.preventDefault(); }
  else if (e.key === "ArrowRight") { k = Math.min(n - 1, k + 1); draw(); }
  else if (e.key === "ArrowLeft") { k = Math.max(0, k - 1); draw(); }
});
draw();
</script></body></html>
"""
