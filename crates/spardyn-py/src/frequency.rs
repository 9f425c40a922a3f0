//! `rao`: the frequency-domain response amplitude operator of a case.
use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray, PyArray2, PyReadonlyArray1};
use pyo3::prelude::*;
use spardyn_sim::frequency::Drag;
use spardyn_sim::model::Spar;

use crate::case::extract_case;
use crate::errors::PyCoreErr;
use crate::instruction_set::by_default;

/// The complex RAO of `case` at the angular frequencies `omegas` (rad/s), about the
/// still-water equilibrium, per unit wave amplitude (m/m for surge, sway, heave; rad/m for
/// roll, pitch, yaw), relative to the elevation ``cos(omega t)`` at the origin. `drag` is
/// ``"linearized"`` (for the case's sea state) or ``"none"``; any other value raises
/// ``InputError`` naming ``drag``.
///
/// Returns
/// -------
/// numpy.ndarray
///     complex128, (len(omegas), 6).
#[pyfunction]
#[pyo3(signature = (case, omegas, drag = "linearized"))]
pub fn rao<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
    omegas: PyReadonlyArray1<'py, f64>,
    drag: &str,
) -> PyResult<Bound<'py, PyArray2<Complex64>>> {
    let spec = extract_case(case)?;
    let omegas = omegas.as_slice()?.to_vec();
    let drag: Drag = drag.parse().map_err(PyCoreErr)?;
    let rows = py
        .detach(|| {
            by_default(|| {
                let spar = Spar::build(&spec)?;
                spardyn_sim::frequency::rao(&spar, &omegas, drag)
            })
        })
        .map_err(PyCoreErr)?;
    let out = Array2::from_shape_fn((rows.len(), 6), |(i, j)| rows[i][j]);
    Ok(out.into_pyarray(py))
}
