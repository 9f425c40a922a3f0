//! Errors of the simulation layer; each wraps the error of the crate it came from.
use thiserror::Error;

/// Anything that can go wrong building or running a case.
#[derive(Debug, Error)]
pub enum SimError {
    /// A case field with a value the core cannot use.
    #[error("{field}: {reason} (got {value})")]
    InvalidInput { field: String, value: String, reason: String },
    #[error("the mass matrix is not positive definite")]
    MassNotPositiveDefinite,
    #[error("the eigenvalue solver did not converge")]
    EigenNotConverged,
    #[error("cancelled before it finished")]
    Cancelled,
}
