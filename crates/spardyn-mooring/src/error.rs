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
        "no initial configuration: {reason} (V0 = {} N; reachable fairlead heights {}..{} m, wanted {} m)",
        shown(*.vertical_force),
        shown(*.minimum_height),
        shown(*.maximum_height),
        shown(*.fairlead_height)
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
    /// A line of a mooring system failed.
    #[error("mooring line {line}: {source}")]
    InLine {
        /// Index of the line in the system.
        line: usize,
        /// What went wrong.
        source: Box<MooringError>,
    },
}
