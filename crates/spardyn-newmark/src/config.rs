//! The method's parameters and the integration constants derived from them.

use nalgebra::SVector;

/// How each time step's nonlinear equation `r(x) = 0` is iterated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum IterationScheme {
    /// Newton's method with the tangent returned by `load`:
    /// `x <- x + (K_t + a0 M + a1 (C + C_t))^-1 r(x)`, the tangent evaluated afresh as
    /// [`NewmarkConfig::tangent_interval`] says (every iteration when it is 1: quadratic
    /// convergence; an iteration that reuses an older one converges linearly, at the rate
    /// `|(K_t + a0 M + ...)^-1 (K_t - K_t,old)|`, to the same solution).
    #[default]
    Newton,
    /// The paper's scheme (Agarwal & Jain 2003, section 10, step 7): the effective stiffness
    /// `K^ = K_0 + a0 M + a1 C` is built once from the tangent `K_0` returned at the initial
    /// state and kept for the whole run; the change of the stiffness `(K(x) - K_0) x` is carried
    /// on the load side. This is the fixed-point iteration `x <- x + K^-1 r(x)`: it converges
    /// to the same solution as Newton (the fixed point is `r(x) = 0` whatever `K^`), linearly.
    Paper,
}

/// Parameters of the Newmark-beta integrator.
///
/// `N` is the number of degrees of freedom; it only enters through the per-DOF
/// [`displacement_scale`](Self::displacement_scale) of the convergence test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NewmarkConfig<const N: usize> {
    /// Newmark's `beta` (the paper's `alpha`), > 0. Unconditional stability for linear systems
    /// needs `beta >= (0.5 + gamma)^2 / 4`; this is not enforced.
    pub beta: f64,
    /// Newmark's `gamma` (the paper's `delta`), > 0. `gamma > 0.5` adds numerical damping,
    /// `gamma < 0.5` negative damping.
    pub gamma: f64,
    /// Time step `dt` (s), > 0.
    pub time_step: f64,
    /// Convergence threshold on the relative change of the displacement between two iterations
    /// (dimensionless), > 0; see [`displacement_scale`](Self::displacement_scale).
    pub tolerance: f64,
    /// Number of load evaluations allowed per step, >= 1. The first iteration cannot confirm
    /// convergence unless its correction is already below the tolerance, so a step that moves
    /// needs at least 2 (a linear system takes exactly 2 with [`IterationScheme::Newton`]).
    pub maximum_iterations: usize,
    /// How the nonlinear equation of each step is iterated.
    pub iteration: IterationScheme,
    /// Steps between [`IterationScheme::Newton`]'s fresh tangents, >= 1: the first iteration of
    /// the first step and of every `tangent_interval`-th step after it (steps 1, k + 1,
    /// 2k + 1, ...) evaluates the tangent and factorizes the effective stiffness, and so does
    /// every iteration after a step's first; the first iteration of the other steps evaluates
    /// the load alone ([`StructuralSystem::force`](crate::StructuralSystem::force)) and solves
    /// with the inverse of the last effective stiffness a completed step made from a tangent.
    /// 1 is Newton's method with a new tangent at every iteration. The
    /// converged solution is the same (`r(x) = 0`); what an older tangent changes is the error
    /// left when the step ends, about `rate / (1 - rate)` times the last correction instead of
    /// its square: negligible where `a0 M` dominates the tangent (a spar at a small time step),
    /// not where the tangent is a large part of the effective stiffness.
    pub tangent_interval: usize,
    /// Absolute displacement scale of each DOF (its own unit: m, rad, ...), > 0. A step has
    /// converged when the last correction `dx` satisfies
    /// `max_i |dx_i| / (|x_i| + displacement_scale_i) <= tolerance`, so a DOF whose
    /// displacement is much smaller than its scale is tested on the absolute change
    /// `|dx_i| <= tolerance * displacement_scale_i` instead of a meaningless relative one.
    pub displacement_scale: SVector<f64, N>,
}

impl<const N: usize> Default for NewmarkConfig<N> {
    /// Average acceleration (`beta = 1/4`, `gamma = 1/2`, the paper's choice), `dt = 0.1 s`,
    /// the paper's 0.01 % (`tolerance = 1e-4`), 30 Newton iterations each with its own tangent
    /// (`tangent_interval = 1`), a displacement scale of `1e-6` for every DOF.
    fn default() -> Self {
        Self {
            beta: 0.25,
            gamma: 0.5,
            time_step: 0.1,
            tolerance: 1e-4,
            maximum_iterations: 30,
            iteration: IterationScheme::Newton,
            tangent_interval: 1,
            displacement_scale: SVector::repeat(1e-6),
        }
    }
}

impl<const N: usize> NewmarkConfig<N> {
    /// The first field that is not positive and finite, with its value.
    pub(crate) fn first_invalid(&self) -> Option<(&'static str, f64)> {
        let usable = |value: f64| value.is_finite() && value > 0.0;
        [
            ("beta", self.beta),
            ("gamma", self.gamma),
            ("time_step", self.time_step),
            ("tolerance", self.tolerance),
            // Exact for any realistic count; 0 is the only invalid value.
            ("maximum_iterations", self.maximum_iterations as f64),
            ("tangent_interval", self.tangent_interval as f64),
        ]
        .into_iter()
        .chain(
            self.displacement_scale
                .iter()
                .map(|&scale| ("displacement_scale", scale)),
        )
        .find(|&(_, value)| !usable(value))
    }
}

/// The integration constants of the paper's section 10 (with `alpha = beta`, `delta = gamma`).
///
/// With `x` the unknown displacement at `t + dt`, the Newmark relations read
/// `a(x) = a0 (x - x_n) - a2 v_n - a3 a_n` and `v(x) = v_n + a6 a_n + a7 a(x)`; the
/// effective load is `R^ = M (a0 x_n + a2 v_n + a3 a_n) + C (a1 x_n + a4 v_n + a5 a_n)`, so that
/// `M a(x) + C v(x) = (a0 M + a1 C) x - R^`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Constants {
    /// `1 / (beta dt^2)` (1/s^2).
    pub a0: f64,
    /// `gamma / (beta dt)` (1/s).
    pub a1: f64,
    /// `1 / (beta dt)` (1/s).
    pub a2: f64,
    /// `1 / (2 beta) - 1`.
    pub a3: f64,
    /// `gamma / beta - 1`.
    pub a4: f64,
    /// `(dt / 2) (gamma / beta - 2)` (s).
    pub a5: f64,
    /// `dt (1 - gamma)` (s).
    pub a6: f64,
    /// `gamma dt` (s).
    pub a7: f64,
}

impl Constants {
    pub(crate) fn new(beta: f64, gamma: f64, time_step: f64) -> Self {
        let dt = time_step;
        Self {
            a0: 1.0 / (beta * dt * dt),
            a1: gamma / (beta * dt),
            a2: 1.0 / (beta * dt),
            a3: 1.0 / (2.0 * beta) - 1.0,
            a4: gamma / beta - 1.0,
            a5: 0.5 * dt * (gamma / beta - 2.0),
            a6: dt * (1.0 - gamma),
            a7: gamma * dt,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn average_acceleration_constants() {
        // beta = 1/4, gamma = 1/2, dt = 0.5 s: the textbook values 4/dt^2, 2/dt, 4/dt, 1, 1, 0.
        let c = Constants::new(0.25, 0.5, 0.5);
        assert_relative_eq!(c.a0, 16.0);
        assert_relative_eq!(c.a1, 4.0);
        assert_relative_eq!(c.a2, 8.0);
        assert_relative_eq!(c.a3, 1.0);
        assert_relative_eq!(c.a4, 1.0);
        assert_relative_eq!(c.a5, 0.0);
        assert_relative_eq!(c.a6, 0.25);
        assert_relative_eq!(c.a7, 0.25);
    }

    #[test]
    fn effective_load_identities() {
        // `M a(x) + C v(x) = (a0 M + a1 C) x - R^` holds for every beta, gamma iff
        // a7 a0 = a1, a7 a2 = a4 + 1 and a7 a3 - a6 = a5.
        let c = Constants::new(0.3, 0.6, 0.07);
        assert_relative_eq!(c.a7 * c.a0, c.a1, max_relative = 1e-14);
        assert_relative_eq!(c.a7 * c.a2, c.a4 + 1.0, max_relative = 1e-14);
        assert_relative_eq!(c.a7 * c.a3 - c.a6, c.a5, max_relative = 1e-14);
    }

    #[test]
    fn validation_names_the_first_bad_field() {
        let valid = NewmarkConfig::<2>::default();
        assert_eq!(valid.first_invalid(), None);
        let bad = NewmarkConfig {
            time_step: -0.1,
            tolerance: f64::NAN,
            ..valid
        };
        assert_eq!(bad.first_invalid(), Some(("time_step", -0.1)));
        let mut scale = valid;
        scale.displacement_scale[1] = 0.0;
        assert_eq!(scale.first_invalid(), Some(("displacement_scale", 0.0)));
    }
}
