//! A uniform piece of a mooring line (chain, wire, clump weight).

use crate::error::MooringError;

/// A uniform segment of a mooring line.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// Name used in errors and regime names (`"mooring_line"`, `"clump"`, ...).
    pub name: String,
    /// Unstretched length `L` (m).
    pub length: f64,
    /// Submerged weight per unstretched length `w` (N/m).
    pub weight_per_length: f64,
    /// Axial stiffness `EA` (N).
    pub axial_stiffness: f64,
    /// Diameter (m); not used by the quasi-static line, carried for the system's users.
    pub diameter: f64,
    /// Largest tension the segment may carry (N), if any.
    pub maximum_tension: Option<f64>,
}

impl Segment {
    /// Total submerged weight `w L` (N).
    #[must_use]
    pub fn weight(&self) -> f64 {
        self.weight_per_length * self.length
    }

    /// Checks every field; `check_length = false` skips the length (the unknown of the
    /// initial configuration).
    pub(crate) fn validate(&self, check_length: bool) -> Result<(), MooringError> {
        let positive = [
            ("length", self.length, check_length),
            ("weight_per_length", self.weight_per_length, true),
            ("axial_stiffness", self.axial_stiffness, true),
            ("diameter", self.diameter, true),
            (
                "maximum_tension",
                self.maximum_tension.unwrap_or(1.0),
                self.maximum_tension.is_some(),
            ),
        ];
        for (field, value, check) in positive {
            if !check {
                continue;
            }
            let reason = if !value.is_finite() {
                "must be finite"
            } else if value <= 0.0 {
                "must be positive"
            } else {
                continue;
            };
            return Err(MooringError::InvalidSegment {
                segment: self.name.clone(),
                field,
                value,
                reason,
            });
        }
        Ok(())
    }
}
