//! `hdi.surface`: the disk of a parameter set as `hdi surface` writes it.

use hdi::slider::{available_memory, disk_grid, disk_stats, surface_memory};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use pyo3::prelude::*;

use crate::errors::{Kind, err, slider_err};
use crate::params::PyParams;

/// What to change when a surface does not fit in memory (the command line's hint, less
/// its `--max-memory`).
const MEMORY_HINT: &str = "give a smaller surface.nx and surface.ny, or shorten \
    solver.duration or lower disk.velocity (which size the grid)";

/// The disk grid of `params` (the run's own grid, or an analytic kind sampled at the
/// nodes of one): heights \[m\] of shape (n_y, n_x), the same bits as `surface.npy`, and
/// the text of `surface_stats.json`. The grid's memory is checked first against the
/// machine's available memory, as `hdi surface` does.
#[pyfunction]
pub fn surface<'py>(
    py: Python<'py>,
    params: PyRef<'py, PyParams>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, String)> {
    let p = params.inner.clone();
    drop(params);
    let (heights, stats) = py.detach(move || -> PyResult<_> {
        surface_memory(&p)
            .and_then(|m| {
                let budget = available_memory();
                m.check(budget.bytes, budget.source, MEMORY_HINT)
            })
            .map_err(|e| slider_err(&e))?;
        let (grid, note) = disk_grid(&p).map_err(|e| slider_err(&e))?;
        let stats = disk_stats(&p, &grid, note);
        let stats = serde_json::to_string(&stats).map_err(|e| err(Kind::Run, e.to_string()))?;
        // One copy: hdi_surface::Surface lends its heights, it does not give them up.
        let heights = Array2::from_shape_vec((grid.ny(), grid.nx()), grid.heights().to_vec())
            .map_err(|e| err(Kind::Run, e.to_string()))?;
        Ok((heights, stats))
    })?;
    Ok((heights.into_pyarray(py), stats))
}
