//! A point mass or buoy at a connection between two segments of a line (MoorDyn's and MoorPy's
//! "point" with mass `m` and displaced volume `v`).

use crate::error::MooringError;
use crate::segment::Segment;

/// A point load at the bottom of one segment (the connection to the next).
///
/// Its net submerged weight `P = (m - rho v) g` (N) is positive for a clump weight and negative
/// for a buoy. Walking down the line from the fairlead, the vertical force drops by `P` at the
/// connection: a clump's weight is taken off it, a buoy's net buoyancy added to it.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// Name used in errors and regime names (`"clump"`, `"buoy"`, ...).
    pub name: String,
    /// Index of the segment just above the connection (fairlead side); never the last one.
    pub after: usize,
    /// Net submerged weight `P` (N): a clump if positive, a buoy if negative, never zero.
    pub weight: f64,
}

impl Point {
    /// Whether the point is a buoy (negative net weight).
    #[must_use]
    pub fn is_buoy(&self) -> bool {
        self.weight < 0.0
    }

    pub(crate) fn validate(&self, segments: &[Segment]) -> Result<(), MooringError> {
        let invalid = |field, value, reason| MooringError::InvalidPoint {
            point: self.name.clone(),
            field,
            value,
            reason,
        };
        if self.after + 1 >= segments.len() {
            return Err(invalid(
                "after",
                self.after as f64,
                "must be a segment with another below it (a connection between two segments)",
            ));
        }
        if !self.weight.is_finite() {
            return Err(invalid("net weight", self.weight, "must be finite"));
        }
        if self.weight == 0.0 {
            return Err(invalid(
                "net weight",
                self.weight,
                "is zero (mass = water density x volume): neither a clump nor a buoy",
            ));
        }
        Ok(())
    }
}

/// The net point load at the bottom of each segment (N, 0 where none; several points at one
/// connection add up), one entry per segment.
pub(crate) fn point_loads(segments: &[Segment], points: &[Point]) -> Vec<f64> {
    let mut loads = vec![0.0; segments.len()];
    for point in points {
        loads[point.after] += point.weight;
    }
    loads
}
