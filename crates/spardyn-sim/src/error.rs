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
    #[error("the stiffness matrix is singular: no static equilibrium step")]
    SingularStiffness,
    #[error("no still-water equilibrium found (residual {residual:e} N)")]
    NoEquilibrium { residual: f64 },
    #[error("mooring: {0}")]
    Mooring(#[from] spardyn_mooring::MooringError),
    #[error("hydrodynamics: {0}")]
    Hydro(#[from] spardyn_hydro::HydroError),
    #[error("at t = {time} s: {source}")]
    Load { time: f64, source: Box<SimError> },
    #[error(
        "Newmark step to t = {time} s not converged after {iterations} iterations: \
         relative displacement change {residual:e} in {dof}"
    )]
    NotConverged { time: f64, dof: &'static str, residual: f64, iterations: usize },
    #[error("non-finite {dof} at t = {time} s")]
    NonFinite { time: f64, dof: &'static str },
    #[error("singular effective stiffness at t = {time} s")]
    SingularEffectiveStiffness { time: f64 },
}
