//! `plan()` for Python: a planner by name with options, run with the GIL released.

use std::time::Instant;

use manoa_core::global::{
    OptionValue, PlanRequest, PlanStatus, PlannerOptions, plan_in_map_frame, planner_with_options,
};
use manoa_core::rng_from_seed;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict};

use crate::errors::{ParameterError, to_pyerr};
use crate::map::PyGridMap;

/// Plans a path (start, goal and path in the map frame); returns a dict (see
/// ``manoa.planning.Plan`` for the keys).
#[pyfunction]
#[pyo3(signature = (map, start, goal, planner = "astar", seed = 0, clearance = 0.0, options = None))]
#[allow(clippy::too_many_arguments)]
pub fn plan<'py>(
    py: Python<'py>,
    map: &PyGridMap,
    start: (f64, f64),
    goal: (f64, f64),
    planner: &str,
    seed: u64,
    clearance: f64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut opts = PlannerOptions::new();
    if let Some(d) = options {
        for (k, v) in d.iter() {
            let name: String = k.extract()?;
            if v.is_instance_of::<PyBool>() {
                opts.set(&name, OptionValue::Bool(v.extract()?));
            } else if let Ok(x) = v.extract::<f64>() {
                opts.set(&name, OptionValue::F64(x));
            } else {
                return Err(ParameterError::new_err(format!(
                    "{name} = {v}: expected a number or a bool"
                )));
            }
        }
    }
    let p = planner_with_options(planner, &opts).map_err(to_pyerr)?;
    let m = map.inner.clone();
    let req = PlanRequest::new(start, goal, clearance);
    let t0 = Instant::now();
    let result = py.detach(|| {
        let mut rng = rng_from_seed(seed);
        plan_in_map_frame(p.as_ref(), &m, &req, &mut rng)
    });
    let wall_ms = t0.elapsed().as_secs_f64() * 1e3;
    let plan = result.map_err(to_pyerr)?;
    let d = PyDict::new(py);
    d.set_item("planner", p.name())?;
    let ok = plan.status == PlanStatus::Ok;
    d.set_item("status", if ok { "ok" } else { "no_path" })?;
    d.set_item("path", plan.path.points.clone())?;
    d.set_item("length_m", if ok { Some(plan.length_m) } else { None })?;
    d.set_item("nodes", plan.path.nodes())?;
    d.set_item("turns", plan.path.turns())?;
    d.set_item(
        "smoothness",
        if ok {
            Some(plan.path.smoothness())
        } else {
            None
        },
    )?;
    d.set_item("wall_ms", wall_ms)?;
    d.set_item("seed", seed)?;
    d.set_item("evaluations", plan.evaluations)?;
    d.set_item("expansions", plan.expansions)?;
    d.set_item("exact", plan.exact)?;
    d.set_item("searches", plan.searches)?;
    d.set_item("repairs", plan.repairs)?;
    if plan.coarse_factor > 0 || plan.fallback {
        d.set_item("coarse_factor", plan.coarse_factor)?;
        d.set_item("fallback", plan.fallback)?;
    }
    if !plan.convergence.is_empty() {
        let conv: Vec<(f64, f64)> = plan
            .convergence
            .iter()
            .map(|&(fes, cost)| (fes as f64, cost))
            .collect();
        d.set_item("convergence", conv)?;
    }
    Ok(d)
}

/// The names of the registered global planners.
#[pyfunction]
pub fn planner_names() -> Vec<String> {
    manoa_core::global::registry::PlannerRegistry::default()
        .names()
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// The convex obstacle corners of ``map`` in map-frame metres (the nodes of the exact visibility graph).
#[pyfunction]
pub fn convex_corners(map: &PyGridMap) -> Vec<(f64, f64)> {
    let m = &map.inner;
    manoa_core::global::convex_corners(m)
        .iter()
        .map(|c| {
            let (x, y) = m.to_world(c.at.0, c.at.1);
            m.local_to_map(x, y)
        })
        .collect()
}

/// A map-frame point in grid units.
fn grid_of(m: &manoa_core::GridMap, p: (f64, f64)) -> (f64, f64) {
    let (x, y) = m.map_to_local(p.0, p.1);
    m.to_grid(x, y)
}

/// Whether the segment between two map-frame points is valid under the no-squeezing rule and
/// keeps ``clearance`` metres from every obstacle.
#[pyfunction]
#[pyo3(signature = (map, p, q, clearance = 0.0))]
pub fn segment_valid(map: &PyGridMap, p: (f64, f64), q: (f64, f64), clearance: f64) -> bool {
    let m = &map.inner;
    let (a, b) = (grid_of(m, p), grid_of(m, q));
    manoa_core::geom::segment_clear(m, a, b, clearance / m.resolution_m())
}

/// All index pairs ``(a, b)``, ``a < b``, of ``points`` (map-frame metres) joined by a valid segment:
/// the full visibility graph (O(n²) segment tests; for benchmarks against graph libraries).
#[pyfunction]
pub fn visibility_edges(
    py: Python<'_>,
    map: &PyGridMap,
    points: Vec<(f64, f64)>,
) -> Vec<(usize, usize)> {
    let m = map.inner.clone();
    py.detach(|| {
        let g: Vec<(f64, f64)> = points.iter().map(|&p| grid_of(&m, p)).collect();
        let mut out = Vec::new();
        for a in 0..g.len() {
            for b in a + 1..g.len() {
                if manoa_core::geom::segment_valid(&m, g[a], g[b]) {
                    out.push((a, b));
                }
            }
        }
        out
    })
}
