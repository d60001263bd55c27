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
from ..report import mean, median, std, wilcoxon_signed_rank, write_table
from .runner import Suite, Trial, numeric, trial_seed

FE_BUDGET = int(os.environ.get("MANOA_TABLE2_FE_BUDGET", "2000"))
POPULATION = int(os.environ.get("MANOA_TABLE2_POPULATION", "30"))
SIZES = [20, 30, 40]
COVERAGE = 0.40
STYLE = "blocks"
OPTIMIZERS = ["manoa", "noa", "hho", "woabat", "fho", "so"]
BASELINES = ["astar", "theta", "shortcut", "optimal"]
#: Ours beside the paper's: MANOA+ at the same budget, and MANOA+'s initial population alone (its FE budget
#: = its population: no optimizer step), with the same trial seed as MANOA+ so the two runs pair up.
OURS: Dict[str, Tuple[str, Dict[str, Any]]] = {
    "manoa-plus": ("manoa-plus", {}),
    "manoa-plus-init": ("manoa-plus", {"fe_budget": "population"}),
    "MANOA+ -A* seed, initial population alone": ("manoa-plus", {"seed_astar": False, "fe_budget": "population"}),
}
#: Configurations sharing a trial seed (paired runs).
SEED_OF = {"manoa-plus-init": "manoa-plus", "MANOA+ -A* seed, initial population alone": "MANOA+ -A* seed"}
#: The pairs of the budget table: (with the optimizer, its initial population alone).
BUDGET_PAIRS = [("manoa-plus", "manoa-plus-init"),
                ("MANOA+ -A* seed", "MANOA+ -A* seed, initial population alone")]
# label -> (planner, options): the ablation of the paper's three strategies, then of our additions
ABLATION: Dict[str, Tuple[str, Dict[str, Any]]] = {
    "NOA": ("noa", {}),
    "NOA+init": ("noa", {"grid_init": True}),
    "NOA+simplify": ("noa", {"simplify": True}),
    "NOA+weight": ("noa", {"inertia": True}),
    "MANOA": ("manoa", {}),
    "MANOA+ -corridor": ("manoa-plus", {"corridor": 0}),
    "MANOA+ -refine": ("manoa-plus", {"refine": False}),
    "MANOA+ -A* seed": ("manoa-plus", {"seed_astar": False}),
    "MANOA+ -A* seed, initial population alone": ("manoa-plus", {"seed_astar": False, "fe_budget": "population"}),
    "MANOA+": ("manoa-plus", {}),
}
#: Ablation labels that are rows of the main table.
_SAME = {"NOA": "noa", "MANOA": "manoa", "MANOA+": "manoa-plus"}
FE_NOTE = ("An FE is one decode and fitness of one individual: lanes rounded and repaired to admissible cells, "
           "consecutive must-pass cells joined by the Table-1 insertion (an A* between them where insertion fails; "
           "joins are cached per cell pair), loops erased, nodes simplified (when on), the fitness computed. The "
           "FE budget counts the initial population. Work outside the FEs is counted beside them: `searches` (graph "
           "searches: the A* of MANOA+'s A* individual, A* repairs of failed joins, the corridor step's visibility "
           "searches) and `repairs` (joins computed by insertion); the corner refinement's segment tests are in the "
           "wall time only.")
COLUMNS = ["map", "size", "config", "planner", "trial", "seed", "status", "length_m", "optimal_m", "ratio", "nodes",
           "turns", "fitness", "fes", "searches", "repairs", "wall_ms", "path", "convergence"]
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
    out.update(OURS)
    for label, (p, o) in ABLATION.items():
        if label not in _SAME:
            out[label] = (p, o)
    return out


#: The main table's rows, in order: the paper's MANOA, ours, then the paper's comparison optimizers.
MAIN = ["manoa", "manoa-plus", "manoa-plus-init", *OPTIMIZERS[1:]]
LABELS = {"manoa": "MANOA", "manoa-plus": "MANOA+", "manoa-plus-init": "MANOA+ initial population alone",
          "noa": "NOA", "hho": "HHO", "woabat": "WOABAT", "fho": "FHO", "so": "SO", "astar": "A*",
          "theta": "Theta*", "shortcut": "A* + shortcut", "optimal": "optimum"}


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
            opts = dict(opts)
            budget = self.population if opts.pop("fe_budget", None) == "population" else self.fe_budget
            p = plan(grid, start, goal, planner=planner, seed=seed, population=self.population,
                     fe_budget=budget, **opts)
        conv = p.convergence
        return {"size": grid.width, "planner": p.planner, "status": p.status,
                "length_m": p.length_m if p.ok else "", "optimal_m": opt,
                "ratio": p.length_m / opt if p.ok and opt > 0 else "", "nodes": p.nodes, "turns": p.turns,
                "fitness": float(conv[-1, 1]) if len(conv) else "",
                "fes": "" if config in BASELINES else p.evaluations,
                "searches": "" if config in BASELINES else p.searches,
                "repairs": "" if config in BASELINES else p.repairs, "wall_ms": p.wall_ms,
                "path": json.dumps(np.round(p.path, 6).tolist()),
                "convergence": json.dumps([[int(a), round(float(b), 6)] for a, b in conv])}

    def trials(self, runs: int, master: int) -> List[Trial]:
        out = []
        for mname in self.maps():
            for config in [*_configs(), *BASELINES]:
                for t in range(1 if config in BASELINES else runs):
                    seed = trial_seed(master, self.name, mname, SEED_OF.get(config, config), t)

                    def run(tr: Trial, mname=mname, config=config) -> Dict[str, Any]:
                        return self.run(master, mname, config, tr.seed)

                    out.append(Trial(key={"map": mname, "config": config, "trial": t}, seed=seed, run=run))
        return out

    def config(self, runs: int) -> Dict[str, Any]:
        return {"maps": self.maps(), "coverage": COVERAGE, "style": STYLE, "optimizers": OPTIMIZERS,
                "baselines": BASELINES, "ours": {k: [p, o] for k, (p, o) in OURS.items()},
                "ablation": {k: [p, o] for k, (p, o) in ABLATION.items()},
                "fe_budget": self.fe_budget, "population": self.population}

    def report(self, folder: Path, rows: List[Dict[str, str]]) -> List[Path]:
        header = ["map", "algorithm", "runs", "success", "length mean", "best", "worst", "std", "mean length/optimum",
                  "median length/optimum", "nodes", "fitness", "FEs", "searches", "repairs", "ms"]

        def summary(rs):
            ok = [r for r in rs if r["status"] == "ok"]
            ls = numeric(ok, "length_m")
            return [len(rs), len(ok) / len(rs) if rs else float("nan"), mean(ls), min(ls, default=float("nan")),
                    max(ls, default=float("nan")), std(ls), mean(numeric(ok, "ratio")), median(numeric(ok, "ratio")),
                    mean(numeric(ok, "nodes")), mean(numeric(rs, "fitness")), mean(numeric(rs, "fes")),
                    mean(numeric(rs, "searches")), mean(numeric(rs, "repairs")), mean(numeric(rs, "wall_ms"))]

        table, abl, budget = [], [], []
        for mname in self.maps():
            for config in [*MAIN, *BASELINES]:
                rs = [r for r in rows if r["map"] == mname and r["config"] == config]
                if rs:
                    table.append([mname, LABELS.get(config, config), *summary(rs)])
            for label, _ in ABLATION.items():
                config = _SAME.get(label, label)
                rs = [r for r in rows if r["map"] == mname and r["config"] == config]
                if rs:
                    abl.append([mname, label, *summary(rs)])
            for full, init in BUDGET_PAIRS:
                budget.extend(self._budget_row(mname, rows, full, init))
        notes = (f"Equal FE budget {self.fe_budget} and population {self.population} for every optimizer; lengths in "
                 "metres under the no-squeezing rule; `optimum` is the exact any-angle optimum. **MANOA** is the "
                 "paper's method (NOA + grid-insertion init + simplified nodes + chaotic inertia weight, nothing of "
                 "ours); **MANOA+** is ours: MANOA + an A* individual in the initial population + the corner "
                 "refinement + the corridor step (the shortest path through the convex corners within 3 cells of a "
                 "path), both applied to the 8 best distinct paths of its initial population and the 8 best of its "
                 "run, the shortest kept; **MANOA+ initial population alone** is MANOA+ with its FE budget equal to its population "
                 "(no optimizer step, the same trial seeds as MANOA+): the control that shows what the optimizer adds. "
                 "NOA, HHO, WOABAT, FHO, SO run as plain optimizers on the same problem (uniform init, no "
                 "simplification). " + FE_NOTE)
        budget_notes = self._budget_notes(budget)
        outputs = write_table(folder, header, table, title=f"Experiment 1 ({self.name})",
                              notes=notes + "\n\n" + budget_notes, digits=3)
        outputs += write_table(folder, header, abl, stem="ablation", title=f"Ablation of MANOA's strategies and "
                               f"MANOA+'s additions ({self.name})",
                               notes="Configurations of one planner (see `docs/paper-notes.md`); each MANOA+ row "
                               "removes one of our additions. " + FE_NOTE, digits=3)
        outputs += write_table(folder, ["map", "configuration", "pairs", "mean ratio", "initial population mean ratio",
                                        "mean gap (m)", "MANOA+ shorter", "ties", "longer", "Wilcoxon p (one-sided)"],
                               budget, stem="budget", title=f"Does MANOA+'s optimizer earn its budget? ({self.name})",
                               notes=budget_notes, digits=4)
        outputs += self.figures(folder, rows)
        return outputs

    @staticmethod
    def _budget_row(mname: str, rows: List[Dict[str, str]], full_config: str, init_config: str) -> List[list]:
        """A configuration against its initial population alone on one map, paired by trial."""
        full = {r["trial"]: r for r in rows if r["map"] == mname and r["config"] == full_config and r["status"] == "ok"}
        init = {r["trial"]: r for r in rows if r["map"] == mname and r["config"] == init_config
                and r["status"] == "ok"}
        pairs = [(float(full[t]["length_m"]), float(init[t]["length_m"])) for t in sorted(full) if t in init]
        if not pairs:
            return []
        a, b = [p[0] for p in pairs], [p[1] for p in pairs]
        eps = 1e-9
        return [[mname, LABELS.get(full_config, full_config), len(pairs), mean([float(full[t]["ratio"]) for t in full if t in init]),
                 mean([float(init[t]["ratio"]) for t in full if t in init]), mean([y - x for x, y in pairs]),
                 sum(x < y - eps for x, y in pairs), sum(abs(x - y) <= eps for x, y in pairs),
                 sum(x > y + eps for x, y in pairs), wilcoxon_signed_rank(a, b)]]

    @staticmethod
    def _budget_notes(budget: List[list]) -> str:
        if not budget:
            return ""
        text = ("Each configuration against its own initial population alone (same trial seeds, so each run pairs "
                "with the initial population it started from; the refinement and the corridor step run on both): the "
                "mean gap is how much shorter the full run's path is; the Wilcoxon signed-rank test is one-sided (the "
                "full run shorter), exact for up to 25 pairs. ")
        for cfg in dict.fromkeys(r[1] for r in budget):
            rs = [r for r in budget if r[1] == cfg]
            clear = [r[0] for r in rs if r[9] == r[9] and r[9] < 0.05 and r[5] > 0]
            not_clear = [r[0] for r in rs if r[0] not in clear]
            if clear:
                text += f"{cfg}: the optimizer's budget brings a significant gain (p < 0.05) on {', '.join(clear)}. "
            if not_clear:
                text += (f"**{cfg}: on {', '.join(not_clear)} the optimizer does not earn its budget** — the paths "
                         "of its initial population, after the refinement and the corridor step, are (nearly) as "
                         "short. ")
        return text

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
            for config in [*OPTIMIZERS, "manoa-plus"]:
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
