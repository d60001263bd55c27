//! The exact any-angle shortest path: A* over the visibility graph of the convex obstacle
//! corners, with an upper bound from A* + shortcut and vertex Theta*, ellipse, taut and tangent
//! pruning.

use super::along::along_query;
use super::anyangle::mesh_search;
use super::astar::finish;
use super::astar::{astar_search, astar_surely_reaches, ends_may_join};
use super::search::Item;
use super::shortcut::Shortcut;
use super::tangent::{Dead, TangentFound, tangent_at, tangent_search, touching_gap};
use super::theta::{JUMP_MIN_CELLS, ZeroSearch};
use super::theta_clear::theta_clear;
use super::theta_vertex::theta_vertices;
use super::visibility::{Corner, convex_corners, tangent, taut};
use super::{Endpoints, GlobalPlanner, Plan, PlanRequest};
use crate::Rng;
use crate::error::Error;
use crate::geom::{self, Point, point_dist as dist, round};
use crate::grid::GridMap;
use std::collections::BinaryHeap;

/// The exact any-angle optimum under the no-squeezing rule (clearance 0): shortest paths bend
/// only at convex obstacle corners, so A* (Euclidean heuristic) over the visibility graph of
/// those corners plus start and goal, with edges checked by the exact segment test, is exact.
///
/// Pruning (none loses optimality): an upper bound *U* = the shorter of A* + shortcut and vertex Theta*; only corners
/// `v` with `|s v| + |v g| ≤ U` are candidates and any `g + h > U` is dropped; a path may bend
/// at a corner only if it arrived along a line tangent to the corner's blocked cell and leaves
/// wrapping round it (taut paths); line of sight is tested last, after the cheap rejections.
///
/// With a clearance `d > 0` polygonal paths cannot be exact (true optima contain arcs), so the
/// default searches the tangent visibility graph of circles of radius `d` round the convex
/// corners (`global::tangent`): the plan's `length_m` is the exact length of its segments and
/// arcs and [`Plan::exact`] is true; the path gives each arc as a polygon of tangent lines at
/// most 0.9 mm outside it. (With `mesh = false` the older polygonal search runs instead: the
/// corners moved outward along their diagonal by `d·√2`, the better of that and A* + shortcut,
/// not exact, bounded by A* + shortcut.) The tangent search runs first inside ellipses of
/// 1.1 and 1.4 times the straight line (an answer there is the optimum), and bounded by
/// `astar`'s path at the same clearance only when neither holds one. The status is `astar`'s:
/// `astar` runs whenever the components of its clearance space do not surely join the ends,
/// and when it finds no path the plan is `NoPath` (a passage that no cell-centre path can pass
/// is not taken). The tangent graph cannot pass a gap exactly `2d` wide between a corner's
/// circle and another blocked square: an answer is marked exact only when no such gap lies in
/// its ellipse, or when the optimum keeping a hair less than `d` is no shorter; otherwise (or when the answer is not exact for another reason) `astar` and
/// `theta` run too, and whenever the graph's answer is not shorter than the better of their
/// paths the plan is that path, not exact. So `optimal` is never longer than `theta` or `astar`.
///
/// With clearance 0 (and [`Optimal::mesh`], the default) the search runs instead on the map's
/// rectangle mesh (`global::anyangle`: Polyanya's interval search, no visibility graph and no
/// upper bound needed); the visibility-graph search stays as the reference it is tested against.
#[derive(Debug, Clone)]
pub struct Optimal {
    /// Apply the taut/tangent pruning (on by default; off only for testing).
    pub prune: bool,
    /// Search the rectangle mesh (clearance 0) and the tangent visibility graph (clearance > 0);
    /// on by default, off = the older visibility-graph searches (kept as the tests' reference).
    pub mesh: bool,
    /// With clearance 0 and `mesh`: search a mostly vertical query on the map's transpose, whose
    /// row mesh runs along it (`global::along`; ours; exact either way, often faster on maps with
    /// ragged walls).
    pub along_query: bool,
}

impl Default for Optimal {
    fn default() -> Self {
        Optimal {
            prune: true,
            mesh: true,
            along_query: true,
        }
    }
}

impl GlobalPlanner for Optimal {
    fn name(&self) -> &str {
        "optimal"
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
        if ends.d == 0.0 && self.mesh {
            let found = along_query(map, ends, self.along_query, mesh_search, |f| {
                f.points.as_mut()
            });
            let mut plan = finish(map, found.points, found.expansions, found.generated);
            plan.exact = plan.status == super::PlanStatus::Ok;
            return Ok(plan);
        }
        if ends.d > 0.0 && self.mesh {
            return self.with_clearance(map, ends);
        }
        let (upper, mut e0, mut v0) = Shortcut::solve(map, ends)?;
        let Some(mut upper) = upper else {
            return Ok(Plan::no_path(e0, v0));
        };
        let mut ulen = len(&upper);
        if ends.d == 0.0 {
            // Theta* over grid vertices is typically within 0.3 % of the optimum: a bound that
            // tight confines the search to a thin ellipse around the answer.
            let th = theta_vertices(map, ends);
            e0 += th.expansions;
            v0 += th.evaluations;
            if let Some(mut p) = th.points {
                p.dedup();
                let l = len(&p);
                if l < ulen && geom::polyline_valid(map, &p) {
                    (upper, ulen) = (p, l);
                }
            }
        }
        let (best, e1, v1) = self.visibility_search(map, ends, ulen, &|_| true);
        let exact = ends.d == 0.0 && best.is_some();
        let pts = match best {
            Some(b) if len(&b) <= ulen => b,
            _ => upper,
        };
        let mut plan = finish(map, Some(pts), e0 + e1, v0 + v1);
        plan.exact = exact;
        Ok(plan)
    }
}

/// Largest distance (metres) of the returned arc polygon from the exact arcs (≤ 1 mm).
const SAGITTA_M: f64 = 0.0009;

/// The tangent graph's first searches with a clearance, bounded by ellipses of these multiples
/// of the straight-line distance (plus `2d`), before any other planner runs: most shortest
/// paths on real maps are within 10 % of it (Nav2's warehouse at 0.2 m: 1.00–1.15, `astar`'s
/// paths 1.03–1.23). A search bounded by `L` that finds a path has found the shortest, since
/// every path no longer than `L` bends only round corners inside that ellipse. (Session 19's
/// second ellipse, 1.4, is gone: where 1.1 fails, `astar`'s path is cheap beside the search and
/// bounds it more tightly for most detours.)
const ELLIPSE_FACTORS: [f64; 1] = [1.1];

/// The relative amount by which the lower-bound search of [`Optimal::with_clearance`] keeps
/// less than the clearance: enough to open every gap exactly `2d` wide to circles enlarged by
/// 1e-12, small enough that its optimum is the true one's within rounding where no gap helps.
const THINNER: f64 = 1e-9;

impl Optimal {
    /// Clearance `d > 0`: the tangent visibility graph ([`super::tangent`]), first inside the
    /// ellipses of [`ELLIPSE_FACTORS`]; when none holds a path, bounded by `astar`'s path at
    /// the same clearance. The status is `astar`'s: it runs unless the components of its
    /// clearance space surely join the ends, and when it has no path the plan is `NoPath`. The
    /// plan's length is the exact length of the arcs and segments; its path gives each arc as
    /// the polygon of tangent lines outside it (at most [`SAGITTA_M`] away). Should that polygon
    /// come closer than `d` to another obstacle (an arc grazing a second obstacle's clearance
    /// boundary), the search is repeated with the clearance plus the sagitta and the plan is not
    /// marked exact.
    ///
    /// The tangent graph cannot pass a gap exactly `2d` wide between a corner's circle and
    /// another blocked square (a passage exactly as wide as the robot, possible only when
    /// `(2d)²` is a whole number of squared cells, see [`corners_may_touch`]). Where such gaps can
    /// exist, every search keeps `d·(1 − THINNER)`, which passes them and bounds the optimum from
    /// below, and its answer's corners are followed again at `d` ([`tangent_at`]): where that
    /// path keeps `d` and is no longer (within rounding), it is the exact answer. Elsewhere the
    /// search at `d` runs, bounded by `astar`'s path, and its answer is certified exact when no
    /// gap lies in its ellipse ([`touching_gap`]) or the thinner optimum is no shorter. Where
    /// it is shorter, and whenever the answer is not exact,
    /// `astar` and `theta` at the same clearance run as well (`theta` with its bends slid where
    /// gaps may touch): when the tangent graph's answer is not shorter than the better of the
    /// two — or there is none — the plan is that path, not exact. So `optimal` is never longer
    /// than `theta` or `astar` at the same clearance; elsewhere an exact answer is the optimum,
    /// shorter than theirs by itself, and neither runs.
    fn with_clearance(&self, map: &GridMap, ends: &Endpoints) -> Result<Plan, Error> {
        let (mut e0, mut v0) = (0u64, 0u64);
        let touch = corners_may_touch(ends.d);
        let sag = SAGITTA_M / map.resolution_m();
        let straight = dist(ends.start, ends.goal);
        // where circles may touch, the searches keep a hair less than `d` (so they pass every
        // gap exactly `2d` wide, and their optimum is never longer than the true one); their
        // answer's corners are followed again at `d` below
        let thin = touch.then(|| {
            let mut t = ends.clone();
            t.d = ends.d * (1.0 - THINNER);
            t
        });
        let (sends, sdead) = match &thin {
            Some(t) => (t, Dead::SkipThinnerOf(ends.d)),
            None => (ends, Dead::Skip),
        };
        let mut found = None;
        for k in ELLIPSE_FACTORS {
            let f = tangent_search(map, sends, k * straight + 2.0 * ends.d, sag, sdead);
            if f.points.is_some() {
                found = Some(f);
                break;
            }
            // (a search that found nothing counts here; the answer's own counts at the end)
            (e0, v0) = (e0 + f.expansions, v0 + f.evaluations);
        }
        // the better of `astar`'s and `theta`'s paths, when asked for
        let mut bound: Option<(Vec<Point>, f64)> = None;
        let run_astar = |bound: &mut Option<(Vec<Point>, f64)>| -> Result<(u64, u64), Error> {
            let a = astar_search(map, ends)?;
            if let Some(mut p) = a.points {
                p.dedup();
                let l = len(&p);
                *bound = Some((p, l));
            }
            Ok((a.expansions, a.evaluations))
        };
        // the plan's status is `astar`'s: it runs unless its space surely joins the ends
        let mut astar_run = found.is_none() || !astar_surely_reaches(map, ends)?;
        if astar_run && found.is_some() {
            let (e, v) = run_astar(&mut bound)?;
            (e0, v0) = (e0 + e, v0 + v);
            if bound.is_none() {
                return Ok(Plan::no_path(e0, v0));
            }
        }
        let mut found = match found {
            Some(f) => f,
            None => {
                let (e, v) = run_astar(&mut bound)?;
                (e0, v0) = (e0 + e, v0 + v);
                let Some((_, blen)) = &bound else {
                    return Ok(Plan::no_path(e0, v0));
                };
                tangent_search(map, sends, *blen, sag, sdead)
            }
        };
        // the thinner search's corners at `d`: where they give a path keeping `d` no longer than
        // the thinner optimum (a lower bound on the true one) but for rounding, that path is the
        // optimum; elsewhere (its path passes a gap exactly `2d` wide) the search at `d` runs,
        // bounded by `astar`'s path, and the thinner optimum stays its lower bound
        let mut low = None;
        if thin.is_some() && found.points.is_some() {
            (e0, v0) = (e0 + found.expansions, v0 + found.evaluations);
            match tangent_at(map, ends, &found.bends, sag) {
                Some(at) if at.length <= found.length + 1e-9 * at.length.max(1.0) => found = at,
                at => {
                    v0 += at.map_or(0, |a| a.evaluations);
                    if !astar_run {
                        let (e, v) = run_astar(&mut bound)?;
                        (e0, v0) = (e0 + e, v0 + v);
                        astar_run = true;
                    }
                    low = Some(found.length);
                    found = match &bound {
                        Some((_, blen)) => tangent_search(map, ends, *blen, sag, Dead::Skip),
                        None => return Ok(Plan::no_path(e0, v0)),
                    };
                }
            }
        }
        let clear = |found: &TangentFound| {
            found
                .points
                .as_ref()
                .is_some_and(|p| geom::polyline_clear_rects(map, p, ends.d))
        };
        let mut exact = true;
        let mut ok = clear(&found);
        if found.points.is_some() && !ok {
            let mut wider = ends.clone();
            wider.d += sag;
            let reach = bound
                .as_ref()
                .map_or(found.length, |b| b.1.max(found.length));
            (e0, v0) = (e0 + found.expansions, v0 + found.evaluations);
            found = tangent_search(map, &wider, reach * 1.01 + 1.0, sag, Dead::Keep);
            exact = false;
            ok = clear(&found);
        }
        // where a circle touches another square's clearance within the answer's ellipse, a
        // shorter path may pass between them, which the graph at `d` cannot: its answer is
        // certified exact only when the thinner optimum (which passes every such gap) is no
        // shorter
        exact = exact && ok;
        if exact && let Some(low) = low {
            exact = !touching_gap(map, ends, found.length)
                || low >= found.length - 1e-9 * found.length.max(1.0);
        }
        if !exact {
            if !astar_run {
                let (e, v) = run_astar(&mut bound)?;
                (e0, v0) = (e0 + e, v0 + v);
            }
            // (`theta`'s defaults: never longer than `theta`'s own path; where corners may
            // touch, its bends slid too, never longer and sometimes shorter)
            let dual = ZeroSearch {
                jump_min_cells: Some(JUMP_MIN_CELLS),
                taut_jump: true,
                taut_mesh: false,
            };
            if let Ok(t) = theta_clear(map, ends, true, true, touch, dual) {
                (e0, v0) = (e0 + t.expansions, v0 + t.evaluations);
                if let Some(p) = t.points {
                    let l = len(&p);
                    if bound.as_ref().is_none_or(|b| l < b.1) {
                        bound = Some((p, l));
                    }
                }
            }
        }
        let (e, v) = (e0 + found.expansions, v0 + found.evaluations);
        let short = bound
            .as_ref()
            .is_none_or(|b| found.length <= b.1 * (1.0 + 1e-12));
        Ok(match (found.points, bound) {
            (Some(p), _) if ok && short => {
                let mut plan = finish(map, Some(p), e, v);
                if exact {
                    plan.length_m = found.length * map.resolution_m();
                }
                plan.exact = exact;
                plan
            }
            (_, Some((p, _))) => finish(map, Some(p), e, v),
            _ => Plan::no_path(e, v),
        })
    }
}

/// Whether a corner circle of radius `d` (grid units) can touch another blocked square's
/// `d`-neighbourhood: a grid vertex lies a whole number of cells from a square's sides on
/// each axis, so their squared distance is a whole number, and they touch when it equals
/// `(2d)²` — within a relative 1e-9 here, which covers the circles' enlargement by 1e-12 and
/// the rounding of `d`.
fn corners_may_touch(d: f64) -> bool {
    let dd = 4.0 * d * d;
    (dd - dd.round()).abs() <= 1e-9 * dd.max(1.0)
}

fn len(p: &[Point]) -> f64 {
    geom::polyline_length(p)
}

const NONE: u32 = u32::MAX;

/// Side of a bucket of the candidate grid, grid units.
const BUCKET: f64 = 4.0;

/// The candidate nodes (all but the start) binned on a coarse grid, bucket rows bottom first
/// (CSR layout), so a search step enumerates only the nodes near its ellipse.
struct Buckets {
    bw: usize,
    bh: usize,
    /// `start[b]..start[b + 1]` = the slice of `ids` in bucket `b`; `bw·bh + 1` entries.
    start: Vec<u32>,
    ids: Vec<u32>,
}

impl Buckets {
    fn new(map: &GridMap, nodes: &[Corner]) -> Buckets {
        let bw = (map.width() as f64 / BUCKET).floor() as usize + 1;
        let bh = (map.height() as f64 / BUCKET).floor() as usize + 1;
        let bucket = |p: Point| -> usize {
            let bx = ((p.0 / BUCKET).max(0.0) as usize).min(bw - 1); // ⌊·⌋ of a value ≥ 0
            let by = ((p.1 / BUCKET).max(0.0) as usize).min(bh - 1);
            by * bw + bx
        };
        let of: Vec<usize> = nodes[1..].iter().map(|c| bucket(c.at)).collect();
        let (start, ids) = crate::csr::group_by_bucket(&of, bw * bh, 1);
        Buckets { bw, bh, start, ids }
    }

    /// The bucket columns `(x0, x1)` (inclusive) of bucket row `by` that can hold a point `v`
    /// with `|a v| + |v b| ≤ sum`. The ellipse lies inside the capsule of radius equal to its
    /// semi-minor axis around the focal segment `a b` (a vertex of the major axis is `a − c ≤ b`
    /// from it), so the columns are those of that capsule within the row's band.
    fn row_range(&self, a: Point, b: Point, sum: f64, by: usize) -> Option<(usize, usize)> {
        let half = 0.5 * sum;
        let fd = 0.5 * dist(a, b);
        let r = (half * half - fd * fd).max(0.0).sqrt() + 1e-6 * (1.0 + half);
        let (y0, y1) = (by as f64 * BUCKET - r, (by + 1) as f64 * BUCKET + r);
        let dy = b.1 - a.1;
        let (t0, t1) = if dy == 0.0 {
            if a.1 < y0 || a.1 > y1 {
                return None;
            }
            (0.0, 1.0)
        } else {
            let (u, v) = ((y0 - a.1) / dy, (y1 - a.1) / dy);
            let (lo, hi) = if u < v { (u, v) } else { (v, u) };
            let (lo, hi) = (lo.max(0.0), hi.min(1.0));
            if lo > hi {
                return None;
            }
            (lo, hi)
        };
        let (xa, xb) = (a.0 + t0 * (b.0 - a.0), a.0 + t1 * (b.0 - a.0));
        let (x0, x1) = (xa.min(xb) - r, xa.max(xb) + r);
        let clamp = |v: f64| -> usize { ((v / BUCKET).max(0.0) as usize).min(self.bw - 1) };
        if x1 < 0.0 {
            return None;
        }
        Some((clamp(x0), clamp(x1)))
    }

    /// Bucket ranges `(x0, y0, x1, y1)` (inclusive) covering every point `v` with
    /// `|a v| + |v b| ≤ sum`, or `None` when there is none.
    fn ellipse_buckets(
        &self,
        a: Point,
        b: Point,
        sum: f64,
    ) -> Option<(usize, usize, usize, usize)> {
        let half = 0.5 * sum;
        let fd = 0.5 * dist(a, b);
        // a margin for rounding (the caller applies the exact test to each candidate)
        let m = 1e-6 * (1.0 + half);
        if half + m < fd || half.is_nan() {
            return None;
        }
        let c = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
        let minor2 = (half * half - fd * fd).max(0.0);
        let (ux, uy) = if fd > 0.0 {
            ((b.0 - a.0) / (2.0 * fd), (b.1 - a.1) / (2.0 * fd))
        } else {
            (1.0, 0.0)
        };
        // half extents of the ellipse's bounding box
        let hx = (half * half * ux * ux + minor2 * uy * uy).sqrt() + m;
        let hy = (half * half * uy * uy + minor2 * ux * ux).sqrt() + m;
        let clamp = |v: f64, hi: usize| -> usize { ((v / BUCKET).max(0.0) as usize).min(hi - 1) };
        let (x0, x1) = (clamp(c.0 - hx, self.bw), clamp(c.0 + hx, self.bw));
        let (y0, y1) = (clamp(c.1 - hy, self.bh), clamp(c.1 + hy, self.bh));
        Some((x0, y0, x1, y1))
    }
}

impl Optimal {
    /// The shortest path through the convex corners that `keep` accepts (corner points in grid
    /// units, moved by the clearance), no longer than `upper` (grid units): the exact search of
    /// [`Optimal`] on a subset of its nodes. `None` when no such path is shorter than `upper`
    /// (+1e-9). Returns the polyline in grid units, the expansions and the segment tests.
    ///
    /// MANOA+'s corridor step uses it with the corners near its path (see
    /// [`crate::global::meta::corridor`](mod@crate::global::meta::corridor)); with every corner kept it is the optimum.
    pub fn restricted(
        map: &GridMap,
        ends: &Endpoints,
        upper: f64,
        keep: &dyn Fn(Point) -> bool,
    ) -> (Option<Vec<Point>>, u64, u64) {
        Optimal::default().visibility_search(map, ends, upper, keep)
    }

    /// Visibility-graph A* bounded by `upper` (grid units) over the corners `keep` accepts; the
    /// polyline in grid units.
    fn visibility_search(
        &self,
        map: &GridMap,
        ends: &Endpoints,
        upper: f64,
        keep: &dyn Fn(Point) -> bool,
    ) -> (Option<Vec<Point>>, u64, u64) {
        let (s, gpt, d) = (ends.start, ends.goal, ends.d);
        let bound = upper + 1e-9;
        // Node 0 = start, 1 = goal, 2.. = candidate corners inside the ellipse.
        let mut nodes: Vec<Corner> = vec![
            Corner { at: s, quadrant: 0 },
            Corner {
                at: gpt,
                quadrant: 0,
            },
        ];
        // clearance·√2 along the diagonal = the clearance along each axis
        let off = d;
        for c in convex_corners(map) {
            let at = if d > 0.0 {
                // move outward, away from the blocked quadrant
                let (sx, sy) = match c.quadrant {
                    0 => (-1.0, -1.0),
                    1 => (1.0, -1.0),
                    2 => (1.0, 1.0),
                    _ => (-1.0, 1.0),
                };
                (c.at.0 + sx * off, c.at.1 + sy * off)
            } else {
                c.at
            };
            if dist(s, at) + dist(at, gpt) > bound || !keep(at) {
                continue;
            }
            if d > 0.0 && !geom::point_clear(map, at, d) {
                continue;
            }
            nodes.push(Corner {
                at,
                quadrant: c.quadrant,
            });
        }
        let n = nodes.len();
        let grid = Buckets::new(map, &nodes);
        let hv: Vec<f64> = nodes.iter().map(|c| dist(c.at, gpt)).collect();
        let mut g = vec![f64::INFINITY; n];
        let mut parent = vec![NONE; n];
        let mut closed = vec![false; n];
        let mut heap = BinaryHeap::new();
        let (mut expansions, mut evaluations) = (0u64, 0u64);
        g[0] = 0.0;
        heap.push(Item {
            f: hv[0],
            g: 0.0,
            node: 0,
        });
        while let Some(it) = heap.pop() {
            let u = it.node as usize;
            if closed[u] || it.g > g[u] {
                continue;
            }
            closed[u] = true;
            expansions += 1;
            if u == 1 {
                let mut pts = Vec::new();
                let mut k = 1u32;
                while k != NONE {
                    pts.push(nodes[k as usize].at);
                    k = parent[k as usize];
                }
                pts.reverse();
                debug_assert!(d > 0.0 || geom::polyline_valid(map, &pts));
                return (Some(pts), expansions, evaluations);
            }
            let (pu, gu) = (nodes[u].at, g[u]);
            let from = (parent[u] != NONE).then(|| nodes[parent[u] as usize].at);
            // candidates: the buckets meeting the bounding box of the ellipse
            // |pu v| + |v goal| ≤ bound − g(u)
            let Some((_, by0, _, by1)) = grid.ellipse_buckets(pu, gpt, bound - gu) else {
                continue;
            };
            for by in by0..=by1 {
                let Some((bx0, bx1)) = grid.row_range(pu, gpt, bound - gu, by) else {
                    continue;
                };
                let row = by * grid.bw;
                for &v in
                    &grid.ids[grid.start[row + bx0] as usize..grid.start[row + bx1 + 1] as usize]
                {
                    let v = v as usize;
                    if closed[v] || v == u {
                        continue;
                    }
                    let pv = nodes[v].at;
                    // cheap ellipse rejection on squared lengths (a relative margin keeps
                    // it conservative: the exact test below decides the rest)
                    let r = bound - gu - hv[v];
                    let (ex, ey) = (pv.0 - pu.0, pv.1 - pu.1);
                    let rr = r * (1.0 + 1e-9) + 1e-12;
                    if r < -1e-12 || ex * ex + ey * ey > rr * rr {
                        continue;
                    }
                    let gv = gu + dist(pu, pv);
                    if gv >= g[v] || gv + hv[v] > bound {
                        continue;
                    }
                    if self.prune {
                        if u >= 2
                            && let Some(f) = from
                            && !taut(&nodes[u], f, pv)
                        {
                            continue;
                        }
                        if v >= 2 && !tangent(&nodes[v], pu) {
                            continue;
                        }
                    }
                    if crosses_blocked_interior(map, pu, pv) {
                        continue;
                    }
                    evaluations += 1;
                    if !geom::segment_clear(map, pu, pv, d) {
                        continue;
                    }
                    g[v] = gv;
                    parent[v] = u as u32;
                    heap.push(Item {
                        f: gv + hv[v],
                        g: gv,
                        node: v as u32,
                    });
                }
            }
        }
        (None, expansions, evaluations)
    }
}

/// A cheap, exact rejection: whether a few sample points of the segment (½, ¼, ¾) lie strictly
/// inside a blocked cell, which makes the segment invalid for any clearance. `false` decides
/// nothing: the exact test must still run.
#[inline]
fn crosses_blocked_interior(map: &GridMap, p: Point, q: Point) -> bool {
    [0.5, 0.25, 0.75].iter().any(|&t| {
        let (x, y) = (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1));
        !round::is_integral(x)
            && !round::is_integral(y)
            && map.is_blocked(round::floor(x) as i64, round::floor(y) as i64)
    })
}
