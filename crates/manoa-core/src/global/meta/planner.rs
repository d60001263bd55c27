//! [`MetaheuristicPlanner`]: a [`PathProblem`] + an optimizer from `manoa_optim` + an
//! initializer + an FE budget, then (optionally) our corner refinement.

use super::cells::Cell;
use super::insertion::GridInsertion;
use super::problem::{FitnessWeights, PathProblem};
use super::refine::{CornerIndex, refine};
use crate::Rng;
use crate::error::Error;
use crate::geom::Point;
use crate::global::{GlobalPlanner, Plan, PlanRequest, validate_request};
use crate::grid::GridMap;
use crate::path::Path;
use manoa_optim::{Initializer, Termination, UniformInit, minimize, registry};
use rand::RngExt;
use std::collections::BTreeMap;

/// Default population of every metaheuristic planner.
pub const DEFAULT_POPULATION: usize = 20;
/// Default FE budget of every metaheuristic planner (a 30×30 plan at the defaults takes well
/// under 50 ms in release builds; see `docs/paper-notes.md`).
pub const DEFAULT_FE_BUDGET: u64 = 400;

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
    /// Ours: one individual of the initial population is the A* path between the start and
    /// goal cells (its cell in each lane); the rest come from the initializer.
    pub seed_astar: bool,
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
            seed_astar: false,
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

impl GlobalPlanner for MetaheuristicPlanner {
    fn name(&self) -> &str {
        &self.config.name
    }

    fn plan(&self, map: &GridMap, req: &PlanRequest, rng: &mut Rng) -> Result<Plan, Error> {
        let t = std::time::Instant::now();
        let cfg = &self.config;
        let ends = validate_request(map, req)?;
        let seed: u64 = rng.random();
        let Some(start_cell) = pick(&ends.start_cells, |_| true) else {
            let mut p = Plan::no_path(0, 0);
            p.wall_time_s = t.elapsed().as_secs_f64();
            return Ok(p);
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
            let mut p = Plan::no_path(0, 0);
            p.wall_time_s = t.elapsed().as_secs_f64();
            return Ok(p);
        };
        problem.weights = cfg.weights;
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
        let mut pts: Vec<Point> = decoded.points;
        if decoded.unjoined > 0 {
            let mut p = Plan::no_path(0, run.nfev);
            p.wall_time_s = t.elapsed().as_secs_f64();
            p.convergence = run.history.curve();
            return Ok(p);
        }
        if cfg.refine {
            let index = CornerIndex::new(map, ends.d);
            let r = refine(map, &index, &pts, ends.d, 2, 50);
            if crate::geom::polyline_clear(map, &r, ends.d) {
                pts = r;
            }
        }
        let mut plan = Plan::found(Path::from_grid(map, &pts), 0, run.nfev);
        plan.convergence = run.history.curve();
        plan.wall_time_s = t.elapsed().as_secs_f64();
        Ok(plan)
    }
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
