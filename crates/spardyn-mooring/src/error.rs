//! Errors of the mooring model. Every variant carries the numbers that caused it.

use spardyn_report::shown;
use thiserror::Error;

/// Why a mooring line or system could not be built or solved.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum MooringError {
    /// A segment property is non-finite or out of its physical range.
    #[error("segment `{segment}`: {field} = {}: {reason}", shown(*.value))]
    InvalidSegment {
        /// The segment's name.
        segment: String,
        /// The offending field (`length`, `weight_per_length`, ...).
        field: &'static str,
        /// Its value (SI units).
        value: f64,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// A point load (clump or buoy) is out of its physical range or misplaced.
    #[error("point `{point}`: {field} = {}: {reason}", shown(*.value))]
    InvalidPoint {
        /// The point's name.
        point: String,
        /// The offending field (`after`, `net weight`).
        field: &'static str,
        /// Its value (SI units; `after` as the segment's index).
        value: f64,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// A buoy would leave the suspended part of the line: the fairlead's vertical force needed
    /// falls to the weight above the buoy, so the line's vertical force would reach zero above
    /// it and the buoy would rest on the seabed or lift the line into an arch (a lazy wave),
    /// which the monotone catenary does not describe.
    #[error(
        "buoy `{point}` (net buoyancy {} N) cannot hang in the suspended part of the line at span {} m, height {} m: the fairlead's vertical force falls to the weight above it, {} N, so the buoy would rest on the seabed or lift the line into an arch (not modelled)",
        shown(*.net_buoyancy),
        shown(*.span),
        shown(*.height),
        shown(*.weight_above)
    )]
    BuoyNotSuspended {
        /// The buoy's name.
        point: String,
        /// Its net buoyancy `(rho v - m) g` (N).
        net_buoyancy: f64,
        /// The submerged weight of the line above it (N).
        weight_above: f64,
        /// Horizontal fairlead-anchor distance (m).
        span: f64,
        /// Fairlead height above the seabed (m).
        height: f64,
    },
    /// Any other input is non-finite or out of range.
    #[error("{field} = {}: {reason}", shown(*.value))]
    InvalidInput {
        /// The offending input.
        field: &'static str,
        /// Its value (SI units).
        value: f64,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// The fairlead is at or below the seabed.
    #[error("the fairlead is {} m above the seabed: it must be above it", shown(*.height))]
    FairleadBelowSeabed {
        /// Fairlead height above the seabed (m).
        height: f64,
    },
    /// The fairlead is above the still water level.
    #[error(
        "the fairlead is {} m above the seabed, above the water depth {} m",
        shown(*.height),
        shown(*.water_depth)
    )]
    FairleadAboveWater {
        /// Fairlead height above the seabed (m).
        height: f64,
        /// Water depth (m).
        water_depth: f64,
    },
    /// The span is so short that the line would go slack (H -> 0): the frictionless seabed
    /// model has no equilibrium with a horizontal force.
    #[error(
        "slack line: span {} m at height {} m needs a horizontal force below {} N",
        shown(*.span),
        shown(*.height),
        shown(*.horizontal_force)
    )]
    Slack {
        /// Horizontal fairlead-anchor distance (m).
        span: f64,
        /// Fairlead height above the seabed (m).
        height: f64,
        /// The smallest horizontal force the solver tried (N).
        horizontal_force: f64,
    },
    /// A segment's strain exceeds the line's strain limit (default [`crate::STRAIN_LIMIT`]).
    #[error(
        "segment `{segment}` overstretched: tension {} N exceeds the elastic limit {} N (span {} m, height {} m)",
        shown(*.tension),
        shown(*.limit),
        shown(*.span),
        shown(*.height)
    )]
    Overstretched {
        /// The segment's name.
        segment: String,
        /// Its largest tension (N).
        tension: f64,
        /// `strain limit x EA` (N).
        limit: f64,
        /// Horizontal fairlead-anchor distance (m).
        span: f64,
        /// Fairlead height above the seabed (m).
        height: f64,
    },
    /// A segment's tension exceeds its `maximum_tension`.
    #[error(
        "segment `{segment}`: tension {} N exceeds its maximum tension {} N (span {} m, height {} m)",
        shown(*.tension),
        shown(*.limit),
        shown(*.span),
        shown(*.height)
    )]
    TensionLimit {
        /// The segment's name.
        segment: String,
        /// Its largest tension (N).
        tension: f64,
        /// The segment's `maximum_tension` (N).
        limit: f64,
        /// Horizontal fairlead-anchor distance (m).
        span: f64,
        /// Fairlead height above the seabed (m).
        height: f64,
    },
    /// The Newton iteration on the closure equations did not converge.
    #[error(
        "catenary not converged after {iterations} iterations: residual {} m (span {} m, height {} m)",
        shown(*.residual),
        shown(*.span),
        shown(*.height)
    )]
    NotConverged {
        /// Newton iterations taken.
        iterations: usize,
        /// Largest closure residual (m).
        residual: f64,
        /// Horizontal fairlead-anchor distance (m).
        span: f64,
        /// Fairlead height above the seabed (m).
        height: f64,
    },
    /// The initial configuration (paper section 6) has no solution.
    #[error(
        "no initial configuration: {reason} (V0 = {} N; the lines leaving the fairlead so reach fairlead heights {}..{} m, the wanted {} m is {} m {} them)",
        shown(*.vertical_force),
        shown(*.minimum_height),
        shown(*.maximum_height),
        shown(*.fairlead_height),
        shown((.fairlead_height - .minimum_height).min(.maximum_height - .fairlead_height).abs()),
        if .fairlead_height < .minimum_height { "below" } else { "above" }
    )]
    NoInitialConfiguration {
        /// Why.
        reason: &'static str,
        /// The fairlead vertical force `V0 = H0 tan(angle)` (N).
        vertical_force: f64,
        /// The fairlead height asked for (m).
        fairlead_height: f64,
        /// The lowest fairlead height a line with touchdown after its first segment reaches (m).
        minimum_height: f64,
        /// The highest such height (m).
        maximum_height: f64,
    },
    /// The initial configuration (paper section 6) has several solutions.
    #[error(
        "the initial configuration is ambiguous: H0 and the fairlead angle give the fairlead height with {} lengths of segment `{segment}`: {}; give every segment's length and the anchor instead (mooring.anchor_radius)",
        .solutions.len(),
        listed_solutions(.solutions)
    )]
    AmbiguousInitialConfiguration {
        /// The first segment's name.
        segment: String,
        /// Every solution, shortest first segment first.
        solutions: Vec<InitialSolution>,
    },
    /// The initial configuration (paper section 6) does not fix the first segment's length:
    /// the fairlead height is the wanted one over a whole range of it.
    #[error(
        "the initial configuration does not fix the length of segment `{segment}`: every length from {} to {} m gives the fairlead height {} m for these H0 and fairlead angle{}; give every segment's length and the anchor instead (mooring.anchor_radius)",
        shown(*.shortest),
        shown(*.longest),
        shown(*.fairlead_height),
        .next.as_ref().map_or_else(String::new, |next| format!(
            " (it and the next segment, `{next}`, have the same weight per length and axial \
             stiffness, so only their total length matters and the split is arbitrary)"
        ))
    )]
    DegenerateInitialConfiguration {
        /// The first segment's name.
        segment: String,
        /// The next segment's name, if it is identical to the first.
        next: Option<String>,
        /// The range of first-segment lengths (m).
        shortest: f64,
        longest: f64,
        /// The fairlead height asked for (m).
        fairlead_height: f64,
    },
    /// A line of a mooring system failed.
    #[error("mooring line {line}: {source}")]
    InLine {
        /// Index of the line in the system.
        line: usize,
        /// What went wrong.
        source: Box<MooringError>,
    },
}

/// One solution of an ambiguous initial configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct InitialSolution {
    /// The first segment's length (m).
    pub first_length: f64,
    /// The horizontal fairlead-anchor distance it gives (m).
    pub span: f64,
    /// Where that line meets the seabed ([`crate::Line::regime_name`]).
    pub regime: String,
}

fn listed_solutions(solutions: &[InitialSolution]) -> String {
    solutions
        .iter()
        .map(|s| {
            format!(
                "{} m (span {} m, {})",
                shown(s.first_length),
                shown(s.span),
                s.regime
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}
