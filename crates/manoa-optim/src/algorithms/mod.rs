//! The optimizers, one file each. Every file starts with its source, the equations it
//! implements and its deviations from the source.

pub mod noa;
pub mod random_search;
mod util;
