//! The optimizers, one file each. Every file starts with its source, the equations it
//! implements and its deviations from the source.

pub mod fho;
pub mod hho;
pub mod noa;
pub mod random_search;
pub mod so;
mod util;
pub mod woabat;
