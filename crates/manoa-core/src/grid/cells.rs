//! The occupancy cells that a map's derived structures are built from: the bit-packed copy
//! ([`super::bits`]), the distance field ([`super::distance`]) and the rectangle mesh
//! ([`super::mesh`]) read a map through this trait, so that the map can cache them without the
//! modules importing each other ([`super::GridMap`] implements it).

/// A grid of cells stored with a one-cell blocked border: `(width + 2) × (height + 2)` flags,
/// bottom row first, `true` = blocked.
pub trait Cells {
    /// Cells per row.
    fn width(&self) -> usize;
    /// Rows.
    fn height(&self) -> usize;
    /// The padded storage (see the trait docs).
    fn padded(&self) -> &[bool];
    /// Flags per padded row: `width + 2`.
    #[inline]
    fn stride(&self) -> usize {
        self.width() + 2
    }
    /// Index of cell `(i, j)` in the padded storage; `i, j ∈ −1..=width/height`.
    #[inline]
    fn padded_index(&self, i: i64, j: i64) -> usize {
        ((j + 1) as usize) * self.stride() + (i + 1) as usize
    }
    /// Whether cell `(i, j)` is blocked; any cell outside the grid is blocked.
    #[inline]
    fn is_blocked(&self, i: i64, j: i64) -> bool {
        if i < 0 || j < 0 || i >= self.width() as i64 || j >= self.height() as i64 {
            return true;
        }
        self.padded()[self.padded_index(i, j)]
    }
}
