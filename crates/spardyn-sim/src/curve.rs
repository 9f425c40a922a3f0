//! One line of the case on its own: the paper's initial configuration (section 6) and its
//! force-excursion curve (section 7, Fig. 7).
use spardyn_mooring::{ExcursionPoint, InitialConfiguration, force_excursion};

use crate::error::SimError;
use crate::model::build_mooring_of;
use crate::spec::CaseSpec;

/// The initial configuration and the curve at the requested excursions.
#[derive(Clone, Debug)]
pub struct MooringCurve {
    pub initial: InitialConfiguration,
    /// Horizontal distance from the spar axis to each anchor (m).
    pub anchor_radius: f64,
    pub points: Vec<ExcursionPoint>,
}

/// H and V of one line of the case for fairlead excursions `excursions` (m, positive away
/// from the anchor) at the initial fairlead height.
pub fn mooring_curve(spec: &CaseSpec, excursions: &[f64]) -> Result<MooringCurve, SimError> {
    let (initial, _) = build_mooring_of(spec)?;
    let points = force_excursion(&initial.line, initial.span, initial.height, excursions)?;
    let anchor_radius = spec.mooring.fairlead_radius + initial.span;
    Ok(MooringCurve {
        initial,
        anchor_radius,
        points,
    })
}

/// The most points per segment [`line_profile`] draws (a plot needs a few hundred).
pub const MAXIMUM_PROFILE_POINTS: usize = 100_000;

/// Points (horizontal distance from the anchor, height above the seabed) along one line of
/// the case with its fairlead moved by `excursion` (m).
///
/// # Errors
/// [`SimError::InvalidInput`] for more than [`MAXIMUM_PROFILE_POINTS`] points per segment;
/// the mooring's own for a line that cannot be built or solved.
pub fn line_profile(
    spec: &CaseSpec,
    excursion: f64,
    points_per_segment: usize,
) -> Result<Vec<(f64, f64)>, SimError> {
    if points_per_segment > MAXIMUM_PROFILE_POINTS {
        return Err(SimError::invalid_input(
            "points_per_segment",
            points_per_segment,
            format!("must be at most {MAXIMUM_PROFILE_POINTS}"),
            &[],
        ));
    }
    let (initial, _) = build_mooring_of(spec)?;
    let solution = initial.line.solve(
        initial.span + excursion,
        initial.height,
        Some(initial.solution.guess()),
    )?;
    Ok(initial.line.profile(&solution, points_per_segment))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::paper_a;

    #[test]
    fn a_runaway_point_count_is_an_error() {
        assert!(matches!(
            line_profile(&paper_a(), 0.0, 1 << 62),
            Err(SimError::InvalidInput { field, .. }) if field == "points_per_segment"
        ));
        // The bound itself is drawn: the segments' points, the touchdown and the anchor.
        let points = line_profile(&paper_a(), 0.0, MAXIMUM_PROFILE_POINTS).unwrap();
        assert!(points.len() >= 3 * (MAXIMUM_PROFILE_POINTS - 1));
    }
}
