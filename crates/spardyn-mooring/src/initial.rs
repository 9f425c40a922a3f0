//! The initial configuration of a line (paper section 6): given the fairlead forces and
//! height, find the unknown length of the first (mooring-line) segment.

use crate::catenary::{Elasticity, closure, segment_loads};
use crate::error::MooringError;
use crate::line::{Line, LineGuess, LineSolution, StretchModel};
use crate::segment::Segment;

mod solutions;

use solutions::{HeightCurve, legacy_root, listed, trial_line};

/// Intervals of the scan that brackets the first-segment length before the root solve (the
/// paper's cases were solved from its first bracket, which the unique root is still solved
/// from, to keep their bits).
const SCAN_INTERVALS: usize = 64;
/// Samples of the fairlead height and its slope on each regime's range of first-segment
/// lengths, where every extremum of the height between them is then found (see
/// [`HeightCurve::solutions`]).
const REGIME_SAMPLES: usize = 64;

/// The line's state at the start of the analysis.
#[derive(Clone, Debug, PartialEq)]
pub struct InitialConfiguration {
    /// The line, its first segment's length derived; with [`StretchModel::Paper`] it carries
    /// the reference tensions `T0` of this state.
    pub line: Line,
    /// H0 (N).
    pub horizontal_force: f64,
    /// V0 = H0 tan(angle) (N).
    pub vertical_force: f64,
    /// Line angle at the fairlead from the horizontal (rad).
    pub fairlead_angle: f64,
    /// Horizontal fairlead-anchor distance (m).
    pub span: f64,
    /// Fairlead height above the seabed (m).
    pub height: f64,
    /// Unstretched hanging length of each segment (m).
    pub suspended_lengths: Vec<f64>,
    /// Unstretched length on the seabed (m).
    pub grounded_length: f64,
    /// The segment the line touches down in.
    pub touchdown_segment: usize,
    /// The solved line at `(span, height)`.
    pub solution: LineSolution,
}

/// The paper's section 6, for any segment list: the line leaves the fairlead at
/// `fairlead_angle` (rad, from the horizontal) with horizontal force `horizontal_force` H0
/// (N), so `V0 = H0 tan(angle)`, and touches down with zero slope in a segment after the first
/// at `fairlead_height` (m) below the fairlead. The first segment's length is the unknown
/// (`segments[0].length` is ignored): the paper iterates on the junction force
/// `Vj = V0 - w_1 S_c` (eq. 10); here the first segment's length is bracketed between "the
/// touchdown at the anchor" and "the touchdown at the end of the first segment" and solved for
/// by a bracketed secant (Illinois) method.
///
/// With [`StretchModel::Exact`] the given lengths are unstretched and the state is the exact
/// elastic catenary; with [`StretchModel::Paper`] the state is the inextensible catenary, the
/// lengths being those of this state (the paper's assumption (d)), and the returned line
/// carries this state's mean tensions as `T0`.
pub fn initial_configuration(
    segments: &[Segment],
    horizontal_force: f64,
    fairlead_angle: f64,
    fairlead_height: f64,
    stretch: StretchModel,
) -> Result<InitialConfiguration, MooringError> {
    let H0 = horizontal_force;
    if segments.len() < 2 {
        return Err(MooringError::InvalidInput {
            field: "segments",
            value: segments.len() as f64,
            reason: "the initial configuration needs a segment after the first to touch down in",
        });
    }
    for (index, segment) in segments.iter().enumerate() {
        segment.validate(index > 0)?;
    }
    let checks = [
        (
            "horizontal_force",
            H0,
            H0 > 0.0,
            "must be finite and positive",
        ),
        (
            "fairlead_angle",
            fairlead_angle,
            fairlead_angle > 0.0 && fairlead_angle < std::f64::consts::FRAC_PI_2,
            "must be between 0 and pi/2 rad (from the horizontal)",
        ),
        (
            "fairlead_height",
            fairlead_height,
            fairlead_height > 0.0,
            "must be finite and positive",
        ),
    ];
    for (field, value, valid, reason) in checks {
        if !(value.is_finite() && valid) {
            return Err(MooringError::InvalidInput {
                field,
                value,
                reason,
            });
        }
    }
    let V0 = H0 * fairlead_angle.tan();
    let w1 = segments[0].weight_per_length;
    let rest: f64 = segments[1..].iter().map(Segment::weight).sum();
    // The first segment hangs entirely and the touchdown is below it: V0 - W_rest <= w1 L1 < V0.
    let shortest = ((V0 - rest) / w1).max(0.0);
    let longest = V0 / w1;
    let elasticity = match stretch {
        StretchModel::Exact => Elasticity::Exact,
        StretchModel::Paper => Elasticity::Rigid,
    };
    let mut trial = segments.to_vec();
    let no_points = vec![0.0; segments.len()];
    let mut height_for = |length: f64| {
        trial[0].length = length;
        closure(&trial, &no_points, elasticity, H0, V0).z
    };
    let solutions = HeightCurve {
        segments,
        elasticity,
        H0,
        V0,
        height: fairlead_height,
    }
    .solutions(shortest, longest)?;
    let first_length = match solutions.roots.as_slice() {
        [] => {
            return Err(MooringError::NoInitialConfiguration {
                // V0 = H0 tan(angle) sets the suspended weight: too much of it lifts the line
                // above the fairlead, too little leaves it short, whichever of the two is to
                // blame.
                reason: if solutions.lowest > fairlead_height {
                    "the fairlead's vertical force H0 tan(angle) is too large for the line (the \
                     angle too steep or H0 too high): it would hang higher than the fairlead"
                } else {
                    "the fairlead's vertical force H0 tan(angle) is too small for the line (the \
                     angle too flat or H0 too low): it cannot reach the fairlead height"
                },
                vertical_force: V0,
                fairlead_height,
                minimum_height: solutions.lowest,
                maximum_height: solutions.highest,
            });
        }
        [root] => legacy_root(&mut height_for, shortest, longest, fairlead_height, root),
        several => {
            let mut solutions = Vec::with_capacity(several.len());
            for root in several {
                let line = trial_line(segments, root.length, stretch)?;
                solutions.push(listed(&line, H0, V0, elasticity));
            }
            return Err(MooringError::AmbiguousInitialConfiguration {
                segment: segments[0].name.clone(),
                solutions,
            });
        }
    };
    let mut segments = segments.to_vec();
    segments[0].length = first_length;
    let mut line = Line::new(segments, stretch)?;
    if stretch == StretchModel::Paper {
        let tensions = segment_loads(line.segments(), line.point_loads(), V0)
            .map(|load| 0.5 * (H0.hypot(load.top) + H0.hypot(load.bottom)))
            .collect::<Vec<_>>();
        line = line.with_reference_tensions(tensions.into_iter())?;
    }
    let span = closure(
        line.segments(),
        line.point_loads(),
        line.elasticity(),
        H0,
        V0,
    )
    .x;
    let guess = LineGuess {
        horizontal_force: H0,
        vertical_force: V0,
    };
    let solution = line.solve(span, fairlead_height, Some(guess))?;
    // A line with its first segment at the shortest length touches down at the anchor, whose
    // solve may find it just lifted.
    let touchdown_segment = solution
        .touchdown_segment
        .unwrap_or(line.segments().len() - 1);
    Ok(InitialConfiguration {
        horizontal_force: H0,
        vertical_force: V0,
        fairlead_angle,
        span,
        height: fairlead_height,
        suspended_lengths: solution.suspended_lengths.clone(),
        grounded_length: solution.grounded_length,
        touchdown_segment,
        solution,
        line,
    })
}

#[cfg(test)]
mod tests;
