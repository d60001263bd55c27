//! The occupancy grid and the coordinate convention (see the crate docs).

use crate::error::{Error, Result};
use crate::limits;
use std::sync::OnceLock;

use super::bits::BitGrid;
use super::distance::DistanceField;
use super::inflated::{ClearSpace, InflatedCache};
use super::mesh::RectMesh;

/// A cell index `(i, j)`: column `i` from the left, row `j` from the **bottom**.
pub type Cell = (usize, usize);

/// A 2-D occupancy grid. Cells are free or blocked; everything outside the map is blocked.
///
/// Storage is padded by one ring of blocked cells so that neighbour look-ups never branch on
/// the border. The distance field and the bit-packed copy are computed once, on first use.
///
/// ```
/// use manoa_core::GridMap;
/// let m = GridMap::from_ascii(&["..#", "...",]).unwrap();
/// assert_eq!((m.width(), m.height()), (3, 2));
/// assert!(m.is_blocked(2, 1)); // top row, right column
/// assert!(!m.is_blocked(2, 0));
/// assert!(m.is_blocked(-1, 0)); // outside is blocked
/// assert_eq!(m.cell_centre(2, 1), (2.5, 1.5));
/// ```
#[derive(Debug, Clone)]
pub struct GridMap {
    width: usize,
    height: usize,
    resolution_m: f64,
    /// Where the map's lower-left corner lies in the user's map frame (a ROS map's `origin`
    /// x, y), metres. Internal geometry never uses it: see [`GridMap::origin_m`].
    origin_m: [f64; 2],
    /// `(width + 2) × (height + 2)`, bottom row first, `true` = blocked.
    padded: Vec<bool>,
    distance: OnceLock<DistanceField>,
    bits: OnceLock<BitGrid>,
    mesh: OnceLock<RectMesh>,
    transposed: OnceLock<Box<GridMap>>,
    components: OnceLock<Vec<u32>>,
    inflated: InflatedCache,
}

impl PartialEq for GridMap {
    fn eq(&self, other: &Self) -> bool {
        self.width == other.width
            && self.height == other.height
            && self.resolution_m == other.resolution_m
            && self.origin_m == other.origin_m
            && self.padded == other.padded
    }
}

impl GridMap {
    /// An all-free map of `width × height` cells of `resolution_m` metres. Sizes beyond
    /// [`limits::MAX_CELLS`] (or a side beyond [`limits::MAX_SIDE_CELLS`]) and resolutions outside
    /// [[`limits::MIN_RESOLUTION_M`], [`limits::MAX_RESOLUTION_M`]] are refused.
    pub fn new(width: usize, height: usize, resolution_m: f64) -> Result<Self> {
        if width == 0 {
            return Err(Error::param("width", width, "must be at least 1 cell"));
        }
        if height == 0 {
            return Err(Error::param("height", height, "must be at least 1 cell"));
        }
        limits::check_cells("map size", width, height)?;
        limits::check_resolution("resolution", resolution_m)?;
        let stride = width + 2;
        let mut padded = vec![true; stride * (height + 2)];
        for j in 0..height {
            let row = (j + 1) * stride;
            padded[row + 1..row + 1 + width].fill(false);
        }
        Ok(GridMap {
            width,
            height,
            resolution_m,
            origin_m: [0.0; 2],
            padded,
            distance: OnceLock::new(),
            bits: OnceLock::new(),
            mesh: OnceLock::new(),
            transposed: OnceLock::new(),
            components: OnceLock::new(),
            inflated: InflatedCache::default(),
        })
    }

    /// A map whose cell `(i, j)` is blocked when `blocked(i, j)` (row `j` from the bottom).
    pub fn from_fn(
        width: usize,
        height: usize,
        resolution_m: f64,
        mut blocked: impl FnMut(usize, usize) -> bool,
    ) -> Result<Self> {
        let mut m = GridMap::new(width, height, resolution_m)?;
        // written straight into the padded cells: a new map has no caches to forget
        let stride = m.stride();
        for j in 0..height {
            let row = &mut m.padded[(j + 1) * stride + 1..][..width];
            for (i, c) in row.iter_mut().enumerate() {
                *c = blocked(i, j);
            }
        }
        Ok(m)
    }

    /// A map from rows of text, **top row first** (`.` free; `#`, `@`, `O`, `T`, `W` blocked),
    /// at 1 m per cell. Rows must have equal length.
    pub fn from_ascii(rows: &[&str]) -> Result<Self> {
        super::io::ascii::parse_rows(rows.iter().copied(), "<ascii>")
    }

    /// Width in cells.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Height in cells.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Metres per cell.
    pub fn resolution_m(&self) -> f64 {
        self.resolution_m
    }

    /// Sets the resolution (metres per cell); the cells do not change.
    pub fn set_resolution_m(&mut self, resolution_m: f64) -> Result<()> {
        limits::check_resolution("resolution", resolution_m)?;
        self.resolution_m = resolution_m;
        self.transposed = OnceLock::new();
        self.inflated.clear();
        Ok(())
    }

    /// Width and height of the map in metres.
    pub fn size_m(&self) -> (f64, f64) {
        (
            self.width as f64 * self.resolution_m,
            self.height as f64 * self.resolution_m,
        )
    }

    /// Where the map's lower-left corner lies in the **map frame** (a ROS map's `origin` x, y;
    /// `[0, 0]` for Moving AI, ASCII and array maps unless given), metres.
    ///
    /// Everything inside manoa-core (cells, [`GridMap::to_grid`], planners, the simulator)
    /// works in the map's own frame, whose origin is the lower-left corner. The map frame is
    /// applied at the boundaries only, where a user's coordinate comes in or goes out
    /// ([`GridMap::map_to_local`], [`GridMap::local_to_map`]).
    pub fn origin_m(&self) -> [f64; 2] {
        self.origin_m
    }

    /// Sets the map-frame origin (finite metres); the cells do not change.
    pub fn set_origin_m(&mut self, origin_m: [f64; 2]) -> Result<()> {
        for (k, v) in origin_m.iter().enumerate() {
            if !v.is_finite() {
                return Err(Error::param(
                    format!("origin[{k}]"),
                    v,
                    "must be a finite number (metres)",
                ));
            }
        }
        self.origin_m = origin_m;
        self.transposed = OnceLock::new();
        self.inflated.clear();
        Ok(())
    }

    /// A map-frame point → the map's own lower-left frame (metres).
    #[inline]
    pub fn map_to_local(&self, x: f64, y: f64) -> (f64, f64) {
        (x - self.origin_m[0], y - self.origin_m[1])
    }

    /// A point in the map's own lower-left frame → the map frame (metres).
    #[inline]
    pub fn local_to_map(&self, x: f64, y: f64) -> (f64, f64) {
        (x + self.origin_m[0], y + self.origin_m[1])
    }

    /// The map's extent in the map frame: `([x_min, x_max], [y_min, y_max])`, metres.
    pub fn bounds_m(&self) -> ([f64; 2], [f64; 2]) {
        let (w, h) = self.size_m();
        let [ox, oy] = self.origin_m;
        ([ox, ox + w], [oy, oy + h])
    }

    /// The map-frame extent as text for messages: `"[x_min, x_max] × [y_min, y_max] m"`.
    pub fn bounds_text(&self) -> String {
        let ([x0, x1], [y0, y1]) = self.bounds_m();
        let f = crate::error::fmt_num;
        format!("[{}, {}] × [{}, {}] m", f(x0), f(x1), f(y0), f(y1))
    }

    /// Stride of the padded storage (`width + 2`).
    #[inline]
    pub fn stride(&self) -> usize {
        self.width + 2
    }

    /// Index of cell `(i, j)` in the padded storage; `i, j ∈ −1..=width/height`.
    #[inline]
    pub fn padded_index(&self, i: i64, j: i64) -> usize {
        ((j + 1) as usize) * self.stride() + (i + 1) as usize
    }

    /// The padded storage: `(width + 2) × (height + 2)` flags, bottom row first, `true` = blocked.
    #[inline]
    pub fn padded(&self) -> &[bool] {
        &self.padded
    }

    /// Whether cell `(i, j)` is blocked; any cell outside the map is blocked.
    #[inline]
    pub fn is_blocked(&self, i: i64, j: i64) -> bool {
        if i < 0 || j < 0 || i >= self.width as i64 || j >= self.height as i64 {
            return true;
        }
        self.padded[self.padded_index(i, j)]
    }

    /// Whether cell `(i, j)` is inside the map and free.
    #[inline]
    pub fn is_free(&self, i: i64, j: i64) -> bool {
        !self.is_blocked(i, j)
    }

    /// Blocks or frees cell `(i, j)` (which must be inside the map).
    ///
    /// # Panics
    /// If `(i, j)` is outside the map (a programming error, not bad input).
    pub fn set_blocked(&mut self, i: usize, j: usize, blocked: bool) {
        assert!(
            i < self.width && j < self.height,
            "cell ({i}, {j}) outside the map"
        );
        let k = self.padded_index(i as i64, j as i64);
        self.padded[k] = blocked;
        self.distance = OnceLock::new();
        self.bits = OnceLock::new();
        self.mesh = OnceLock::new();
        self.transposed = OnceLock::new();
        self.components = OnceLock::new();
        self.inflated.clear();
    }

    /// Number of blocked cells inside the map.
    pub fn blocked_count(&self) -> usize {
        (0..self.height)
            .map(|j| {
                let row = (j + 1) * self.stride() + 1;
                self.padded[row..row + self.width]
                    .iter()
                    .filter(|&&b| b)
                    .count()
            })
            .sum()
    }

    /// Fraction of blocked cells (obstacle coverage), in `[0, 1]`.
    pub fn coverage(&self) -> f64 {
        self.blocked_count() as f64 / (self.width * self.height) as f64
    }

    /// Centre of cell `(i, j)` in world metres.
    #[inline]
    pub fn cell_centre(&self, i: usize, j: usize) -> (f64, f64) {
        (
            (i as f64 + 0.5) * self.resolution_m,
            (j as f64 + 0.5) * self.resolution_m,
        )
    }

    /// The cell containing the world point `(x, y)`, or `None` outside the map (or for NaN).
    /// Points on a shared edge belong to the cell above / to the right; the map's top and
    /// right borders belong to the last row / column.
    pub fn world_to_cell(&self, x: f64, y: f64) -> Option<Cell> {
        let (gx, gy) = self.to_grid(x, y);
        if !(gx >= 0.0 && gy >= 0.0 && gx <= self.width as f64 && gy <= self.height as f64) {
            return None;
        }
        let i = (gx.floor() as usize).min(self.width - 1);
        let j = (gy.floor() as usize).min(self.height - 1);
        Some((i, j))
    }

    /// World metres → grid units (cell side = 1).
    #[inline]
    pub fn to_grid(&self, x: f64, y: f64) -> (f64, f64) {
        (x / self.resolution_m, y / self.resolution_m)
    }

    /// Grid units → world metres.
    #[inline]
    pub fn to_world(&self, gx: f64, gy: f64) -> (f64, f64) {
        (gx * self.resolution_m, gy * self.resolution_m)
    }

    /// Whether the world point lies inside the map (borders included).
    pub fn contains_world(&self, x: f64, y: f64) -> bool {
        self.world_to_cell(x, y).is_some()
    }

    /// Row counted from the top (Moving AI's `y`) of row `j` counted from the bottom.
    #[inline]
    pub fn row_from_top(&self, j: usize) -> usize {
        self.height - 1 - j
    }

    /// The paper's grid serial number of cell `(i, j)`: cells numbered row by row from the
    /// top-left, starting at 0 (`serial = row_from_top · width + i`), as the GA grid planners
    /// the paper builds on number them.
    #[inline]
    pub fn serial(&self, i: usize, j: usize) -> usize {
        self.row_from_top(j) * self.width + i
    }

    /// The rows of the map as text, **top row first** (`.` free, `@` blocked).
    pub fn to_ascii_rows(&self) -> Vec<String> {
        (0..self.height)
            .rev()
            .map(|j| {
                (0..self.width)
                    .map(|i| {
                        if self.is_blocked(i as i64, j as i64) {
                            '@'
                        } else {
                            '.'
                        }
                    })
                    .collect()
            })
            .collect()
    }

    /// Row-major blocked flags, **top row first** (the layout of an image or a numpy array
    /// of shape `(height, width)`).
    pub fn to_top_first_flags(&self) -> Vec<bool> {
        let mut out = Vec::with_capacity(self.width * self.height);
        for j in (0..self.height).rev() {
            for i in 0..self.width {
                out.push(self.is_blocked(i as i64, j as i64));
            }
        }
        out
    }

    /// A map from row-major blocked flags, **top row first** (`flags.len() == width·height`).
    pub fn from_top_first_flags(
        width: usize,
        height: usize,
        resolution_m: f64,
        flags: &[bool],
    ) -> Result<Self> {
        limits::check_cells("array", width, height)?;
        if flags.len() != width * height {
            return Err(Error::param(
                "array",
                flags.len(),
                format!("expected {width}×{height} = {} cells", width * height),
            ));
        }
        GridMap::from_fn(width, height, resolution_m, |i, j| {
            flags[(height - 1 - j) * width + i]
        })
    }

    /// The blocked cells packed into bits by rows and columns, built once on first use.
    pub fn bit_grid(&self) -> &BitGrid {
        self.bits.get_or_init(|| BitGrid::new(self))
    }

    /// The free cells' connected components, built once on first use: per cell (row-major from
    /// the bottom) a label shared by the cells joined by steps between free cells sharing a side
    /// ([`super::inflated::NOT_FREE`] for a blocked cell). A path that does not squeeze between
    /// two blocked cells meeting at a corner — and the 8-connected search without corner
    /// cutting — reaches exactly the cells of its start's component.
    pub(crate) fn components(&self) -> &[u32] {
        self.components
            .get_or_init(|| super::inflated::label_components(self))
    }

    /// The free space as a mesh of rectangles ([`RectMesh`]), built once on first use.
    pub fn rect_mesh(&self) -> &RectMesh {
        self.mesh.get_or_init(|| RectMesh::new(self))
    }

    /// This map with rows and columns swapped, built once on first use (with caches of its own):
    /// cell `(i, j)` of the copy is cell `(j, i)` of this map, and its origin is `[oy, ox]`, so a
    /// point `(x, y)` here is the point `(y, x)` there, in grid units and in the map frame alike.
    /// The any-angle mesh searches run a mostly vertical query on it (`along_query`): the row
    /// mesh of the copy is this map's mesh of columns.
    ///
    /// ```
    /// use manoa_core::GridMap;
    /// let m = GridMap::from_ascii(&["..#", "...",]).unwrap();
    /// let t = m.transposed();
    /// assert_eq!((t.width(), t.height()), (2, 3));
    /// assert!(t.is_blocked(1, 2) && m.is_blocked(2, 1));
    /// assert!(!t.is_blocked(0, 2));
    /// ```
    pub fn transposed(&self) -> &GridMap {
        self.transposed.get_or_init(|| {
            let mut t = GridMap::from_fn(self.height, self.width, self.resolution_m, |i, j| {
                self.is_blocked(j as i64, i as i64)
            })
            .expect("the transpose of a valid map is valid");
            t.origin_m = [self.origin_m[1], self.origin_m[0]];
            // (the distance field, when this map has one, transposed: the same values,
            // without the transform's passes)
            if let Some(field) = self.distance.get() {
                let _ = t.distance.set(field.transposed_for(&t));
            }
            Box::new(t)
        })
    }

    /// The Euclidean distance field of this map, computed once on first use.
    pub fn distance_field(&self) -> &DistanceField {
        self.distance.get_or_init(|| DistanceField::compute(self))
    }

    /// Clearance of a world point: its distance in metres to the nearest blocked cell or to
    /// the map border (0 inside an obstacle or outside the map).
    pub fn clearance_m(&self, x: f64, y: f64) -> f64 {
        let (gx, gy) = self.to_grid(x, y);
        self.distance_field().clearance(self, gx, gy) * self.resolution_m
    }

    /// `min(clearance_m(x, y), cap_m)`, exact: one look-up when the point is farther than
    /// `cap_m` from every obstacle, else a scan of the cells within `cap_m` only (the exact
    /// [`GridMap::clearance_m`] scans every cell within the clearance itself).
    pub fn clearance_capped_m(&self, x: f64, y: f64, cap_m: f64) -> f64 {
        let (gx, gy) = self.to_grid(x, y);
        let cap = (cap_m / self.resolution_m).max(0.0);
        self.distance_field().clearance_capped(self, gx, gy, cap) * self.resolution_m
    }

    /// A copy in which every cell whose centre lies closer than `radius_m` to a blocked cell
    /// or the border is blocked (the configuration space of a disc robot of that radius, on
    /// cell centres). `radius_m = 0` returns an identical map; the origin is kept.
    ///
    /// Linear in the cells (plus a small scan for the few cells whose answer the distance
    /// transform alone leaves open): the transform gives each centre's distance `d` to the
    /// nearest blocked cell **centre**, and the nearest blocked **square** is then within
    /// `[d − √2/2, d − 1/2]`; only centres with `r` inside that band are checked exactly.
    pub fn inflate(&self, radius_m: f64) -> Result<GridMap> {
        if !(radius_m.is_finite() && radius_m >= 0.0) {
            return Err(Error::param(
                "radius",
                radius_m,
                "must be a finite number ≥ 0 (metres)",
            ));
        }
        self.inflate_grid(radius_m / self.resolution_m)
    }

    /// [`GridMap::inflate`] by `r` grid units, cached on the map (the last two radii): what the
    /// cell-centre planners (`astar`, `theta`, `shortcut`) search when a clearance is asked for.
    /// Editing the map ([`GridMap::set_blocked`]) forgets the copies.
    pub(crate) fn inflated(&self, r: f64) -> Result<std::sync::Arc<ClearSpace>> {
        self.inflated.get_or_build(r, || self.inflate_grid(r))
    }

    fn inflate_grid(&self, r: f64) -> Result<GridMap> {
        if !(r.is_finite() && r >= 0.0) {
            return Err(Error::param(
                "radius",
                r * self.resolution_m,
                "must be a finite number ≥ 0 (metres)",
            ));
        }
        // the distance field and the copy scale with the cells: the limit in force now
        limits::check_cells("map", self.width, self.height)?;
        let field = self.distance_field();
        // a copy of the cells only (cloning the map would copy its distance field too)
        let mut out = GridMap {
            padded: self.padded.clone(),
            distance: OnceLock::new(),
            bits: OnceLock::new(),
            mesh: OnceLock::new(),
            transposed: OnceLock::new(),
            components: OnceLock::new(),
            inflated: InflatedCache::default(),
            ..*self
        };
        const EPS: f64 = 1e-9;
        for j in 0..self.height {
            let row = (j + 1) * self.stride() + 1;
            for i in 0..self.width {
                if self.padded[row + i] {
                    continue;
                }
                let d = field.centre_distance(i, j);
                let blocked = if d - 0.5 < r - EPS {
                    true
                } else if d - std::f64::consts::FRAC_1_SQRT_2 >= r + EPS {
                    false
                } else {
                    // capped a little above r: the scan then surely covers squares at exactly r
                    let (cx, cy) = (i as f64 + 0.5, j as f64 + 0.5);
                    field.clearance_capped(self, cx, cy, r + 1e-6) < r
                };
                out.padded[row + i] = blocked;
            }
        }
        Ok(out)
    }

    /// The inflation of [`GridMap::inflate`] by the direct definition: every free centre's
    /// exact clearance compared with the radius (quadratic in the radius; for tests).
    #[doc(hidden)]
    pub fn inflate_reference(&self, radius_m: f64) -> Result<GridMap> {
        let r = radius_m / self.resolution_m;
        let field = self.distance_field();
        let mut out = GridMap::from_fn(self.width, self.height, self.resolution_m, |i, j| {
            self.is_blocked(i as i64, j as i64)
                || field.clearance(self, i as f64 + 0.5, j as f64 + 0.5) < r
        })?;
        out.origin_m = self.origin_m;
        Ok(out)
    }
}

impl super::cells::Cells for GridMap {
    #[inline]
    fn width(&self) -> usize {
        self.width
    }
    #[inline]
    fn height(&self) -> usize {
        self.height
    }
    #[inline]
    fn padded(&self) -> &[bool] {
        &self.padded
    }
}
