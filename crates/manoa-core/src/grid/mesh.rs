//! The free space as a mesh of rectangles (row runs of free cells merged down columns), the
//! navigation mesh of the exact any-angle search ([`crate::global`]'s `optimal`).
//!
//! Every rectangle is a maximal run of free cells in each of its rows, so its left and right
//! sides are obstacle (or border) walls and rectangles meet only along horizontal lines. The
//! passable part of each rectangle's top and bottom side is a sorted list of [`Piece`]s, each
//! shared with exactly one neighbour. Rectangles that touch only at a point (a diagonal pinch)
//! are not neighbours, which is the no-squeezing rule of [`crate::geom::segment_valid`]. Built
//! once per map on first use (linear in the cells) and cached on the map.

use super::cells::Cells;

/// A rectangle of free cells: columns `x0..x1`, rows `y0..y1` (its closure is
/// `[x0, x1] × [y0, y1]` in grid units).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rect {
    /// First column.
    pub x0: u32,
    /// One past the last column.
    pub x1: u32,
    /// First row.
    pub y0: u32,
    /// One past the last row.
    pub y1: u32,
}

/// A passable stretch `[x0, x1]` of a rectangle's top or bottom side, shared with rectangle
/// `next` on the other side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Piece {
    /// Left end (grid units).
    pub x0: u32,
    /// Right end (grid units), `> x0`.
    pub x1: u32,
    /// The neighbouring rectangle across the piece.
    pub next: u32,
    /// The convex corner at the left end (its [`RectMesh::corner_id`]), or `u32::MAX`.
    pub c0: u32,
    /// The convex corner at the right end, or `u32::MAX`.
    pub c1: u32,
}

/// The rectangle mesh of a map's free space.
#[derive(Debug, Clone, Default)]
pub struct RectMesh {
    /// The rectangles, bottom rows first.
    pub rects: Vec<Rect>,
    /// `top[top_at[r]..top_at[r + 1]]` = rectangle `r`'s top pieces, left to right.
    top_at: Vec<u32>,
    top: Vec<Piece>,
    /// The same for the bottom sides.
    bottom_at: Vec<u32>,
    bottom: Vec<Piece>,
    /// The rectangle of each cell (`u32::MAX` for a blocked cell), row-major from the bottom.
    cell_rect: Vec<u32>,
    width: usize,
    /// The convex obstacle corners (grid vertices with exactly one blocked cell among their
    /// four), as sorted keys `y · (width + 1) + x`.
    corners: Vec<u64>,
    /// Which cell round each corner is blocked (0 NE, 1 NW, 2 SW, 3 SE of the vertex), by id.
    corner_quadrant: Vec<u8>,
    /// `corner_row[y]` = the id of the first corner in row `y` or above (`height + 2` entries),
    /// so a row's corners are `corner_row[y]..corner_row[y + 1]`.
    corner_row: Vec<u32>,
    /// A table of vertices along the rectangles' sides, built by its first user.
    sides: std::sync::OnceLock<SideTable>,
}

/// Grid-vertex columns along each rectangle's bottom (entry `2r`) and top (entry `2r + 1`) side,
/// left to right: a search's choice of vertices (`theta`'s nodes), computed once per mesh by the
/// first search that asks ([`RectMesh::side_table`]) and kept with the mesh.
#[derive(Debug, Clone, Default)]
pub struct SideTable {
    /// `x[at[e]..at[e + 1]]` = the columns of side entry `e`.
    pub at: Vec<u32>,
    /// The columns, side after side.
    pub x: Vec<u32>,
    /// Each column's vertex as a dense index (a vertex on several sides has one index).
    pub id: Vec<u32>,
    /// The vertex `(x, y)` of each dense index.
    pub xy: Vec<(u32, u32)>,
}

impl SideTable {
    /// The columns on rectangle `r`'s top (`top`) or bottom side, left to right.
    #[inline]
    pub fn side(&self, r: u32, top: bool) -> &[u32] {
        let e = 2 * r as usize + usize::from(top);
        &self.x[self.at[e] as usize..self.at[e + 1] as usize]
    }

    /// The dense indices of [`SideTable::side`]'s vertices.
    #[inline]
    pub fn side_ids(&self, r: u32, top: bool) -> &[u32] {
        let e = 2 * r as usize + usize::from(top);
        &self.id[self.at[e] as usize..self.at[e + 1] as usize]
    }
}

impl RectMesh {
    /// The mesh of `map`'s free cells.
    ///
    /// ```
    /// use manoa_core::GridMap;
    /// use manoa_core::grid::mesh::RectMesh;
    /// let m = GridMap::from_ascii(&["...", ".#.", "..."]).unwrap();
    /// let mesh = RectMesh::new(&m);
    /// // bottom row, the two side cells of the middle row, the top row
    /// assert_eq!(mesh.rects.len(), 4);
    /// assert_eq!(mesh.top(0).len(), 2);
    /// ```
    pub fn new(map: &impl Cells) -> RectMesh {
        let (w, h) = (map.width(), map.height());
        let mut rects: Vec<Rect> = Vec::new();
        let mut cell_rect = vec![u32::MAX; w * h];
        let mut tops: Vec<Vec<Piece>> = Vec::new();
        let mut bottoms: Vec<Vec<Piece>> = Vec::new();
        // runs of the previous row: (x0, x1, rect)
        let mut prev: Vec<(u32, u32, u32)> = Vec::new();
        let mut cur: Vec<(u32, u32, u32)> = Vec::new();
        let pad = map.padded();
        for y in 0..h {
            cur.clear();
            let row = map.padded_index(0, y as i64);
            let mut x = 0usize;
            let mut k = 0usize; // cursor into prev
            while x < w {
                if pad[row + x] {
                    x += 1;
                    continue;
                }
                let x0 = x;
                while x < w && !pad[row + x] {
                    x += 1;
                }
                let (a, b) = (x0 as u32, x as u32);
                while k < prev.len() && prev[k].1 <= a {
                    k += 1;
                }
                let id = if k < prev.len() && prev[k].0 == a && prev[k].1 == b {
                    let id = prev[k].2;
                    rects[id as usize].y1 = y as u32 + 1;
                    id
                } else {
                    rects.push(Rect {
                        x0: a,
                        x1: b,
                        y0: y as u32,
                        y1: y as u32 + 1,
                    });
                    tops.push(Vec::new());
                    bottoms.push(Vec::new());
                    (rects.len() - 1) as u32
                };
                cell_rect[y * w + x0..y * w + x].fill(id);
                cur.push((a, b, id));
            }
            // pieces on the line between row y - 1 and row y (merge walk of the two run lists)
            let (mut i, mut j) = (0, 0);
            while i < prev.len() && j < cur.len() {
                let (p, c) = (prev[i], cur[j]);
                let (lo, hi) = (p.0.max(c.0), p.1.min(c.1));
                if lo < hi && p.2 != c.2 {
                    let piece = |next| Piece {
                        x0: lo,
                        x1: hi,
                        next,
                        c0: u32::MAX,
                        c1: u32::MAX,
                    };
                    tops[p.2 as usize].push(piece(c.2));
                    bottoms[c.2 as usize].push(piece(p.2));
                }
                if p.1 < c.1 {
                    i += 1;
                } else {
                    j += 1;
                }
            }
            std::mem::swap(&mut prev, &mut cur);
        }
        let flatten = |lists: Vec<Vec<Piece>>| -> (Vec<u32>, Vec<Piece>) {
            let mut at = Vec::with_capacity(lists.len() + 1);
            let mut all = Vec::new();
            at.push(0);
            for l in lists {
                all.extend(l);
                at.push(all.len() as u32);
            }
            (at, all)
        };
        let (top_at, top) = flatten(tops);
        let (bottom_at, bottom) = flatten(bottoms);
        let mut corners = Vec::new();
        let mut corner_quadrant = Vec::new();
        // rows 0 and 1 start at corner 0 (row 0 has none)
        let mut corner_row = vec![0u32; 2];
        let s = map.stride();
        for y in 1..h {
            if y > 1 {
                corner_row.push(corners.len() as u32);
            }
            for x in 1..w {
                // the four cells around vertex (x, y): padded indices of (x - 1, y - 1) and up
                let k = (y) * s + x;
                let n = pad[k] as u8 + pad[k + 1] as u8 + pad[k + s] as u8 + pad[k + s + 1] as u8;
                if n == 1 {
                    corners.push((y * (w + 1) + x) as u64);
                    // NE = (x, y), NW = (x − 1, y), SW = (x − 1, y − 1), SE = (x, y − 1)
                    let q = [pad[k + s + 1], pad[k + s], pad[k], pad[k + 1]];
                    corner_quadrant.push(q.iter().position(|&b| b).unwrap_or(0) as u8);
                }
            }
        }
        // the end of the last row, and row h (none): h + 2 entries in all
        corner_row.resize(h + 2, corners.len() as u32);
        let mut mesh = RectMesh {
            corners,
            corner_quadrant,
            corner_row,
            rects,
            top_at,
            top,
            bottom_at,
            bottom,
            cell_rect,
            width: w,
            sides: Default::default(),
        };
        // the corners at the pieces' ends, looked up once here instead of in every search
        for r in 0..mesh.rects.len() {
            let rect = mesh.rects[r];
            for (at, y) in [(&mesh.top_at, rect.y1), (&mesh.bottom_at, rect.y0)] {
                let (a, b) = (at[r] as usize, at[r + 1] as usize);
                let ids: Vec<(u32, u32)> = (a..b)
                    .map(|k| {
                        let p = if y == rect.y1 {
                            mesh.top[k]
                        } else {
                            mesh.bottom[k]
                        };
                        let id = |x| mesh.corner_id(x, y).unwrap_or(u32::MAX);
                        (id(p.x0), id(p.x1))
                    })
                    .collect();
                let list = if y == rect.y1 {
                    &mut mesh.top
                } else {
                    &mut mesh.bottom
                };
                for (k, (c0, c1)) in (a..b).zip(ids) {
                    list[k].c0 = c0;
                    list[k].c1 = c1;
                }
            }
        }
        mesh
    }

    /// Rectangle `r`'s top pieces, left to right.
    #[inline]
    pub fn top(&self, r: u32) -> &[Piece] {
        &self.top[self.top_at[r as usize] as usize..self.top_at[r as usize + 1] as usize]
    }

    /// The mesh's [`SideTable`], built by `build` on the first call (later calls return that one
    /// and ignore their `build`: every caller must build the same table).
    pub fn side_table(&self, build: impl FnOnce() -> SideTable) -> &SideTable {
        self.sides.get_or_init(build)
    }

    /// Rectangle `r`'s bottom pieces, left to right.
    #[inline]
    pub fn bottom(&self, r: u32) -> &[Piece] {
        &self.bottom[self.bottom_at[r as usize] as usize..self.bottom_at[r as usize + 1] as usize]
    }

    /// The index of the convex corner at grid vertex `(x, y)` (in [`RectMesh::corner_count`]'s
    /// range), or `None` when that vertex is not a convex corner.
    #[inline]
    pub fn corner_id(&self, x: u32, y: u32) -> Option<u32> {
        let key = y as u64 * (self.width as u64 + 1) + x as u64;
        self.corners.binary_search(&key).ok().map(|i| i as u32)
    }

    /// The grid vertex of convex corner `id`.
    #[inline]
    pub fn corner_at(&self, id: u32) -> (u32, u32) {
        let key = self.corners[id as usize];
        let w1 = self.width as u64 + 1;
        ((key % w1) as u32, (key / w1) as u32)
    }

    /// Number of convex corners.
    pub fn corner_count(&self) -> usize {
        self.corners.len()
    }

    /// Which of the four cells round convex corner `id` is blocked: 0 = NE, 1 = NW, 2 = SW,
    /// 3 = SE of the vertex.
    #[inline]
    pub fn corner_quadrant(&self, id: u32) -> u8 {
        self.corner_quadrant[id as usize]
    }

    /// The convex corners with `x0 ≤ x ≤ x1` and `y0 ≤ y ≤ y1` (grid vertices), as
    /// `(id, x, y)`, row by row from the bottom: a binary search per row, no scan of the others.
    pub fn corners_in(
        &self,
        x0: u32,
        x1: u32,
        y0: u32,
        y1: u32,
    ) -> impl Iterator<Item = (u32, u32, u32)> + '_ {
        // rows y with both corner_row[y] and corner_row[y + 1]
        let end = (y1 as usize + 1).min(self.corner_row.len().saturating_sub(1));
        let w1 = self.width as u64 + 1;
        (y0 as usize..end).flat_map(move |y| {
            let (a, b) = (self.corner_row[y] as usize, self.corner_row[y + 1] as usize);
            let row = &self.corners[a..b];
            let base = y as u64 * w1;
            let lo = row.partition_point(|&k| k < base + x0 as u64);
            let hi = row.partition_point(|&k| k <= base + x1 as u64);
            (a + lo..a + hi.max(lo)).map(move |i| {
                let x = (self.corners[i] - base) as u32;
                (i as u32, x, y as u32)
            })
        })
    }

    /// The rectangle holding free cell `(i, j)`, or `None` for a blocked cell.
    #[inline]
    pub fn rect_of(&self, i: usize, j: usize) -> Option<u32> {
        let r = self.cell_rect[j * self.width + i];
        (r != u32::MAX).then_some(r)
    }
}
