//! `ensemble`: many cases on all cores with the GIL released.
use numpy::IntoPyArray;
use numpy::ndarray::{Array1, Array2, Array3};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use spardyn_sim::DOF_NAMES;
use spardyn_sim::ensemble::run_ensemble;
use spardyn_sim::parallel::Parallelism;
use spardyn_sim::summary::{Statistics, Summary};

/// One of a summary's per-line statistics.
type LineStatistics = fn(&Summary) -> &Vec<Statistics>;

/// The up-crossing count in a float array: NaN where the other statistics are (a failed member).
fn upcrossings(s: &Statistics) -> f64 {
    if s.mean.is_nan() {
        f64::NAN
    } else {
        s.upcrossings as f64
    }
}

use crate::case::extract_case;
use crate::detached::run_detached;
use crate::errors::PyCoreErr;
use crate::instruction_set::chosen;
use crate::simulation::FLOAT_STATISTICS;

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
/// instruction_set : str, optional
///     The build of the hot loops every member runs, on every worker thread (as ``simulate``'s;
///     the result's ``instruction_set`` names it).
#[pyfunction]
#[pyo3(signature = (cases, threads=None, histories=false, progress=None, instruction_set=None))]
pub fn ensemble<'py>(
    py: Python<'py>,
    cases: &Bound<'py, PyList>,
    threads: Option<usize>,
    histories: bool,
    progress: Option<Py<PyAny>>,
    instruction_set: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let instruction_set = chosen(instruction_set).map_err(PyCoreErr)?;
    let specs: Vec<_> = cases
        .iter()
        .map(|case| {
            extract_case(&case).map_err(|error| {
                spardyn_sim::SimError::invalid_input("case", "", error.to_string(), &[])
            })
        })
        .collect();
    let parallelism = Parallelism::with_threads(threads).with_instruction_set(instruction_set);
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
        let stat = |f: &dyn Fn(&spardyn_sim::summary::DofSummary) -> f64| {
            Array1::from_iter(output.members.iter().map(|m| f(&m.summary.dofs[index])))
                .into_pyarray(py)
        };
        for (key, value) in FLOAT_STATISTICS {
            dof.set_item(key, stat(&|d| value(&d.window)))?;
        }
        dof.set_item("upcrossings", stat(&|d| upcrossings(&d.window)))?;
        dof.set_item("amplitude", stat(&|d| d.amplitude))?;
        dof.set_item("record_max", stat(&|d| d.record_max))?;
        dof.set_item("record_min", stat(&|d| d.record_min))?;
        dof.set_item("record_peak", stat(&|d| d.record_peak))?;
        summary.set_item(name, dof)?;
    }
    out.set_item("summary", summary)?;
    let lines = output
        .members
        .iter()
        .map(|m| m.summary.tension_max.len())
        .max()
        .unwrap_or(0);
    let tensions = |f: fn(&Summary) -> &Vec<f64>| {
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
    // Each line's window statistics, `{stat: (members, lines)}`, and the elevation's.
    for (key, of) in [
        (
            "fairlead_tension_statistics",
            (|s| &s.fairlead_tension) as LineStatistics,
        ),
        ("anchor_tension_statistics", |s| &s.anchor_tension),
    ] {
        let table = PyDict::new(py);
        let per_line = |f: &dyn Fn(&Statistics) -> f64| {
            Array2::from_shape_fn((members, lines), |(m, l)| {
                of(&output.members[m].summary).get(l).map_or(f64::NAN, f)
            })
            .into_pyarray(py)
        };
        for (stat, value) in FLOAT_STATISTICS {
            table.set_item(stat, per_line(&value))?;
        }
        table.set_item("upcrossings", per_line(&upcrossings))?;
        out.set_item(key, table)?;
    }
    let elevation = PyDict::new(py);
    let member = |f: &dyn Fn(&Summary) -> f64| {
        Array1::from_iter(output.members.iter().map(|m| f(&m.summary))).into_pyarray(py)
    };
    for (stat, value) in FLOAT_STATISTICS {
        elevation.set_item(stat, member(&|s| value(&s.wave_elevation)))?;
    }
    elevation.set_item("upcrossings", member(&|s| upcrossings(&s.wave_elevation)))?;
    elevation.set_item("hs", member(&|s| s.wave_elevation.significant))?;
    elevation.set_item("tp", member(&|s| s.peak_period))?;
    out.set_item("wave_elevation_statistics", elevation)?;
    out.set_item(
        "mean_iterations",
        Array1::from_iter(output.members.iter().map(|m| m.summary.mean_iterations))
            .into_pyarray(py),
    )?;
    out.set_item("threads", output.threads)?;
    out.set_item("instruction_set", output.instruction_set.name())?;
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
