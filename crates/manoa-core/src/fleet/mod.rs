//! Fleets that share space: prioritized planning in space–time and the execution of its timed
//! plans (see `docs/paper-notes.md`, "Prioritized planning").
//!
//! - [`lattice`]: the planning lattice over the map (points, moves, static distances);
//! - [`reservation`]: timed paths as moving discs, safe intervals and move checks;
//! - [`sipp`]: safe-interval path planning of one robot;
//! - [`schedule`]: the priority order, start reservation and re-scheduling;
//! - [`execute`]: following the timed plans in the simulator — the order of passage they
//!   imply, hold points and speeds.

pub mod execute;
pub mod lattice;
pub mod reservation;
pub mod schedule;
pub mod sipp;
