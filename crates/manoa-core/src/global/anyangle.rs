//! The exact any-angle shortest path (clearance 0) by interval search on the map's rectangle
//! mesh: Polyanya (Cui, Harabor & Grastien, IJCAI 2017) specialised to the mesh of
//! [`crate::grid::mesh::RectMesh`], whose rectangles meet only along horizontal lines.
//!
//! A search node is either
//! - an **interval node** `(root r, interval [a, b] on a horizontal line, rectangle R beyond it)`:
//!   every point of `R` seen from `r` through the interval is reached at cost `g(r) + |r p|`;
//!   expanding it projects the cone from `r` through `[a, b]` onto `R`'s far side (the sides
//!   of `R` are walls) and continues through each passable piece it meets;
//! - a **point node** at a convex obstacle corner `c` (or the start): every point of the (up to
//!   four) rectangles around `c` is seen from it, so it roots interval nodes on their pieces.
//!   Corners become point nodes where an interval ends at them (Polyanya's non-observable
//!   successors, here rooted at the corner itself), and the corners of the rectangles around
//!   a point node are point nodes too (a path along a grid line passes rectangle ends only at
//!   corners). A corner is expanded only towards the side of its blocked cell as seen from the
//!   arriving segment (a shortest path turns round the obstacle it touches);
//! - a **goal node**, pushed with its exact cost where the goal is seen.
//!
//! `f = g + h` with Polyanya's interval heuristic (the goal mirrored across the interval's line
//! when it lies on the root's side), admissible; the first goal node popped is optimal.
//! Root-level pruning (Polyanya's): a node whose root was since reached more cheaply (by more
//! than a rounding margin) is dropped. Corners and the goal check are exact in grid
//! coordinates (corners are integer vertices); the cone's projections are rounded `f64`s,
//! so a corner seen exactly along a cone's boundary ray is reached through the corner that
//! bounds that ray instead (the same length).

use super::endpoints::Endpoints;
use crate::geom::{Point, point_dist as dist};
use crate::grid::GridMap;
use crate::grid::mesh::{Piece, Rect, RectMesh};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

const START: u32 = u32::MAX - 1;
const NONE: u32 = u32::MAX;
/// Rounding margin of the root-level pruning (grid units).
const EPS: f64 = 1e-9;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Interval,
    Point,
    Goal,
}

#[derive(Debug, Clone, Copy)]
struct Node {
    f: f64,
    /// Cost from the start to the root.
    g: f64,
    root: u32,
    /// Point nodes: the root the corner was reached from.
    from: u32,
    a: f64,
    b: f64,
    y: f64,
    rect: u32,
    up: bool,
    kind: Kind,
}

impl PartialEq for Node {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Node {}
impl PartialOrd for Node {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Node {
    fn cmp(&self, o: &Self) -> Ordering {
        // max-heap: smaller f first, then larger g
        o.f.total_cmp(&self.f).then(self.g.total_cmp(&o.g))
    }
}

/// Per-corner search state, generation-stamped so a query touches only what it uses.
#[derive(Default)]
struct Scratch {
    stamp: Vec<u32>,
    best: Vec<f64>,
    parent: Vec<u32>,
    /// The arrival (`from`) of the last expansion of the corner, and its `g`.
    done_from: Vec<u32>,
    done_g: Vec<f64>,
    generation: u32,
}

impl Scratch {
    fn reset(&mut self, n: usize) {
        if self.stamp.len() < n {
            self.stamp.resize(n, 0);
            self.best.resize(n, f64::INFINITY);
            self.parent.resize(n, NONE);
            self.done_from.resize(n, NONE);
            self.done_g.resize(n, f64::INFINITY);
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.stamp.fill(0);
            self.generation = 1;
        }
    }

    #[inline]
    fn touch(&mut self, c: u32) {
        let c = c as usize;
        if self.stamp[c] != self.generation {
            self.stamp[c] = self.generation;
            self.best[c] = f64::INFINITY;
            self.parent[c] = NONE;
            self.done_from[c] = NONE;
            self.done_g[c] = f64::INFINITY;
        }
    }
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

#[inline]
fn contains(r: &Rect, p: Point) -> bool {
    r.x0 as f64 <= p.0 && p.0 <= r.x1 as f64 && r.y0 as f64 <= p.1 && p.1 <= r.y1 as f64
}

/// What the search returns: the polyline (grid units) or `None`, and the nodes expanded.
pub(crate) struct MeshFound {
    pub points: Option<Vec<Point>>,
    pub expansions: u64,
    pub generated: u64,
}

struct Search<'a> {
    map: &'a GridMap,
    mesh: &'a RectMesh,
    start: Point,
    goal: Point,
    heap: BinaryHeap<Node>,
    sc: &'a mut Scratch,
    generated: u64,
}

impl Search<'_> {
    #[inline]
    fn pos(&self, root: u32) -> Point {
        if root == START {
            self.start
        } else {
            let (x, y) = self.mesh.corner_at(root);
            (x as f64, y as f64)
        }
    }

    #[inline]
    fn push(&mut self, n: Node) {
        self.generated += 1;
        self.heap.push(n);
    }

    /// A point node at corner `c`, reached from `from` (at `pf`, cost `gf`).
    #[inline]
    fn reach_corner(&mut self, c: u32, from: u32, pf: Point, gf: f64) {
        let (x, y) = self.mesh.corner_at(c);
        let pc = (x as f64, y as f64);
        if !turns_round(self.map, pf, pc) {
            return;
        }
        let g = gf + dist(pf, pc);
        self.sc.touch(c);
        let best = self.sc.best[c as usize];
        if g > best + EPS {
            return;
        }
        if g < best {
            self.sc.best[c as usize] = g;
            self.sc.parent[c as usize] = from;
        }
        self.push(Node {
            f: g + dist(pc, self.goal),
            g,
            root: c,
            from,
            a: 0.0,
            b: 0.0,
            y: 0.0,
            rect: NONE,
            up: false,
            kind: Kind::Point,
        });
    }

    /// The corner at vertex `(x, y)` if there is one.
    #[inline]
    fn corner(&self, x: f64, y: f64) -> Option<u32> {
        self.mesh.corner_id(x as u32, y as u32)
    }

    /// An interval node `(root, [a, b] on line y, rect beyond)` with Polyanya's heuristic.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn push_interval(
        &mut self,
        root: u32,
        pr: Point,
        g: f64,
        a: f64,
        b: f64,
        y: f64,
        rect: u32,
        up: bool,
    ) {
        let t = self.goal;
        // mirror the goal across the line when it lies on the root's side
        let t = if (t.1 - y) * (pr.1 - y) > 0.0 {
            (t.0, 2.0 * y - t.1)
        } else {
            t
        };
        let xs = if t.1 == y {
            t.0
        } else {
            pr.0 + (t.0 - pr.0) * (y - pr.1) / (t.1 - pr.1)
        };
        let h = if a <= xs && xs <= b {
            dist(pr, t)
        } else {
            let (pa, pb) = ((a, y), (b, y));
            (dist(pr, pa) + dist(pa, t)).min(dist(pr, pb) + dist(pb, t))
        };
        self.push(Node {
            f: g + h,
            g,
            root,
            from: NONE,
            a,
            b,
            y,
            rect,
            up,
            kind: Kind::Interval,
        });
    }

    /// A goal node: total cost `total`, its root reached at cost `groot`.
    fn goal_node(&mut self, root: u32, groot: f64, total: f64) {
        self.push(Node {
            f: total,
            g: total,
            root,
            from: NONE,
            a: groot,
            b: 0.0,
            y: 0.0,
            rect: NONE,
            up: false,
            kind: Kind::Goal,
        });
    }

    /// Expands the point node at `root` (position `pv`, cost `g`) reached from `from`.
    fn expand_point(&mut self, root: u32, pv: Point, g: f64, from: u32) {
        let wedge = if root == START || from == NONE {
            None
        } else {
            Some(Wedge::new(self.map, self.pos(from), pv))
        };
        let keep = |w: Point| -> bool { wedge.as_ref().is_none_or(|k| k.holds(w)) };
        // the rectangles whose closure holds pv
        let mut rects: [u32; 4] = [NONE; 4];
        let mut nr = 0;
        let xs = cells_1d(pv.0, self.map.width());
        let ys = cells_1d(pv.1, self.map.height());
        for j in ys.0..=ys.1 {
            for i in xs.0..=xs.1 {
                if let Some(r) = self.mesh.rect_of(i, j)
                    && !rects[..nr].contains(&r)
                {
                    rects[nr] = r;
                    nr += 1;
                }
            }
        }
        for &r in &rects[..nr] {
            let rect = self.mesh.rects[r as usize];
            if contains(&rect, self.goal) {
                let gg = g + dist(pv, self.goal);
                self.goal_node(root, g, gg);
            }
            for (line, pieces, up) in [
                (rect.y1 as f64, self.mesh.top(r), true),
                (rect.y0 as f64, self.mesh.bottom(r), false),
            ] {
                // the rectangle's own corners on this line, then its pieces
                for x in [rect.x0 as f64, rect.x1 as f64] {
                    if (x, line) != pv
                        && let Some(c) = self.corner(x, line)
                        && keep((x, line))
                    {
                        self.reach_corner(c, root, pv, g);
                    }
                }
                for &Piece {
                    x0,
                    x1,
                    next,
                    c0,
                    c1,
                } in pieces
                {
                    let (a, b) = (x0 as f64, x1 as f64);
                    for (x, c) in [(a, c0), (b, c1)] {
                        if c != NONE
                            && x != rect.x0 as f64
                            && x != rect.x1 as f64
                            && (x, line) != pv
                            && keep((x, line))
                        {
                            self.reach_corner(c, root, pv, g);
                        }
                    }
                    if line == pv.1 {
                        continue;
                    }
                    let (a, b) = match &wedge {
                        None => (a, b),
                        Some(k) => match k.clip(a, b, line) {
                            Some(ab) => ab,
                            None => continue,
                        },
                    };
                    if a < b {
                        self.push_interval(root, pv, g, a, b, line, next, up);
                    }
                }
            }
        }
    }

    /// Expands an interval node: the cone from its root through `[a, b]` across its rectangle.
    fn expand_interval(&mut self, n: &Node) {
        let pr = self.pos(n.root);
        let rect = self.mesh.rects[n.rect as usize];
        let t = self.goal;
        if contains(&rect, t) {
            let xs = if t.1 == n.y {
                t.0
            } else {
                pr.0 + (t.0 - pr.0) * (n.y - pr.1) / (t.1 - pr.1)
            };
            if n.a <= xs && xs <= n.b {
                self.goal_node(n.root, n.g, n.g + dist(pr, t));
            }
        }
        let y2 = if n.up { rect.y1 } else { rect.y0 } as f64;
        let s = (y2 - pr.1) / (n.y - pr.1);
        let pa = pr.0 + (n.a - pr.0) * s;
        let pb = pr.0 + (n.b - pr.0) * s;
        let (lo, hi) = (pa.max(rect.x0 as f64), pb.min(rect.x1 as f64));
        if lo > hi {
            return;
        }
        let pieces = if n.up {
            self.mesh.top(n.rect)
        } else {
            self.mesh.bottom(n.rect)
        };
        // the first piece that can overlap [lo, hi]
        let first = pieces.partition_point(|p| (p.x1 as f64) < lo);
        for &Piece {
            x0,
            x1,
            next,
            c0,
            c1,
        } in &pieces[first..]
        {
            let (p0, p1) = (x0 as f64, x1 as f64);
            if p0 > hi {
                break;
            }
            let (a, b) = (lo.max(p0), hi.min(p1));
            for (x, c) in [(p0, c0), (p1, c1)] {
                if c != NONE && x >= a && x <= b {
                    self.reach_corner(c, n.root, pr, n.g);
                }
            }
            if a < b {
                self.push_interval(n.root, pr, n.g, a, b, y2, next, n.up);
            }
        }
    }
}

/// Whether a path arriving at convex corner `c` from `u` can usefully turn there: not when it
/// arrives heading into (or along an edge of) the corner's blocked cell, where every
/// continuation but straight on is blocked or could be shortened (straight on is the cone's
/// own continuation).
#[inline]
fn turns_round(map: &GridMap, u: Point, c: Point) -> bool {
    let (x, y) = (c.0 as i64, c.1 as i64);
    let dir = (c.0 - u.0, c.1 - u.1);
    // the blocked quadrant's directions: (sx·dx ≥ 0, sy·dy ≥ 0)
    for (dx, dy, sx, sy) in [
        (0, 0, 1.0, 1.0),
        (-1, 0, -1.0, 1.0),
        (-1, -1, -1.0, -1.0),
        (0, -1, 1.0, -1.0),
    ] {
        if map.is_blocked(x + dx, y + dy) {
            return !(sx * dir.0 >= 0.0 && sy * dir.1 >= 0.0);
        }
    }
    true
}

/// The directions in which a shortest path can leave convex corner `c` after arriving from
/// `u`: turning towards the corner's blocked cell, from straight on (`dir`) at most to the
/// blocked cell's edge (`edge`); any other continuation could be shortened round the corner.
struct Wedge {
    c: Point,
    dir: Point,
    edge: Point,
    /// +1: the turn is counter-clockwise; −1: clockwise; 0: no turn is useful (arriving
    /// straight at the blocked cell's diagonal), only straight on.
    s: f64,
}

impl Wedge {
    fn new(map: &GridMap, u: Point, c: Point) -> Wedge {
        let (x, y) = (c.0 as i64, c.1 as i64);
        // the blocked cell and its clockwise-most / counter-clockwise-most edge from c
        let mut q = ((0.5, 0.5), (1.0, 0.0), (0.0, 1.0));
        for (dx, dy, cw, ccw) in [
            (0, 0, (1.0, 0.0), (0.0, 1.0)),
            (-1, 0, (0.0, 1.0), (-1.0, 0.0)),
            (-1, -1, (-1.0, 0.0), (0.0, -1.0)),
            (0, -1, (0.0, -1.0), (1.0, 0.0)),
        ] {
            if map.is_blocked(x + dx, y + dy) {
                q = ((dx as f64 + 0.5, dy as f64 + 0.5), cw, ccw);
            }
        }
        let dir = (c.0 - u.0, c.1 - u.1);
        let s = (dir.0 * q.0.1 - dir.1 * q.0.0).signum();
        let edge = if s > 0.0 { q.1 } else { q.2 };
        Wedge { c, dir, edge, s }
    }

    /// The two signed margins of `w` (both ≥ 0 inside), and a rounding tolerance.
    #[inline]
    fn margins(&self, w: Point) -> (f64, f64, f64) {
        let v = (w.0 - self.c.0, w.1 - self.c.1);
        let m1 = self.s * (self.dir.0 * v.1 - self.dir.1 * v.0);
        let m2 = self.s * (v.0 * self.edge.1 - v.1 * self.edge.0);
        let tol = 1e-12 * (self.dir.0.abs() + self.dir.1.abs() + 1.0) * (v.0.abs() + v.1.abs());
        (m1, m2, tol)
    }

    #[inline]
    fn holds(&self, w: Point) -> bool {
        let (m1, m2, tol) = self.margins(w);
        m1 >= -tol && m2 >= -tol
    }

    /// The part of `[a, b]` on line `y` inside the wedge, or `None`.
    fn clip(&self, a: f64, b: f64, y: f64) -> Option<(f64, f64)> {
        let (ma1, ma2, ta) = self.margins((a, y));
        let (mb1, mb2, tb) = self.margins((b, y));
        let tol = ta.max(tb);
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for (fa, fb) in [(ma1, mb1), (ma2, mb2)] {
            let (fa, fb) = (fa + tol, fb + tol);
            if fa < 0.0 && fb < 0.0 {
                return None;
            }
            if fa < 0.0 {
                lo = lo.max(fa / (fa - fb));
            } else if fb < 0.0 {
                hi = hi.min(fa / (fa - fb));
            }
        }
        if lo > hi {
            return None;
        }
        Some((a + lo * (b - a), a + hi * (b - a)))
    }
}

/// The cells (along one axis) whose closed extent holds coordinate `c`, clamped to the map.
#[inline]
fn cells_1d(c: f64, n: usize) -> (usize, usize) {
    let f = c.floor();
    let (lo, hi) = if f == c {
        (c as i64 - 1, c as i64)
    } else {
        (f as i64, f as i64)
    };
    (lo.max(0) as usize, (hi.min(n as i64 - 1)).max(0) as usize)
}

/// The exact any-angle shortest path from `ends.start` to `ends.goal` (clearance 0) on the
/// map's rectangle mesh (built and cached on the map on first use).
pub(crate) fn mesh_search(map: &GridMap, ends: &Endpoints) -> MeshFound {
    let mesh = map.rect_mesh();
    SCRATCH.with(|cell| {
        let mut sc = cell.borrow_mut();
        sc.reset(mesh.corner_count());
        let mut s = Search {
            map,
            mesh,
            start: ends.start,
            goal: ends.goal,
            heap: BinaryHeap::new(),
            sc: &mut sc,
            generated: 0,
        };
        s.expand_point(START, ends.start, 0.0, NONE);
        let mut expansions = 1u64;
        let mut points = None;
        while let Some(n) = s.heap.pop() {
            let root_best = if n.root == START {
                0.0
            } else {
                s.sc.best[n.root as usize]
            };
            let groot = if n.kind == Kind::Goal { n.a } else { n.g };
            if groot > root_best + EPS {
                continue;
            }
            expansions += 1;
            match n.kind {
                Kind::Goal => {
                    let mut pts = vec![ends.goal];
                    let mut k = n.root;
                    while k != START {
                        pts.push(s.pos(k));
                        k = s.sc.parent[k as usize];
                    }
                    pts.push(ends.start);
                    pts.reverse();
                    points = Some(pts);
                    break;
                }
                Kind::Point => {
                    let c = n.root as usize;
                    if s.sc.done_from[c] == n.from && s.sc.done_g[c] <= n.g {
                        continue;
                    }
                    s.sc.done_from[c] = n.from;
                    s.sc.done_g[c] = n.g;
                    let pv = s.pos(n.root);
                    s.expand_point(n.root, pv, n.g, n.from);
                }
                Kind::Interval => s.expand_interval(&n),
            }
        }
        MeshFound {
            points,
            expansions,
            generated: s.generated,
        }
    })
}
