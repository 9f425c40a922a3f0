//! Shared pieces of the verification tests: case variants, a still-water system started from
//! any state, and signal measurements (zero crossings, peaks, Fourier projection).
use nalgebra::{Complex, Matrix6, Vector6};
use spardyn_body::Kinematics;
use spardyn_mooring::MooringState;
use spardyn_newmark::{Load, Newmark, NewmarkConfig, NewmarkState, StructuralSystem};
use spardyn_sim::SimError;
use spardyn_sim::instruction_set::InstructionSet;
use spardyn_sim::model::Spar;
use spardyn_sim::reference::paper_a;
use spardyn_sim::simulate::{Histories, Monitor, simulate};
use spardyn_sim::spec::CaseSpec;

/// Case A with `edit` applied.
pub fn paper_a_with(edit: impl FnOnce(&mut CaseSpec)) -> CaseSpec {
    let mut spec = paper_a();
    edit(&mut spec);
    spec
}

/// Still water (`H = 0`), no structural damping: the free, conservative system.
pub fn undamped_still_water(spec: &mut CaseSpec) {
    spec.waves.height = 0.0;
    spec.damping.ratio = 0.0;
}

/// Runs a case through the core (`simulate`) and returns its histories.
pub fn histories(spec: &CaseSpec) -> Histories {
    simulate(spec, InstructionSet::default(), Monitor::default())
        .expect("the case runs")
        .histories
}

/// One DOF of a run's response (from the equilibrium).
pub fn column(histories: &Histories, dof: usize) -> Vec<f64> {
    histories
        .displacements()
        .iter()
        .map(|row| row[dof])
        .collect()
}

/// The spar in still water as the integrator sees it, `M x'' + C x' = Q_s(x)`, with the
/// model's own mass, damping and restoring load ([`Spar::restoring`]): the core's time-domain
/// system without the wave, so that a run can start from any displaced state (the core's `run`
/// starts at rest).
pub struct StillWater<'a> {
    pub spar: &'a Spar,
    states: Vec<MooringState>,
}

impl<'a> StillWater<'a> {
    pub fn new(spar: &'a Spar) -> Self {
        Self {
            spar,
            states: spar.mooring_states(),
        }
    }
}

impl StructuralSystem<6> for StillWater<'_> {
    type Error = SimError;

    fn mass(&self) -> &Matrix6<f64> {
        &self.spar.mass
    }

    fn damping(&self) -> &Matrix6<f64> {
        &self.spar.damping
    }

    fn load(&mut self, _: f64, x: &Vector6<f64>, _: &Vector6<f64>) -> Result<Load<6>, SimError> {
        let kinematics = Kinematics::new(x);
        let (force, stiffness) = self.spar.restoring(x, &kinematics, &mut self.states)?;
        Ok(Load {
            force,
            stiffness,
            damping: None,
        })
    }
}

/// The core's displacement scale of the convergence test (1 mm, 1e-5 rad).
pub const DISPLACEMENT_SCALE: [f64; 6] = [1e-3, 1e-3, 1e-3, 1e-5, 1e-5, 1e-5];

/// Integrates the still-water system from `(x0, v0)` for `steps` steps of `dt` at the Newton
/// tolerance `tolerance`, returning every state from t = 0.
pub fn integrate_still_water(
    spar: &Spar,
    x0: Vector6<f64>,
    v0: Vector6<f64>,
    dt: f64,
    steps: usize,
    tolerance: f64,
) -> Vec<NewmarkState<6>> {
    let config = NewmarkConfig {
        time_step: dt,
        tolerance,
        displacement_scale: Vector6::from_row_slice(&DISPLACEMENT_SCALE),
        ..NewmarkConfig::default()
    };
    let mut newmark = Newmark::new(StillWater::new(spar), config, 0.0, x0, v0).expect("starts");
    let mut states = Vec::with_capacity(steps + 1);
    states.push(*newmark.state());
    for _ in 0..steps {
        newmark.step().expect("the step converges");
        states.push(*newmark.state());
    }
    states
}

/// Times of the upward zero crossings of `values` sampled at `times` (linear interpolation:
/// its error at a crossing of a sinusoid is third order in the sampling interval).
pub fn upward_crossings(times: &[f64], values: &[f64]) -> Vec<f64> {
    times
        .windows(2)
        .zip(values.windows(2))
        .filter(|(_, v)| v[0] < 0.0 && v[1] >= 0.0)
        .map(|(t, v)| t[0] + (t[1] - t[0]) * v[0] / (v[0] - v[1]))
        .collect()
}

/// Mean period between the first and the last upward zero crossing.
pub fn crossing_period(times: &[f64], values: &[f64]) -> f64 {
    let crossings = upward_crossings(times, values);
    assert!(crossings.len() >= 3, "too few crossings: {crossings:?}");
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

/// Local maxima of `values` refined by a parabola through the sample and its neighbours.
pub fn peaks(values: &[f64]) -> Vec<f64> {
    values
        .windows(3)
        .filter(|w| w[1] > w[0] && w[1] >= w[2] && w[1] > 0.0)
        .map(|w| {
            let curvature = w[0] - 2.0 * w[1] + w[2];
            let offset = 0.5 * (w[0] - w[2]) / curvature;
            w[1] - 0.25 * (w[0] - w[2]) * offset
        })
        .collect()
}

/// Complex amplitude `X` of `x(t) = Re(X e^{i omega t})` from samples `x_n = x(n dt)`,
/// `first <= n < first + count`, where `count` samples span a whole number of periods: the
/// discrete projection `X = (2/count) sum x_n e^{-i omega t_n}`, exact for a sinusoid (and blind
/// to a constant) on such a span.
pub fn fourier_amplitude(
    values: &[f64],
    dt: f64,
    omega: f64,
    first: usize,
    count: usize,
) -> Complex<f64> {
    let sum: Complex<f64> = (first..first + count)
        .map(|n| values[n] * Complex::from_polar(1.0, -omega * n as f64 * dt))
        .sum();
    sum * (2.0 / count as f64)
}
