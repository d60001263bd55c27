//! manoa-core: the robotics domain of manoa.
//!
//! # Coordinate convention (written once, used everywhere)
//!
//! World frame: x to the right, y up, metres, origin at the lower-left corner of the map
//! (ROS REP 103 style). Cell `(i, j)` is column `i`, row `j` counted **from the bottom**; it covers
//! `[i, i+1]·res × [j, j+1]·res` and its centre is `((i + 0.5)·res, (j + 0.5)·res)`. A Moving AI
//! cell (column `c`, row `r` counted from the top) is cell `(c, H − 1 − r)`, with its centre at
//! `(c + 0.5, H − r − 0.5)` at 1 m resolution. Everything outside the map is blocked.
//!
//! Geometry runs in *grid units* (one cell = 1), where cell centres lie on the half grid and
//! corners on the integer grid; [`grid::GridMap`] converts between metres and grid units.
#![deny(missing_docs)]

mod csr;
pub mod error;
pub mod fleet;
pub mod geom;
pub mod global;
pub mod grid;
pub mod limits;
pub mod local;
pub mod path;
pub mod sim;

pub use error::{Error, Result};
pub use grid::GridMap;
pub use manoa_optim::{Rng, derive_seed, rng_from_seed};
