//! Why the integrator could not start or could not finish a step.

/// A failure of the Newmark integrator; `E` is the structural system's own error.
#[derive(Debug, thiserror::Error)]
pub enum NewmarkError<E> {
    /// A configuration field is unusable. `field` names it (`beta`, `gamma`, `time_step`,
    /// `tolerance`, `maximum_iterations`, `displacement_scale`), or is `time` for a non-finite
    /// initial time.
    #[error("invalid Newmark input: {field} = {value} ({})", requirement(field))]
    InvalidConfig {
        /// Name of the field.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A non-finite value at time `time` (s) in DOF `dof`: in the initial state, the mass or
    /// damping matrix, the load or its tangent (row `dof`), or a displacement correction.
    #[error("non-finite value in degree of freedom {dof} at t = {time} s")]
    NonFinite {
        /// Time (s) of the state being evaluated.
        time: f64,
        /// Index of the degree of freedom (row of a matrix).
        dof: usize,
    },
    /// The mass matrix is singular, so the initial acceleration `M^-1 (L - C v0)` is undefined.
    #[error("singular mass matrix: no initial acceleration at t = {time} s")]
    SingularMass {
        /// Initial time (s).
        time: f64,
    },
    /// The effective stiffness `K_t + a0 M + a1 (C + C_t)` (or the paper's frozen `K^`) is
    /// singular to working precision.
    #[error("singular effective stiffness at t = {time} s")]
    SingularEffectiveStiffness {
        /// Time (s) of the step (the initial time for the paper's frozen matrix).
        time: f64,
    },
    /// The step to `time` did not converge within `iterations` iterations.
    #[error(
        "Newmark step to t = {time} s not converged after {iterations} iterations: \
         relative displacement change {residual:e} in degree of freedom {dof}"
    )]
    NotConverged {
        /// Time (s) the step was heading to.
        time: f64,
        /// The DOF with the largest relative change in the last iteration.
        dof: usize,
        /// That largest relative change `|dx_i| / (|x_i| + scale_i)` (dimensionless).
        residual: f64,
        /// Iterations made (`maximum_iterations`).
        iterations: usize,
    },
    /// The structural system's `load` failed (its message is part of this one's).
    #[error("structural system failed: {0}")]
    System(E),
}

fn requirement(field: &str) -> &'static str {
    if field == "time" {
        "must be finite"
    } else {
        "must be positive and finite"
    }
}
