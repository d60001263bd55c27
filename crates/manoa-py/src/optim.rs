//! `manoa-optim` for Python: `minimize` on a Python callable or a built-in test function,
//! the test functions themselves, and the registry's names.
//!
//! Built-in functions run entirely in Rust with the GIL released. A Python callable is
//! called back with the GIL held ([`PyProblem`]); an exception it raises is stored, aborts
//! the run through [`EvalError`] and is re-raised unchanged.

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

use manoa_optim::functions::{self, TestFunction};
use manoa_optim::{
    Bounds, EvalError, Evaluation, OptimError, Problem, Run, StopReason, Termination, UniformInit,
    registry,
};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyString};

use crate::errors::ParameterError;

/// Maps an optimizer error onto `ParameterError`, prefixed with the argument it concerns.
fn param_err(argument: &str, e: OptimError) -> PyErr {
    ParameterError::new_err(format!("{argument}: {e}"))
}

/// The cost of a value returned by a Python objective: a float (or anything with
/// `__float__`); NaN, `-inf` and values that are not numbers become NaN, which ranks below
/// every other evaluation (so such a point is never the best).
fn to_cost(v: &Bound<'_, PyAny>) -> f64 {
    let c = match v.cast::<PyFloat>() {
        Ok(f) => f.value(),
        Err(_) => v.extract::<f64>().unwrap_or(f64::NAN),
    };
    if c.is_nan() || c == f64::NEG_INFINITY {
        f64::NAN
    } else {
        c
    }
}

/// A Python callable as a [`Problem`]. Each point is passed as a fresh numpy array (the
/// callable may keep it); with `vectorized`, batches are passed as one `(k, D)` array and
/// the callable returns `k` costs.
struct PyProblem {
    fun: Py<PyAny>,
    bounds: Bounds,
    vectorized: bool,
    /// The first exception raised by the callable (the run stops there).
    error: Mutex<Option<PyErr>>,
}

impl PyProblem {
    fn fail(&self, e: PyErr) -> EvalError {
        let msg = Python::attach(|py| e.value(py).to_string());
        let mut slot = self.error.lock().unwrap_or_else(|p| p.into_inner());
        if slot.is_none() {
            *slot = Some(e);
        }
        EvalError::new(format!("the objective raised: {msg}"))
    }

    fn call_one(&self, py: Python<'_>, x: &[f64]) -> PyResult<f64> {
        let arr = PyArray1::from_slice(py, x);
        let v = self.fun.bind(py).call1((arr,))?;
        Ok(to_cost(&v))
    }

    fn call_batch(&self, py: Python<'_>, xs: &[Vec<f64>]) -> PyResult<Vec<f64>> {
        let d = self.bounds.dim();
        let k = xs.len();
        let mut flat = Vec::with_capacity(k * d);
        for x in xs {
            flat.extend_from_slice(x);
        }
        let arr = PyArray1::from_vec(py, flat).reshape([k, d])?;
        let ret = self.fun.bind(py).call1((arr,))?;
        let np = py.import("numpy")?;
        let out = np
            .getattr("asarray")?
            .call1((ret, np.getattr("float64")?))?;
        let out = out.cast_into::<PyArray1<f64>>().map_err(|_| {
            PyValueError::new_err(format!(
                "fun (vectorized=True) must return a 1-D array of {k} costs for a ({k}, {d}) batch"
            ))
        })?;
        if out.len() != k {
            return Err(PyValueError::new_err(format!(
                "fun (vectorized=True) returned {} costs for a batch of {k} points",
                out.len()
            )));
        }
        let ro = out.readonly();
        Ok(ro
            .as_array()
            .iter()
            .map(|&c| {
                if c.is_nan() || c == f64::NEG_INFINITY {
                    f64::NAN
                } else {
                    c
                }
            })
            .collect())
    }
}

impl Problem for PyProblem {
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.try_evaluate(x)
            .unwrap_or_else(|_| Evaluation::feasible(f64::NAN))
    }

    fn try_evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalError> {
        let r = Python::attach(|py| {
            if self.vectorized {
                self.call_batch(py, &[x.to_vec()]).map(|v| v[0])
            } else {
                self.call_one(py, x)
            }
        });
        r.map(Evaluation::feasible).map_err(|e| self.fail(e))
    }

    fn try_evaluate_batch(&self, xs: &[Vec<f64>]) -> Result<Vec<Evaluation>, EvalError> {
        if xs.is_empty() {
            return Ok(Vec::new());
        }
        let r = Python::attach(|py| {
            if self.vectorized {
                self.call_batch(py, xs)
            } else {
                xs.iter().map(|x| self.call_one(py, x)).collect()
            }
        });
        r.map(|v| v.into_iter().map(Evaluation::feasible).collect())
            .map_err(|e| self.fail(e))
    }
}

/// A built-in test function on caller-given bounds.
struct Builtin {
    f: TestFunction,
    bounds: Bounds,
}

impl Problem for Builtin {
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.f.evaluate(x)
    }
}

fn stop_name(s: StopReason) -> &'static str {
    match s {
        StopReason::Budget => "budget",
        StopReason::MaxIterations => "max_iterations",
        StopReason::Target => "target",
    }
}

fn run_to_dict<'py>(
    py: Python<'py>,
    run: &Run,
    function_seed: Option<u64>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("x", PyArray1::from_slice(py, &run.best_x))?;
    d.set_item("fun", run.best.cost)?;
    d.set_item("nfev", run.nfev)?;
    d.set_item("nit", run.iterations)?;
    let mut rows: Vec<f64> = Vec::with_capacity(2 * run.history.improvements.len() + 2);
    for imp in &run.history.improvements {
        rows.push(imp.fes as f64);
        rows.push(imp.cost);
    }
    let last = run.history.improvements.last().map_or(0, |i| i.fes);
    if last < run.nfev {
        rows.push(run.nfev as f64);
        rows.push(run.best.cost);
    }
    let n = rows.len() / 2;
    d.set_item("history", PyArray1::from_vec(py, rows).reshape([n, 2])?)?;
    d.set_item("algorithm", run.algorithm.as_str())?;
    d.set_item("seed", run.seed)?;
    d.set_item("stop", stop_name(run.stop))?;
    d.set_item("function_seed", function_seed)?;
    Ok(d)
}

/// Runs one optimizer; returns a dict (see ``manoa.optim.OptimizeResult`` for the keys).
///
/// `fun` is a Python callable or the name of a built-in test function (then the run holds
/// no GIL). `low`/`high` are the bounds; `params` are the algorithm's named parameters.
#[pyfunction]
#[pyo3(signature = (fun, low, high, algorithm = "noa", population = 30, fe_budget = 15000, seed = 0,
                    vectorized = false, params = None, function_seed = None))]
#[allow(clippy::too_many_arguments)]
pub fn minimize<'py>(
    py: Python<'py>,
    fun: &Bound<'py, PyAny>,
    low: Vec<f64>,
    high: Vec<f64>,
    algorithm: &str,
    population: u64,
    fe_budget: u64,
    seed: u64,
    vectorized: bool,
    params: Option<BTreeMap<String, f64>>,
    function_seed: Option<u64>,
) -> PyResult<Bound<'py, PyDict>> {
    let bounds = Bounds::new(low, high).map_err(|e| param_err("bounds", e))?;
    if population < 2 {
        return Err(ParameterError::new_err(format!(
            "population = {population}: must be at least 2"
        )));
    }
    if fe_budget < population {
        return Err(ParameterError::new_err(format!(
            "fe_budget = {fe_budget}: must be at least the population ({population})"
        )));
    }
    let mut params = params.unwrap_or_default();
    if params.contains_key("pop_size") {
        return Err(ParameterError::new_err(
            "pop_size: pass population= instead".to_string(),
        ));
    }
    params.insert("pop_size".into(), population as f64);
    let mut opt = registry::optimizer(algorithm, &params).map_err(|e| match e {
        OptimError::UnknownAlgorithm { .. } => param_err("algorithm", e),
        other => param_err("params", other),
    })?;
    let term = Termination::evaluations(fe_budget);
    if let Ok(name) = fun.cast::<PyString>() {
        let name: String = name.extract()?;
        let fseed = function_seed.unwrap_or(seed);
        let f = functions::by_name(&name, bounds.dim(), fseed).map_err(|e| param_err("fun", e))?;
        let problem = Builtin { f, bounds };
        let run = py
            .detach(|| manoa_optim::minimize(&problem, &mut *opt, &UniformInit, &term, seed))
            .map_err(|e| param_err("minimize", e))?;
        return run_to_dict(py, &run, Some(fseed));
    }
    if !fun.is_callable() {
        return Err(ParameterError::new_err(format!(
            "fun: expected a callable or the name of a built-in function, got {}",
            fun.get_type().name()?
        )));
    }
    let problem = PyProblem {
        fun: fun.clone().unbind(),
        bounds,
        vectorized,
        error: Mutex::new(None),
    };
    let result = manoa_optim::minimize(&problem, &mut *opt, &UniformInit, &term, seed);
    if let Some(e) = problem
        .error
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .take()
    {
        return Err(e);
    }
    let run = result.map_err(|e| param_err("minimize", e))?;
    run_to_dict(py, &run, None)
}

/// A built-in test function (``[shifted_][rotated_]<base>`` on ``[-100, 100]^dim``, minimum
/// 0), callable on a 1-D array of length ``dim``.
#[pyclass(name = "TestFunction", module = "manoa._native", frozen)]
pub struct PyTestFunction {
    inner: Arc<TestFunction>,
    dim: usize,
}

fn point(x: &Bound<'_, PyAny>, dim: usize) -> PyResult<Vec<f64>> {
    let v: Vec<f64> = match x.extract::<PyReadonlyArray1<'_, f64>>() {
        Ok(a) => a.as_array().to_vec(),
        Err(_) => x.extract()?,
    };
    if v.len() != dim {
        return Err(ParameterError::new_err(format!(
            "x: {} coordinates, the function has {dim} dimensions",
            v.len()
        )));
    }
    Ok(v)
}

#[pymethods]
impl PyTestFunction {
    /// The function called `name` in dimension `dim`; `seed` draws its shift and rotation.
    #[new]
    #[pyo3(signature = (name, dim, seed = 0))]
    fn new(name: &str, dim: usize, seed: u64) -> PyResult<Self> {
        let f = functions::by_name(name, dim, seed).map_err(|e| param_err("name", e))?;
        Ok(Self {
            inner: Arc::new(f),
            dim,
        })
    }

    /// The value at `x` (a 1-D array or sequence of `dim` floats).
    fn __call__(&self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let v = point(x, self.dim)?;
        Ok(self.inner.evaluate(&v).cost)
    }

    /// The function's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// Its dimension.
    #[getter]
    fn dim(&self) -> usize {
        self.dim
    }

    /// The global minimiser (value 0 there), a 1-D array.
    fn optimum<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.optimum())
    }

    fn __repr__(&self) -> String {
        format!("TestFunction({:?}, {})", self.inner.name(), self.dim)
    }
}

/// The value of built-in function `name` (dimension `dim`, shift/rotation seed `seed`) at `x`.
#[pyfunction]
pub fn test_function_value(
    name: &str,
    dim: usize,
    seed: u64,
    x: &Bound<'_, PyAny>,
) -> PyResult<f64> {
    let f = functions::by_name(name, dim, seed).map_err(|e| param_err("name", e))?;
    let v = point(x, dim)?;
    Ok(f.evaluate(&v).cost)
}

/// The optimizer registry's names.
#[pyfunction]
pub fn algorithm_names() -> Vec<String> {
    registry::ALGORITHMS.iter().map(|s| s.to_string()).collect()
}

/// Every built-in test-function name.
#[pyfunction]
pub fn function_names() -> Vec<String> {
    functions::names()
}
