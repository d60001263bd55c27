//! The Python exception hierarchy and the mapping of core errors onto it.
//!
//! `manoa.Error` derives from `ValueError`, so bad input reads naturally to scipy-style callers.
//! The orphan rule forbids `impl From<manoa_core::Error> for PyErr` here, hence [`to_pyerr`].

use pyo3::prelude::*;

pyo3::create_exception!(
    manoa,
    Error,
    pyo3::exceptions::PyValueError,
    "Root of manoa's errors (a ValueError)."
);
pyo3::create_exception!(
    manoa,
    MapError,
    Error,
    "A map or scenario file that cannot be read."
);
pyo3::create_exception!(
    manoa,
    ParameterError,
    Error,
    "A parameter or option out of range."
);
pyo3::create_exception!(
    manoa,
    PointError,
    Error,
    "A start or goal outside the map or inside an obstacle."
);

/// Maps a core error onto its Python exception class.
pub fn to_pyerr(e: manoa_core::Error) -> PyErr {
    use manoa_core::Error as E;
    let msg = e.to_string();
    match e {
        E::Parse { .. } | E::Io { .. } => MapError::new_err(msg),
        E::InvalidParameter { .. } => ParameterError::new_err(msg),
        E::InvalidPoint { .. } => PointError::new_err(msg),
    }
}

/// Adds the exception classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("Error", py.get_type::<Error>())?;
    m.add("MapError", py.get_type::<MapError>())?;
    m.add("ParameterError", py.get_type::<ParameterError>())?;
    m.add("PointError", py.get_type::<PointError>())?;
    Ok(())
}
