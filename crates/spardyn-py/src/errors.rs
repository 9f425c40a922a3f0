//! One mapping from core errors to the Python exception hierarchy of `spardyn.errors`.
use pyo3::exceptions::PyKeyboardInterrupt;
use pyo3::prelude::*;
use spardyn_sim::{ErrorKind, SimError};

pyo3::import_exception!(spardyn.errors, InputError);
pyo3::import_exception!(spardyn.errors, CatenaryError);
pyo3::import_exception!(spardyn.errors, ConvergenceError);

/// A core error on its way to Python (a newtype, for the orphan rule).
pub struct PyCoreErr(pub SimError);

impl From<SimError> for PyCoreErr {
    fn from(error: SimError) -> Self {
        Self(error)
    }
}

impl From<spardyn_mooring::MooringError> for PyCoreErr {
    fn from(error: spardyn_mooring::MooringError) -> Self {
        Self(SimError::from(error))
    }
}

impl From<PyCoreErr> for PyErr {
    /// The exception of the error's kind; an input error naming a key also carries it as the
    /// attributes `field`, `reason` and `involves` (the other keys it was judged with), for
    /// `Case` to say which file set each key.
    fn from(PyCoreErr(error): PyCoreErr) -> Self {
        let message = error.to_string();
        let exception = match error.kind() {
            ErrorKind::Input => InputError::new_err(message),
            ErrorKind::Catenary => CatenaryError::new_err(message),
            ErrorKind::Convergence => ConvergenceError::new_err(message),
            ErrorKind::Cancelled => PyKeyboardInterrupt::new_err(message),
        };
        if let Some(named) = error.field_error() {
            Python::attach(|py| {
                let value = exception.value(py);
                // Setting an attribute on a fresh exception instance cannot fail; if it did,
                // the exception would still carry the whole message.
                let _ = value.setattr("field", named.field);
                let _ = value.setattr("reason", named.reason);
                let _ = value.setattr("involves", named.involves);
            });
        }
        exception
    }
}

/// A case dict that does not have the shape of a case.
pub fn case_shape_error(error: &pythonize::PythonizeError) -> PyErr {
    InputError::new_err(format!("case: {error}"))
}
