//! `simulate` and `periods`: one case in the time domain, and its natural periods.
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use spardyn_sim::summary::{Statistics, Summary};
use spardyn_sim::{DOF_NAMES, simulate::Monitor};

use crate::case::extract_case;
use crate::detached::run_detached;
use crate::errors::{InputError, PyCoreErr};
use crate::instruction_set::{by_default, chosen};

/// The window statistics of one response with a float value, by the keys Python reads them
/// by (`upcrossings`, a count, is apart).
pub const FLOAT_STATISTICS: [(&str, fn(&Statistics) -> f64); 7] = [
    ("mean", |s| s.mean),
    ("std", |s| s.std),
    ("max", |s| s.max),
    ("min", |s| s.min),
    ("significant", |s| s.significant),
    ("tz", |s| s.tz),
    ("mpm", |s| s.mpm),
];

/// One response's window statistics as `{stat: value}` (NaN where undefined: `tz` and `mpm`
/// without an up-crossing).
pub fn statistics_dict<'py>(py: Python<'py>, s: &Statistics) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    for (key, value) in FLOAT_STATISTICS {
        out.set_item(key, value(s))?;
    }
    out.set_item("upcrossings", s.upcrossings)?;
    Ok(out)
}

/// The summary as `{dof: {stat: value}}`: the window statistics, the amplitude and the
/// record's extremes.
pub fn summary_dict<'py>(py: Python<'py>, summary: &Summary) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    for (name, d) in DOF_NAMES.iter().zip(&summary.dofs) {
        let dof = statistics_dict(py, &d.window)?;
        for (key, value) in [
            ("amplitude", d.amplitude),
            ("record_max", d.record_max),
            ("record_min", d.record_min),
            ("record_peak", d.record_peak),
        ] {
            dof.set_item(key, value)?;
        }
        out.set_item(name, dof)?;
    }
    Ok(out)
}

/// The lines' and the elevation's window statistics: `{"fairlead": [per line], "anchor":
/// [per line], "wave_elevation": {..., "hs", "tp"}}`.
pub fn response_statistics_dict<'py>(
    py: Python<'py>,
    summary: &Summary,
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    for (key, lines) in [
        ("fairlead", &summary.fairlead_tension),
        ("anchor", &summary.anchor_tension),
    ] {
        let each = lines
            .iter()
            .map(|s| statistics_dict(py, s))
            .collect::<PyResult<Vec<_>>>()?;
        out.set_item(key, each)?;
    }
    let elevation = statistics_dict(py, &summary.wave_elevation)?;
    elevation.set_item("hs", summary.wave_elevation.significant)?;
    elevation.set_item("tp", summary.peak_period)?;
    out.set_item("wave_elevation", elevation)?;
    Ok(out)
}

fn shape_error(error: impl std::fmt::Display) -> PyErr {
    pyo3::exceptions::PyRuntimeError::new_err(error.to_string())
}

/// Runs `case` in the time domain with the GIL released.
///
/// Parameters
/// ----------
/// case : dict
///     A validated case (``Case.native()``).
/// progress : callable, optional
///     Called from this thread a few times a second with the fraction done (0 to 1).
/// instruction_set : str, optional
///     The build of the hot loops, ``"baseline"``, ``"avx2"`` or ``"avx512"``; None means the
///     environment variable ``SPARDYN_ISA`` (read when the module is loaded), else the best the
///     processor has. A name of no build, or of one the processor lacks, raises ``InputError``.
///
/// Returns
/// -------
/// dict
///     ``time`` (n,), ``displacement`` and ``velocity`` (n, 6) from the still-water equilibrium,
///     ``wave_elevation`` (n,), ``fairlead_tension`` (n, lines), ``iterations`` (n,),
///     ``equilibrium`` (6,), ``summary``, ``statistics`` (the lines' tensions and the wave
///     elevation over the window), ``tension_max``, ``tension_min``, ``mean_iterations``,
///     ``instruction_set`` (the build that ran).
#[pyfunction]
#[pyo3(signature = (case, progress=None, instruction_set=None))]
pub fn simulate<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
    progress: Option<Py<PyAny>>,
    instruction_set: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = extract_case(case)?;
    let instruction_set = chosen(instruction_set).map_err(PyCoreErr)?;
    let total = spardyn_sim::simulate::sample_count(&spec.simulation)
        .saturating_sub(1)
        .max(1) as f64;
    let (done, cancel) = (AtomicUsize::new(0), AtomicBool::new(false));
    let fraction = progress.map(|callback| -> PyResult<Py<PyAny>> {
        // Turn the step counter into a fraction before it reaches the user's callable.
        let code = c"lambda callback, total: (lambda done: callback(min(done / total, 1.0)))";
        let make = py.eval(code, None, None)?;
        Ok(make.call1((callback, total))?.unbind())
    });
    let fraction = fraction.transpose()?;
    let output = run_detached(py, &done, &cancel, fraction.as_ref(), || {
        spardyn_sim::simulate::simulate(
            &spec,
            instruction_set,
            Monitor {
                steps: Some(&done),
                cancel: Some(&cancel),
            },
        )
    })?
    .map_err(PyCoreErr)?;
    let h = output.histories;
    let n = h.time.len();
    let out = PyDict::new(py);
    out.set_item("time", h.time.into_pyarray(py))?;
    let rows = |flat: Vec<f64>| Array2::from_shape_vec((n, 6), flat);
    out.set_item(
        "displacement",
        rows(h.displacement).map_err(shape_error)?.into_pyarray(py),
    )?;
    out.set_item(
        "velocity",
        rows(h.velocity).map_err(shape_error)?.into_pyarray(py),
    )?;
    out.set_item("wave_elevation", h.wave_elevation.into_pyarray(py))?;
    out.set_item(
        "fairlead_tension",
        Array2::from_shape_vec((n, h.lines), h.fairlead_tension)
            .map_err(shape_error)?
            .into_pyarray(py),
    )?;
    out.set_item(
        "iterations",
        Array1::from_vec(h.iterations).into_pyarray(py),
    )?;
    out.set_item(
        "equilibrium",
        PyArray1::from_slice(py, output.equilibrium.as_slice()),
    )?;
    out.set_item("summary", summary_dict(py, &output.summary)?)?;
    out.set_item("statistics", response_statistics_dict(py, &output.summary)?)?;
    out.set_item(
        "tension_max",
        PyArray1::from_vec(py, output.summary.tension_max.clone()),
    )?;
    out.set_item(
        "tension_min",
        PyArray1::from_vec(py, output.summary.tension_min.clone()),
    )?;
    out.set_item("mean_iterations", output.summary.mean_iterations)?;
    out.set_item("steps_completed", done.load(Ordering::Relaxed))?;
    out.set_item("instruction_set", output.instruction_set.name())?;
    Ok(out)
}

/// Natural periods (s) of `case` about its still-water equilibrium, or about the pose `about`
/// (m, rad, from the design position).
///
/// Returns
/// -------
/// dict
///     ``diagonal`` (the paper's way, dry mass), ``diagonal_added_mass`` and ``eigen`` (the
///     generalized eigenproblem with added mass), each a list of six periods; ``modes``, the
///     eigenproblem's mode shapes, six lists (the mode of each DOF) of six components (m, rad)
///     scaled so that the mode's own DOF's component is 1; ``equilibrium``.
#[pyfunction]
#[pyo3(signature = (case, about=None))]
pub fn periods<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
    about: Option<PyReadonlyArray1<'py, f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = extract_case(case)?;
    let about = match about {
        Some(array) => {
            let values = array.as_slice()?;
            if values.len() != 6 || values.iter().any(|v| !v.is_finite()) {
                return Err(InputError::new_err(
                    "about: must be six finite numbers (m, rad)",
                ));
            }
            Some(nalgebra::Vector6::from_column_slice(values))
        }
        None => None,
    };
    let (periods, equilibrium) = py
        .detach(|| {
            by_default(|| {
                let spar = spardyn_sim::model::Spar::build(&spec)?;
                let pose = about.unwrap_or(spar.equilibrium);
                Ok((spar.periods(&pose)?, spar.equilibrium))
            })
        })
        .map_err(PyCoreErr)?;
    let out = PyDict::new(py);
    out.set_item("diagonal", periods.diagonal.as_slice().to_vec())?;
    out.set_item(
        "diagonal_added_mass",
        periods.diagonal_added_mass.as_slice().to_vec(),
    )?;
    out.set_item("eigen", periods.eigen.as_slice().to_vec())?;
    let modes: Vec<Vec<f64>> = periods
        .modes
        .column_iter()
        .map(|shape| shape.iter().copied().collect())
        .collect();
    out.set_item("modes", modes)?;
    out.set_item("equilibrium", equilibrium.as_slice().to_vec())?;
    Ok(out)
}
