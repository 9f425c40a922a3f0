//! Case dicts (from `spardyn.cases.Case.native()`) into the core's `CaseSpec`.
use pyo3::prelude::*;
use spardyn_sim::spec::CaseSpec;

use crate::errors::{PyCoreErr, case_shape_error};

/// The core specification of a validated case dict.
pub fn extract_case(case: &Bound<'_, PyAny>) -> PyResult<CaseSpec> {
    pythonize::depythonize(case).map_err(|e| case_shape_error(&e))
}

/// The physically doubtful inputs of `case` (``Case.native()``): ``(field, reason,
/// involves)`` triples, ``involves`` the other keys each was judged with, in the order of
/// `spardyn_sim::plausibility` (microseconds of work: the GIL is kept).
#[pyfunction]
pub fn case_warnings(
    case: &Bound<'_, PyAny>,
) -> PyResult<Vec<(&'static str, String, Vec<&'static str>)>> {
    let spec = extract_case(case)?;
    Ok(spardyn_sim::plausibility::warnings(&spec)
        .into_iter()
        .map(|warning| (warning.field, warning.reason, warning.involves))
        .collect())
}

/// Checks `case` (``Case.native()``) against the core's rules of single values and across
/// fields (`spardyn_sim::rules`); raises the first broken one as an ``InputError`` with its
/// ``field``, ``reason`` and ``involves`` (microseconds of work: the GIL is kept).
#[pyfunction]
pub fn check_case(case: &Bound<'_, PyAny>) -> PyResult<()> {
    let spec = extract_case(case)?;
    spardyn_sim::rules::check(&spec).map_err(|error| PyCoreErr(error).into())
}

/// The range of every ranged case key (`spardyn_sim::ranges::RANGES`, in file order): `(key,
/// bounds)`, the bounds in JSON Schema's words (`Range::bounds`), `[]` in a key standing for an
/// entry of an array of tables.
#[pyfunction]
pub fn case_ranges() -> Vec<(&'static str, Vec<(&'static str, f64)>)> {
    spardyn_sim::ranges::RANGES
        .iter()
        .map(|(key, range)| (*key, range.bounds()))
        .collect()
}
