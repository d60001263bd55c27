//! Grid maps: the occupancy grid, its file formats, random maps and the distance field.

pub mod bits;
pub mod cells;
pub mod distance;
pub mod generate;
mod inflated;
pub mod io;
mod map;
pub mod mesh;
pub mod rect_index;

pub use distance::{DistanceField, NearBits};
pub(crate) use inflated::{ClearSpace, NOT_FREE};
pub use map::{Cell, GridMap};
