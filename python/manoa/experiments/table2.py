"""Suites ``table2`` and ``table2-movingai``: the paper's Experiment 1 (Table 2, Figure 3).

``table2`` — three seeded maps with 40 % obstacle coverage at 20×20, 30×30 and 40×40, obstacles
in 1–3-cell blocks (``style="blocks"``: the paper's figures show blocky obstacles, and the
generator keeps the free space connected, so every map is solvable), start and goal in opposite
corners. The six optimizers (``manoa``, ``noa``, ``hho``, ``woabat``, ``fho``, ``so``) run on the
same path problem at the same FE budget and population (``FE_BUDGET``, ``POPULATION``; override
with ``MANOA_TABLE2_FE_BUDGET`` / ``MANOA_TABLE2_POPULATION`` or :func:`make_suite`), 20 runs each
by default; A*, Theta*, A* + shortcut and the exact optimum run once per map. The ablation runs the
strategy configurations NOA, NOA + init, NOA + simplify, NOA + weight, MANOA as in the paper, and
ours (with the corner refinement and/or the A* individual).

``table2-movingai`` runs the same on the Moving AI maps room-32-32-4, maze-32-32-2 and
random-32-32-20 (``../shared/benchmarks/movingai``), three of the longest scenarios each.

Outputs in ``DIR/NAME/``: ``runs.csv``, ``table.md``/``table.csv``, ``ablation.md``/``ablation.csv``,
``paths-MAP.png`` (the best path of each optimizer) and ``convergence-MAP.png`` (mean curves).
"""

from __future__ import annotations

import json
import os
import threading
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from .. import _native
from ..planning import plan
from ..report import mean, std, write_table
from .runner import Suite, Trial, numeric, trial_seed

FE_BUDGET = int(os.environ.get("MANOA_TABLE2_FE_BUDGET", "2000"))
POPULATION = int(os.environ.get("MANOA_TABLE2_POPULATION", "30"))
SIZES = [20, 30, 40]
COVERAGE = 0.40
STYLE = "blocks"
OPTIMIZERS = ["manoa", "noa", "hho", "woabat", "fho", "so"]
BASELINES = ["astar", "theta", "shortcut", "optimal"]
# label -> (planner, options): the ablation of the three strategies (and ours)
ABLATION: Dict[str, Tuple[str, Dict[str, Any]]] = {
    "NOA": ("noa", {}),
    "NOA+init": ("noa", {"grid_init": True}),
    "NOA+simplify": ("noa", {"simplify": True}),
    "NOA+weight": ("noa", {"inertia": True}),
    "MANOA (paper)": ("manoa", {"refine": False, "seed_astar": False}),
    "MANOA+refine": ("manoa", {"seed_astar": False}),
    "MANOA+A* seed, no refine": ("manoa", {"refine": False}),
    "MANOA (default)": ("manoa", {}),
}
COLUMNS = ["map", "size", "config", "planner", "trial", "seed", "status", "length_m", "optimal_m", "ratio", "nodes",
           "turns", "fitness", "fes", "wall_ms", "path", "convergence"]
KEY = ["map", "config", "trial"]
MOVINGAI = ["room-32-32-4", "maze-32-32-2", "random-32-32-20"]

_cache: Dict[tuple, Any] = {}
_lock = threading.Lock()


def movingai_dir() -> Path:
    env = os.environ.get("MANOA_MOVINGAI")
    if env:
        return Path(env)
    here = Path(__file__).resolve()
    for base in [Path.cwd(), *here.parents]:
        cand = base.parent / "shared" / "benchmarks" / "movingai"
        if cand.is_dir():
            return cand
    return Path.cwd().parent / "shared" / "benchmarks" / "movingai"


def _scen(name: str, k: int = 3) -> List[Tuple[Tuple[float, float], Tuple[float, float]]]:
    """The ``k`` longest scenarios of ``NAME-even-1.scen`` (world metres)."""
    rows = []
    for line in (movingai_dir() / f"{name}-even-1.scen").read_text().splitlines()[1:]:
        f = line.split()
        if len(f) < 9:
            continue
        h = int(f[3])
        sx, sy, gx, gy, opt = int(f[4]), int(f[5]), int(f[6]), int(f[7]), float(f[8])
        rows.append((opt, (sx + 0.5, h - sy - 0.5), (gx + 0.5, h - gy - 0.5)))
    rows.sort(key=lambda r: -r[0])
    return [(s, g) for _, s, g in rows[:k]]


def _configs() -> Dict[str, Tuple[str, Dict[str, Any]]]:
    out: Dict[str, Tuple[str, Dict[str, Any]]] = {o: (o, {}) for o in OPTIMIZERS}
    for label, (p, o) in ABLATION.items():
        if label not in ("NOA", "MANOA (default)"):
            out[label] = (p, o)
    return out


def _label(config: str) -> str:
    return {"noa": "NOA", "manoa": "MANOA (default)"}.get(config, config)


class _Spec:
    def __init__(self, name: str, movingai: bool, fe_budget: int, population: int):
        self.name, self.movingai, self.fe_budget, self.population = name, movingai, fe_budget, population

    def maps(self) -> List[str]:
        if self.movingai:
            return [f"{m}#{k}" for m in MOVINGAI for k in range(3)]
        return [f"blocks40-{n}" for n in SIZES]

    def instance(self, master: int, mname: str):
        key = (self.name, master, mname)
        with _lock:
            if key in _cache:
                return _cache[key]
        if self.movingai:
            base, k = mname.split("#")
            grid = _native.GridMap.load(str(movingai_dir() / f"{base}.map"))
            start, goal = _scen(base)[int(k)]
        else:
            n = int(mname.rsplit("-", 1)[1])
            grid = _native.GridMap.random(n, n, COVERAGE, seed=trial_seed(master, "table2", mname, "map"), style=STYLE)
            start, goal = (0.5, 0.5), (n - 0.5, n - 0.5)
        best = plan(grid, start, goal, planner="optimal")
        inst = (grid, start, goal, best.length_m)
        with _lock:
            _cache[key] = inst
        return inst

    def run(self, master: int, mname: str, config: str, seed: int) -> Dict[str, Any]:
        grid, start, goal, opt = self.instance(master, mname)
        if config in BASELINES:
            p = plan(grid, start, goal, planner=config, seed=seed)
        else:
            planner, opts = _configs()[config]
            p = plan(grid, start, goal, planner=planner, seed=seed, population=self.population,
                     fe_budget=self.fe_budget, **opts)
        conv = p.convergence
        return {"size": grid.width, "planner": p.planner, "status": p.status,
                "length_m": p.length_m if p.ok else "", "optimal_m": opt,
                "ratio": p.length_m / opt if p.ok and opt > 0 else "", "nodes": p.nodes, "turns": p.turns,
                "fitness": float(conv[-1, 1]) if len(conv) else "",
                "fes": "" if config in BASELINES else p.evaluations, "wall_ms": p.wall_ms,
                "path": json.dumps(np.round(p.path, 6).tolist()),
                "convergence": json.dumps([[int(a), round(float(b), 6)] for a, b in conv])}

    def trials(self, runs: int, master: int) -> List[Trial]:
        out = []
        for mname in self.maps():
            for config in [*_configs(), *BASELINES]:
                for t in range(1 if config in BASELINES else runs):
                    seed = trial_seed(master, self.name, mname, config, t)

                    def run(tr: Trial, mname=mname, config=config) -> Dict[str, Any]:
                        return self.run(master, mname, config, tr.seed)

                    out.append(Trial(key={"map": mname, "config": config, "trial": t}, seed=seed, run=run))
        return out

    def config(self, runs: int) -> Dict[str, Any]:
        return {"maps": self.maps(), "coverage": COVERAGE, "style": STYLE, "optimizers": OPTIMIZERS,
                "baselines": BASELINES, "ablation": {k: [p, o] for k, (p, o) in ABLATION.items()},
                "fe_budget": self.fe_budget, "population": self.population}

    def report(self, folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
        header = ["map", "algorithm", "runs", "success", "length mean", "best", "worst", "std", "mean length/optimum",
                  "nodes", "fitness", "FEs", "ms"]

        def summary(rs):
            ok = [r for r in rs if r["status"] == "ok"]
            ls = numeric(ok, "length_m")
            return [len(rs), len(ok) / len(rs) if rs else float("nan"), mean(ls), min(ls, default=float("nan")),
                    max(ls, default=float("nan")), std(ls), mean(numeric(ok, "ratio")), mean(numeric(ok, "nodes")),
                    mean(numeric(rs, "fitness")), mean(numeric(rs, "fes")), mean(numeric(rs, "wall_ms"))]

        table, abl = [], []
        for mname in self.maps():
            for config in [*OPTIMIZERS, *BASELINES]:
                rs = [r for r in rows if r["map"] == mname and r["config"] == config]
                if rs:
                    table.append([mname, config, *summary(rs)])
            for label, _ in ABLATION.items():
                config = {"NOA": "noa", "MANOA (default)": "manoa"}.get(label, label)
                rs = [r for r in rows if r["map"] == mname and r["config"] == config]
                if rs:
                    abl.append([mname, label, *summary(rs)])
        notes = (f"Equal FE budget {self.fe_budget} and population {self.population} for every optimizer; lengths in "
                 "metres under the no-squeezing rule; `optimal` is the exact any-angle optimum. `manoa` runs with its "
                 "defaults (grid-insertion init, simplification, inertia weight, plus our A* individual and corner "
                 "refinement); the others as plain optimizers on the same problem (uniform init, no simplification).")
        outputs = write_table(folder, header, table, title=f"Experiment 1 ({self.name})", notes=notes, digits=3)
        outputs += write_table(folder, header, abl, stem="ablation", title=f"Ablation of MANOA's strategies ({self.name})",
                               notes="Configurations of one planner (see `docs/paper-notes.md`).", digits=3)
        outputs += self.figures(folder, rows)
        return outputs

    def figures(self, folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
        from ..plots.convergence import plot_convergence
        from ..plots.paths import plot_paths

        master = 0
        manifest = folder / "manifest.json"
        if manifest.exists():
            master = json.loads(manifest.read_text()).get("seed", 0)
        out = []
        for mname in self.maps():
            rs = [r for r in rows if r["map"] == mname]
            if not rs:
                continue
            grid, start, goal, opt = self.instance(master, mname)
            paths, curves = {}, {}
            for config in OPTIMIZERS:
                cr = [r for r in rs if r["config"] == config]
                ok = [r for r in cr if r["status"] == "ok" and r["length_m"]]
                if ok:
                    b = min(ok, key=lambda r: float(r["length_m"]))
                    paths[config] = np.asarray(json.loads(b["path"]), dtype=float).reshape(-1, 2)
                curves[config] = [np.asarray(json.loads(r["convergence"]), dtype=float).reshape(-1, 2) for r in cr
                                  if r["convergence"]]
            safe = mname.replace("#", "-")
            out.append(plot_paths(grid, paths, str(folder / f"paths-{safe}.png"), start=start, goal=goal,
                                  title=f"{mname}: best path of each optimizer (optimum {opt:.2f} m)"))
            out.append(plot_convergence(curves, str(folder / f"convergence-{safe}.png"), title=f"{mname}"))
        return out


def make_suite(name: str = "table2", movingai: bool = False, fe_budget: Optional[int] = None,
               population: Optional[int] = None) -> Suite:
    """The suite (``fe_budget`` / ``population`` override the defaults, e.g. for a smoke run)."""
    spec = _Spec(name, movingai, int(fe_budget or FE_BUDGET), int(population or POPULATION))

    def make_trials(runs: int, master: int) -> List[Trial]:
        if movingai and not movingai_dir().is_dir():
            from .runner import ExperimentError

            raise ExperimentError(f"{name}: the Moving AI maps are not in {movingai_dir()} "
                                  "(set MANOA_MOVINGAI to the folder); skipped")
        return spec.trials(runs, master)

    desc = ("the paper's Experiment 1 on Moving AI maps" if movingai else
            "the paper's Experiment 1 (Table 2, Figure 3): six optimizers on 40 % maps")
    return Suite(name=name, description=desc, columns=COLUMNS, key_columns=KEY, make_trials=make_trials,
                 config=spec.config, report=spec.report, default_runs=20)


SUITE = make_suite()
SUITE_MOVINGAI = make_suite("table2-movingai", movingai=True)
