//! The exact any-angle shortest path: A* over the visibility graph of the convex obstacle
//! corners, with an upper bound from A* + shortcut, ellipse, taut and tangent pruning.

use super::astar::finish;
use super::search::Item;
use super::shortcut::Shortcut;
use super::visibility::{Corner, convex_corners, tangent, taut};
use super::{Endpoints, GlobalPlanner, Plan, PlanRequest, validate_request};
use crate::Rng;
use crate::error::Error;
use crate::geom::{self, Point};
use crate::grid::GridMap;
use std::collections::BinaryHeap;

/// The exact any-angle optimum under the no-squeezing rule (clearance 0): shortest paths bend
/// only at convex obstacle corners, so A* (Euclidean heuristic) over the visibility graph of
/// those corners plus start and goal, with edges checked by the exact segment test, is exact.
///
/// Pruning (none loses optimality): an upper bound *U* = the A* + shortcut length; only corners
/// `v` with `|s v| + |v g| ≤ U` are candidates and any `g + h > U` is dropped; a path may bend
/// at a corner only if it arrived along a line tangent to the corner's blocked cell and leaves
/// wrapping round it (taut paths); line of sight is tested last, after the cheap rejections.
///
/// With a clearance `d > 0` polygonal paths cannot be exact (true optima contain arcs): the
/// nodes are the corners moved outward along their diagonal by `d·√2`, edges keep the
/// clearance, and the result is the better of that and A* + shortcut; [`Plan::exact`] is false.
#[derive(Debug, Clone)]
pub struct Optimal {
    /// Apply the taut/tangent pruning (on by default; off only for testing).
    pub prune: bool,
}

impl Default for Optimal {
    fn default() -> Self {
        Optimal { prune: true }
    }
}

impl GlobalPlanner for Optimal {
    fn name(&self) -> &str {
        "optimal"
    }

    fn plan(&self, map: &GridMap, req: &PlanRequest, _rng: &mut Rng) -> Result<Plan, Error> {
        let t = std::time::Instant::now();
        let ends = validate_request(map, req)?;
        let (upper, e0, v0) = Shortcut::solve(map, &ends);
        let Some(upper) = upper else {
            let mut p = Plan::no_path(e0, v0);
            p.wall_time_s = t.elapsed().as_secs_f64();
            return Ok(p);
        };
        let ulen = len(&upper);
        let (best, e1, v1) = self.search(map, &ends, ulen);
        let exact = ends.d == 0.0 && best.is_some();
        let pts = match best {
            Some(b) if len(&b) <= ulen => b,
            _ => upper,
        };
        let mut plan = finish(map, Some(pts), e0 + e1, v0 + v1);
        plan.exact = exact;
        plan.wall_time_s = t.elapsed().as_secs_f64();
        Ok(plan)
    }
}

fn len(p: &[Point]) -> f64 {
    p.windows(2)
        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
        .sum()
}

#[inline]
fn dist(a: Point, b: Point) -> f64 {
    (b.0 - a.0).hypot(b.1 - a.1)
}

const NONE: u32 = u32::MAX;

impl Optimal {
    /// Visibility-graph A* bounded by `upper` (grid units); the polyline in grid units.
    fn search(
        &self,
        map: &GridMap,
        ends: &Endpoints,
        upper: f64,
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
            if dist(s, at) + dist(at, gpt) > bound {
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
            for v in 1..n {
                if closed[v] || v == u {
                    continue;
                }
                let pv = nodes[v].at;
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
        (None, expansions, evaluations)
    }
}
