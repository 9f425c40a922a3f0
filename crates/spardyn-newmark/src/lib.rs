//! Iterative Newmark-beta time integration of a nonlinear structural system.
//!
//! The system (see [`StructuralSystem`]) has `N` degrees of freedom, constant mass `M` and
//! damping `C`, and a load `L` that holds everything else (external load minus the restoring
//! force, linear or not):
//!
//! ```text
//! M x'' + C x' = L(t, x, x')
//! ```
//!
//! Newmark's scheme (Agarwal & Jain 2003, section 10, whose `alpha`, `delta` are `beta`,
//! `gamma` here) relates the state at `t + dt` to the last one through the constants
//!
//! ```text
//! a0 = 1/(beta dt^2)   a1 = gamma/(beta dt)   a2 = 1/(beta dt)    a3 = 1/(2 beta) - 1
//! a4 = gamma/beta - 1  a5 = (dt/2)(gamma/beta - 2)   a6 = dt (1 - gamma)   a7 = gamma dt
//!
//! a(x) = a0 (x - x_n) - a2 v_n - a3 a_n          (acceleration at t + dt)
//! v(x) = v_n + a6 a_n + a7 a(x)                  (velocity at t + dt)
//! ```
//!
//! so each step solves the nonlinear equation for the displacement `x` at `t + dt`
//!
//! ```text
//! r(x) = L(t + dt, x, v(x)) - M a(x) - C v(x) = 0,
//! equivalently  (a0 M + a1 C) x = R^ + L(t + dt, x, v(x)),
//! R^ = M (a0 x_n + a2 v_n + a3 a_n) + C (a1 x_n + a4 v_n + a5 a_n)   (the paper's effective load)
//! ```
//!
//! starting from the predictor `x = x_n + dt v_n + dt^2/4 (3 a_n - a_{n-1})` (the acceleration
//! at `t + dt` extrapolated linearly, `2 a_n - a_{n-1}`; the first step, with no `a_{n-1}`,
//! takes `a_n`: `x_n + dt v_n + dt^2/2 a_n`), with
//! `x <- x + J^-1 r(x)` where ([`IterationScheme`]):
//! - Newton (default): `J = K_t + a0 M + a1 (C + C_t)` from the tangent `K_t = -dL/dx`,
//!   `C_t = -dL/dv` returned with the load, evaluated at the first iteration of the first step
//!   and of every [`tangent_interval`](NewmarkConfig::tangent_interval)-th step after it, and
//!   at every iteration after a step's first (every iteration when it is 1); the other
//!   iterations evaluate the force alone and multiply the residual by the inverse of the `J` of
//!   the last completed step that took a tangent;
//! - Paper: `J = K^ = K_0 + a0 M + a1 C`, the paper's effective stiffness with the tangent
//!   `K_0` at the initial state, never updated; `K^ x = R^ + L(x) + K_0 x` is the paper's "use
//!   the difference of the new and the old `[K]` on the load side". It converges linearly to
//!   the same solution.
//!
//! The step has converged when the last correction `dx` is below the paper's 0.01 %:
//! `max_i |dx_i| / (|x_i| + s_i) <= tolerance`, with `s_i` the per-DOF absolute
//! [`displacement_scale`](NewmarkConfig::displacement_scale). The initial acceleration solves
//! `M a_0 = L(t_0, x_0, v_0) - C v_0`.
//!
//! The default `beta = 1/4`, `gamma = 1/2` (average acceleration, the paper's) is
//! unconditionally stable and second-order accurate, without numerical damping: a linear
//! undamped system keeps `v'Mv/2 + x'Kx/2` exactly and its periods lengthen by
//! `omega dt / (2 atan(omega dt / 2))`. It does not damp spurious high-frequency content
//! either; if the system has some, `gamma > 1/2` (with `beta = (gamma + 1/2)^2 / 4`) does.
//!
//! ```
//! use spardyn_newmark::{NewmarkConfig, test_models::free_oscillator};
//!
//! // m = 2 kg, k = 8 N/m released from 0.5 m: x_n = A cos(n 2 atan(omega dt / 2)).
//! let (problem, reference) = free_oscillator();
//! let config = NewmarkConfig { time_step: 0.05, ..NewmarkConfig::default() };
//! let mut solver = problem.integrator(config)?;
//! for _ in 0..100 {
//!     let info = solver.step()?;
//!     assert!(info.iterations <= 2);
//! }
//! let expected = reference.average_acceleration_displacement(100, 0.05);
//! assert!((solver.state().displacement[0] - expected).abs() < 1e-12);
//! # Ok::<(), spardyn_newmark::NewmarkError<std::convert::Infallible>>(())
//! ```
//!
//! Everything per step is on the stack (`SVector`, `SMatrix`, an `N x N` LU per iteration that
//! takes a tangent, and its inverse, `N` substitutions, once per step that took one when the
//! tangent is kept); the load evaluations are the system's cost.
#![allow(non_snake_case)]

mod config;
mod error;
mod solver;
mod state;
mod system;
pub mod test_models;

pub use config::{IterationScheme, NewmarkConfig};
pub use error::NewmarkError;
pub use solver::Newmark;
pub use state::{NewmarkState, StepInfo};
pub use system::{Load, StructuralSystem};
