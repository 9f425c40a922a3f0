//! Reference problems with independently known answers, shared by the tests and the benches.
//!
//! Every problem is a [`NonlinearOscillator`]: `M x'' + C x' + K x + k3 x^3 + c2 x'|x'| =
//! F cos(w t)` (the cubic and quadratic terms per DOF). Each constructor returns
//! `(problem, reference)`.

use std::convert::Infallible;

use nalgebra::{Matrix1, SMatrix, SVector, Vector1};

use crate::{Load, Newmark, NewmarkConfig, NewmarkError, StructuralSystem};

/// `M x'' + C x' + K x + k3 x^3 + c2 x'|x'| = F cos(w t)`, the powers taken per DOF.
#[derive(Clone, Debug, PartialEq)]
pub struct NonlinearOscillator<const N: usize> {
    /// `M` (kg).
    pub mass: SMatrix<f64, N, N>,
    /// `C` (N s/m).
    pub damping: SMatrix<f64, N, N>,
    /// Linear stiffness `K` (N/m), symmetric.
    pub stiffness: SMatrix<f64, N, N>,
    /// Cubic stiffness `k3` of each DOF (N/m^3); positive hardens.
    pub cubic_stiffness: SVector<f64, N>,
    /// Quadratic (drag-like) damping `c2` of each DOF (N s^2/m^2).
    pub quadratic_damping: SVector<f64, N>,
    /// Force amplitude `F` (N).
    pub force_amplitude: SVector<f64, N>,
    /// Force angular frequency `w` (rad/s).
    pub force_frequency: f64,
}

impl<const N: usize> NonlinearOscillator<N> {
    /// Mechanical energy `v'Mv/2 + x'Kx/2 + sum k3 x^4/4` (J), conserved when the system is
    /// undamped (`C = 0`, `c2 = 0`) and unforced.
    #[must_use]
    pub fn energy(&self, displacement: &SVector<f64, N>, velocity: &SVector<f64, N>) -> f64 {
        let quartic: f64 = self
            .cubic_stiffness
            .iter()
            .zip(displacement.iter())
            .map(|(k3, x)| 0.25 * k3 * x.powi(4))
            .sum();
        0.5 * velocity.dot(&(self.mass * velocity))
            + 0.5 * displacement.dot(&(self.stiffness * displacement))
            + quartic
    }
}

impl<const N: usize> StructuralSystem<N> for NonlinearOscillator<N> {
    type Error = Infallible;

    fn mass(&self) -> &SMatrix<f64, N, N> {
        &self.mass
    }

    fn damping(&self) -> &SMatrix<f64, N, N> {
        &self.damping
    }

    fn load(
        &mut self,
        time: f64,
        displacement: &SVector<f64, N>,
        velocity: &SVector<f64, N>,
    ) -> Result<Load<N>, Infallible> {
        let cube = displacement.map(|x| x * x * x);
        let drag = velocity.map(|v| v * v.abs());
        let force = self.force_amplitude * (self.force_frequency * time).cos()
            - self.stiffness * displacement
            - self.cubic_stiffness.component_mul(&cube)
            - self.quadratic_damping.component_mul(&drag);
        let stiffness = self.stiffness
            + SMatrix::from_diagonal(
                &(3.0
                    * self
                        .cubic_stiffness
                        .component_mul(&displacement.component_mul(displacement))),
            );
        let damping = self.quadratic_damping.iter().any(|&c2| c2 != 0.0).then(|| {
            SMatrix::from_diagonal(&(2.0 * self.quadratic_damping.component_mul(&velocity.abs())))
        });
        Ok(Load {
            force,
            stiffness,
            damping,
        })
    }
}

/// A system with its initial state.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem<S, const N: usize> {
    /// The structural system.
    pub system: S,
    /// Initial time (s).
    pub time: f64,
    /// Initial displacement.
    pub displacement: SVector<f64, N>,
    /// Initial velocity.
    pub velocity: SVector<f64, N>,
}

impl<S: StructuralSystem<N>, const N: usize> Problem<S, N> {
    /// The integrator started at this problem's initial state.
    ///
    /// # Errors
    /// Those of [`Newmark::new`].
    pub fn integrator(
        self,
        config: NewmarkConfig<N>,
    ) -> Result<Newmark<S, N>, NewmarkError<S::Error>> {
        Newmark::new(
            self.system,
            config,
            self.time,
            self.displacement,
            self.velocity,
        )
    }
}

fn oscillator(
    mass: f64,
    damping: f64,
    stiffness: f64,
    force_amplitude: f64,
    force_frequency: f64,
) -> NonlinearOscillator<1> {
    NonlinearOscillator {
        mass: Matrix1::new(mass),
        damping: Matrix1::new(damping),
        stiffness: Matrix1::new(stiffness),
        cubic_stiffness: SVector::zeros(),
        quadratic_damping: SVector::zeros(),
        force_amplitude: Vector1::new(force_amplitude),
        force_frequency,
    }
}

/// Undamped free vibration `x = A cos(omega t)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FreeVibration {
    /// `A` (m).
    pub amplitude: f64,
    /// `omega = sqrt(k/m)` (rad/s).
    pub natural_frequency: f64,
}

impl FreeVibration {
    /// The exact displacement (m) at time `t` (s).
    #[must_use]
    pub fn displacement(&self, time: f64) -> f64 {
        self.amplitude * (self.natural_frequency * time).cos()
    }

    /// The average-acceleration solution after `step` steps of `time_step` (s), exactly:
    /// `A cos(n omega_bar dt)` with `omega_bar dt = 2 atan(omega dt / 2)`: no amplitude error,
    /// only period elongation.
    #[must_use]
    pub fn average_acceleration_displacement(&self, step: u32, time_step: f64) -> f64 {
        let phase_per_step = 2.0 * (0.5 * self.natural_frequency * time_step).atan();
        self.amplitude * (f64::from(step) * phase_per_step).cos()
    }
}

/// `m = 2 kg`, `k = 8 N/m` (`omega = 2 rad/s`), released from `x = 0.5 m` at rest.
#[must_use]
pub fn free_oscillator() -> (Problem<NonlinearOscillator<1>, 1>, FreeVibration) {
    let amplitude = 0.5;
    (
        Problem {
            system: oscillator(2.0, 0.0, 8.0, 0.0, 0.0),
            time: 0.0,
            displacement: Vector1::new(amplitude),
            velocity: SVector::zeros(),
        },
        FreeVibration {
            amplitude,
            natural_frequency: 2.0,
        },
    )
}

/// The exact response of `m x'' + c x' + k x = F cos(w t)` (underdamped) from `x0`, `v0` at
/// `t = 0`: a decaying transient plus the steady state `X cos(w t - phi)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForcedResponse {
    /// `omega zeta` (1/s), the transient's decay rate.
    decay_rate: f64,
    /// `omega sqrt(1 - zeta^2)` (rad/s).
    damped_frequency: f64,
    /// Transient `e^(-omega zeta t) (A cos + B sin)(omega_d t)`: `A`, `B` (m).
    transient: (f64, f64),
    /// `X = F / sqrt((k - m w^2)^2 + (c w)^2)` (m).
    amplitude: f64,
    /// `phi = atan2(c w, k - m w^2)` (rad).
    phase: f64,
    /// `w` (rad/s).
    force_frequency: f64,
}

impl ForcedResponse {
    /// The exact solution for `m`, `c`, `k`, `F`, `w` of an underdamped `system`
    /// (`c^2 < 4 k m`) and the initial `x0`, `v0`.
    fn new(system: &NonlinearOscillator<1>, displacement: f64, velocity: f64) -> Self {
        let (m, c, k) = (system.mass[0], system.damping[0], system.stiffness[0]);
        let w = system.force_frequency;
        let omega = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        let decay_rate = zeta * omega;
        let damped_frequency = omega * (1.0 - zeta * zeta).sqrt();
        let amplitude = system.force_amplitude[0] / (k - m * w * w).hypot(c * w);
        let phase = (c * w).atan2(k - m * w * w);
        let cosine = displacement - amplitude * phase.cos();
        let sine =
            (velocity + decay_rate * cosine - amplitude * w * phase.sin()) / damped_frequency;
        Self {
            decay_rate,
            damped_frequency,
            transient: (cosine, sine),
            amplitude,
            phase,
            force_frequency: w,
        }
    }

    /// The displacement (m) at time `t` (s).
    #[must_use]
    pub fn displacement(&self, time: f64) -> f64 {
        let (cosine, sine) = self.transient;
        let (s, c) = (self.damped_frequency * time).sin_cos();
        (-self.decay_rate * time).exp() * (cosine * c + sine * s)
            + self.amplitude * (self.force_frequency * time - self.phase).cos()
    }

    /// `X = |F| / sqrt((k - m w^2)^2 + (c w)^2)` (m).
    #[must_use]
    pub fn steady_state_amplitude(&self) -> f64 {
        self.amplitude
    }
}

/// `m = 1 kg`, `c = 0.4 N s/m`, `k = 4 N/m` (`omega = 2 rad/s`, `zeta = 0.1`), forced by
/// `1 N cos(1.5 t)`, starting at rest at the origin.
#[must_use]
pub fn forced_oscillator() -> (Problem<NonlinearOscillator<1>, 1>, ForcedResponse) {
    let system = oscillator(1.0, 0.4, 4.0, 1.0, 1.5);
    let reference = ForcedResponse::new(&system, 0.0, 0.0);
    (
        Problem {
            system,
            time: 0.0,
            displacement: SVector::zeros(),
            velocity: SVector::zeros(),
        },
        reference,
    )
}

/// A hardening Duffing oscillator `x'' + x + 5 x^3 = 0` released from `x = 1 m` at rest; the
/// reference is its energy `x'^2/2 + x^2/2 + 5 x^4/4 = 1.75 J`.
#[must_use]
pub fn duffing_oscillator() -> (Problem<NonlinearOscillator<1>, 1>, f64) {
    let mut system = oscillator(1.0, 0.0, 1.0, 0.0, 0.0);
    system.cubic_stiffness = Vector1::new(5.0);
    let displacement = Vector1::new(1.0);
    let energy = system.energy(&displacement, &SVector::zeros());
    (
        Problem {
            system,
            time: 0.0,
            displacement,
            velocity: SVector::zeros(),
        },
        energy,
    )
}

/// A chain of six masses (1 to 6 kg) between two walls, springs of 10 N/m, with a mass coupling
/// of 0.3 kg between DOFs 0 and 4 (like the spar's surge-pitch added mass); undamped, unforced,
/// started from a displacement and velocity that excite every mode. Reference: its energy (J).
#[must_use]
pub fn coupled_six_dof() -> (Problem<NonlinearOscillator<6>, 6>, f64) {
    let mut mass = SMatrix::<f64, 6, 6>::from_diagonal(&SVector::from_fn(|i, _| (i + 1) as f64));
    mass[(0, 4)] = 0.3;
    mass[(4, 0)] = 0.3;
    let spring = 10.0;
    let stiffness = SMatrix::<f64, 6, 6>::from_fn(|i, j| match i.abs_diff(j) {
        0 => 2.0 * spring,
        1 => -spring,
        _ => 0.0,
    });
    let system = NonlinearOscillator {
        mass,
        damping: SMatrix::zeros(),
        stiffness,
        cubic_stiffness: SVector::zeros(),
        quadratic_damping: SVector::zeros(),
        force_amplitude: SVector::zeros(),
        force_frequency: 0.0,
    };
    let displacement = SVector::from([0.3, -0.1, 0.2, 0.0, -0.25, 0.1]);
    let velocity = SVector::from([0.0, 0.5, -0.2, 0.4, 0.0, -0.3]);
    let energy = system.energy(&displacement, &velocity);
    (
        Problem {
            system,
            time: 0.0,
            displacement,
            velocity,
        },
        energy,
    )
}

/// [`coupled_six_dof`] with stiffness-proportional damping `C = 0.01 K`, a cubic stiffness of
/// 2 N/m^3 and a quadratic damping of 0.5 N s^2/m^2 on every DOF, forced by
/// `(1, 0, 0.5, 0, 0.2, 0) N cos(0.5 t)` from rest: a cheap nonlinear 6-DOF system (the bench).
///
/// Its reference is a discrete identity rather than a number: average acceleration balances
/// `x'Kx/2 + v'Mv/2` exactly against the trapezoidal work of the remaining forces, step by step.
#[must_use]
pub fn forced_nonlinear_six_dof() -> Problem<NonlinearOscillator<6>, 6> {
    let (Problem { mut system, .. }, _) = coupled_six_dof();
    system.damping = 0.01 * system.stiffness;
    system.cubic_stiffness = SVector::repeat(2.0);
    system.quadratic_damping = SVector::repeat(0.5);
    system.force_amplitude = SVector::from([1.0, 0.0, 0.5, 0.0, 0.2, 0.0]);
    system.force_frequency = 0.5;
    Problem {
        system,
        time: 0.0,
        displacement: SVector::zeros(),
        velocity: SVector::zeros(),
    }
}
