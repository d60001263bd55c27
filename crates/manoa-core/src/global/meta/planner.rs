//! [`MetaheuristicPlanner`]: a [`PathProblem`] + an optimizer from `manoa_optim` + an
//! initializer + an FE budget, then (optionally) our corner refinement.

use super::cells::Cell;
use super::coarse;
use super::corridor::corridor;
use super::insertion::GridInsertion;
use super::problem::{FitnessWeights, PathProblem};
use super::refine::{CornerIndex, refine};
use crate::Rng;
use crate::error::Error;
use crate::geom::Point;
use crate::global::{Endpoints, GlobalPlanner, Plan, PlanRequest, simplify_grid};
use crate::grid::GridMap;
use crate::path::Path;
use manoa_optim::{Initializer, Termination, UniformInit, minimize, registry};
use rand::RngExt;
use std::collections::BTreeMap;

/// Default population of every metaheuristic planner (Experiment 1's, `manoa experiment table2`).
pub const DEFAULT_POPULATION: usize = 30;
/// Default FE budget of every metaheuristic planner (Experiment 1's: a 40×40 plan at the defaults
/// takes about 0.1 s in release builds; see `docs/paper-notes.md`).
pub const DEFAULT_FE_BUDGET: u64 = 2000;

/// Most visibility searches of the corridor step (each recentres the corridor on the last
/// path; it stops as soon as one brings no gain).
pub const CORRIDOR_ROUNDS: usize = 4;

/// One metaheuristic planner configuration. The paper's ablations are values of it.
#[derive(Debug, Clone, PartialEq)]
pub struct MetaConfig {
    /// Registry name of the planner (`"manoa"`, `"noa"`, `"hho"`, …).
    pub name: String,
    /// The optimizer's name in `manoa_optim::registry` (`"noa"`, `"hho"`, …); for NOA the
    /// inertia switch picks `"manoa-weight"`.
    pub optimizer: String,
    /// Population size.
    pub population: usize,
    /// FE budget (the initial population included).
    pub fe_budget: u64,
    /// Strategy 1: the grid-insertion initializer (else uniform, Eq. 19).
    pub grid_init: bool,
    /// Strategy 2: simplified path nodes in decoding.
    pub simplify: bool,
    /// Strategy 3: the chaotic inertia weight (NOA only: optimizer `manoa-weight`).
    pub inertia: bool,
    /// Our corner refinement of the final path.
    pub refine: bool,
    /// Ours: the corridor step's radius, cells (0 = off): the final path becomes the shortest
    /// path through the convex corners within this many cells of it ([`super::corridor`](mod@super::corridor)).
    pub corridor: usize,
    /// Ours: how many of the best distinct paths met during the run — and as many of the
    /// initial population's — go through the refinement and the corridor step, the shortest
    /// result kept (1 = only the optimizer's best; only with `refine` or `corridor`). Keeping
    /// the initial population's best means the run never ends worse than its own start.
    pub candidates: usize,
    /// Ours: one individual of the initial population is the A* path between the start and
    /// goal cells (its cell in each lane); the rest come from the initializer.
    pub seed_astar: bool,
    /// Ours: the longest map side, cells, the optimizer works on directly; a larger map is
    /// planned on a coarse grid ([`super::coarse`]); 0 = never coarsen (the paper's method at
    /// any size, within [`crate::limits::MAX_META_WORK`]).
    pub coarse_side: usize,
    /// Fitness weights.
    pub weights: FitnessWeights,
}

impl MetaConfig {
    /// Plain optimizer `optimizer` on the path problem: uniform initialization, no
    /// simplification, no inertia weight, no refinement (the comparison setting).
    pub fn plain(name: &str, optimizer: &str) -> MetaConfig {
        MetaConfig {
            name: name.to_string(),
            optimizer: optimizer.to_string(),
            population: DEFAULT_POPULATION,
            fe_budget: DEFAULT_FE_BUDGET,
            grid_init: false,
            simplify: false,
            inertia: false,
            refine: false,
            corridor: 0,
            candidates: 1,
            seed_astar: false,
            coarse_side: super::coarse::DEFAULT_COARSE_SIDE,
            weights: FitnessWeights::default(),
        }
    }

    /// The registry name of the optimizer actually used.
    pub fn optimizer_name(&self) -> &str {
        if self.optimizer == "noa" && self.inertia {
            "manoa-weight"
        } else {
            &self.optimizer
        }
    }
}

/// A metaheuristic global planner (see the module docs of [`super`]).
#[derive(Debug, Clone)]
pub struct MetaheuristicPlanner {
    /// Its configuration.
    pub config: MetaConfig,
}

impl MetaheuristicPlanner {
    /// The planner with `config`.
    pub fn new(config: MetaConfig) -> Self {
        MetaheuristicPlanner { config }
    }
}

/// The start (or goal) cell: the linked cell with the shortest link, ties to the first.
fn pick(cells: &[((usize, usize), f64)], keep: impl Fn(Cell) -> bool) -> Option<Cell> {
    cells
        .iter()
        .map(|&((i, j), l)| ((i as i64, j as i64), l))
        .filter(|&(c, _)| keep(c))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(c, _)| c)
}

/// What the optimizer produced on one (possibly coarse) map, before the polishing.
struct Optimized {
    /// The optimizer's best decoded path (grid units of the map it ran on), `None` for no path.
    best: Option<Vec<Point>>,
    /// The archive's paths (MANOA+'s candidates), best first.
    archive: Vec<Vec<Point>>,
    nfev: u64,
    convergence: Vec<(u64, f64)>,
    searches: u64,
    joins: u64,
}

impl Optimized {
    fn none(nfev: u64) -> Optimized {
        Optimized {
            best: None,
            archive: Vec::new(),
            nfev,
            convergence: Vec::new(),
            searches: 0,
            joins: 0,
        }
    }
}

impl MetaheuristicPlanner {
    /// The optimizer on `map` for the validated `ends` (grid units of `map`).
    fn optimize(&self, map: &GridMap, ends: &Endpoints, seed: u64) -> Result<Optimized, Error> {
        let cfg = &self.config;
        let Some(start_cell) = pick(&ends.start_cells, |_| true) else {
            return Ok(Optimized::none(0));
        };
        let graph = super::cells::CellGraph::new(map, ends.d, start_cell);
        let goal_cell = pick(&ends.goal_cells, |c| graph.reachable(c));
        let problem = goal_cell.and_then(|g| {
            PathProblem::with_graph(
                map,
                graph,
                ends.start,
                ends.goal,
                start_cell,
                g,
                ends.d,
                cfg.simplify,
            )
        });
        let Some(mut problem) = problem else {
            return Ok(Optimized::none(0));
        };
        problem.weights = cfg.weights;
        let polish = cfg.refine || cfg.corridor > 0;
        if polish && cfg.candidates > 1 {
            problem.keep_archive(cfg.candidates, cfg.population as u64);
        }
        let params = BTreeMap::from([("pop_size".to_string(), cfg.population as f64)]);
        let mut opt = registry::optimizer(cfg.optimizer_name(), &params)
            .map_err(|e| Error::param("optimizer", cfg.optimizer_name(), e.to_string()))?;
        let grid = GridInsertion::new(&problem);
        let base: &dyn Initializer = if cfg.grid_init { &grid } else { &UniformInit };
        let seeded = Seeded {
            first: if cfg.seed_astar {
                astar_individual(&problem)
            } else {
                None
            },
            rest: base,
        };
        let init: &dyn Initializer = &seeded;
        let run = minimize(
            &problem,
            &mut *opt,
            init,
            &Termination::evaluations(cfg.fe_budget),
            seed,
        )
        .map_err(|e| Error::param("optimizer", cfg.optimizer_name(), e.to_string()))?;
        let decoded = problem.decode(&run.best_x);
        let (joins, astar_joins) = problem.join_work();
        Ok(Optimized {
            best: (decoded.unjoined == 0).then_some(decoded.points),
            archive: problem.archive().into_iter().map(|c| c.1).collect(),
            nfev: run.nfev,
            convergence: run.history.curve(),
            searches: astar_joins + u64::from(seeded.first.is_some()),
            joins,
        })
    }

    /// Our polishing of the optimizer's best path `pts` and its archive `cands` (grid units of
    /// `map`): the corner refinement and the corridor step, the shortest result kept. Returns
    /// the path and the (searches, expansions) spent.
    fn polish(
        &self,
        map: &GridMap,
        ends: &Endpoints,
        pts: Vec<Point>,
        mut cands: Vec<Vec<Point>>,
    ) -> (Vec<Point>, u64, u64) {
        let cfg = &self.config;
        let (mut searches, mut expansions) = (0, 0);
        if !(cfg.refine || cfg.corridor > 0) {
            return (pts, searches, expansions);
        }
        let index = cfg.refine.then(|| CornerIndex::new(map, ends.d));
        if !cands.contains(&pts) {
            cands.insert(0, pts.clone());
        }
        let mut best: Option<(f64, Vec<Point>)> = None;
        for c in cands {
            let mut q = c;
            if let Some(index) = &index {
                let r = refine(map, index, &q, ends.d, 2, 50);
                if crate::geom::polyline_clear(map, &r, ends.d) {
                    q = r;
                }
            }
            if cfg.corridor > 0 {
                let (r, work) = corridor(map, ends, &q, cfg.corridor, CORRIDOR_ROUNDS);
                searches += work.searches;
                expansions += work.expansions;
                q = r;
            }
            let l = polyline_length(&q);
            if best.as_ref().is_none_or(|b| l < b.0 - 1e-12) {
                best = Some((l, q));
            }
        }
        (best.map_or(pts, |b| b.1), searches, expansions)
    }

    /// The plan on `map` itself (the paper's method, plus our polishing when configured).
    fn plan_direct(&self, map: &GridMap, ends: &Endpoints, seed: u64) -> Result<Plan, Error> {
        let o = self.optimize(map, ends, seed)?;
        let Some(best) = o.best else {
            return Ok(o.into_no_path());
        };
        let (pts, s, e) = self.polish(map, ends, best, o.archive);
        let mut plan = Plan::found(Path::from_grid(map, &pts), e, o.nfev);
        plan.convergence = o.convergence;
        (plan.searches, plan.repairs) = (o.searches + s, o.joins);
        plan.coarse_factor = 1;
        Ok(plan)
    }

    /// The plan on a coarse grid of `k × k` blocks (see [`super::coarse`]), else the A*
    /// fallback.
    fn plan_coarse(
        &self,
        map: &GridMap,
        req: &PlanRequest,
        ends: &Endpoints,
        seed: u64,
        k: usize,
    ) -> Result<Plan, Error> {
        let cfg = &self.config;
        let cmap = coarse::coarsen(map, k)?;
        let kf = k as f64;
        let cends = Endpoints {
            start: (ends.start.0 / kf, ends.start.1 / kf),
            goal: (ends.goal.0 / kf, ends.goal.1 / kf),
            d: ends.d / kf,
            start_cells: coarse::anchors(map, &cmap, k, ends.start, ends.d),
            goal_cells: coarse::anchors(map, &cmap, k, ends.goal, ends.d),
        };
        let o = self.optimize(&cmap, &cends, seed)?;
        let fine = |p: &[Point]| {
            let mut q = coarse::to_fine(p, k, ends.start, ends.goal);
            if cfg.simplify {
                q = simplify_grid(map, &q, ends.d);
            }
            q
        };
        let pts = o.best.as_deref().map(fine);
        if let Some(pts) = pts.filter(|p| crate::geom::polyline_clear(map, p, ends.d)) {
            let cands = o
                .archive
                .iter()
                .map(|c| fine(c))
                .filter(|c| crate::geom::polyline_clear(map, c, ends.d))
                .collect();
            let (pts, s, e) = self.polish(map, ends, pts, cands);
            let mut plan = Plan::found(Path::from_grid(map, &pts), e, o.nfev);
            plan.convergence = o.convergence;
            (plan.searches, plan.repairs) = (o.searches + s, o.joins);
            plan.coarse_factor = k as u32;
            return Ok(plan);
        }
        // no coarse path: the grid A* path, simplified (and polished), marked as a fallback
        let a = crate::global::AStar.plan(map, req, &mut crate::rng_from_seed(seed))?;
        let mut plan = if a.status == crate::global::PlanStatus::Ok {
            let pts = simplify_grid(map, &a.path.to_grid(map), ends.d);
            let (pts, s, e) = self.polish(map, ends, pts, Vec::new());
            let mut p = Plan::found(Path::from_grid(map, &pts), a.expansions + e, o.nfev);
            p.searches = o.searches + s + 1;
            p
        } else {
            let mut p = Plan::no_path(a.expansions, o.nfev);
            p.searches = o.searches + 1;
            p
        };
        plan.convergence = o.convergence;
        plan.repairs = o.joins;
        plan.coarse_factor = k as u32;
        plan.fallback = true;
        Ok(plan)
    }
}

impl Optimized {
    fn into_no_path(self) -> Plan {
        let mut p = Plan::no_path(0, self.nfev);
        p.convergence = self.convergence;
        (p.searches, p.repairs) = (self.searches, self.joins);
        p.coarse_factor = 1;
        p
    }
}

impl GlobalPlanner for MetaheuristicPlanner {
    fn name(&self) -> &str {
        &self.config.name
    }

    fn search(
        &self,
        map: &GridMap,
        req: &PlanRequest,
        ends: &Endpoints,
        rng: &mut Rng,
    ) -> Result<Plan, Error> {
        let seed: u64 = rng.random();
        let k = coarse::factor(map, self.config.coarse_side);
        let map_side = map.width().max(map.height());
        crate::limits::check_meta_work(self.config.fe_budget, map_side.div_ceil(k), map_side, k)?;
        if k == 1 {
            self.plan_direct(map, ends, seed)
        } else {
            self.plan_coarse(map, req, ends, seed, k)
        }
    }
}

fn polyline_length(p: &[Point]) -> f64 {
    p.windows(2)
        .map(|s| (s[1].0 - s[0].0).hypot(s[1].1 - s[0].1))
        .sum()
}

/// The A* individual: for each lane, the first cell of the A* cell path in that lane.
fn astar_individual(p: &PathProblem<'_>) -> Option<Vec<f64>> {
    let enc = p.encoding();
    let path = p.graph().astar(enc.start, enc.goal)?;
    let mut x = Vec::with_capacity(enc.dim());
    for (k, &lane) in enc.lanes.iter().enumerate() {
        let c = path.iter().find(|&&c| match enc.axis {
            super::Axis::Rows => c.1 == lane,
            super::Axis::Columns => c.0 == lane,
        });
        let s = match c {
            Some(&c) => enc.secondary(c),
            None => enc.choices(k).first().copied()?,
        };
        x.push(s as f64 + 0.5);
    }
    Some(x)
}

/// An optional first position, then the positions of `rest`.
struct Seeded<'a> {
    first: Option<Vec<f64>>,
    rest: &'a dyn Initializer,
}

impl Initializer for Seeded<'_> {
    fn positions(
        &self,
        bounds: &manoa_optim::Bounds,
        n: usize,
        rng: &mut dyn manoa_optim::Random,
    ) -> Result<Vec<Vec<f64>>, manoa_optim::OptimError> {
        let mut out: Vec<Vec<f64>> = self.first.iter().cloned().collect();
        out.extend(
            self.rest
                .positions(bounds, n.saturating_sub(out.len()), rng)?,
        );
        Ok(out)
    }
}
