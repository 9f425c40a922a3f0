//! One line of the case on its own: its state at the zero pose (the paper's initial
//! configuration, section 6, where it is given so) and its force-excursion curve (section 7,
//! Fig. 7).
use spardyn_mooring::{ExcursionPoint, force_excursion};

use crate::error::SimError;
use crate::model::build_mooring_of;
use crate::mooring::LineSetup;
use crate::spec::CaseSpec;

/// The line at the zero pose and the curve at the requested excursions.
#[derive(Clone, Debug)]
pub struct MooringCurve {
    /// The line (index `line` of the case) at the zero pose.
    pub setup: LineSetup,
    /// Horizontal distance from the spar axis to the line's anchor (m).
    pub anchor_radius: f64,
    pub points: Vec<ExcursionPoint>,
}

/// Line `line` (0-based) of the case, or an error naming the index and the line count.
fn line_of(spec: &CaseSpec, line: usize) -> Result<LineSetup, SimError> {
    let (mut lines, _) = build_mooring_of(spec)?;
    if line >= lines.len() {
        return Err(no_such_line(line, lines.len()));
    }
    Ok(lines.swap_remove(line))
}

/// The error for line `line` of a case of `count` lines that has no such line.
pub(crate) fn no_such_line(line: usize, count: usize) -> SimError {
    SimError::invalid_input(
        "line",
        line,
        format!(
            "must be a line of the case, 0 to {}",
            count.saturating_sub(1)
        ),
        &[],
    )
}

/// H and V of line `line` of the case for fairlead excursions `excursions` (m, positive away
/// from the anchor) at its zero-pose fairlead height.
pub fn mooring_curve(
    spec: &CaseSpec,
    line: usize,
    excursions: &[f64],
) -> Result<MooringCurve, SimError> {
    let setup = line_of(spec, line)?;
    let points = force_excursion(&setup.line, setup.span, setup.height, excursions)?;
    Ok(MooringCurve {
        anchor_radius: setup.anchor_radius,
        setup,
        points,
    })
}

/// The most points per segment [`line_profile`] draws (a plot needs a few hundred).
pub const MAXIMUM_PROFILE_POINTS: usize = 100_000;

/// Points (horizontal distance from the anchor, height above the seabed) along line `line` of
/// the case with its fairlead moved by `excursion` (m).
///
/// # Errors
/// [`SimError::InvalidInput`] for more than [`MAXIMUM_PROFILE_POINTS`] points per segment;
/// the mooring's own for a line that cannot be built or solved.
pub fn line_profile(
    spec: &CaseSpec,
    line: usize,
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
    let setup = line_of(spec, line)?;
    let solution = setup.line.solve(
        setup.span + excursion,
        setup.height,
        Some(setup.solution.guess()),
    )?;
    Ok(setup.line.profile(&solution, points_per_segment))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::paper_a;

    #[test]
    fn a_runaway_point_count_is_an_error() {
        assert!(matches!(
            line_profile(&paper_a(), 0, 0.0, 1 << 62),
            Err(SimError::InvalidInput { field, .. }) if field == "points_per_segment"
        ));
        // The bound itself is drawn: the segments' points, the touchdown and the anchor.
        let points = line_profile(&paper_a(), 0, 0.0, MAXIMUM_PROFILE_POINTS).unwrap();
        assert!(points.len() >= 3 * (MAXIMUM_PROFILE_POINTS - 1));
    }
}
