//! Errors of the simulation layer; each wraps the error of the crate it came from.
pub use spardyn_report::{Shown, shown, shown_time};
use thiserror::Error;

/// Anything that can go wrong building or running a case.
#[derive(Debug, Error)]
pub enum SimError {
    /// A case field with a value the core cannot use, alone or with the other fields it was
    /// judged with (`involves`: the hull and the water for a spar too heavy to float); a key
    /// that is missing has no value (`value` empty).
    #[error("{field}: {reason}{}", got(value))]
    InvalidInput {
        field: String,
        value: String,
        reason: String,
        involves: Vec<String>,
    },
    #[error("the mass matrix is not positive definite")]
    MassNotPositiveDefinite,
    #[error("the eigenvalue solver did not converge")]
    EigenNotConverged,
    #[error("cancelled before it finished")]
    Cancelled,
    #[error("the stiffness matrix is singular: no static equilibrium step")]
    SingularStiffness,
    #[error("no still-water equilibrium found (residual {} N)", shown(*.residual))]
    NoEquilibrium { residual: f64 },
    #[error("mooring: {0}")]
    Mooring(#[from] spardyn_mooring::MooringError),
    /// Shown as the hydrodynamics crate words it: its fields are named as the case names them
    /// (`waves.significant_height`) or are the crate's own inputs (`water_depth`), and a
    /// `hydrodynamics:` prefix read as the case's `[hydrodynamics]` table.
    #[error(transparent)]
    Hydro(#[from] spardyn_hydro::HydroError),
    #[error("at t = {} s: {source}", shown_time(*.time))]
    Load { time: f64, source: Box<SimError> },
    #[error(
        "Newmark step to t = {} s not converged after {iterations} iterations \
         (simulation.maximum_iterations): relative displacement change {} in {dof}, above \
         simulation.tolerance = {}",
        shown_time(*.time),
        shown(*.residual),
        shown(*.tolerance)
    )]
    NotConverged {
        time: f64,
        dof: &'static str,
        residual: f64,
        iterations: usize,
        /// The run's `simulation.tolerance`.
        tolerance: f64,
    },
    #[error(
        "the drag linearization did not converge in {iterations} iterations \
         (relative change of the strip coefficients {change:e})"
    )]
    DragNotLinearized { iterations: usize, change: f64 },
    #[error("non-finite {dof} at t = {} s", shown_time(*.time))]
    NonFinite { time: f64, dof: &'static str },
    #[error("singular effective stiffness at t = {} s", shown_time(*.time))]
    SingularEffectiveStiffness { time: f64 },
}

/// ` (got VALUE)` after an input error's reason; nothing for a missing key (no value).
fn got(value: &str) -> String {
    if value.is_empty() {
        String::new()
    } else {
        format!(" (got {value})")
    }
}

/// An input error's key ([`SimError::field_error`]).
#[derive(Clone, Debug, PartialEq)]
pub struct FieldError {
    /// The dotted input key, e.g. `spar.weight`.
    pub field: String,
    /// What is wrong with its value, the value included.
    pub reason: String,
    /// The other keys it was judged with.
    pub involves: Vec<String>,
}

/// What kind of failure an error is, for front ends: bad input, a mooring line that cannot be
/// solved, a solver that did not converge, or a cancelled run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    Input,
    Catenary,
    Convergence,
    Cancelled,
}

impl ErrorKind {
    /// The name of the Python exception class (`spardyn.errors`) for this kind.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Input => "InputError",
            Self::Catenary => "CatenaryError",
            Self::Convergence => "ConvergenceError",
            Self::Cancelled => "Cancelled",
        }
    }
}

fn mooring_kind(error: &spardyn_mooring::MooringError) -> ErrorKind {
    use spardyn_mooring::MooringError as E;
    match error {
        E::InvalidSegment { .. }
        | E::InvalidPoint { .. }
        | E::InvalidInput { .. }
        | E::FairleadBelowSeabed { .. }
        | E::FairleadAboveWater { .. } => ErrorKind::Input,
        E::Slack { .. }
        | E::Overstretched { .. }
        | E::TensionLimit { .. }
        | E::NoInitialConfiguration { .. }
        | E::AmbiguousInitialConfiguration { .. }
        | E::DegenerateInitialConfiguration { .. }
        | E::BuoyNotSuspended { .. } => ErrorKind::Catenary,
        E::NotConverged { .. } => ErrorKind::Convergence,
        E::InLine { source, .. } => mooring_kind(source),
    }
}

impl SimError {
    /// [`SimError::InvalidInput`]: `field`'s `value` (a number shown to six digits) is wrong for
    /// `reason`, judged with the other fields `involves` (none for a value wrong on its own).
    pub fn invalid_input(
        field: impl Into<String>,
        value: impl Shown,
        reason: impl Into<String>,
        involves: &[&str],
    ) -> Self {
        Self::invalid_keys(
            field,
            value,
            reason,
            involves.iter().map(|&key| key.to_owned()).collect(),
        )
    }

    /// [`SimError::invalid_input`] judged with keys made at run time (`mooring.lines[2].anchor`).
    pub fn invalid_keys(
        field: impl Into<String>,
        value: impl Shown,
        reason: impl Into<String>,
        involves: Vec<String>,
    ) -> Self {
        Self::InvalidInput {
            field: field.into(),
            value: value.shown(),
            reason: reason.into(),
            involves,
        }
    }

    /// An input error whose `reason` states the value itself, or says that the key is missing
    /// (and what may replace it), judged with `involves`.
    pub fn stated(
        field: impl Into<String>,
        reason: impl Into<String>,
        involves: Vec<String>,
    ) -> Self {
        Self::InvalidInput {
            field: field.into(),
            value: String::new(),
            reason: reason.into(),
            involves,
        }
    }

    /// What an input error says about one input key, for a front end that can say which file
    /// set each key; `None` for the other errors.
    #[must_use]
    pub fn field_error(&self) -> Option<FieldError> {
        match self {
            Self::InvalidInput {
                field,
                value,
                reason,
                involves,
            } => Some(FieldError {
                field: field.clone(),
                reason: format!("{reason}{}", got(value)),
                involves: involves.clone(),
            }),
            Self::Hydro(error) => error.field_and_reason().map(|(field, reason)| FieldError {
                field: field.to_owned(),
                reason,
                involves: error.involves().iter().map(|&key| key.to_owned()).collect(),
            }),
            _ => None,
        }
    }

    #[must_use]
    pub fn kind(&self) -> ErrorKind {
        match self {
            Self::InvalidInput { .. } | Self::MassNotPositiveDefinite | Self::Hydro(_) => {
                ErrorKind::Input
            }
            Self::Mooring(error) => mooring_kind(error),
            Self::Load { source, .. } => source.kind(),
            Self::Cancelled => ErrorKind::Cancelled,
            Self::EigenNotConverged
            | Self::SingularStiffness
            | Self::NoEquilibrium { .. }
            | Self::NotConverged { .. }
            | Self::DragNotLinearized { .. }
            | Self::NonFinite { .. }
            | Self::SingularEffectiveStiffness { .. } => ErrorKind::Convergence,
        }
    }
}
