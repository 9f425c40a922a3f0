//! Errors of the hydrodynamic models: every variant names the offending input and its value.

use spardyn_report::{Shown, shown};
use thiserror::Error;

/// Invalid input to a hydrodynamic model, or a solve that did not converge.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum HydroError {
    /// A quantity that must be positive and finite is not.
    #[error("{field} = {} must be positive and finite", shown(*.value))]
    NotPositive {
        /// The input's name, e.g. `sections[2].top_diameter`.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// A quantity that must be finite and at least `minimum` is not.
    #[error("{field} = {} must be finite and at least {}", shown(*.value), shown(*.minimum))]
    BelowMinimum {
        /// The input's name.
        field: String,
        /// The rejected value.
        value: f64,
        /// The smallest accepted value.
        minimum: f64,
    },
    /// A quantity that must lie strictly between two bounds does not.
    #[error(
        "{field} = {} must lie strictly between {} and {}",
        shown(*.value),
        shown(*.lower),
        shown(*.upper)
    )]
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
    #[error("{field} = {} must be finite", shown(*.value))]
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
    #[error(
        "the draft {} m must be less than the water depth {} m",
        shown(*.draft),
        shown(*.water_depth)
    )]
    KeelBelowSeabed {
        /// Hull draft (m).
        draft: f64,
        /// Water depth (m).
        water_depth: f64,
    },
    /// A sea (a regular wave, a spectrum, its discretization, spreading or current) that cannot
    /// be built.
    #[error("{field} = {value}: {reason}")]
    InvalidSea {
        /// The case key, e.g. `waves.frequencies[3]`.
        field: String,
        /// The rejected value.
        value: String,
        /// What is wrong with it.
        reason: String,
        /// The other case keys it was judged with (`waves.frequencies` for the densities).
        involves: Vec<&'static str>,
    },
    /// The dispersion relation `x tanh x = omega^2 h / g` has no wave number a double holds:
    /// `omega^2 h / g`, or `k = x / h` itself, overflows, underflows or is not finite.
    #[error(
        "the dispersion relation has no wave number a double holds for period {} s in {} m of \
         water (omega^2 h / g = {}): it is beyond a double's range",
        shown(*.period),
        shown(*.water_depth),
        shown(*.depth_ratio)
    )]
    DispersionOutOfRange {
        /// Wave period (s).
        period: f64,
        /// Water depth (m).
        water_depth: f64,
        /// `omega^2 h / g`.
        depth_ratio: f64,
    },
    /// Newton's iteration on the dispersion relation did not reach machine precision.
    #[error(
        "the dispersion relation did not converge for period {} s, depth {} m \
         (relative residual {})",
        shown(*.period),
        shown(*.water_depth),
        shown(*.residual)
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
    /// [`HydroError::InvalidSea`] for `field`'s `value` (shown to six digits) and the reason.
    pub(crate) fn invalid_sea(
        field: impl Into<String>,
        value: impl Shown,
        reason: impl Into<String>,
    ) -> Self {
        Self::invalid_sea_judged(field, value, reason, &[])
    }

    /// [`HydroError::invalid_sea`] judged with the other case keys `involves`.
    pub(crate) fn invalid_sea_judged(
        field: impl Into<String>,
        value: impl Shown,
        reason: impl Into<String>,
        involves: &[&'static str],
    ) -> Self {
        Self::InvalidSea {
            field: field.into(),
            value: value.shown(),
            reason: reason.into(),
            involves: involves.to_vec(),
        }
    }

    /// The other case keys an input error was judged with (none but for a sea's rules across
    /// its keys).
    #[must_use]
    pub fn involves(&self) -> &[&'static str] {
        match self {
            Self::InvalidSea { involves, .. } => involves,
            _ => &[],
        }
    }

    /// This error with a [`HydroError::DispersionOutOfRange`] blamed on the input `field` of
    /// `value` that set the frequency (an [`HydroError::InvalidSea`]); any other unchanged.
    pub(crate) fn dispersion_blamed_on(self, field: impl Into<String>, value: f64) -> Self {
        match self {
            Self::DispersionOutOfRange {
                water_depth,
                depth_ratio,
                ..
            } => Self::invalid_sea(
                field,
                value,
                format!(
                    "is beyond a double's range for the dispersion relation: no wave number a \
                     double holds in h = {} m (omega^2 h / g = {})",
                    shown(water_depth),
                    shown(depth_ratio)
                ),
            ),
            other => other,
        }
    }

    /// The input an error about one input names, and what is wrong with its value (the value
    /// included, as `must be positive and finite (got -1)`); `None` for the others. Read off
    /// the message, `{field} = {value} {requirement}`, so that each requirement is worded once.
    #[must_use]
    pub fn field_and_reason(&self) -> Option<(&str, String)> {
        let (field, value) = match self {
            Self::NotPositive { field, value }
            | Self::BelowMinimum { field, value, .. }
            | Self::OutOfRange { field, value, .. }
            | Self::NotFinite { field, value } => (field, shown(*value)),
            Self::InvalidSea { field, value, .. } => (field, value.clone()),
            _ => return None,
        };
        let message = self.to_string();
        let requirement = message.strip_prefix(&format!("{field} = {value}"))?;
        let requirement = requirement.trim_start_matches([':', ' ']);
        Some((field, format!("{requirement} (got {value})")))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_field_and_reason_of_each_input_error() {
        let cases = [
            (
                positive("waves.period", -1.0),
                "waves.period",
                "must be positive and finite (got -1)",
            ),
            (
                at_least("waves.gamma", 0.5, 1.0),
                "waves.gamma",
                "must be finite and at least 1 (got 0.5)",
            ),
            (
                strictly_between("waves.height", 2000.0, 0.0, 1828.8),
                "waves.height",
                "must lie strictly between 0 and 1828.8 (got 2000)",
            ),
            (
                finite("heading", f64::NAN),
                "heading",
                "must be finite (got NaN)",
            ),
        ];
        for (error, field, reason) in cases {
            let error = error.unwrap_err();
            assert_eq!(error.field_and_reason(), Some((field, reason.to_owned())));
        }
        let sea = HydroError::InvalidSea {
            field: "waves.frequency_min".into(),
            value: "0.5".into(),
            reason: "the spectrum has no energy".into(),
            involves: vec![],
        };
        assert_eq!(
            sea.field_and_reason(),
            Some((
                "waves.frequency_min",
                "the spectrum has no energy (got 0.5)".into()
            ))
        );
        assert_eq!(HydroError::NoSections.field_and_reason(), None);
    }
}
