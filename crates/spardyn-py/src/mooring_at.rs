//! `mooring_at` and `mooring_line_profile`: the case's lines on their own at a pose (`spardyn_sim::mooring_at`), for `spardyn.mooring`.
use pyo3::prelude::*;
use pyo3::types::PyDict;
use spardyn_sim::mooring_at::CaseMooring;

use crate::case::extract_case;
use crate::errors::PyCoreErr;
use crate::instruction_set::by_default;

/// The lines of `case` at `pose` (m, rad, from the design position; the still-water
/// equilibrium when `None`).
///
/// Returns
/// -------
/// dict
///     ``pose`` (6), ``equilibrium`` (6), ``force`` (6: N, N m), ``stiffness`` (6 lists of 6: N/m,
///     N, N m/rad, the lines alone), and per line (lists, one entry a line): ``fairlead`` and
///     ``anchor`` ([x, y, z] m, origin at the still water level on the design axis),
///     ``fairlead_tension``, ``anchor_tension``, ``horizontal_force``, ``vertical_force`` (N),
///     ``span``, ``height``, ``grounded_length`` (m), ``regime`` (names).
#[pyfunction]
#[pyo3(signature = (case, pose=None))]
pub fn mooring_at<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
    pose: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = extract_case(case)?;
    let (mooring, at) = py
        .detach(|| {
            by_default(|| -> Result<_, spardyn_sim::SimError> {
                let mooring = CaseMooring::build(&spec)?;
                let pose = mooring.pose(pose.as_deref())?;
                let at = mooring.at(&pose)?;
                Ok((mooring, at))
            })
        })
        .map_err(PyCoreErr)?;
    let out = PyDict::new(py);
    out.set_item("pose", at.pose.as_slice().to_vec())?;
    out.set_item("equilibrium", mooring.equilibrium.as_slice().to_vec())?;
    out.set_item("force", at.force.as_slice().to_vec())?;
    let rows: Vec<Vec<f64>> = at
        .stiffness
        .row_iter()
        .map(|row| row.iter().copied().collect())
        .collect();
    out.set_item("stiffness", rows)?;
    let lines = &at.lines;
    let point = |p: &nalgebra::Vector3<f64>| vec![p.x, p.y, p.z];
    out.set_item(
        "fairlead",
        lines.iter().map(|l| point(&l.fairlead)).collect::<Vec<_>>(),
    )?;
    out.set_item(
        "anchor",
        lines.iter().map(|l| point(&l.anchor)).collect::<Vec<_>>(),
    )?;
    let column = |f: fn(&spardyn_mooring::LineSolution) -> f64| {
        lines.iter().map(|l| f(&l.solution)).collect::<Vec<_>>()
    };
    out.set_item("fairlead_tension", column(|s| s.fairlead_tension))?;
    out.set_item("anchor_tension", column(|s| s.anchor_tension))?;
    out.set_item("horizontal_force", column(|s| s.horizontal_force))?;
    out.set_item("vertical_force", column(|s| s.vertical_force))?;
    out.set_item("span", column(|s| s.span))?;
    out.set_item("height", column(|s| s.height))?;
    out.set_item("grounded_length", column(|s| s.grounded_length))?;
    out.set_item(
        "regime",
        lines
            .iter()
            .map(|l| l.solution.regime_name.clone())
            .collect::<Vec<_>>(),
    )?;
    Ok(out)
}

/// Points along line `line` of `case` at `pose` (as [`mooring_at`]) from its anchor to its
/// fairlead: a list of [x, y, z] (m, origin at the still water level on the design axis).
#[pyfunction]
#[pyo3(signature = (case, pose=None, line=0, points_per_segment=50))]
pub fn mooring_line_profile(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    pose: Option<Vec<f64>>,
    line: usize,
    points_per_segment: usize,
) -> PyResult<Vec<[f64; 3]>> {
    let spec = extract_case(case)?;
    let points = py
        .detach(|| {
            by_default(|| -> Result<_, spardyn_sim::SimError> {
                let mooring = CaseMooring::build(&spec)?;
                let pose = mooring.pose(pose.as_deref())?;
                mooring.profile(&pose, line, points_per_segment)
            })
        })
        .map_err(PyCoreErr)?;
    Ok(points.iter().map(|p| [p.x, p.y, p.z]).collect())
}
