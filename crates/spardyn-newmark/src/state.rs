//! The integrator's state at one instant.

use nalgebra::SVector;

/// Time, displacement, velocity and acceleration at the last completed step.
///
/// Units are those of the system's degrees of freedom (for the spar: m and rad, m/s and
/// rad/s, m/s^2 and rad/s^2). Every component is finite: a step that would produce a
/// non-finite value fails and leaves the state unchanged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewmarkState<const N: usize> {
    /// Time `t` (s).
    pub time: f64,
    /// Displacement `x(t)`.
    pub displacement: SVector<f64, N>,
    /// Velocity `x'(t)`.
    pub velocity: SVector<f64, N>,
    /// Acceleration `x''(t)`.
    pub acceleration: SVector<f64, N>,
}

/// What one step cost and how close it got.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepInfo {
    /// Number of load evaluations (iterations) the step took, `1..=maximum_iterations`.
    pub iterations: usize,
    /// How many of them evaluated the tangent and factorized the effective stiffness
    /// ([`NewmarkConfig::tangent_interval`](crate::NewmarkConfig::tangent_interval)); the
    /// others solved with the kept inverse.
    pub tangents: usize,
    /// The convergence measure of the last iteration, `max_i |dx_i| / (|x_i| + scale_i)`
    /// (dimensionless, `<= tolerance`).
    pub increment_norm: f64,
}
