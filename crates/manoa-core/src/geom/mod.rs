//! Exact geometry on grid maps under the no-squeezing rule.
//!
//! Everything here works in **grid units** (cell side 1, origin at the lower-left corner of the
//! map; world metres = grid units × resolution). Let *U* be the union of the closed free cells.
//! A segment is valid when it stays in *U* and never squeezes: it may not pass between two
//! blocked cells that touch only at a corner, nor run along a grid edge with blocked cells on
//! both sides (see [`segment_valid`] for the exact rule). Grazing one obstacle is allowed;
//! a safety distance is a separate, explicit parameter ([`segment_clear`]).
//!
//! ```
//! use manoa_core::{GridMap, geom};
//! // Two blocked cells touching at the corner (1, 1): a diagonal pinch.
//! let m = GridMap::from_ascii(&["#.", ".#"]).unwrap();
//! assert!(!geom::segment_valid(&m, (0.5, 0.5), (1.5, 1.5))); // squeezes through the pinch
//! let g = GridMap::from_ascii(&["..", ".#"]).unwrap();
//! assert!(geom::segment_valid(&g, (0.5, 0.5), (1.5, 1.5))); // grazes one corner: fine
//! ```

mod clearance;
mod polyline;
pub mod round;
mod sector;
mod segment;

pub use clearance::{point_clear, segment_clear, segment_clear_rects};
pub use polyline::{polyline_clear, polyline_clear_rects, polyline_length, polyline_valid};
pub use sector::{bend_ok, sector_ok};
pub use segment::{
    is_half_grid, point_in_free_space, segment_valid, segment_valid_general,
    segment_valid_half_grid,
};

/// A point in grid units `(x, y)`.
pub type Point = (f64, f64);

/// The Euclidean distance of two points (`sqrt(dx² + dy²)`, not `hypot`: the any-angle searches
/// call it in their inner loops, where `hypot` cost a third of the time).
///
/// ```
/// assert_eq!(manoa_core::geom::point_dist((0.0, 0.0), (3.0, 4.0)), 5.0);
/// ```
#[inline]
pub fn point_dist(a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    (dx * dx + dy * dy).sqrt()
}
