//! Moving AI scenario rows and random queries for Python.

use std::path::PathBuf;

use manoa_core::grid::generate;
use manoa_core::grid::io;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{ParameterError, to_pyerr};
use crate::map::PyGridMap;

/// The rows of a Moving AI ``.scen`` file as dicts (``start``/``goal`` as world cell centres in metres).
#[pyfunction]
pub fn load_scen<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let rows = py.detach(|| io::load_scen(&path)).map_err(to_pyerr)?;
    rows.iter()
        .map(|r| {
            let d = PyDict::new(py);
            d.set_item("bucket", r.bucket)?;
            d.set_item("map", &r.map)?;
            d.set_item("width", r.width)?;
            d.set_item("height", r.height)?;
            d.set_item("start", r.start_world())?;
            d.set_item("goal", r.goal_world())?;
            d.set_item("optimal_length", r.optimal_length)?;
            d.set_item("line", r.line)?;
            Ok(d)
        })
        .collect()
}

/// A seeded random query: ``(start, goal)`` cell centres in map-frame metres, at least
/// ``min_distance`` metres apart.
#[pyfunction]
pub fn random_query(
    map: &PyGridMap,
    seed: u64,
    min_distance: f64,
) -> PyResult<((f64, f64), (f64, f64))> {
    let m = &map.inner;
    let res = m.resolution_m();
    match generate::random_query(m, seed, min_distance / res) {
        Some((a, b)) => {
            let centre = |(i, j)| {
                let (x, y) = m.cell_centre(i, j);
                m.local_to_map(x, y)
            };
            Ok((centre(a), centre(b)))
        }
        None => Err(ParameterError::new_err(format!(
            "min_distance = {min_distance}: no two free cells that far apart were found"
        ))),
    }
}
