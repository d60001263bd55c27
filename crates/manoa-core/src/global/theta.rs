//! Theta* with the exact line of sight: Lazy Theta* over jump point search's jump points (the
//! default) or over the vertices of the rectangle mesh (option `jump = false`), Theta* over all
//! grid vertices (option `mesh = false`, Nash et al.'s original form), over the dual of the
//! clearance space when a clearance is asked for, or over cell centres (option `centres`).

use super::along::along_query;
use super::astar::{ends_may_join, finish, finish_found};
use super::search::{Mode, grid_search};
use super::theta_clear::{dual_jumps, theta_clear};
use super::theta_jump::theta_jump;
use super::theta_mesh::theta_mesh;
use super::theta_taut;
use super::theta_vertex::{VertexFound, theta_vertices};
use super::{Endpoints, GlobalPlanner, Plan, PlanRequest};
use crate::Rng;
use crate::error::Error;
use crate::grid::GridMap;

/// Theta* (Nash et al.): a node's parent may be its neighbour's parent whenever the exact
/// segment test ([`crate::geom::segment_clear`]) allows it; the start and goal points take part
/// in the line-of-sight tests.
///
/// With clearance 0 and `centres == false`:
/// - `mesh && jump` (the default) on a map of at least `jump_min_cells` cells: Lazy Theta* over
///   the jump points of jump point search (`global::theta_jump`), its path pulled taut through
///   the rectangle mesh;
/// - `mesh` otherwise: Lazy Theta* (Nash, Koenig & Tovey 2010, one line-of-sight
///   test per expansion) over the vertices of the map's cached rectangle mesh — the
///   rectangles' corners and the ends of the pieces they share (`global::theta_mesh`);
/// - `mesh == false`: Theta* over every grid vertex, as in the original Theta* (slow on large
///   maps: one exact segment test per neighbour of every expanded vertex).
///
/// With a clearance `d > 0` (and `centres == false`): Lazy Theta* over the rectangle mesh of
/// the clearance space's dual, whose vertices are the cell centres that keep `d` and whose
/// free cells are squares of four of them (`global::theta_clear`): where the dual's jump search
/// runs, from the start and checked against `astar`'s path (`astar_guard`), elsewhere from both
/// ends when `both_ways`; it falls back to cell centres when the dual has no path.
///
/// With `centres`, the nodes are cell centres with A*'s neighbours and an exact segment test
/// per neighbour (the original Theta* on centres; slow on large maps).
#[derive(Debug, Clone)]
pub struct ThetaStar {
    /// Search over cell centres instead of grid vertices.
    pub centres: bool,
    /// With clearance 0: Lazy Theta* over the rectangle mesh's vertices (default) instead of
    /// Theta* over every grid vertex.
    pub mesh: bool,
    /// With a clearance: search from the goal to the start as well and keep the shorter path
    /// (where [`ThetaStar::astar_guard`] does not decide instead).
    pub both_ways: bool,
    /// With a clearance, where the dual's jump search runs (`jump` and a map of at least
    /// `jump_min_cells` cells): search from the start, and from the goal too only where that
    /// path is longer than `astar`'s at the same clearance; where both are, `astar`'s path
    /// string-pulled. Never longer than `astar`, at about two thirds of the cost of `both_ways` on
    /// Nav2's maps (ours, `docs/paper-notes.md`, "Both ways"). Overrides `both_ways` there.
    pub astar_guard: bool,
    /// With a clearance: slide the path's bends out to the clearance boundary (shorter by
    /// 0.01–0.6 %; off by default: guides that hug the door posts this tightly brought fewer
    /// robots of a fleet through a doorway, `docs/paper-notes.md`).
    pub slide_bends: bool,
    /// With clearance 0 and `mesh`: pull the path taut through the rectangles it crosses
    /// (`global::theta_taut`; ours, never longer): Lazy Theta* can bend at free mesh nodes.
    pub taut: bool,
    /// The mesh searches (clearance 0 with `mesh`, and the clearance space's dual with a
    /// clearance where its mesh search runs): search a mostly vertical query on the map's
    /// transpose, whose row mesh runs along it (`global::along`; ours): ragged side walls stack
    /// one-row rectangles across a corridor, which a search along it would cross one by one.
    /// (Where the dual's jump search runs, the query is searched on the map itself.)
    pub along_query: bool,
    /// With clearance 0 and `mesh`: Lazy Theta* over the jump points of jump point search
    /// (`global::theta_jump`; ours) instead of the mesh's vertices (far fewer nodes on a SLAM
    /// map's ragged walls), on maps of at least [`ThetaStar::jump_min_cells`] cells.
    pub jump: bool,
    /// The smallest map (width × height, cells) that `jump` applies to. Below it the mesh search
    /// runs: on small maps both take microseconds, and the mesh search's paths are a little
    /// shorter (on the paper's 40 × 40 maps of Table 2 the jump search came out 3 % above the
    /// optimum where the mesh search is at it; `docs/paper-notes.md`).
    pub jump_min_cells: u64,
}

/// [`ThetaStar::jump_min_cells`]'s default: 100,000 cells (the paper's maps and Moving AI's
/// small ones below it, Nav2's maps of 0.15 M cells and more above).
pub const JUMP_MIN_CELLS: u64 = 100_000;

impl Default for ThetaStar {
    fn default() -> Self {
        ThetaStar {
            centres: false,
            mesh: true,
            both_ways: true,
            astar_guard: true,
            slide_bends: false,
            taut: true,
            along_query: true,
            jump: true,
            jump_min_cells: JUMP_MIN_CELLS,
        }
    }
}

impl ThetaStar {
    /// The clearance-0 search these options ask for (on the map, or on a clearance space's dual).
    fn zero_search(&self) -> ZeroSearch {
        ZeroSearch {
            jump_min_cells: self.jump.then_some(self.jump_min_cells),
            taut_jump: self.taut,
            taut_mesh: self.taut,
        }
    }
}

/// A clearance-0 Lazy Theta* search with the mesh: over the jump points (`global::theta_jump`) on
/// a map of at least `jump_min_cells` cells, else over the mesh's vertices (`global::theta_mesh`),
/// each pulled taut (`global::theta_taut`) when asked. Used on the map itself and on a clearance
/// space's dual (`global::theta_clear`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ZeroSearch {
    /// The jump search on a map of at least this many cells (`None`: the mesh search always).
    pub jump_min_cells: Option<u64>,
    /// The taut pass after the jump search.
    pub taut_jump: bool,
    /// The taut pass after the mesh search.
    pub taut_mesh: bool,
}

impl ZeroSearch {
    /// Whether [`ZeroSearch::run`] runs the jump search on `map`.
    pub(crate) fn jumps_on(&self, map: &GridMap) -> bool {
        let cells = map.width() as u64 * map.height() as u64;
        self.jump_min_cells.is_some_and(|m| cells >= m)
    }

    /// The search on `map` (clearance 0) from `e`.
    pub(crate) fn run(&self, map: &GridMap, e: &Endpoints) -> VertexFound {
        let jump = self.jumps_on(map);
        let mut found = if jump {
            theta_jump(map, e)
        } else {
            theta_mesh(map, e)
        };
        if (if jump { self.taut_jump } else { self.taut_mesh })
            && let Some(pts) = &found.points
            && let Some(t) = theta_taut::taut(map, map.rect_mesh(), pts)
        {
            found.points = Some(t);
        }
        found
    }
}

impl GlobalPlanner for ThetaStar {
    fn name(&self) -> &str {
        "theta"
    }

    fn search(
        &self,
        map: &GridMap,
        _req: &PlanRequest,
        ends: &Endpoints,
        _rng: &mut Rng,
    ) -> Result<Plan, Error> {
        // (the status is `astar`'s: a goal the cached components prove unreachable is answered
        // without a search)
        if !ends_may_join(map, ends)? {
            return Ok(Plan::no_path(0, 0));
        }
        if self.centres || ends.d > 0.0 {
            // (the dual's mesh search without the taut pass, as before the jump search)
            let dual = ZeroSearch {
                taut_mesh: false,
                ..self.zero_search()
            };
            let found = if self.centres {
                grid_search(map, ends, Mode::Theta)
            } else {
                // where the dual's jump search runs, on this map: the transpose would give the
                // same paths (39 of 39 queries on Nav2's warehouse and depot×3 at 0.3 m, session
                // 21) at the price of its own distance field and clearance space
                let along = self.along_query && !dual_jumps(map, ends, dual)?;
                along_query(
                    map,
                    ends,
                    along,
                    |m, e| {
                        theta_clear(
                            m,
                            e,
                            self.both_ways,
                            self.astar_guard,
                            self.slide_bends,
                            dual,
                        )
                    },
                    |r| r.as_mut().ok().and_then(|f| f.points.as_mut()),
                )?
            };
            return Ok(finish_found(map, found));
        }
        let found = if self.mesh {
            along_query(
                map,
                ends,
                self.along_query,
                |m, e| self.zero_search().run(m, e),
                |f| f.points.as_mut(),
            )
        } else {
            theta_vertices(map, ends)
        };
        Ok(finish(
            map,
            found.points,
            found.expansions,
            found.evaluations,
        ))
    }
}
