//! `GridMap` for Python: loading, saving, numpy conversion, random maps, clearance.

use std::path::PathBuf;
use std::sync::Arc;

use manoa_core::GridMap;
use manoa_core::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
use manoa_core::grid::io;
use numpy::{PyArray2, PyReadonlyArray2, ToPyArray};
use pyo3::prelude::*;

use crate::errors::{ParameterError, to_pyerr};

/// A 2-D occupancy grid (metres, x right, y up) in its **map frame**: the map's lower-left
/// corner lies at ``origin`` (a ROS map's YAML ``origin``; ``(0, 0)`` for Moving AI, ASCII and
/// arrays unless given). Every coordinate the Python API takes or returns is in the map frame.
///
/// Arrays use the image layout: shape ``(height, width)``, row 0 the **top** row, ``True`` blocked.
#[pyclass(name = "GridMap", module = "manoa._native", frozen)]
#[derive(Clone)]
pub struct PyGridMap {
    /// The shared core map.
    pub inner: Arc<GridMap>,
}

impl PyGridMap {
    /// Wraps a core map.
    pub fn new(map: GridMap) -> Self {
        PyGridMap {
            inner: Arc::new(map),
        }
    }
}

#[pymethods]
impl PyGridMap {
    /// Loads a map file: Moving AI ``.map``, ROS ``.yaml`` (+ image), ``.pgm``/``.png``, or ASCII text.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let m = py.detach(|| io::load(&path)).map_err(to_pyerr)?;
        Ok(PyGridMap::new(m))
    }

    /// A map from a 2-D boolean array (row 0 = top row, ``True`` = blocked); ``origin`` is the
    /// map-frame position ``(x, y)`` of its lower-left corner in metres.
    #[staticmethod]
    #[pyo3(signature = (array, resolution = 1.0, origin = (0.0, 0.0)))]
    fn from_array(
        array: PyReadonlyArray2<'_, bool>,
        resolution: f64,
        origin: (f64, f64),
    ) -> PyResult<Self> {
        let a = array.as_array();
        let (h, w) = a.dim();
        // before the copy: a 20000 × 20000 array is refused without another 400 MB
        manoa_core::limits::check_cells("array", w, h).map_err(to_pyerr)?;
        let flags: Vec<bool> = a.iter().copied().collect();
        let mut m = GridMap::from_top_first_flags(w, h, resolution, &flags).map_err(to_pyerr)?;
        m.set_origin_m([origin.0, origin.1]).map_err(to_pyerr)?;
        Ok(PyGridMap::new(m))
    }

    /// A map from ASCII text, top row first (``.`` free, ``#``/``@`` blocked); ``origin`` as in
    /// :meth:`from_array`.
    #[staticmethod]
    #[pyo3(signature = (text, resolution = 1.0, origin = (0.0, 0.0)))]
    fn from_ascii(text: &str, resolution: f64, origin: (f64, f64)) -> PyResult<Self> {
        let mut m = io::ascii::parse_text(text, "<text>").map_err(to_pyerr)?;
        m.set_resolution_m(resolution).map_err(to_pyerr)?;
        m.set_origin_m([origin.0, origin.1]).map_err(to_pyerr)?;
        Ok(PyGridMap::new(m))
    }

    /// A copy of this map with its lower-left corner at ``origin`` ``(x, y)`` in the map frame.
    fn with_origin(&self, origin: (f64, f64)) -> PyResult<Self> {
        let mut m = (*self.inner).clone();
        m.set_origin_m([origin.0, origin.1]).map_err(to_pyerr)?;
        Ok(PyGridMap::new(m))
    }

    /// A seeded random map whose free space stays connected (see the docs of
    /// ``manoa_core::grid::generate``). ``style`` is ``"cells"`` or ``"blocks"``.
    #[staticmethod]
    #[pyo3(signature = (width, height, coverage, seed = 0, style = "cells", max_side = 3, keep_free = None, resolution = 1.0))]
    #[allow(clippy::too_many_arguments)]
    fn random(
        py: Python<'_>,
        width: usize,
        height: usize,
        coverage: f64,
        seed: u64,
        style: &str,
        max_side: usize,
        keep_free: Option<Vec<(usize, usize)>>,
        resolution: f64,
    ) -> PyResult<Self> {
        let style = match style {
            "cells" => ObstacleStyle::Cells,
            "blocks" => ObstacleStyle::Blocks { max_side },
            other => {
                return Err(ParameterError::new_err(format!(
                    "style = {other:?}: expected \"cells\" or \"blocks\""
                )));
            }
        };
        let mut spec = RandomMapSpec::corners(width, height, coverage, style, seed);
        if let Some(k) = keep_free {
            spec.keep_free = k;
        }
        spec.resolution_m = resolution;
        let m = py.detach(|| random_map(&spec)).map_err(to_pyerr)?;
        Ok(PyGridMap::new(m))
    }

    /// The map as a ``(height, width)`` boolean array, row 0 the top row, ``True`` blocked.
    fn to_array<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<bool>> {
        let (w, h) = (self.inner.width(), self.inner.height());
        let flags = self.inner.to_top_first_flags();
        numpy::ndarray::Array2::from_shape_vec((h, w), flags)
            .expect("shape matches")
            .to_pyarray(py)
    }

    /// Saves the map; the format follows the extension (``.map``, ``.yaml``, ``.pgm``, ``.png``, else ASCII).
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        let m = self.inner.clone();
        py.detach(|| io::save(&m, &path)).map_err(to_pyerr)
    }

    /// The map as ASCII text, top row first.
    fn to_ascii(&self) -> String {
        io::ascii::to_text(&self.inner)
    }

    /// Width in cells.
    #[getter]
    fn width(&self) -> usize {
        self.inner.width()
    }

    /// Height in cells.
    #[getter]
    fn height(&self) -> usize {
        self.inner.height()
    }

    /// Metres per cell.
    #[getter]
    fn resolution(&self) -> f64 {
        self.inner.resolution_m()
    }

    /// Map-frame position ``(x, y)`` of the map's lower-left corner, metres.
    #[getter]
    fn origin(&self) -> (f64, f64) {
        let [x, y] = self.inner.origin_m();
        (x, y)
    }

    /// The map-frame extent ``((x_min, x_max), (y_min, y_max))`` in metres.
    #[getter]
    fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        let ([x0, x1], [y0, y1]) = self.inner.bounds_m();
        ((x0, x1), (y0, y1))
    }

    /// Fraction of blocked cells.
    #[getter]
    fn coverage(&self) -> f64 {
        self.inner.coverage()
    }

    /// Whether the cell containing the map-frame point ``(x, y)`` is blocked (outside: ``True``).
    fn is_blocked(&self, x: f64, y: f64) -> bool {
        let (x, y) = self.inner.map_to_local(x, y);
        match self.inner.world_to_cell(x, y) {
            Some((i, j)) => self.inner.is_blocked(i as i64, j as i64),
            None => true,
        }
    }

    /// Distance in metres from the map-frame point ``(x, y)`` to the nearest obstacle or border.
    fn clearance(&self, x: f64, y: f64) -> f64 {
        let (x, y) = self.inner.map_to_local(x, y);
        self.inner.clearance_m(x, y)
    }

    /// A copy with every cell whose centre is closer than ``radius`` metres to an obstacle blocked
    /// (a linear-time distance transform; the origin is kept).
    fn inflate(&self, py: Python<'_>, radius: f64) -> PyResult<Self> {
        let m = self.inner.clone();
        Ok(PyGridMap::new(
            py.detach(|| m.inflate(radius)).map_err(to_pyerr)?,
        ))
    }

    fn __eq__(&self, other: &Self) -> bool {
        *self.inner == *other.inner
    }

    fn __repr__(&self) -> String {
        let [ox, oy] = self.inner.origin_m();
        let origin = if ox == 0.0 && oy == 0.0 {
            String::new()
        } else {
            format!(", origin=({ox}, {oy})")
        };
        format!(
            "GridMap(width={}, height={}, resolution={}{origin}, coverage={:.3})",
            self.inner.width(),
            self.inner.height(),
            self.inner.resolution_m(),
            self.inner.coverage()
        )
    }
}
