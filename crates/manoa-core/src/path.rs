//! Paths (polylines in world metres) and their metrics.
//!
//! Metric definitions (shared by the global and the local planners):
//! - **length**: the sum of the segment lengths, metres;
//! - **nodes**: the number of points;
//! - **turns**: the number of interior nodes where the heading changes by more than
//!   [`TURN_EPS_RAD`] (repeated points are skipped);
//! - **total turning**: the sum of the absolute heading changes at the interior nodes, radians;
//! - **smoothness**: total turning divided by length, "total absolute heading change per
//!   metre" (rad/m; 0 for a straight path, smaller is smoother; 0 for a path of length 0).

use crate::geom::{self, Point};
use crate::grid::GridMap;

/// Heading changes at or below this angle (radians) do not count as turns.
pub const TURN_EPS_RAD: f64 = 1e-9;

/// A path: a polyline of world points in metres, start first, goal last.
///
/// ```
/// use manoa_core::path::Path;
/// let p = Path::new(vec![(0.0, 0.0), (3.0, 0.0), (3.0, 4.0)]);
/// assert_eq!(p.length(), 7.0);
/// assert_eq!((p.nodes(), p.turns()), (3, 1));
/// assert!((p.total_turning_rad() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// assert!((p.smoothness() - std::f64::consts::FRAC_PI_2 / 7.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Path {
    /// The points, world metres.
    pub points: Vec<Point>,
}

impl Path {
    /// A path through `points` (world metres).
    pub fn new(points: Vec<Point>) -> Self {
        Path { points }
    }

    /// Whether the path has no points.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Length in metres.
    pub fn length(&self) -> f64 {
        self.points
            .windows(2)
            .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
            .fold(0.0, |a, b| a + b) // (`sum` of nothing is −0.0)
    }

    /// Number of points.
    pub fn nodes(&self) -> usize {
        self.points.len()
    }

    /// Absolute heading changes (radians) at the interior nodes, repeated points skipped.
    fn heading_changes(&self) -> impl Iterator<Item = f64> + '_ {
        let mut dirs = self
            .points
            .windows(2)
            .map(|w| (w[1].0 - w[0].0, w[1].1 - w[0].1))
            .filter(|d| d.0 != 0.0 || d.1 != 0.0)
            .peekable();
        std::iter::from_fn(move || {
            let a = dirs.next()?;
            let b = *dirs.peek()?;
            let cross = a.0 * b.1 - a.1 * b.0;
            let dot = a.0 * b.0 + a.1 * b.1;
            Some(cross.atan2(dot).abs())
        })
    }

    /// Number of interior nodes where the heading changes by more than [`TURN_EPS_RAD`].
    pub fn turns(&self) -> usize {
        self.heading_changes().filter(|&a| a > TURN_EPS_RAD).count()
    }

    /// Total absolute heading change along the path, radians.
    pub fn total_turning_rad(&self) -> f64 {
        self.heading_changes().fold(0.0, |a, b| a + b)
    }

    /// Smoothness: total absolute heading change per metre (rad/m); 0 for length 0.
    pub fn smoothness(&self) -> f64 {
        let len = self.length();
        if len > 0.0 {
            self.total_turning_rad() / len
        } else {
            0.0
        }
    }

    /// Whether the path is valid on `map` under the no-squeezing rule, keeping `clearance_m`
    /// metres from every obstacle and the border (0 = pure geometry). See
    /// [`geom::polyline_clear`]. An empty path is invalid.
    ///
    /// ```
    /// use manoa_core::{GridMap, path::Path};
    /// let m = GridMap::from_ascii(&["...", ".#.", "..."]).unwrap();
    /// let p = Path::new(vec![(0.5, 0.5), (0.5, 2.5), (2.5, 2.5)]);
    /// assert!(p.is_valid(&m, 0.0) && p.is_valid(&m, 0.5) && !p.is_valid(&m, 0.6));
    /// ```
    pub fn is_valid(&self, map: &GridMap, clearance_m: f64) -> bool {
        let pts = self.to_grid(map);
        geom::polyline_clear(map, &pts, clearance_m / map.resolution_m())
    }

    /// The points in grid units of `map`.
    pub fn to_grid(&self, map: &GridMap) -> Vec<Point> {
        self.points
            .iter()
            .map(|&(x, y)| map.to_grid(x, y))
            .collect()
    }

    /// A path from points in grid units of `map`.
    pub fn from_grid(map: &GridMap, pts: &[Point]) -> Path {
        Path::new(pts.iter().map(|&(x, y)| map.to_world(x, y)).collect())
    }
}
