//! `mooring_curve` and `line_profile`: one line of a case (paper sections 6-7).
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use spardyn_mooring::{ExcursionPoint, Line};

use crate::case::extract_case;
use crate::errors::PyCoreErr;
use crate::instruction_set::by_default;

/// Force-excursion curve of one line of `case` (paper section 7, Fig. 7).
///
/// Parameters
/// ----------
/// case : dict
///     A validated case (``Case.native()``).
/// excursions : numpy.ndarray
///     Horizontal fairlead excursions (m), positive away from the anchor.
/// line : int
///     The line (0-based, in the case's order).
///
/// Returns
/// -------
/// dict
///     ``excursion_m``, ``horizontal_force_N``, ``vertical_force_N``,
///     ``horizontal_stiffness_N_per_m``, ``vertical_stiffness_N_per_m`` (arrays), ``regime`` and
///     ``touchdown_segment`` (lists), ``initial`` (the line at the zero pose: the paper's
///     initial configuration where the line is given by H0 and the fairlead angle).
#[pyfunction]
#[pyo3(signature = (case, excursions, line=0))]
pub fn mooring_curve<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
    excursions: PyReadonlyArray1<'py, f64>,
    line: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = extract_case(case)?;
    let excursions = excursions.as_slice()?.to_vec();
    let curve = py
        .detach(|| by_default(|| spardyn_sim::curve::mooring_curve(&spec, line, &excursions)))
        .map_err(PyCoreErr)?;
    let line = &curve.setup.line;
    let out = excursion_columns(py, &curve.points, line)?;
    let names: Vec<&str> = line.segments().iter().map(|s| s.name.as_str()).collect();
    let initial = PyDict::new(py);
    let setup = &curve.setup;
    let (horizontal, vertical) = setup.forces();
    let (suspended, grounded, touchdown) = match &setup.initial {
        Some(i) => (
            &i.suspended_lengths,
            i.grounded_length,
            Some(i.touchdown_segment),
        ),
        None => (
            &setup.solution.suspended_lengths,
            setup.solution.grounded_length,
            setup.solution.touchdown_segment,
        ),
    };
    initial.set_item("horizontal_force_N", horizontal)?;
    initial.set_item("vertical_force_N", vertical)?;
    let hanging = PyDict::new(py);
    for (name, length) in names.iter().zip(suspended) {
        hanging.set_item(name, length)?;
    }
    initial.set_item("hanging_length_m", hanging)?;
    initial.set_item("grounded_length_m", grounded)?;
    initial.set_item("anchor_radius_m", curve.anchor_radius)?;
    initial.set_item("span_m", setup.span)?;
    initial.set_item("fairlead_height_m", setup.height)?;
    initial.set_item("mooring_line_length_m", line.segments()[0].length)?;
    initial.set_item("touchdown_segment", touchdown.map(|i| names[i]))?;
    out.set_item("initial", initial)?;
    Ok(out)
}

/// Horizontal distance from the anchor and height above the seabed of each profile point (m).
type Profile<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// Points along line `line` of `case` with its fairlead moved by `excursion` (m): arrays of the
/// horizontal distance from the anchor and the height above the seabed (m).
#[pyfunction]
#[pyo3(signature = (case, excursion=0.0, points_per_segment=50, line=0))]
pub fn line_profile<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
    excursion: f64,
    points_per_segment: usize,
    line: usize,
) -> PyResult<Profile<'py>> {
    let spec = extract_case(case)?;
    let points = spardyn_sim::curve::line_profile(&spec, line, excursion, points_per_segment)
        .map_err(PyCoreErr)?;
    let (x, z): (Vec<f64>, Vec<f64>) = points.into_iter().unzip();
    Ok((PyArray1::from_vec(py, x), PyArray1::from_vec(py, z)))
}

/// The columns of a force-excursion curve of `line`: ``excursion_m``, ``horizontal_force_N``,
/// ``vertical_force_N``, ``horizontal_stiffness_N_per_m``, ``vertical_stiffness_N_per_m``,
/// ``fairlead_tension_N`` (arrays), ``regime`` and ``touchdown_segment`` (lists of names).
pub fn excursion_columns<'py>(
    py: Python<'py>,
    points: &[ExcursionPoint],
    line: &Line,
) -> PyResult<Bound<'py, PyDict>> {
    let names: Vec<&str> = line.segments().iter().map(|s| s.name.as_str()).collect();
    let column = |f: fn(&ExcursionPoint) -> f64| points.iter().map(f).collect::<Vec<_>>();
    let out = PyDict::new(py);
    out.set_item(
        "excursion_m",
        PyArray1::from_vec(py, column(|p| p.excursion)),
    )?;
    out.set_item(
        "horizontal_force_N",
        PyArray1::from_vec(py, column(|p| p.horizontal_force)),
    )?;
    out.set_item(
        "vertical_force_N",
        PyArray1::from_vec(py, column(|p| p.vertical_force)),
    )?;
    out.set_item(
        "horizontal_stiffness_N_per_m",
        PyArray1::from_vec(py, column(|p| p.horizontal_stiffness)),
    )?;
    out.set_item(
        "vertical_stiffness_N_per_m",
        PyArray1::from_vec(py, column(|p| p.vertical_stiffness)),
    )?;
    out.set_item(
        "fairlead_tension_N",
        PyArray1::from_vec(py, column(|p| p.fairlead_tension)),
    )?;
    out.set_item(
        "regime",
        points
            .iter()
            .map(|p| line.regime_name(p.regime))
            .collect::<Vec<_>>(),
    )?;
    out.set_item(
        "touchdown_segment",
        points
            .iter()
            .map(|p| p.touchdown_segment.map(|i| names[i]))
            .collect::<Vec<_>>(),
    )?;
    Ok(out)
}
