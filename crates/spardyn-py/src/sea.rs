//! `wave_components` and `wave_spectrum`: the discretized sea and the target spectrum of a case.
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use spardyn_sim::sea::{components_of, spectrum_of};

use crate::case::extract_case;
use crate::errors::PyCoreErr;

fn irregular_only() -> PyErr {
    PyCoreErr(spardyn_sim::SimError::invalid_input(
        "waves.kind",
        "regular",
        "the case has regular waves, not a spectrum",
        &[],
    ))
    .into()
}

/// The components of the case's irregular sea, in frequency order.
///
/// Returns
/// -------
/// dict
///     ``frequency`` (Hz), ``amplitude`` (m), ``heading`` (rad), ``phase`` (rad), each (n,).
#[pyfunction]
pub fn wave_components<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = extract_case(case)?;
    let components = py
        .detach(|| components_of(&spec.waves))
        .map_err(PyCoreErr)?
        .ok_or_else(irregular_only)?;
    let out = PyDict::new(py);
    let column =
        |f: fn(&spardyn_sim::sea::Component) -> f64| components.iter().map(f).collect::<Vec<f64>>();
    out.set_item("frequency", column(|c| c.frequency).into_pyarray(py))?;
    out.set_item("amplitude", column(|c| c.amplitude).into_pyarray(py))?;
    out.set_item("heading", column(|c| c.heading).into_pyarray(py))?;
    out.set_item("phase", column(|c| c.phase).into_pyarray(py))?;
    Ok(out)
}

/// The case's target spectral density S(f) (m^2/Hz) at `frequencies` (Hz).
#[pyfunction]
pub fn wave_spectrum<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
    frequencies: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let spec = extract_case(case)?;
    let spectrum = spectrum_of(&spec.waves)
        .map_err(PyCoreErr)?
        .ok_or_else(irregular_only)?;
    let density: Vec<f64> = frequencies
        .as_slice()?
        .iter()
        .map(|f| spectrum.density(*f))
        .collect();
    Ok(density.into_pyarray(py))
}
