//! Case dicts (from `spardyn.cases.Case.native()`) into the core's `CaseSpec`.
use pyo3::prelude::*;
use spardyn_sim::spec::CaseSpec;

use crate::errors::case_shape_error;

/// The core specification of a validated case dict.
pub fn extract_case(case: &Bound<'_, PyAny>) -> PyResult<CaseSpec> {
    pythonize::depythonize(case).map_err(|e| case_shape_error(&e))
}
