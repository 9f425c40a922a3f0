//! Errors of the hydrodynamic models: every variant names the offending input and its value.

use thiserror::Error;

/// Invalid input to a hydrodynamic model, or a solve that did not converge.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum HydroError {
    /// A quantity that must be positive and finite is not.
    #[error("{field} = {value} must be positive and finite")]
    NotPositive {
        /// The input's name, e.g. `sections[2].top_diameter`.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// A quantity that must be finite and at least `minimum` is not.
    #[error("{field} = {value} must be finite and at least {minimum}")]
    BelowMinimum {
        /// The input's name.
        field: String,
        /// The rejected value.
        value: f64,
        /// The smallest accepted value.
        minimum: f64,
    },
    /// A quantity that must lie strictly between two bounds does not.
    #[error("{field} = {value} must lie strictly between {lower} and {upper}")]
    OutOfRange {
        /// The input's name.
        field: String,
        /// The rejected value.
        value: f64,
        /// Lower bound (excluded).
        lower: f64,
        /// Upper bound (excluded).
        upper: f64,
    },
    /// A quantity that must be finite is not.
    #[error("{field} = {value} must be finite")]
    NotFinite {
        /// The input's name.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// The hull has no sections.
    #[error("the hull needs at least one section")]
    NoSections,
    /// Fewer Morison strips than hull sections: every section needs one strip at least.
    #[error(
        "hydrodynamics.strip_count = {strip_count} is below the number of hull sections ({sections})"
    )]
    TooFewStrips {
        /// The requested total number of strips.
        strip_count: usize,
        /// The number of hull sections.
        sections: usize,
    },
    /// More Morison strips than [`MAXIMUM_STRIPS`](crate::morison::MAXIMUM_STRIPS).
    #[error("hydrodynamics.strip_count = {strip_count} is above the maximum {maximum}")]
    TooManyStrips {
        /// The requested total number of strips.
        strip_count: usize,
        /// The largest accepted number.
        maximum: usize,
    },
    /// The keel would sit at or below the seabed.
    #[error("the draft {draft} m must be less than the water depth {water_depth} m")]
    KeelBelowSeabed {
        /// Hull draft (m).
        draft: f64,
        /// Water depth (m).
        water_depth: f64,
    },
    /// An irregular sea (spectrum, discretization, spreading or current) that cannot be built.
    #[error("{field} = {value}: {reason}")]
    InvalidSea {
        /// The case key, e.g. `waves.frequencies[3]`.
        field: String,
        /// The rejected value.
        value: String,
        /// What is wrong with it.
        reason: String,
    },
    /// Newton's iteration on the dispersion relation did not reach machine precision.
    #[error(
        "the dispersion relation did not converge for period {period} s, depth {water_depth} m \
         (relative residual {residual})"
    )]
    DispersionNotConverged {
        /// Wave period (s).
        period: f64,
        /// Water depth (m).
        water_depth: f64,
        /// Relative residual `|omega^2 - g k tanh(k h)| / omega^2` at the last iterate.
        residual: f64,
    },
}

impl HydroError {
    /// The input an error about one input names, and what is wrong with its value (the value
    /// included); `None` for the others.
    #[must_use]
    pub fn field_and_reason(&self) -> Option<(&str, String)> {
        match self {
            Self::NotPositive { field, value } => {
                Some((field, format!("must be positive and finite (got {value})")))
            }
            Self::BelowMinimum {
                field,
                value,
                minimum,
            } => Some((
                field,
                format!("must be finite and at least {minimum} (got {value})"),
            )),
            Self::OutOfRange {
                field,
                value,
                lower,
                upper,
            } => Some((
                field,
                format!("must lie strictly between {lower} and {upper} (got {value})"),
            )),
            Self::NotFinite { field, value } => {
                Some((field, format!("must be finite (got {value})")))
            }
            Self::InvalidSea {
                field,
                value,
                reason,
            } => Some((field, format!("{reason} (got {value})"))),
            _ => None,
        }
    }
}

/// `Ok(value)` if `value` is positive and finite, else [`HydroError::NotPositive`].
pub(crate) fn positive(field: impl Into<String>, value: f64) -> Result<f64, HydroError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(HydroError::NotPositive {
            field: field.into(),
            value,
        })
    }
}

/// `Ok(value)` if `value` is finite and at least `minimum`, else [`HydroError::BelowMinimum`].
pub(crate) fn at_least(
    field: impl Into<String>,
    value: f64,
    minimum: f64,
) -> Result<f64, HydroError> {
    if value.is_finite() && value >= minimum {
        Ok(value)
    } else {
        Err(HydroError::BelowMinimum {
            field: field.into(),
            value,
            minimum,
        })
    }
}

/// `Ok(value)` if `lower < value < upper`, else [`HydroError::OutOfRange`].
pub(crate) fn strictly_between(
    field: impl Into<String>,
    value: f64,
    lower: f64,
    upper: f64,
) -> Result<f64, HydroError> {
    if value > lower && value < upper {
        Ok(value)
    } else {
        Err(HydroError::OutOfRange {
            field: field.into(),
            value,
            lower,
            upper,
        })
    }
}

/// `Ok(value)` if `value` is finite, else [`HydroError::NotFinite`].
pub(crate) fn finite(field: impl Into<String>, value: f64) -> Result<f64, HydroError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(HydroError::NotFinite {
            field: field.into(),
            value,
        })
    }
}
