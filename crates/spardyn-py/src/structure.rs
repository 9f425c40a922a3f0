//! `mass_properties` and `still_water`: what `spardyn info` reports of a case.
use nalgebra::{Matrix3, Matrix6};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use spardyn_sim::still_water::LinesAt;

use crate::case::extract_case;
use crate::errors::PyCoreErr;
use crate::instruction_set::by_default;

fn rows3(m: &Matrix3<f64>) -> Vec<Vec<f64>> {
    (0..3).map(|i| m.row(i).iter().copied().collect()).collect()
}

fn rows6(m: &Matrix6<f64>) -> Vec<Vec<f64>> {
    (0..6).map(|i| m.row(i).iter().copied().collect()).collect()
}

/// The system's mass properties of `case` (``Case.native()``): the platform and
/// ``spar.masses`` assembled by the parallel-axis theorem, the CG wherever it is (off the axis
/// too), without building the rest of the model.
///
/// Returns
/// -------
/// dict
///     ``mass`` (kg), ``cg`` ([x, y, z] m from the still-water level on the axis at the zero
///     pose), ``inertia`` (3x3 kg m2 about the CG, products of inertia included).
#[pyfunction]
pub fn mass_properties<'py>(
    py: Python<'py>,
    case: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = extract_case(case)?;
    let (_, system) = spardyn_sim::structure::system_mass_properties(&spec).map_err(PyCoreErr)?;
    let out = PyDict::new(py);
    out.set_item("mass", system.mass)?;
    out.set_item("cg", system.centre.as_slice().to_vec())?;
    out.set_item("inertia", rows3(&system.inertia))?;
    Ok(out)
}

fn lines_dict<'py>(py: Python<'py>, lines: &LinesAt) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("pose", lines.pose.as_slice().to_vec())?;
    out.set_item("fairlead_tensions", lines.fairlead_tensions.clone())?;
    out.set_item("horizontal_forces", lines.horizontal_forces.clone())?;
    out.set_item("mooring_force", lines.force.as_slice().to_vec())?;
    out.set_item("mooring_stiffness", rows6(&lines.stiffness))?;
    Ok(out)
}

/// The model of `case` in still water: the mass the model carries, the hydrostatics, and the
/// lines at the undisplaced position and at the equilibrium (the GIL released while building).
///
/// Returns
/// -------
/// dict
///     ``mass``, ``cg``, ``inertia`` (as ``mass_properties``, the model's: with
///     ``imbalance = "ballast"`` its weight), ``weight``, ``buoyancy`` (N),
///     ``displaced_volume`` (m3), ``structural_mass``, ``added_mass``,
///     ``hydrostatic_stiffness``, ``additional_stiffness`` (6x6 about the CG),
///     ``undisplaced`` and ``equilibrium`` (each ``pose``, ``fairlead_tensions``,
///     ``horizontal_forces``, ``mooring_force``, ``mooring_stiffness``: the lines only, about
///     the CG) and ``periods`` (the eigenproblem's, s, at the equilibrium).
#[pyfunction]
pub fn still_water<'py>(py: Python<'py>, case: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
    let spec = extract_case(case)?;
    let (spar, state, periods) = py
        .detach(|| {
            by_default(|| -> Result<_, spardyn_sim::SimError> {
                let spar = spardyn_sim::model::Spar::build(&spec)?;
                let state = spar.still_water()?;
                let periods = spar.periods(&spar.equilibrium)?;
                Ok((spar, state, periods))
            })
        })
        .map_err(PyCoreErr)?;
    let out = PyDict::new(py);
    let system = &spar.mass_properties;
    out.set_item("mass", system.mass)?;
    out.set_item("cg", system.centre.as_slice().to_vec())?;
    out.set_item("inertia", rows3(&system.inertia))?;
    out.set_item("weight", spar.weight)?;
    out.set_item("buoyancy", spar.hydrostatics.buoyancy)?;
    out.set_item("displaced_volume", spar.hydrostatics.displaced_volume)?;
    out.set_item("structural_mass", rows6(&spar.structural_mass))?;
    out.set_item("added_mass", rows6(&spar.added_mass))?;
    out.set_item("hydrostatic_stiffness", rows6(&spar.hydrostatics.stiffness))?;
    out.set_item(
        "additional_stiffness",
        rows6(&(spar.linear_stiffness - spar.hydrostatics.stiffness)),
    )?;
    out.set_item("undisplaced", lines_dict(py, &state.undisplaced)?)?;
    out.set_item("equilibrium", lines_dict(py, &state.equilibrium)?)?;
    out.set_item("periods", periods.eigen.as_slice().to_vec())?;
    Ok(out)
}
