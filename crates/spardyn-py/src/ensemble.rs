//! `ensemble`: many cases on all cores with the GIL released.
use numpy::IntoPyArray;
use numpy::ndarray::{Array1, Array2, Array3};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use spardyn_sim::DOF_NAMES;
use spardyn_sim::ensemble::run_ensemble;
use spardyn_sim::parallel::Parallelism;

use crate::case::extract_case;
use crate::detached::run_detached;
use crate::errors::PyCoreErr;

fn shape_error(error: impl std::fmt::Display) -> PyErr {
    pyo3::exceptions::PyRuntimeError::new_err(error.to_string())
}

/// Runs every case of `cases` in parallel (rayon, `threads` threads, default all cores),
/// results in input order and identical on 1 or N threads. A member that fails is reported with
/// its status and message and NaN statistics; the others complete.
///
/// Parameters
/// ----------
/// cases : list of dict
///     Validated cases (``Case.native()``).
/// threads : int, optional
///     Worker threads; None means all cores.
/// histories : bool
///     Also return the displacement histories, ``(members, samples, 6)``, NaN-padded.
/// progress : callable, optional
///     Called from this thread a few times a second with the number of finished members.
#[pyfunction]
#[pyo3(signature = (cases, threads=None, histories=false, progress=None))]
pub fn ensemble<'py>(
    py: Python<'py>,
    cases: &Bound<'py, PyList>,
    threads: Option<usize>,
    histories: bool,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let specs: Vec<_> = cases
        .iter()
        .map(|case| {
            extract_case(&case).map_err(|error| {
                spardyn_sim::SimError::invalid_input("case", "", error.to_string(), &[])
            })
        })
        .collect();
    let parallelism = Parallelism::with_threads(threads);
    let output = run_detached(
        py,
        &parallelism.completed,
        &parallelism.cancel,
        progress.as_ref(),
        || run_ensemble(&specs, &parallelism, histories),
    )?
    .map_err(PyCoreErr)?;
    let members = output.members.len();
    let out = PyDict::new(py);
    out.set_item(
        "status",
        output
            .members
            .iter()
            .map(|m| m.status.name())
            .collect::<Vec<_>>(),
    )?;
    out.set_item(
        "error_kind",
        output
            .members
            .iter()
            .map(|m| m.error_kind)
            .collect::<Vec<_>>(),
    )?;
    out.set_item(
        "message",
        output
            .members
            .iter()
            .map(|m| m.message.clone())
            .collect::<Vec<_>>(),
    )?;
    // A failure about one case key: the key, the reason and the keys it was judged with, for
    // the caller to blame the file or override that set them (None for the others).
    let (mut fields, mut reasons, mut involves) = (Vec::new(), Vec::new(), Vec::new());
    for error in output.members.iter().map(|m| m.field_error.as_ref()) {
        fields.push(error.map(|e| e.field.as_str()));
        reasons.push(error.map(|e| e.reason.as_str()));
        involves.push(error.map_or(&[][..], |e| e.involves.as_slice()));
    }
    out.set_item("field", fields)?;
    out.set_item("reason", reasons)?;
    out.set_item("involves", involves)?;
    let summary = PyDict::new(py);
    for (index, name) in DOF_NAMES.iter().enumerate() {
        let dof = PyDict::new(py);
        let stat = |f: fn(&spardyn_sim::summary::DofSummary) -> f64| {
            Array1::from_iter(output.members.iter().map(|m| f(&m.summary.dofs[index])))
                .into_pyarray(py)
        };
        dof.set_item("max", stat(|d| d.max))?;
        dof.set_item("min", stat(|d| d.min))?;
        dof.set_item("mean", stat(|d| d.mean))?;
        dof.set_item("amplitude", stat(|d| d.amplitude))?;
        dof.set_item("record_max", stat(|d| d.record_max))?;
        dof.set_item("record_min", stat(|d| d.record_min))?;
        dof.set_item("record_peak", stat(|d| d.record_peak))?;
        summary.set_item(name, dof)?;
    }
    out.set_item("summary", summary)?;
    let lines = output
        .members
        .iter()
        .map(|m| m.summary.tension_max.len())
        .max()
        .unwrap_or(0);
    let tensions = |f: fn(&spardyn_sim::summary::Summary) -> &Vec<f64>| {
        Array2::from_shape_fn((members, lines), |(m, l)| {
            f(&output.members[m].summary)
                .get(l)
                .copied()
                .unwrap_or(f64::NAN)
        })
        .into_pyarray(py)
    };
    out.set_item("tension_max", tensions(|s| &s.tension_max))?;
    out.set_item("tension_min", tensions(|s| &s.tension_min))?;
    out.set_item(
        "mean_iterations",
        Array1::from_iter(output.members.iter().map(|m| m.summary.mean_iterations))
            .into_pyarray(py),
    )?;
    out.set_item("threads", output.threads)?;
    if let Some(h) = output.histories {
        out.set_item(
            "time",
            Array2::from_shape_vec((members, h.samples), h.time)
                .map_err(shape_error)?
                .into_pyarray(py),
        )?;
        out.set_item(
            "displacement",
            Array3::from_shape_vec((members, h.samples, 6), h.displacement)
                .map_err(shape_error)?
                .into_pyarray(py),
        )?;
    }
    Ok(out)
}
