//! The Rust scenes of the paper's Experiments 2–4, kept for the calibration and survey examples
//! (`table3_calibrate`, `table3_variants`, `table4_rate`, `table4_survey`, `fig6_survey`).
//!
//! The experiments themselves are suite files now (`python/manoa/experiments/suites/*.yaml`,
//! run through the scenario schema like any user's suite): these modules left the core
//! simulator, and `tests/test_builtin_suites.py` checks that the suite files give these
//! scenes' rows.

#![allow(dead_code)]

pub mod fig6;
pub mod table3;
pub mod table4;
