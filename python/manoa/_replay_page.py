"""The replay page's template: its one inline style sheet, its one inline script and the HTML around
them. The style and the script are constants, so their SHA-256 hashes (the page's Content-Security-Policy
allows exactly these two and nothing else) are fixed; the trace's data goes into a JSON data block, which
is never executed, and the title into text, HTML-escaped (see :mod:`manoa.replay`)."""

from __future__ import annotations

import base64
import hashlib

#: The page's inline style sheet (allowed by its hash).
STYLE = """
body{font-family:system-ui,sans-serif;margin:12px;color:#222}
h3{margin:0 0 4px 0;font-size:1.1em;overflow:hidden;text-overflow:ellipsis;white-space:nowrap}
#bar{display:flex;gap:10px;align-items:center;margin:4px 0;flex-wrap:wrap}
#t{font-variant-numeric:tabular-nums;min-width:16em}
canvas{border:1px solid #999;display:block}
#slider{flex:1;min-width:200px}
#legend{margin-top:4px}
#legend span{display:inline-block;margin-right:12px}
#legend #scalebar span{height:5px;border:2px solid #222;border-top:none;margin:0 6px 0 0;vertical-align:middle}
"""

#: The page's inline script (allowed by its hash): reads the data block ``#trace``, fits the canvas to
#: the window's width and height, draws map, guides, goals, trails, obstacles and robots, with a scale bar
#: in metres in the legend (clear of the map); play / pause, slider, speed, keys. Sets
#: ``data-replay="ready"`` on ``<html>`` once drawn and ``data-fits`` to whether canvas and legend lie
#: inside the window. Text from the trace only ever goes in through ``textContent``.
SCRIPT = r"""
"use strict";
const D = JSON.parse(document.getElementById("trace").textContent);
const M = D.map, res = M.resolution, W = M.width * res, H = M.height * res;
const cv = document.getElementById("c"), ctx = cv.getContext("2d");
const legend = document.getElementById("legend");
const rad = (v, i) => Array.isArray(v) ? v[i] : v;
const col = i => D.colours[i % D.colours.length];
const n = D.steps.length, slider = document.getElementById("slider");
slider.max = Math.max(0, n - 1);
let k = 0, playing = false, last = null, acc = 0, s = 1;
const X = x => x * s, Y = y => cv.height - y * s;
const map = document.createElement("canvas");
const nRobots = n ? D.steps[0][1].length : 0;
function dot(text, colour) {
  const e = document.createElement("span"); e.textContent = text; e.style.color = colour; legend.appendChild(e);
}
for (let i = 0; i < nRobots; i++) dot(`● robot ${i}`, col(i));
dot("● moving obstacles", "#888");
const scale = document.createElement("span"), scaleBar = document.createElement("span");
const scaleText = document.createElement("b");
scale.id = "scalebar"; scale.appendChild(scaleBar); scale.appendChild(scaleText); legend.appendChild(scale);
const O = M.origin || [0, 0], where = document.createElement("span");  // the map frame: origin + position
where.id = "where"; where.textContent = O[0] || O[1] ? `origin (${O[0]}, ${O[1]}) m` : ""; legend.appendChild(where);
cv.onmousemove = e => { const r = cv.getBoundingClientRect();
  const x = O[0] + (e.clientX - r.left) / s, y = O[1] + (cv.height - (e.clientY - r.top)) / s;
  where.textContent = `x ${x.toFixed(2)} m, y ${y.toFixed(2)} m`; };
function box(e, fallback) { return e.getBoundingClientRect ? e.getBoundingClientRect() : fallback; }
function layout() {
  const vw = window.innerWidth || 1000, vh = window.innerHeight || 800;
  const top = box(cv, {top: 90}).top, lh = box(legend, {height: 24}).height;
  const aw = Math.max(120, vw - 26), ah = Math.max(120, vh - top - lh - 24);
  s = Math.min(aw / W, ah / H);
  cv.width = Math.max(1, Math.floor(W * s)); cv.height = Math.max(1, Math.floor(H * s));
  map.width = cv.width; map.height = cv.height;
  const m = map.getContext("2d"); m.fillStyle = "#fff"; m.fillRect(0, 0, map.width, map.height);
  m.fillStyle = "#222";
  const px = v => Math.round(v * res * s);  // cell edges on whole pixels: no seams between blocked cells
  M.rows.forEach((row, r) => { for (let c = 0; c < row.length; c++) if (row[c] !== ".")
    m.fillRect(px(c), cv.height - px(M.height - r), px(c + 1) - px(c), px(M.height - r) - px(M.height - r - 1)); });
  const len = niceLength(W / 5);
  scaleBar.style.width = `${Math.round(len * s)}px`; scaleText.textContent = `${+len.toPrecision(6)} m`;
  const c = box(cv, null), l = box(legend, null);
  if (c && l) document.documentElement.dataset.fits = String(c.bottom <= vh && l.bottom <= vh && c.right <= vw);
}
function niceLength(target) {
  const p = Math.pow(10, Math.floor(Math.log10(target)));
  for (const f of [5, 2, 1]) if (f * p <= target) return f * p;
  return p;
}
function active(step, i) { return !step[3] || step[3][i]; }
function path(pts) {
  ctx.beginPath(); pts.forEach((p, j) => j ? ctx.lineTo(X(p[0]), Y(p[1])) : ctx.moveTo(X(p[0]), Y(p[1])));
  ctx.stroke();
}
function draw() {
  ctx.drawImage(map, 0, 0);
  const st = D.steps[k];
  if (st) {
    if (document.getElementById("guides").checked) {
      D.guides.forEach((g, i) => { if (!g.length) return; ctx.setLineDash([6, 4]); ctx.strokeStyle = col(i);
        ctx.lineWidth = 1.2; path(g); ctx.setLineDash([]); });
    }
    D.goals.forEach((g, i) => { ctx.fillStyle = col(i); ctx.font = `${Math.max(12, 0.8 * s)}px sans-serif`;
      ctx.textAlign = "center"; ctx.textBaseline = "middle"; ctx.fillText("★", X(g[0]), Y(g[1])); });
    if (document.getElementById("trails").checked) {
      for (let i = 0; i < nRobots; i++) { ctx.strokeStyle = col(i); ctx.lineWidth = 2;
        path(D.steps.slice(0, k + 1).map(step => step[1][i])); }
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
if (window.addEventListener) window.addEventListener("resize", () => { layout(); draw(); });
layout();
draw();
document.documentElement.dataset.replay = "ready";
"""


def _sha256(text: str) -> str:
    return "'sha256-" + base64.b64encode(hashlib.sha256(text.encode("utf-8")).digest()).decode("ascii") + "'"


#: The page's Content-Security-Policy: nothing but the page's own inline style sheet and script.
CSP = (f"default-src 'none'; script-src {_sha256(SCRIPT)}; style-src {_sha256(STYLE)}; "
       "base-uri 'none'; form-action 'none'")

_HEAD = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="{CSP}">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>"""

_MIDDLE = f"""</title>
<style>{STYLE}</style></head><body>
<h3>"""

_BODY = """</h3>
<div id="bar"><button id="play">▶ play</button>
<input id="slider" type="range" min="0" value="0">
<label>speed <select id="speed"><option>0.5</option><option selected>1</option><option>2</option>
<option>4</option><option>8</option><option>16</option></select>×</label>
<label><input id="trails" type="checkbox" checked> trails</label>
<label><input id="guides" type="checkbox" checked> guides</label>
<span id="t"></span></div>
<canvas id="c"></canvas>
<div id="legend"></div>
<script type="application/json" id="trace">"""

_TAIL = f"""</script>
<script>{SCRIPT}</script></body></html>
"""


def render(title_html: str, data_json: str) -> str:
    """The page: ``title_html`` must already be HTML-escaped and ``data_json`` escaped for a script data
    block (no ``<``, ``>``, ``&``, U+2028, U+2029); each is placed once, by concatenation, not by
    search-and-replace, so neither can smuggle text into the other's place."""
    return _HEAD + title_html + _MIDDLE + title_html + _BODY + data_json + _TAIL
