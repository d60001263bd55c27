//! Lazy Theta* (Nash, Koenig & Tovey, AAAI 2010) over the vertices of the map's rectangle mesh
//! ([`crate::grid::mesh::RectMesh`], built once and cached on the map).
//!
//! **Nodes**: grid vertices on the top and bottom sides of the mesh's rectangles — the
//! rectangles' corners, the ends of the pieces that neighbouring rectangles share (every convex
//! obstacle corner is one of them) and up to [`STEINER`] evenly spaced points inside each
//! shared piece, at least the lower of the two rectangles' heights apart — except pinch
//! vertices (two blocked cells meeting diagonally); plus the start and goal points.
//!
//! **Neighbours** (symmetric): two nodes on the closure of one rectangle — a node on one side
//! and every node of the opposite side, and the nearest nodes left and right on its own side
//! (the rest of that side lies straight on along the line, reached as cheaply through them).
//! A rectangle is free and convex, so neighbours see each other: the graph needs no
//! line-of-sight test of its own. The start and goal are neighbours of every node of the
//! rectangles whose closure holds them (and of each other when they share one).
//!
//! **Search**: Theta*'s parent rule (Nash, Daniel, Koenig & Felner 2007) — a node's parent may
//! be its predecessor's parent when the exact segment test allows it — in the lazy form: a
//! node generated from `u` takes `u`'s parent, assuming the line of sight, and the assumption is
//! checked once, when the node is expanded (`SetVertex`); if it fails, the node takes its best
//! expanded neighbour as its parent instead. One segment test per expansion, by the mesh walk
//! of [`super::theta_sight`] (the same answers as [`crate::geom::segment_valid`]).
//!
//! Why the Steiner points: with the pieces' ends alone, a path across an open area must cross
//! each rectangle side at a piece end, often far from the straight line, and Theta*'s parent
//! rule can only shortcut to ancestors on that detour (on Nav2's depot map paths came out up
//! to 20 % longer than the optimum and 13 % longer than `astar`). Spacing them by the
//! rectangles' height keeps them dense where the free space is cluttered (short rectangles)
//! and sparse in open halls.
//!
//! Bends happen only at nodes. Pinch vertices are left out, so the free cells around every node
//! are connected round it and no bend squeezes (as in [`super::theta_vertex`]); a pinch is
//! never the end of a shared piece, so leaving it out keeps the graph connected.
//!
//! The nodes of every rectangle side (their columns and dense indices) are computed once per
//! mesh and kept with it ([`crate::grid::mesh::SideTable`]). Per-node state lives in a
//! thread-local scratch indexed by those dense indices and stamped per query (one `u64` per
//! node: small enough to stay in cache, where one per grid vertex did not), with the nodes a
//! query touches in a dense list.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::endpoints::Endpoints;
use super::theta_sight::mesh_sight;
use super::theta_vertex::VertexFound;
use crate::geom::{Point, point_dist as dist};
use crate::grid::GridMap;
use crate::grid::mesh::{RectMesh, SideTable};

/// The start's and goal's ids (the mesh's nodes are their [`SideTable`] dense indices).
const START: u32 = u32::MAX - 1;
const GOAL: u32 = u32::MAX - 2;

/// One node touched by the query.
#[derive(Clone, Copy)]
struct Node {
    /// Node id (a [`SideTable`] dense index), [`START`] or [`GOAL`].
    id: u32,
    /// Index of the parent in the dense list.
    parent: u32,
    /// Cost from the start (grid units).
    g: f64,
    closed: bool,
}

/// Per-vertex slot: generation in the high 32 bits, index into the dense list in the low 32.
#[derive(Default)]
struct Scratch {
    slot: Vec<u64>,
    generation: u32,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}

struct Search<'a> {
    map: &'a GridMap,
    mesh: &'a RectMesh,
    sides: &'a SideTable,
    ends: &'a Endpoints,
    nodes: Vec<Node>,
    slot: &'a mut [u64],
    generation: u64,
    start_rects: Vec<u32>,
    goal_rects: Vec<u32>,
}

/// At most this many Steiner points inside one shared piece.
pub(crate) const STEINER: u32 = 8;

impl Search<'_> {
    #[inline]
    fn pos(&self, id: u32) -> Point {
        match id {
            START => self.ends.start,
            GOAL => self.ends.goal,
            v => {
                let (x, y) = self.sides.xy[v as usize];
                (x as f64, y as f64)
            }
        }
    }

    /// The dense index of node `id`, creating it (unreached) on first touch.
    #[inline]
    fn index(&mut self, id: u32) -> u32 {
        match id {
            START => 0,
            GOAL => 1,
            v => {
                let s = self.slot[v as usize];
                if s >> 32 == self.generation {
                    return s as u32;
                }
                let k = self.nodes.len() as u32;
                self.nodes.push(Node {
                    id: v,
                    parent: u32::MAX,
                    g: f64::INFINITY,
                    closed: false,
                });
                self.slot[v as usize] = self.generation << 32 | k as u64;
                k
            }
        }
    }

    /// The rectangles whose closure holds vertex `(x, y)` (up to four).
    fn rects_at(&self, x: u32, y: u32, out: &mut Vec<u32>) {
        out.clear();
        let (w, h) = (self.map.width() as i64, self.map.height() as i64);
        for (i, j) in [
            (x as i64 - 1, y as i64 - 1),
            (x as i64, y as i64 - 1),
            (x as i64 - 1, y as i64),
            (x as i64, y as i64),
        ] {
            if i >= 0
                && j >= 0
                && i < w
                && j < h
                && let Some(r) = self.mesh.rect_of(i as usize, j as usize)
                && !out.contains(&r)
            {
                out.push(r);
            }
        }
    }

    /// Appends the nodes on one side (line `y`) of rectangle `r`, left to right (from the
    /// mesh's cached [`SideTable`], [`side_columns`]).
    #[inline]
    fn side_nodes(&self, r: u32, top: bool, out: &mut Vec<(u32, Point)>) {
        let rect = self.mesh.rects[r as usize];
        let yf = (if top { rect.y1 } else { rect.y0 }) as f64;
        out.extend(
            self.sides
                .side_ids(r, top)
                .iter()
                .zip(self.sides.side(r, top))
                .map(|(&c, &x)| (c, (x as f64, yf))),
        );
    }

    /// Appends node `u`'s neighbours on rectangle `r` (`u` at `pu` on its closure): for a node
    /// on side `top`, every node of the other side and the nearest nodes left and right on its
    /// own side; for the start or goal (`side == None`), every node of `r`; and the start /
    /// goal when `r` holds them.
    fn rect_neighbours(&self, r: u32, pu: Point, side: Option<bool>, out: &mut Vec<(u32, Point)>) {
        match side {
            None => {
                self.side_nodes(r, true, out);
                self.side_nodes(r, false, out);
            }
            Some(top) => {
                self.side_nodes(r, !top, out);
                let rect = self.mesh.rects[r as usize];
                let yf = (if top { rect.y1 } else { rect.y0 }) as f64;
                let (xs, ids) = (self.sides.side(r, top), self.sides.side_ids(r, top));
                let node = |k: usize| (ids[k], (xs[k] as f64, yf));
                let k = xs.partition_point(|&x| (x as f64) < pu.0);
                if k > 0 {
                    out.push(node(k - 1));
                }
                // skip u itself
                let k = k + usize::from(xs.get(k).is_some_and(|&x| x as f64 == pu.0));
                if k < xs.len() {
                    out.push(node(k));
                }
            }
        }
        if self.start_rects.contains(&r) {
            out.push((START, self.ends.start));
        }
        if self.goal_rects.contains(&r) {
            out.push((GOAL, self.ends.goal));
        }
    }

    /// The neighbours of node `id` at `pu` (with repeats when it lies on several rectangles).
    fn neighbours(&self, id: u32, pu: Point, rects: &mut Vec<u32>, out: &mut Vec<(u32, Point)>) {
        out.clear();
        match id {
            START => rects.clone_from(&self.start_rects),
            GOAL => rects.clone_from(&self.goal_rects),
            v => {
                let (x, y) = self.sides.xy[v as usize];
                self.rects_at(x, y, rects)
            }
        }
        for &r in rects.iter() {
            let side = match id {
                START | GOAL => None,
                _ => Some(pu.1 == self.mesh.rects[r as usize].y1 as f64),
            };
            self.rect_neighbours(r, pu, side, out);
        }
    }
}

/// Whether vertex `(x, y)` of `map` is a pinch (two blocked cells meeting diagonally).
#[inline]
fn pinch(map: &GridMap, x: u32, y: u32) -> bool {
    let (x, y) = (x as i64, y as i64);
    let ne = map.is_free(x, y);
    let nw = map.is_free(x - 1, y);
    let sw = map.is_free(x - 1, y - 1);
    let se = map.is_free(x, y - 1);
    (ne && sw && !nw && !se) || (nw && se && !ne && !sw)
}

/// The columns of the nodes on every rectangle side of `map`'s mesh, left to right: the side's
/// corners (unless pinches), the ends of its pieces and the Steiner points inside them.
fn side_columns(map: &GridMap, mesh: &RectMesh) -> SideTable {
    let mut t = SideTable {
        at: Vec::with_capacity(2 * mesh.rects.len() + 1),
        ..SideTable::default()
    };
    t.at.push(0);
    for (r, &rect) in mesh.rects.iter().enumerate() {
        for top in [false, true] {
            let (y, pieces) = if top {
                (rect.y1, mesh.top(r as u32))
            } else {
                (rect.y0, mesh.bottom(r as u32))
            };
            let out = &mut t.x;
            if !pinch(map, rect.x0, y) {
                out.push(rect.x0);
            }
            let mut last = rect.x0;
            for p in pieces {
                // piece ends are never pinches (both cells beside the end on the piece's side
                // are free) and never the rectangle's corners twice
                if p.x0 != last {
                    out.push(p.x0);
                }
                let len = p.x1 - p.x0;
                let other = mesh.rects[p.next as usize];
                let hmin = (rect.y1 - rect.y0).min(other.y1 - other.y0);
                let n = STEINER.min(len.saturating_sub(1) / hmin.max(1));
                for k in 1..=n {
                    out.push(p.x0 + (k * len) / (n + 1));
                }
                if p.x1 != rect.x1 {
                    out.push(p.x1);
                }
                last = p.x1;
            }
            if !pinch(map, rect.x1, y) {
                out.push(rect.x1);
            }
            t.at.push(t.x.len() as u32);
        }
    }
    // dense indices, in the order the vertices first appear
    let w1 = map.width() + 1;
    let mut dense = vec![u32::MAX; w1 * (map.height() + 1)];
    t.id.reserve(t.x.len());
    for (e, w) in t.at.windows(2).enumerate() {
        let rect = mesh.rects[e / 2];
        let y = if e % 2 == 1 { rect.y1 } else { rect.y0 };
        for k in w[0] as usize..w[1] as usize {
            let x = t.x[k];
            let d = &mut dense[y as usize * w1 + x as usize];
            if *d == u32::MAX {
                *d = t.xy.len() as u32;
                t.xy.push((x, y));
            }
            t.id.push(*d);
        }
    }
    t
}

/// Lazy Theta* from `ends.start` to `ends.goal` over the rectangle mesh's vertices (clearance 0).
pub(crate) fn theta_mesh(map: &GridMap, ends: &Endpoints) -> VertexFound {
    SCRATCH.with(|sc| {
        let mut sc = sc.borrow_mut();
        run(map, ends, &mut sc)
    })
}

fn run(map: &GridMap, ends: &Endpoints, sc: &mut Scratch) -> VertexFound {
    let mesh = map.rect_mesh();
    let sides = mesh.side_table(|| side_columns(map, mesh));
    let nv = sides.xy.len();
    // grown to the largest map seen; let go of most of it on a map 4× smaller
    if sc.slot.len() < nv || sc.slot.len() > 4 * nv.max(1 << 16) {
        sc.slot = vec![0; nv];
        sc.generation = 0;
    }
    sc.generation = sc.generation.wrapping_add(1);
    if sc.generation == 0 {
        sc.slot.fill(0);
        sc.generation = 1;
    }
    let rects_of = |cells: &[((usize, usize), f64)]| -> Vec<u32> {
        let mut v: Vec<u32> = cells
            .iter()
            .filter_map(|&((i, j), _)| mesh.rect_of(i, j))
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let mut s = Search {
        map,
        mesh,
        sides,
        ends,
        nodes: Vec::with_capacity(1024),
        generation: sc.generation as u64,
        slot: &mut sc.slot,
        start_rects: rects_of(&ends.start_cells),
        goal_rects: rects_of(&ends.goal_cells),
    };
    s.nodes.push(Node {
        id: START,
        parent: 0,
        g: 0.0,
        closed: false,
    });
    s.nodes.push(Node {
        id: GOAL,
        parent: u32::MAX,
        g: f64::INFINITY,
        closed: false,
    });
    let goal = ends.goal;
    let mut heap: BinaryHeap<Reverse<(u64, u32)>> = BinaryHeap::new();
    // f ≥ 0, so the bit patterns order like the numbers
    heap.push(Reverse((dist(ends.start, goal).to_bits(), 0)));
    let (mut expansions, mut evaluations) = (0u64, 0u64);
    let (mut rects, mut succ) = (Vec::with_capacity(4), Vec::with_capacity(64));
    while let Some(Reverse((_, k))) = heap.pop() {
        let ku = k as usize;
        if s.nodes[ku].closed {
            continue;
        }
        s.nodes[ku].closed = true;
        expansions += 1;
        let u = s.nodes[ku].id;
        let pu = s.pos(u);
        s.neighbours(u, pu, &mut rects, &mut succ);
        if u != START {
            // Lazy Theta*'s SetVertex: check the assumed line of sight from the parent
            let par = s.nodes[ku].parent as usize;
            let pp = s.pos(s.nodes[par].id);
            evaluations += 1;
            if !mesh_sight(map, mesh, pp, pu) {
                let (mut best, mut bp) = (f64::INFINITY, u32::MAX);
                for &(v, pv) in &succ {
                    let kv = s.index(v);
                    let n = s.nodes[kv as usize];
                    if n.closed && kv != k {
                        let c = n.g + dist(pv, pu);
                        if c < best {
                            (best, bp) = (c, kv);
                        }
                    }
                }
                if bp == u32::MAX {
                    // unreachable: the neighbour relation is symmetric, so the node that
                    // generated u is an expanded neighbour; kept as a guard
                    continue;
                }
                s.nodes[ku].g = best;
                s.nodes[ku].parent = bp;
            }
        }
        if u == GOAL {
            let mut pts = vec![goal];
            let mut i = ku;
            while i != 0 {
                i = s.nodes[i].parent as usize;
                pts.push(s.pos(s.nodes[i].id));
            }
            pts.reverse();
            return VertexFound {
                points: Some(pts),
                expansions,
                evaluations,
            };
        }
        let par = s.nodes[ku].parent;
        let (gp, pp) = (s.nodes[par as usize].g, s.pos(s.nodes[par as usize].id));
        for &(v, pv) in &succ {
            if v == u {
                continue;
            }
            let kv = s.index(v);
            let n = s.nodes[kv as usize];
            // closed, or already reached at most at u's parent's cost: no improvement possible
            if n.closed || n.g <= gp {
                continue;
            }
            // path 2, assumed: straight from u's parent
            let cand = gp + dist(pp, pv);
            if cand < n.g {
                s.nodes[kv as usize].g = cand;
                s.nodes[kv as usize].parent = par;
                heap.push(Reverse(((cand + dist(pv, goal)).to_bits(), kv)));
            }
        }
    }
    VertexFound {
        points: None,
        expansions,
        evaluations,
    }
}
