//! Grid maps: the occupancy grid, its file formats, random maps and the distance field.

pub mod bits;
pub mod cells;
pub mod distance;
pub mod generate;
pub mod io;
mod map;
pub mod mesh;

pub use distance::DistanceField;
pub use map::{Cell, GridMap};
