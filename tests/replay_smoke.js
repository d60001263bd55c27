// Runs the replay page's script against a stub DOM: fails on any exception.
const fs = require("fs");
const html = fs.readFileSync(process.argv[2], "utf8");
const data = html.match(/<script type="application\/json" id="trace">([\s\S]*?)<\/script>/)[1];
const code = html.match(/<script>\n([\s\S]*?)<\/script>/)[1];
const calls = {arc: 0, fillRect: 0, lineTo: 0, fillText: 0};
function ctx2d() {
  return new Proxy({measureText: s => ({width: 7 * String(s).length})}, {get: (t, k) => k in t ? t[k] : (typeof k === "string" && /^[a-z]/.test(k) ?
    (...a) => { if (k in calls) calls[k]++; } : undefined), set: (t, k, v) => { t[k] = v; return true; }});
}
const els = {};
function el(id) {
  if (!els[id]) els[id] = {id, value: id === "speed" ? "4" : "0", checked: true, textContent: id === "trace" ? data : "",
    innerHTML: "", style: {}, getContext: () => ctx2d(), width: 0, height: 0, onclick: null, oninput: null,
    children: [], appendChild(c) { this.children.push(c); }};
  return els[id];
}
global.window = {innerWidth: 1000, innerHeight: 800};
global.document = {getElementById: el, documentElement: {dataset: {}},
  createElement: () => ({getContext: () => ctx2d(), width: 0, height: 0, style: {}, textContent: "",
    children: [], appendChild(c) { this.children.push(c); }}),
  addEventListener: (ev, f) => { global._key = f; }};
const frames = [];
global.requestAnimationFrame = f => frames.push(f);
new Function(code)();
const D = JSON.parse(data);
el("play").onclick();                                  // play
let ts = 0;
for (let i = 0; i < 200 && frames.length; i++) { const f = frames.shift(); ts += 100; f(ts); }
el("slider").value = String(D.steps.length - 1); el("slider").oninput();
global._key({key: "ArrowLeft", preventDefault() {}});
global._key({key: " ", preventDefault() {}});
if (calls.arc === 0 || calls.lineTo === 0) throw new Error("nothing drawn: " + JSON.stringify(calls));
console.log(JSON.stringify({steps: D.steps.length, calls, t: el("t").textContent}));
