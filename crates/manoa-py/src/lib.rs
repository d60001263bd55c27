//! `manoa._native`: the PyO3 bindings of manoa. Conversions and error mapping only; all logic
//! lives in `manoa-core` and `manoa-optim`.
#![deny(missing_docs)]
#![allow(unsafe_code)] // pyo3's macros expand to unsafe blocks

use pyo3::prelude::*;

mod errors;
mod map;
mod optim;
mod planning;
mod records;
mod scen;
mod sim;

/// Derives a trial seed from a master seed and names (see `manoa_optim::derive_seed`).
#[pyfunction]
fn derive_seed(master: u64, names: Vec<String>) -> u64 {
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    manoa_optim::derive_seed(master, &refs)
}

/// The native module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("__git_revision__", env!("MANOA_GIT_REVISION"))?;
    m.add_function(wrap_pyfunction!(derive_seed, m)?)?;
    errors::register(m)?;
    m.add_class::<map::PyGridMap>()?;
    m.add_function(wrap_pyfunction!(scen::load_scen, m)?)?;
    m.add_function(wrap_pyfunction!(planning::plan, m)?)?;
    m.add_function(wrap_pyfunction!(planning::planner_names, m)?)?;
    m.add_function(wrap_pyfunction!(planning::convex_corners, m)?)?;
    m.add_function(wrap_pyfunction!(planning::segment_valid, m)?)?;
    m.add_function(wrap_pyfunction!(planning::visibility_edges, m)?)?;
    m.add_function(wrap_pyfunction!(scen::random_query, m)?)?;
    m.add_function(wrap_pyfunction!(optim::minimize, m)?)?;
    m.add_function(wrap_pyfunction!(optim::test_function_value, m)?)?;
    m.add_function(wrap_pyfunction!(optim::algorithm_names, m)?)?;
    m.add_function(wrap_pyfunction!(optim::function_names, m)?)?;
    m.add_class::<optim::PyTestFunction>()?;
    m.add_function(wrap_pyfunction!(sim::scenario_check, m)?)?;
    m.add_function(wrap_pyfunction!(sim::scenario_generated_map, m)?)?;
    m.add_function(wrap_pyfunction!(sim::scenario_build_check, m)?)?;
    m.add_function(wrap_pyfunction!(sim::simulate_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(sim::verify_trace, m)?)?;
    m.add_function(wrap_pyfunction!(sim::bench_dwa_step, m)?)?;
    Ok(())
}
