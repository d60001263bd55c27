//! The simulator for Python: scenarios (JSON, converted from YAML by ``manoa.scenario``),
//! episodes, the trace verifier and a control-step timer for the benchmark.
//! Every run releases the GIL.

use std::time::Instant;

use manoa_core::GridMap;
use manoa_core::local::{ObstacleView, PlannerKind, StepBench};
use manoa_core::sim::scenario::run_scenario;
use manoa_core::sim::{Scenario, Trace, verify};
use pyo3::prelude::*;

use crate::errors::{ParameterError, to_pyerr};
use crate::map::PyGridMap;
use crate::records::to_python;

/// Parses and validates a scenario given as JSON; raises ``manoa.Error`` (the message names the
/// key path, or the JSON line for a structural error) on bad input.
#[pyfunction]
pub fn scenario_check(json: &str) -> PyResult<()> {
    Scenario::from_json(json).map(|_| ()).map_err(to_pyerr)
}

/// The generated map of a scenario (``None`` when its ``map`` is a file path).
#[pyfunction]
pub fn scenario_generated_map(py: Python<'_>, json: &str) -> PyResult<Option<PyGridMap>> {
    let s = Scenario::from_json(json).map_err(to_pyerr)?;
    let m = py.detach(|| s.generated_map()).map_err(to_pyerr)?;
    Ok(m.map(PyGridMap::new))
}

/// Builds the scenario's world on ``map`` (or its generated map) and discards it: checks the
/// starts and goals against the map and spawns the obstacles (``obstacles.count`` too large for
/// the free space is an error here).
#[pyfunction]
#[pyo3(signature = (json, map = None))]
pub fn scenario_build_check(py: Python<'_>, json: &str, map: Option<&PyGridMap>) -> PyResult<()> {
    let s = Scenario::from_json(json).map_err(to_pyerr)?;
    let given: Option<GridMap> = map.map(|m| (*m.inner).clone());
    py.detach(|| {
        let m = match given {
            Some(m) => m,
            None => s.generated_map()?.ok_or_else(|| {
                manoa_core::Error::param(
                    "map",
                    "(a file)",
                    "the map file must be loaded by the caller",
                )
            })?,
        };
        s.build_world(&m).map(|_| ())
    })
    .map_err(to_pyerr)
}

/// Runs a scenario on ``map`` (required when the scenario's ``map`` is a file; a generated map
/// is built here). Returns ``(outcome, trace lines or None)``, the outcome a dict (the fields of
/// ``manoa_core::sim::EpisodeOutcome``; a value that does not exist, ``None``).
#[pyfunction]
#[pyo3(signature = (json, map = None, trace = false))]
pub fn simulate_scenario<'py>(
    py: Python<'py>,
    json: &str,
    map: Option<&PyGridMap>,
    trace: bool,
) -> PyResult<(Bound<'py, PyAny>, Option<Vec<String>>)> {
    let s = Scenario::from_json(json).map_err(to_pyerr)?;
    let given: Option<GridMap> = map.map(|m| (*m.inner).clone());
    let (out, lines) = py
        .detach(|| {
            let m = match given {
                Some(m) => m,
                None => match s.generated_map()? {
                    Some(m) => m,
                    None => {
                        return Err(manoa_core::Error::param(
                            "map",
                            "(a file)",
                            "the map file must be loaded by the caller",
                        ));
                    }
                },
            };
            run_scenario(&s, &m, trace)
        })
        .map_err(to_pyerr)?;
    Ok((to_python(py, &out)?, lines))
}

/// The Rust verifier's verdict on a trace (JSON lines), as a dict: per robot the first
/// colliding step, the path length and whether the goal was reached.
#[pyfunction]
pub fn verify_trace<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    let text = text.to_string();
    let v = py
        .detach(|| Trace::parse(&text).and_then(|t| verify(&t)))
        .map_err(to_pyerr)?;
    to_python(py, &v)
}

/// Times ``steps`` control steps of one planner on the benchmark scene: a 22 m open map, the
/// robot (radius 0.5 m) at (1.5, 1.5) heading π/4 at 0.4 m/s toward (20, 20), among the given
/// disc obstacles ``(x, y, vx, vy, radius)``. ``matched``: PythonRobotics' window (v ∈ [0, 1]
/// by 0.01 m/s, ω ∈ ±40°/s by 1°/s, 3 s at 0.1 s); else the defaults. Returns
/// ``(rollouts, poses per rollout, seconds per step)`` (wall time with the GIL released, one
/// thread).
#[pyfunction]
#[pyo3(signature = (planner, obstacles, matched = true, steps = 10))]
pub fn bench_dwa_step(
    py: Python<'_>,
    planner: &str,
    obstacles: Vec<(f64, f64, f64, f64, f64)>,
    matched: bool,
    steps: usize,
) -> PyResult<(usize, usize, f64)> {
    let kind = PlannerKind::parse(planner).ok_or_else(|| {
        ParameterError::new_err(format!(
            "planner = {planner:?}: expected \"DWA\" or \"IDWA\""
        ))
    })?;
    let obs: Vec<ObstacleView> = obstacles
        .iter()
        .map(|&(x_m, y_m, vx_mps, vy_mps, radius_m)| ObstacleView {
            x_m,
            y_m,
            vx_mps,
            vy_mps,
            radius_m,
        })
        .collect();
    let mut sb = StepBench::new(kind, matched, obs).map_err(to_pyerr)?;
    let steps = steps.max(1);
    Ok(py.detach(|| {
        sb.step();
        let t0 = Instant::now();
        for _ in 0..steps {
            sb.step();
        }
        let per = t0.elapsed().as_secs_f64() / steps as f64;
        let (rollouts, poses) = sb.poses();
        (rollouts, poses, per)
    }))
}
