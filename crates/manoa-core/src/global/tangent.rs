//! The exact shortest path keeping a clearance `d > 0`: A* over the tangent visibility graph
//! of circles of radius `d` round the convex obstacle corners.
//!
//! With clearance `d` the robot's centre moves in the free space minus the `d`-neighbourhood
//! of the blocked squares (and the border). That region's boundary is made of straight pieces
//! (the squares' sides moved out by `d`) and circular arcs of radius `d` round the convex
//! corners (grid vertices with exactly one blocked cell of four), each arc limited to the
//! corner's exterior quadrant (beyond it a side of the square is nearer than the corner). A
//! shortest path is made of segments tangent to those circles (or through the start and goal)
//! and arcs along them (the classical tangent visibility graph; e.g. de Berg et al.,
//! *Computational Geometry*, ch. 15, for discs; Liu & Arimoto 1992).
//!
//! A search state is a corner circle, a turning sense (counter-clockwise = the obstacle on the
//! left) and the arrival point on it; an expansion follows the arc (inside the exterior
//! quadrant, checked against every blocked square nearby: from the circle's blocked intervals,
//! `global::tangent_arcs`, or exactly by [`arc_clear`]) to a tangent towards another circle
//! or the goal, whose segment is checked exactly with [`geom::segment_clear_rects`]. A state is
//! dropped when an expanded state on the same circle and sense reaches it along the arc at no
//! greater cost. The Euclidean distance to the goal is admissible, so the first goal state
//! popped is optimal. Candidates are limited to the ellipse of an upper bound (`astar`'s path
//! at the same clearance, or `theta`'s where corner circles may touch).
//!
//! Circles get the radius `d·(1 + 1e-12)` so that rounded tangent points never come closer
//! than `d` to their own corner.

use super::endpoints::Endpoints;
use super::tangent_arcs::ArcSet;
use super::tangent_buckets::CircleBuckets;
use super::visibility::{Corner, convex_corners_in_box};
use crate::geom::{self, Point, point_dist as dist};
use crate::grid::GridMap;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::{FRAC_PI_2, TAU};

/// An angle normalised into `[0, 2π)`.
#[inline]
fn norm(a: f64) -> f64 {
    // `a.rem_euclid(TAU)` without its `fmod` call where |a| < 2τ: there `a ∓ τ` is exact
    // (Sterbenz), as `fmod` is, and the sign of a zero is kept as `fmod` keeps it
    let m = if a.abs() < TAU {
        a
    } else if a.abs() < 2.0 * TAU {
        (a.abs() - TAU).copysign(a)
    } else {
        a % TAU
    };
    let r = if m < 0.0 { m + TAU } else { m };
    if r >= TAU { 0.0 } else { r }
}

/// Squared distance from `p` to the square `[i, i + 1] × [j, j + 1]`.
#[cfg(test)]
#[inline]
fn square_d2(p: Point, i: f64, j: f64) -> f64 {
    let dx = (i - p.0).max(p.0 - (i + 1.0)).max(0.0);
    let dy = (j - p.1).max(p.1 - (j + 1.0)).max(0.0);
    dx * dx + dy * dy
}

/// Whether the arc of radius `r` round `c` from angle `a0` counter-clockwise over `span`
/// (≤ π) keeps the distance `d` from every blocked square and the map border: the border from
/// the arc's bounding box, the squares through the blocked rectangles near it
/// ([`crate::grid::rect_index::RectIndex::arc_far`], exact up to rounding).
pub(crate) fn arc_clear(map: &GridMap, c: Point, r: f64, a0: f64, span: f64, d: f64) -> bool {
    let size = (map.width() as f64, map.height() as f64);
    map.distance_field()
        .blocked_rect_index()
        .arc_far(c, r, a0, span, d, size)
}

/// A corner circle of the search.
struct Circle {
    c: Point,
    /// Start angle of the exterior quadrant (the arc's allowed range is `[w0, w0 + π/2]`).
    w0: f64,
    /// The quadrant `w0` starts, 0 for `w0 = 0`, … 3 for `w0 = 3π/2`.
    quarter: u8,
    /// Distance from the centre to the goal.
    to_goal: f64,
    /// The blocked angles of the quadrant arc, computed on first use.
    arcs: Option<ArcSet>,
}

#[derive(Clone, Copy)]
struct State {
    f: f64,
    g: f64,
    /// Circle index (`usize::MAX` for the start, `GOAL` for the goal).
    k: usize,
    /// +1 counter-clockwise, −1 clockwise.
    s: f64,
    /// Arrival angle, relative to the circle's quadrant start (`[0, π/2]`).
    psi: f64,
    /// Arrival point.
    p: Point,
    /// Index of the previous state in the arena (`usize::MAX` for the start).
    prev: usize,
    /// Departure angle on the previous circle (relative to its quadrant start).
    dep: f64,
    /// Departure point on the previous circle (the segment is `q → p`).
    q: Point,
    id: usize,
}

const START: usize = usize::MAX;
const GOAL: usize = usize::MAX - 1;

#[derive(Clone, Copy)]
struct Entry(f64, f64, usize);
impl PartialEq for Entry {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0)
            .then(self.1.total_cmp(&o.1))
            .then(o.2.cmp(&self.2))
    }
}

/// The exact path: the polyline (grid units, arcs as points with a sagitta ≤ `sagitta`
/// outside the circle), its exact length (grid units), and the expansions and segment tests.
pub(crate) struct TangentFound {
    pub points: Option<Vec<Point>>,
    pub length: f64,
    pub expansions: u64,
    pub evaluations: u64,
    /// The corners the path bends round, in order (empty without a path).
    pub bends: Vec<Bend>,
}

/// A corner a path bends round: its circle's centre (grid units), its exterior quadrant
/// (0 NE … 3 SE, as [`Circle::quarter`]) and the sense it is travelled in (+1
/// counter-clockwise).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bend {
    pub c: Point,
    pub quarter: u8,
    pub s: f64,
}

/// The unit normal `n` of the line tangent to circle `(a, ra·sa)` and circle `(b, rb·sb)`
/// travelled from `a` to `b`, with each circle on the left of the travel direction when its
/// sense is +1, and the length of the segment between the tangent points, `√(|ab|² − m²)` with
/// `m = sb·rb − sa·ra` (one square root for both); `None` when there is no such tangent.
/// Tangent points: `a − sa·ra·n`, `b − sb·rb·n` (the travel direction is `(n.y, −n.x)`).
#[inline]
fn tangent_normal(a: Point, sa: f64, ra: f64, b: Point, sb: f64, rb: f64) -> Option<(Point, f64)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let dd = dx * dx + dy * dy;
    let m = sb * rb - sa * ra;
    if dd <= m * m || dd == 0.0 {
        return None;
    }
    // the segment's length: |Δ − m·n|² = D² − 2m(Δ·n) + m² = D² − m², as Δ·n = m
    let seg = (dd - m * m).sqrt();
    let (al, be) = (m / dd, seg / dd);
    // n = (m/D²)Δ + √(1 − m²/D²)·perp(Δ)/D, perp(Δ) = (−Δy, Δx)
    Some(((al * dx - be * dy, al * dy + be * dx), seg))
}

/// Which corner circles a [`tangent_search`] leaves out (none of them can carry a path).
#[derive(Clone, Copy, Debug)]
pub(crate) enum Dead {
    /// None: every convex corner in the ellipse is a node.
    Keep,
    /// Those whose arc keeps the search's clearance nowhere ([`dead_corners`]), found once per
    /// clearance and kept with its clearance space.
    Skip,
    /// For a search keeping a hair less than `outer` (grid units; the lower-bound search of
    /// [`super::optimal`]): the corners dead at `outer` that are dead at the search's own
    /// clearance too, kept with `outer`'s clearance space. (A corner alive at `outer` is kept
    /// without a test: keeping a dead corner changes no answer.)
    SkipThinnerOf(f64),
}

/// The angle (relative to the quadrant start `w0`, in `[0, π/2]`) of the tangent point of a
/// circle travelled in sense `s` on the tangent line of normal `n` ([`tangent_normal`]);
/// `None` when it lies outside the quadrant by more than `tol` rad.
#[inline]
fn quarter_angle(w0: f64, s: f64, n: Point, tol: f64) -> Option<f64> {
    let ang = norm((-s * n.1).atan2(-s * n.0) - w0);
    let ang = if ang > TAU - 1e-9 { ang - TAU } else { ang };
    if ang < -tol || ang > FRAC_PI_2 + tol {
        return None;
    }
    Some(ang.clamp(0.0, FRAC_PI_2))
}

/// The exact shortest path from `ends.start` to `ends.goal` keeping `ends.d > 0`, through the
/// corners inside the ellipse of `upper` (grid units; infinity for none). `sagitta` (grid
/// units) bounds the distance of the returned arc points' polygon from the arcs.
/// `dead`: which corners are left out.
pub(crate) fn tangent_search(
    map: &GridMap,
    ends: &Endpoints,
    upper: f64,
    sagitta: f64,
    dead: Dead,
) -> TangentFound {
    let (s0, t) = (ends.start, ends.goal);
    let d = ends.d;
    if s0 == t {
        return TangentFound {
            points: Some(vec![s0, t]),
            length: 0.0,
            expansions: 0,
            evaluations: 0,
            bends: Vec::new(),
        };
    }
    let r = d * (1.0 + 1e-12);
    let bound = upper * (1.0 + 1e-12) + 1e-9;
    let mut circles: Vec<Circle> = Vec::new();
    let (lo, hi) = ellipse_box(s0, t, bound + 2.0 * r, map);
    // (kept with the clearance space; none when it cannot be built)
    let space_of = |d: f64| map.inflated(d + super::astar::SPACE_SLACK).ok();
    let space = match dead {
        Dead::Keep => None,
        Dead::Skip => space_of(d),
        Dead::SkipThinnerOf(outer) => space_of(outer),
    };
    let dead: Option<&[bool]> = space.as_ref().map(|space| match dead {
        Dead::SkipThinnerOf(outer) => {
            let at_outer =
                space.dead_corners(|| dead_corners(map, outer * (1.0 + 1e-12), outer, None));
            space.dead_corners_thinner(|| dead_corners(map, r, d, Some(at_outer)))
        }
        _ => space.dead_corners(|| dead_corners(map, r, d, None)),
    });
    for (id, Corner { at, quadrant }) in convex_corners_in_box(map, lo, hi) {
        if dist(s0, at) + dist(at, t) - 2.0 * r > bound
            || dead.as_ref().is_some_and(|dead| dead[id as usize])
        {
            continue;
        }
        // the exterior quadrant is opposite the blocked cell (0 NE, 1 NW, 2 SW, 3 SE)
        let quarter = [2u8, 3, 0, 1][quadrant as usize];
        circles.push(Circle {
            c: at,
            w0: quarter as f64 * FRAC_PI_2,
            quarter,
            to_goal: dist(at, t),
            arcs: None,
        });
    }
    let centres: Vec<Point> = circles.iter().map(|c| c.c).collect();
    let buckets = CircleBuckets::new(&centres);
    let mut near: Vec<u32> = Vec::with_capacity(circles.len());
    let mut arena: Vec<State> = Vec::with_capacity(8 * circles.len() + 16);
    let mut heap = BinaryHeap::with_capacity(8 * circles.len() + 16);
    // expanded (psi, g) per circle and sense
    let mut done: Vec<[Vec<(f64, f64)>; 2]> = (0..circles.len())
        .map(|_| [Vec::new(), Vec::new()])
        .collect();
    let (mut expansions, mut evaluations) = (0u64, 0u64);
    let push = |arena: &mut Vec<State>, heap: &mut BinaryHeap<Entry>, mut st: State| {
        st.id = arena.len();
        heap.push(Entry(st.f, st.g, st.id));
        arena.push(st);
    };
    push(
        &mut arena,
        &mut heap,
        State {
            f: dist(s0, t),
            g: 0.0,
            k: START,
            s: 1.0,
            psi: 0.0,
            p: s0,
            prev: START,
            dep: 0.0,
            q: s0,
            id: 0,
        },
    );
    let tol = 1e-9;
    // whether the distance transform proves a point closer than `d` to an obstacle (its upper
    // bound on the clearance of the point's cell below `d`), one bit per cell
    let near_bits = map.distance_field().proven_near(d * (1.0 - 1e-9));
    while let Some(Entry(_, _, id)) = heap.pop() {
        let st = arena[id];
        // lazy edge evaluation: the arc before the segment, the arrival point and the segment
        // are checked when the state is popped (most pushed states never are)
        let valid = |circles: &mut Vec<Circle>, evaluations: &mut u64| -> bool {
            if st.prev == START {
                return true;
            }
            let pr = arena[st.prev];
            if pr.k != START && pr.k < GOAL && st.dep != pr.psi {
                let (lo, hi) = if st.dep < pr.psi {
                    (st.dep, pr.psi)
                } else {
                    (pr.psi, st.dep)
                };
                let ok = piece_clear(map, circles, pr.k, lo, hi, r, d);
                if !ok {
                    return false;
                }
            }
            if st.k < GOAL {
                // (the arrival point was tested in the distance transform when pushed)
                if !piece_clear(map, circles, st.k, st.psi, st.psi, r, d) {
                    return false;
                }
            }
            *evaluations += 1;
            // a segment through an obstacle's clearance is mostly proved blocked by the distance
            // transform at a few of its points (its upper bound on the clearance below `d`)
            let (q, p) = (st.q, st.p);
            let inside = |f: f64| {
                let m = (q.0 + f * (p.0 - q.0), q.1 + f * (p.1 - q.1));
                near_bits.proves(m.0, m.1)
            };
            // (the midpoint was tested when pushed)
            if inside(0.25) || inside(0.75) {
                return false;
            }
            geom::segment_clear_rects(map, st.q, st.p, d)
        };
        if st.k == GOAL {
            if !valid(&mut circles, &mut evaluations) {
                continue;
            }
            expansions += 1;
            let pts = unwind(&arena, &circles, id, r + sagitta.max(0.0), sagitta, s0, t);
            return TangentFound {
                points: Some(pts),
                length: st.g,
                expansions,
                evaluations,
                bends: bends(&arena, &circles, id),
            };
        }
        if st.k != START {
            let side = if st.s > 0.0 { 0 } else { 1 };
            let dominated = done[st.k][side].iter().any(|&(psi1, g1)| {
                let ahead = st.s * (st.psi - psi1);
                ahead >= -tol && g1 + r * ahead.max(0.0) <= st.g + 1e-9 && {
                    let (lo, hi) = if psi1 <= st.psi {
                        (psi1, st.psi)
                    } else {
                        (st.psi, psi1)
                    };
                    piece_clear(map, &mut circles, st.k, lo, hi, r, d)
                }
            });
            if dominated || !valid(&mut circles, &mut evaluations) {
                continue;
            }
            done[st.k][side].push((st.psi, st.g));
        }
        expansions += 1;
        let (pc, sa, ra) = if st.k == START {
            (s0, 1.0, 0.0)
        } else {
            (circles[st.k].c, st.s, r)
        };
        // whether the distance transform proves a point closer than `d` to an obstacle
        let blocked_dt = |m: Point| near_bits.proves(m.0, m.1);
        // the departure: along the arc from the arrival, in the sense, inside the quadrant
        let leave = |arena: &mut Vec<State>,
                     heap: &mut BinaryHeap<Entry>,
                     circles: &[Circle],
                     k2: usize,
                     b: Point,
                     sb: f64,
                     rb: f64| {
            let Some((n, seg)) = tangent_normal(pc, sa, ra, b, sb, rb) else {
                return;
            };
            // the tangent points' directions from the centres must lie in the exterior
            // quadrants: a sign test first (a superset), the angles below only if it passes
            if st.k != START && !in_quarter(circles[st.k].quarter, (-sa * n.0, -sa * n.1)) {
                return;
            }
            if k2 < GOAL && !in_quarter(circles[k2].quarter, (-sb * n.0, -sb * n.1)) {
                return;
            }
            let pa = (pc.0 - sa * ra * n.0, pc.1 - sa * ra * n.1);
            let pb = (b.0 - sb * rb * n.0, b.1 - sb * rb * n.1);
            // (|pb t| ≥ |b t| − rb: the bound without its square root first)
            if k2 < GOAL && st.g + seg + circles[k2].to_goal - rb > bound {
                return;
            }
            let h = dist(pb, t);
            // the bound without the arc before the segment (≥ 0): the angles only if it passes
            if st.g + seg + h > bound {
                return;
            }
            // the segment's midpoint and the arrival point: two look-ups in the distance
            // transform prove most blocked ones blocked (never clear: the arrival point is
            // `r ≥ d` from its own corner), before the state is pushed; the exact tests are
            // made when it is popped (a state refused here would be refused then)
            let m = (pa.0 + 0.5 * (pb.0 - pa.0), pa.1 + 0.5 * (pb.1 - pa.1));
            if blocked_dt(m) || (k2 < GOAL && blocked_dt(pb)) {
                return;
            }
            let mut g = st.g;
            let mut dep = 0.0;
            if st.k != START {
                let Some(ang) = quarter_angle(circles[st.k].w0, sa, n, tol) else {
                    return;
                };
                let turn = sa * (ang - st.psi);
                if turn < -tol {
                    return;
                }
                g += r * turn.max(0.0);
                dep = ang;
            }
            let psi_b = if k2 < GOAL {
                let Some(ang) = quarter_angle(circles[k2].w0, sb, n, tol) else {
                    return;
                };
                ang
            } else {
                0.0
            };
            let g2 = g + seg;
            if g2 + h > bound {
                return;
            }
            push(
                arena,
                heap,
                State {
                    f: g2 + h,
                    g: g2,
                    k: k2,
                    s: sb,
                    psi: psi_b,
                    p: pb,
                    prev: st.id,
                    dep,
                    q: pa,
                    id: 0,
                },
            );
        };
        leave(&mut arena, &mut heap, &circles, GOAL, t, 1.0, 0.0);
        let rem = bound - st.g;
        let cone = (st.k != START).then(|| {
            let (lo, hi) = if sa > 0.0 {
                (st.psi, FRAC_PI_2)
            } else {
                (0.0, st.psi)
            };
            let w0 = circles[st.k].w0 + sa * FRAC_PI_2;
            Cone::new(w0 + lo, w0 + hi, 2.0 * r)
        });
        // the circles whose centres can be within reach: inside the box of the ellipse
        // `|p c| + |c t| ≤ rem + 2r` and, leaving a circle, on the cone's side of the apex on
        // each axis where every direction of the cone (≤ π/2 wide) points one way
        let (mut lo, mut hi) = ellipse_box(st.p, t, rem + 2.0 * r, map);
        if let Some(cone) = &cone {
            let m = cone.m + 1e-9;
            for (axis, (a, b)) in [(0, (cone.e1.0, cone.e2.0)), (1, (cone.e1.1, cone.e2.1))] {
                let (l, h, p) = if axis == 0 {
                    (&mut lo.0, &mut hi.0, pc.0)
                } else {
                    (&mut lo.1, &mut hi.1, pc.1)
                };
                if a >= 0.0 && b >= 0.0 {
                    *l = l.max(p - m);
                } else if a <= 0.0 && b <= 0.0 {
                    *h = h.min(p + m);
                }
            }
        }
        near.clear();
        if lo.0 <= hi.0 && lo.1 <= hi.1 {
            buckets.in_box(lo, hi, &mut near);
        }
        for &k2 in &near {
            let k2 = k2 as usize;
            if k2 == st.k {
                continue;
            }
            let c2 = circles[k2].c;
            if cone
                .as_ref()
                .is_some_and(|cone| !cone.reaches((c2.0 - pc.0, c2.1 - pc.1)))
            {
                continue;
            }
            // |p c2| − r + |c2 t| − r > rem, without the square root
            let reach = rem + 2.0 * r - circles[k2].to_goal;
            let (ex, ey) = (c2.0 - st.p.0, c2.1 - st.p.1);
            if reach < 0.0 || ex * ex + ey * ey > reach * reach {
                continue;
            }
            for sb in [1.0, -1.0] {
                leave(&mut arena, &mut heap, &circles, k2, c2, sb, r);
            }
        }
    }
    TangentFound {
        points: None,
        length: f64::INFINITY,
        expansions,
        evaluations,
        bends: Vec::new(),
    }
}

/// The path through `bends` keeping `ends.d` (the same corners in the same senses, its tangent
/// lines and arcs found again at this clearance), when every tangent point lies in its
/// quadrant, every arc turns the way it is travelled, and every piece keeps `ends.d`: with its
/// exact length (grid units) and its polyline as [`tangent_search`] gives it. `None` otherwise.
/// The lower-bound search of [`super::optimal`] runs at a hair less than the clearance: where
/// its corners give a path at the clearance, that path is within rounding of the optimum.
pub(crate) fn tangent_at(
    map: &GridMap,
    ends: &Endpoints,
    bends: &[Bend],
    sagitta: f64,
) -> Option<TangentFound> {
    let (s0, t, d) = (ends.start, ends.goal, ends.d);
    let r = d * (1.0 + 1e-12);
    let tol = 1e-9;
    let mut circles: Vec<Circle> = bends
        .iter()
        .map(|b| Circle {
            c: b.c,
            w0: b.quarter as f64 * FRAC_PI_2,
            quarter: b.quarter,
            to_goal: dist(b.c, t),
            arcs: None,
        })
        .collect();
    let n = bends.len();
    // per bend: the arrival point and angle, the departure angle
    let mut arrive: Vec<(Point, f64)> = Vec::with_capacity(n);
    let mut depart: Vec<f64> = Vec::with_capacity(n);
    let mut length = 0.0;
    for i in 0..=n {
        let (pa, sa, ra) = if i == 0 {
            (s0, 1.0, 0.0)
        } else {
            (bends[i - 1].c, bends[i - 1].s, r)
        };
        let (pb, sb, rb) = if i == n {
            (t, 1.0, 0.0)
        } else {
            (bends[i].c, bends[i].s, r)
        };
        let (nrm, seg) = tangent_normal(pa, sa, ra, pb, sb, rb)?;
        if i > 0 {
            let dep = quarter_angle(circles[i - 1].w0, sa, nrm, tol)?;
            let turn = sa * (dep - arrive[i - 1].1);
            if turn < -tol {
                return None;
            }
            length += r * turn.max(0.0);
            depart.push(dep);
        }
        let q = (pa.0 - sa * ra * nrm.0, pa.1 - sa * ra * nrm.1);
        let p = (pb.0 - sb * rb * nrm.0, pb.1 - sb * rb * nrm.1);
        if i < n {
            arrive.push((p, quarter_angle(circles[i].w0, sb, nrm, tol)?));
        }
        if !geom::segment_clear_rects(map, q, p, d) {
            return None;
        }
        length += seg;
    }
    for i in 0..n {
        let (psi, dep) = (arrive[i].1, depart[i]);
        let (lo, hi) = if psi <= dep { (psi, dep) } else { (dep, psi) };
        if !piece_clear(map, &mut circles, i, lo, hi, r, d) {
            return None;
        }
    }
    let legs = (0..n).map(|i| (i, arrive[i].0, arrive[i].1, depart[i]));
    Some(TangentFound {
        points: Some(polyline(&circles, legs, sagitta, s0, t)),
        length,
        expansions: 0,
        evaluations: n as u64 + 1,
        bends: bends.to_vec(),
    })
}

/// The corners the path ending in state `id` bends round.
fn bends(arena: &[State], circles: &[Circle], id: usize) -> Vec<Bend> {
    let mut out = Vec::new();
    let mut k = arena[id].prev;
    while k != START {
        let st = &arena[k];
        if st.k < GOAL {
            let circ = &circles[st.k];
            out.push(Bend {
                c: circ.c,
                quarter: circ.quarter,
                s: st.s,
            });
        }
        k = st.prev;
    }
    out.reverse();
    out
}

/// The directions a path can leave a circle in, as a cone: a tangent leaving the circle at
/// angle `φ` (from the centre) in sense `s` travels along `φ + s·π/2`, so over a departure
/// range `[φ0, φ1]` (at most π/2 wide) the travel directions fill the arc from `φ0 + s·π/2`
/// counter-clockwise to `φ1 + s·π/2`. The segment starts within `r` of the centre and ends
/// within `r` of the next circle's centre, so that centre lies within `2r` of the cone with
/// apex at this centre: a necessary condition, tested before any tangent is computed.
struct Cone {
    e1: Point,
    e2: Point,
    /// The allowed distance from the cone, `2r` with room for rounding.
    m: f64,
}

impl Cone {
    /// The cone of directions from angle `a1` counter-clockwise to `a2` (`a2 − a1 ≤ π/2`),
    /// widened by 1e-6 rad on each side (the search's angle tests allow 1e-9 rad), and the
    /// points within `m` of it.
    fn new(a1: f64, a2: f64, m: f64) -> Cone {
        const WIDEN: f64 = 1e-6;
        let (s1, c1) = (a1 - WIDEN).sin_cos();
        let (s2, c2) = (a2 + WIDEN).sin_cos();
        Cone {
            e1: (c1, s1),
            e2: (c2, s2),
            m: m * (1.0 + 1e-9) + 1e-9,
        }
    }

    /// Whether `w` (from the apex) lies within `m` of the cone.
    #[inline]
    fn reaches(&self, w: Point) -> bool {
        let (e1, e2) = (self.e1, self.e2);
        let c1 = e1.0 * w.1 - e1.1 * w.0; // cross(e1, w) ≥ 0: left of e1
        let c2 = w.0 * e2.1 - w.1 * e2.0; // cross(w, e2) ≥ 0: right of e2
        if c1 >= 0.0 && c2 >= 0.0 {
            return true;
        }
        // more than `m` right of `e1`'s line or left of `e2`'s: farther than `m` from the whole
        // cone (on the other side of each line), and from either ray (1e-9 beyond any rounding)
        if c1 < -self.m - 1e-9 || c2 < -self.m - 1e-9 {
            return false;
        }
        // outside a cone narrower than π: the distance to the nearer boundary ray
        let near = |e: Point, c: f64| {
            if e.0 * w.0 + e.1 * w.1 <= 0.0 {
                w.0 * w.0 + w.1 * w.1 <= self.m * self.m
            } else {
                c.abs() <= self.m
            }
        };
        near(e1, c1) || near(e2, c2)
    }
}

/// Per convex corner of the map's mesh (by id): whether its circle (radius `r`) keeps the
/// clearance `d` nowhere on its exterior quadrant's arc, so that no path can bend round it
/// (every state arriving on it would fail its arrival test, so leaving it out changes no
/// answer). From the circle's blocked intervals ([`ArcSet::blocked_inside`]) and the exact
/// test of the arc's two end pieces; built once per clearance and kept with the map's
/// clearance space (`grid::ClearSpace::dead_corners`). With `among`, only the corners it marks
/// are tested (the others are kept, as alive).
fn dead_corners(map: &GridMap, r: f64, d: f64, among: Option<&[bool]>) -> Vec<bool> {
    let mesh = map.rect_mesh();
    (0..mesh.corner_count() as u32)
        .map(|id| {
            if among.is_some_and(|among| !among[id as usize]) {
                return false;
            }
            let (x, y) = mesh.corner_at(id);
            let c = (x as f64, y as f64);
            let q = [2u8, 3, 0, 1][mesh.corner_quadrant(id) as usize];
            let w0 = q as f64 * FRAC_PI_2;
            let end = ArcSet::END;
            // most corners are alive, which one clear point of the arc proves
            let alive = [0.5, 0.25, 0.75]
                .iter()
                .any(|f| arc_clear(map, c, r, w0 + f * FRAC_PI_2, 0.0, d));
            !alive
                && ArcSet::new(map, c, r, q, d).blocked_inside()
                && !arc_clear(map, c, r, w0, end, d)
                && !arc_clear(map, c, r, w0 + FRAC_PI_2 - end, end, d)
        })
        .collect()
}

/// A box holding the ellipse of the points `p` with `|s p| + |p t| ≤ sum` (grid units; the
/// whole map for an infinite `sum`), one cell wider on each side for rounding.
fn ellipse_box(s: Point, t: Point, sum: f64, map: &GridMap) -> (Point, Point) {
    let full = ((0.0, 0.0), (map.width() as f64, map.height() as f64));
    if !sum.is_finite() {
        return full;
    }
    let (a, f) = (0.5 * sum, 0.5 * dist(s, t));
    let b2 = (a * a - f * f).max(0.0);
    let (ux, uy) = if f > 0.0 {
        ((t.0 - s.0) / (2.0 * f), (t.1 - s.1) / (2.0 * f))
    } else {
        (1.0, 0.0)
    };
    // half-extents of an ellipse with semi-axes a (along u) and b
    let hx = (a * a * ux * ux + b2 * uy * uy).sqrt() + 1.0;
    let hy = (a * a * uy * uy + b2 * ux * ux).sqrt() + 1.0;
    let m = (0.5 * (s.0 + t.0), 0.5 * (s.1 + t.1));
    ((m.0 - hx, m.1 - hy), (m.0 + hx, m.1 + hy))
}

/// Whether the unit vector `u` may point into the quadrant `[q·π/2, (q + 1)·π/2]`: `u` rotated
/// by `−q·π/2` has no component below −1e-8. Every direction within 1e-9 rad of the quadrant
/// passes (the search's own angle test, with its tolerance, decides after it).
#[inline]
fn in_quarter(q: u8, u: Point) -> bool {
    const SLACK: f64 = -1e-8;
    let (a, b) = match q {
        0 => u,
        1 => (u.1, -u.0),
        2 => (-u.0, -u.1),
        _ => (-u.1, u.0),
    };
    a >= SLACK && b >= SLACK
}

/// Whether a convex corner inside the ellipse of `length` round `ends` (grid units) lies
/// exactly `2·ends.d` from another blocked square (or the outside) in the directions of its
/// exterior quadrant, with a gap between them: a passage that the tangent graph's circles
/// (radius `d·(1 + 1e-12)`) close, though a path keeping exactly `d` passes it.
///
/// Only there can the graph's answer be beaten: its circles are larger than `d` by a relative
/// 1e-12 and every other test is exact, and the distance from a grid vertex to a square is
/// `√(a² + b²)` with `a`, `b` whole (the gaps along each axis), so it is `2d` exactly or differs
/// from it by far more than the enlargement. For each such `(a, b)` (in the quadrant's frame)
/// the squares at that gap are the one beyond the point `(a, b)` when both are positive, the
/// two beside it when one is 0 (a wall's face). The gap is real when the point halfway, `d`
/// from both, keeps `d` from every other blocked square (on a ragged wall most squares that
/// far away belong to the corner's own wall, with no way between them).
pub(crate) fn touching_gap(map: &GridMap, ends: &Endpoints, length: f64) -> bool {
    let dd = 4.0 * ends.d * ends.d;
    let n = dd.round() as i64;
    if (dd - n as f64).abs() > 1e-9 * dd.max(1.0) {
        return false;
    }
    // (a, b) ≥ 0 with a² + b² = (2d)², in the quadrant's frame
    let mut gaps = Vec::new();
    for a in 0..=((n as f64).sqrt() as i64 + 1) {
        let b2 = n - a * a;
        if b2 < 0 {
            break;
        }
        let b = (b2 as f64).sqrt().round() as i64;
        if b * b == b2 {
            gaps.push((a, b));
        }
    }
    // the squares at each gap, by their lower-left corner in the quadrant's frame
    let mut squares: Vec<((i64, i64), (i64, i64))> = Vec::new();
    for &(a, b) in &gaps {
        match (a, b) {
            (0, b) => squares.extend([((0, b), (-1, b)), ((0, b), (0, b))]),
            (a, 0) => squares.extend([((a, 0), (a, -1)), ((a, 0), (a, 0))]),
            (a, b) => squares.push(((a, b), (a, b))),
        }
    }
    let (s, t, r) = (ends.start, ends.goal, ends.d * (1.0 + 1e-12));
    let reach = length * (1.0 + 1e-9) + 1e-9;
    let (lo, hi) = ellipse_box(s, t, reach + 2.0 * r, map);
    let field = map.distance_field();
    for (_, c) in convex_corners_in_box(map, lo, hi) {
        if dist(s, c.at) + dist(c.at, t) - 2.0 * r > reach {
            continue;
        }
        let (x, y) = (c.at.0 as i64, c.at.1 as i64);
        // the exterior quadrant is opposite the blocked cell (0 NE, 1 NW, 2 SW, 3 SE)
        let q = [2u8, 3, 0, 1][c.quadrant as usize];
        // the quadrant's frame rotated onto the map by q quarter turns
        let rot = |(u, v): (f64, f64)| match q {
            0 => (u, v),
            1 => (-v, u),
            2 => (-u, -v),
            _ => (v, -u),
        };
        for &((a, b), (i, j)) in &squares {
            // a path through the gap passes its midpoint, the one point `d` from both
            let (u, v) = rot((a as f64, b as f64));
            let m = (x as f64 + 0.5 * u, y as f64 + 0.5 * v);
            if dist(s, m) + dist(m, t) > reach {
                continue;
            }
            // the square's centre, and through it the map's cell
            let (cx, cy) = rot((i as f64 + 0.5, j as f64 + 0.5));
            let cell = (
                (x as f64 + cx).floor() as i64,
                (y as f64 + cy).floor() as i64,
            );
            if !map.is_blocked(cell.0, cell.1) {
                continue;
            }
            if field.clearance_capped(map, m.0, m.1, ends.d) >= ends.d * (1.0 - 1e-9) {
                return true;
            }
        }
    }
    false
}

/// Whether the piece `[lo, hi]` (relative angles) of circle `k`'s quadrant arc keeps the
/// clearance: from the circle's blocked intervals ([`ArcSet`], built on first use), or — when
/// an end of the piece is too near an interval's end to tell — by the exact [`arc_clear`].
fn piece_clear(
    map: &GridMap,
    circles: &mut [Circle],
    k: usize,
    lo: f64,
    hi: f64,
    r: f64,
    d: f64,
) -> bool {
    let circ = &mut circles[k];
    let (c, q) = (circ.c, circ.quarter);
    if circ.arcs.is_none() && lo == hi {
        // one point, on a circle not yet tested along an arc: one exact test is cheaper
        return arc_clear(map, c, r, circ.w0 + lo, 0.0, d);
    }
    let arcs = circ
        .arcs
        .get_or_insert_with(|| ArcSet::new(map, c, r, q, d));
    arcs.piece(lo, hi)
        .unwrap_or_else(|| arc_clear(map, c, r, circ.w0 + lo, hi - lo, d))
}

/// The polyline of the path ending in state `id`: each arc as the polygon of its tangent lines
/// at steps of at most `δ` (the polygon lies outside the circle by at most `sagitta`).
fn unwind(
    arena: &[State],
    circles: &[Circle],
    id: usize,
    _r_out: f64,
    sagitta: f64,
    s0: Point,
    t: Point,
) -> Vec<Point> {
    let mut chain = Vec::new();
    let mut k = id;
    while k != START {
        chain.push(k);
        k = arena[k].prev;
    }
    chain.reverse(); // start state, …, goal state
    let legs = chain.windows(2).filter_map(|w| {
        let (a, b) = (&arena[w[0]], &arena[w[1]]);
        (a.k != START).then_some((a.k, a.p, a.psi, b.dep))
    });
    polyline(circles, legs, sagitta, s0, t)
}

/// The polyline from `s0` to `t` round the circles of `legs` — (circle, arrival point, arrival
/// angle, departure angle) in order — each arc as the polygon of its tangent lines (outside
/// the circle by at most `sagitta`).
fn polyline(
    circles: &[Circle],
    legs: impl Iterator<Item = (usize, Point, f64, f64)>,
    sagitta: f64,
    s0: Point,
    t: Point,
) -> Vec<Point> {
    let mut pts = vec![s0];
    for (k, p, p0, p1) in legs {
        let circ = &circles[k];
        let r = dist(p, circ.c);
        let span = (p1 - p0).abs();
        let step = 2.0 * (r / (r + sagitta)).clamp(-1.0, 1.0).acos();
        let n = if step > 0.0 {
            (span / step).ceil() as usize
        } else {
            0
        };
        pts.push(p);
        if n > 0 && span > 0.0 {
            let dl = (p1 - p0) / n as f64;
            let ro = r / (0.5 * dl).cos();
            for i in 0..n {
                let ang = circ.w0 + p0 + (i as f64 + 0.5) * dl;
                pts.push((circ.c.0 + ro * ang.cos(), circ.c.1 + ro * ang.sin()));
            }
        }
        let ang = circ.w0 + p1;
        pts.push((circ.c.0 + r * ang.cos(), circ.c.1 + r * ang.sin()));
    }
    pts.push(t);
    pts.dedup();
    pts
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::global::visibility::convex_corners_cached;
    use crate::grid::GridMap;
    use crate::grid::rect_index::arc_box;
    use std::f64::consts::PI;

    /// The reference [`arc_clear`]: every blocked square in the arc's box scanned. Whether the arc of radius `r` round `c` from angle `a0` counter-clockwise over `span`
    /// (≤ π) keeps the distance `d` from every blocked square and the map border. Exact up to
    /// rounding: the distance from a circle point to a square is, between the angles where the
    /// circle crosses the square's side lines, either the distance to one corner (least towards
    /// that corner) or to one side line (least at an axis angle), so its minimum over the arc is
    /// attained at the arc's ends, an axis angle, a corner's angle or a crossing angle.
    fn arc_clear_cells(map: &GridMap, c: Point, r: f64, a0: f64, span: f64, d: f64) -> bool {
        let inside = |phi: f64| -> Option<f64> {
            let t = norm(phi - a0);
            (t <= span).then_some(a0 + t)
        };
        // the arc's bounding box: its ends and the axis angles it passes
        let mut angles: Vec<f64> = vec![a0, a0 + span];
        for k in 0..4 {
            if let Some(a) = inside(k as f64 * FRAC_PI_2) {
                angles.push(a);
            }
        }
        let at = |a: f64| (c.0 + r * a.cos(), c.1 + r * a.sin());
        let [x0, y0, x1, y1] = arc_box(c, r, a0, span);
        let (w, h) = (map.width() as f64, map.height() as f64);
        if x0 < d || y0 < d || x1 > w - d || y1 > h - d {
            return false;
        }
        let d2 = d * d;
        let i0 = (x0 - d).floor().max(0.0) as i64;
        let i1 = ((x1 + d).ceil() as i64 - 1).min(map.width() as i64 - 1);
        let j0 = (y0 - d).floor().max(0.0) as i64;
        let j1 = ((y1 + d).ceil() as i64 - 1).min(map.height() as i64 - 1);
        let mut cand: Vec<f64> = Vec::with_capacity(24);
        for j in j0..=j1 {
            for i in i0..=i1 {
                if !map.is_blocked(i, j) {
                    continue;
                }
                let (fi, fj) = (i as f64, j as f64);
                cand.clear();
                cand.extend_from_slice(&angles);
                for (qx, qy) in [
                    (fi, fj),
                    (fi + 1.0, fj),
                    (fi, fj + 1.0),
                    (fi + 1.0, fj + 1.0),
                ] {
                    cand.extend(inside((qy - c.1).atan2(qx - c.0)));
                }
                for x in [fi, fi + 1.0] {
                    let u = (x - c.0) / r;
                    if u.abs() <= 1.0 {
                        let a = u.acos();
                        cand.extend(inside(a));
                        cand.extend(inside(-a));
                    }
                }
                for y in [fj, fj + 1.0] {
                    let u = (y - c.1) / r;
                    if u.abs() <= 1.0 {
                        let a = u.asin();
                        cand.extend(inside(a));
                        cand.extend(inside(PI - a));
                    }
                }
                if cand.iter().any(|&a| square_d2(at(a), fi, fj) < d2) {
                    return false;
                }
            }
        }
        true
    }

    /// A seeded xorshift stream of numbers in `[0, 1)`.
    fn uniform(mut state: u64) -> impl FnMut() -> f64 {
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// The rectangle test gives the cell scan's answer on random maps, arcs and clearances.
    #[test]
    fn arc_clear_matches_the_cell_scan() {
        let mut next = uniform(0x9e37_79b9_7f4a_7c15u64);
        let (mut clear, mut blocked) = (0, 0);
        for m in 0..40 {
            let density = 0.05 + 0.3 * next();
            let mut cells: Vec<bool> = (0..24 * 24).map(|_| next() < density).collect();
            if m % 4 >= 2 {
                // long thin walls: arcs that cross a side far from its corners
                cells.iter_mut().for_each(|c| *c = false);
                for _ in 0..4 {
                    let (i0, j0) = ((next() * 20.0) as usize, (next() * 20.0) as usize);
                    let (w, h) = if next() < 0.5 { (12, 1) } else { (1, 12) };
                    for j in j0..(j0 + h).min(24) {
                        for i in i0..(i0 + w).min(24) {
                            cells[j * 24 + i] = true;
                        }
                    }
                }
            }
            let map = GridMap::from_fn(24, 24, 0.1, |i, j| cells[j * 24 + i]).unwrap();
            for _ in 0..200 {
                let c = (24.0 * next(), 24.0 * next());
                // half of them round a grid vertex, as the search's corner circles
                let c = if next() < 0.5 {
                    (c.0.round(), c.1.round())
                } else {
                    c
                };
                let d = if m % 2 == 0 {
                    0.3 + 3.0 * next()
                } else {
                    (1 + (next() * 4.0) as i32) as f64 * 0.5
                };
                let r = d * (1.0 + 1e-12);
                let a0 = TAU * next();
                let span = match (next() * 4.0) as i32 {
                    0 => 0.0,
                    1 => FRAC_PI_2,
                    _ => PI * next(),
                };
                let want = arc_clear_cells(&map, c, r, a0, span, d);
                assert_eq!(
                    arc_clear(&map, c, r, a0, span, d),
                    want,
                    "{c:?} r {r} a0 {a0} span {span}"
                );
                if want { clear += 1 } else { blocked += 1 }
            }
        }
        assert!(
            clear > 300 && blocked > 300,
            "{clear} clear, {blocked} blocked"
        );
    }

    /// Random map `m` (20–26 × 18–22 cells of 0.1 m, blocked with a density up to
    /// `0.05 + max_extra`) and a clearance in cells: half the maps at clearances where corners
    /// can touch (gaps exactly 2d wide).
    /// Random ends on `map` (0.1 m cells) keeping `d` (cells), with the points drawn (grid units);
    /// `None` where the request is refused (an end too near a wall).
    fn random_ends(
        next: &mut impl FnMut() -> f64,
        map: &GridMap,
        d: f64,
    ) -> Option<(Endpoints, Point, Point)> {
        let (w, h) = (map.width() as f64, map.height() as f64);
        let s = (w * next(), h * next());
        let g = (w * next(), h * next());
        let req = crate::global::PlanRequest::new(
            (s.0 * 0.1, s.1 * 0.1),
            (g.0 * 0.1, g.1 * 0.1),
            d * 0.1,
        );
        let ends = crate::global::endpoints::validate_request(map, &req).ok()?;
        Some((ends, s, g))
    }

    fn random_case(next: &mut impl FnMut() -> f64, m: usize, max_extra: f64) -> (GridMap, f64) {
        let (w, h) = (20 + m % 7, 18 + m % 5);
        let density = 0.05 + max_extra * next();
        let cells: Vec<bool> = (0..w * h).map(|_| next() < density).collect();
        let map = GridMap::from_fn(w, h, 0.1, |i, j| cells[j * w + i]).unwrap();
        let d = if m.is_multiple_of(2) {
            0.2 + 2.5 * next()
        } else {
            [0.5, 1.0, 1.5][m % 3]
        };
        (map, d)
    }

    /// A corner circle's blocked intervals answer as the cell scan does, on random maps,
    /// clearances and pieces of the quadrant arc, and leave almost nothing undecided.
    #[test]
    fn arc_intervals_match_the_cell_scan() {
        let mut next = uniform(0x2545_f491_4f6c_dd1du64);
        let (mut clear, mut blocked, mut open) = (0, 0, 0);
        for m in 0..30 {
            let (map, d) = random_case(&mut next, m, 0.25);
            let r = d * (1.0 + 1e-12);
            for Corner { at, quadrant } in convex_corners_cached(&map) {
                let q = [2u8, 3, 0, 1][quadrant as usize];
                let set = ArcSet::new(&map, at, r, q, d);
                let w0 = q as f64 * FRAC_PI_2;
                for k in 0..6 {
                    let (a, b) = (FRAC_PI_2 * next(), FRAC_PI_2 * next());
                    let (lo, hi) = match k {
                        0 => (0.0, FRAC_PI_2),
                        1 => (a, a),
                        _ => (a.min(b), a.max(b)),
                    };
                    let want = arc_clear_cells(&map, at, r, w0 + lo, hi - lo, d);
                    match set.piece(lo, hi) {
                        Some(got) => assert_eq!(got, want, "{at:?} q {q} d {d} [{lo}, {hi}]"),
                        None => open += 1,
                    }
                    if want { clear += 1 } else { blocked += 1 }
                }
            }
        }
        let all = clear + blocked;
        assert!(
            clear > 500 && blocked > 500,
            "{clear} clear, {blocked} blocked"
        );
        assert!(open * 100 < all, "{open} of {all} undecided");
    }

    /// A corner left out of the search as dead keeps the clearance nowhere on its quadrant arc
    /// but within [`ArcSet::END`] of its ends (the cell scan at 401 points), and the searches with
    /// and without the dead corners give the same lengths on random queries.
    #[test]
    fn dead_corners_keep_the_clearance_nowhere() {
        let mut next = uniform(0x9e37_79b9_7f4a_7c15u64);
        let (mut dead_n, mut live_n, mut compared) = (0, 0, 0);
        for m in 0..30 {
            let (map, d) = random_case(&mut next, m, 0.3);
            let r = d * (1.0 + 1e-12);
            let dead = dead_corners(&map, r, d, None);
            let mesh = map.rect_mesh();
            for (id, is_dead) in dead.iter().enumerate() {
                let (x, y) = mesh.corner_at(id as u32);
                let at = (x as f64, y as f64);
                let q = [2u8, 3, 0, 1][mesh.corner_quadrant(id as u32) as usize];
                let w0 = q as f64 * FRAC_PI_2;
                if *is_dead {
                    dead_n += 1;
                    for k in 0..=400 {
                        let inner = FRAC_PI_2 - 2.0 * ArcSet::END;
                        let a = w0 + ArcSet::END + inner * k as f64 / 400.0;
                        assert!(
                            !arc_clear_cells(&map, at, r, a, 0.0, d),
                            "dead corner {at:?} q {q} d {d} clear at {a}"
                        );
                    }
                } else {
                    live_n += 1;
                }
            }
            // the same answers with the dead corners left out
            for _ in 0..40 {
                let Some((ends, s, g)) = random_ends(&mut next, &map, d) else {
                    continue;
                };
                let with = tangent_search(&map, &ends, f64::INFINITY, 0.009, Dead::Keep);
                let without = tangent_search(&map, &ends, f64::INFINITY, 0.009, Dead::Skip);
                assert_eq!(
                    with.length.to_bits(),
                    without.length.to_bits(),
                    "{s:?} → {g:?} d {d}"
                );
                compared += 1;
            }
        }
        assert!(dead_n > 200 && live_n > 200, "{dead_n} dead, {live_n} live");
        assert!(compared > 60, "{compared} compared");
    }

    /// Following a search's corners again ([`tangent_at`]) at the search's own clearance gives
    /// its length and polyline back; from the search keeping d·(1 − 1e-9), where it gives a path,
    /// that path keeps d and is never shorter than the thinner optimum, which is never longer
    /// than the search at d.
    #[test]
    fn corners_followed_again_give_the_search_back() {
        let mut next = uniform(0x51_7cc1_b727_220au64);
        let (mut same, mut kept, mut refused) = (0, 0, 0);
        for m in 0..30 {
            let (map, d) = random_case(&mut next, m, 0.3);
            for _ in 0..50 {
                let Some((ends, s, g)) = random_ends(&mut next, &map, d) else {
                    continue;
                };
                let at_d = tangent_search(&map, &ends, f64::INFINITY, 0.009, Dead::Skip);
                let Some(pts) = &at_d.points else {
                    continue;
                };
                let again = tangent_at(&map, &ends, &at_d.bends, 0.009).expect("its own corners");
                let tol = 1e-9 * at_d.length.max(1.0);
                assert!(
                    (again.length - at_d.length).abs() <= tol,
                    "{s:?} → {g:?} d {d}"
                );
                assert_eq!(again.points.as_ref().map(Vec::len), Some(pts.len()));
                same += 1;
                let mut thin = ends.clone();
                thin.d = d * (1.0 - 1e-9);
                let low = tangent_search(&map, &thin, f64::INFINITY, 0.009, Dead::Keep);
                assert!(low.length <= at_d.length + tol, "{s:?} → {g:?} d {d}");
                match tangent_at(&map, &ends, &low.bends, 0.009) {
                    Some(a) => {
                        assert!(a.length >= low.length - tol, "{s:?} → {g:?} d {d}");
                        let poly = a.points.as_ref().unwrap();
                        assert!(geom::polyline_clear_rects(&map, poly, d * (1.0 - 1e-6)));
                        kept += 1;
                    }
                    // (the thinner path passed a gap exactly 2d wide, or grazed a third corner's
                    // clearance exactly: the search at d then runs, as `optimal` does)
                    None => refused += 1,
                }
            }
        }
        assert!(
            same > 80 && kept > 70,
            "{same} same, {kept} kept, {refused} refused"
        );
    }
}
