//! The time-domain run: the assembled spar advanced by the iterative Newmark integrator from its
//! still-water equilibrium (at rest, or displaced and moving as the case says), under the wave
//! ramped in smoothly or applied abruptly.
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use nalgebra::{Matrix6, Vector6};
use spardyn_body::{Kinematics, axis_direction};
use spardyn_hydro::Waterline;
use spardyn_mooring::MooringState;
use spardyn_newmark::{
    IterationScheme, Load, Newmark, NewmarkConfig, NewmarkError, StructuralSystem,
};

use crate::error::{Shown, SimError, shown};
use crate::huge_pages::history_buffer;
use crate::instruction_set::{InstructionSet, within};
use crate::model::Spar;
use crate::ranges::judge;
use crate::spec::{CaseSpec, InitialPosition, IterationSpec, SimulationSpec, StartSpec};
use crate::summary::{Responses, Summary, SummaryAccumulator};

/// Absolute scale of the Newmark convergence test (its `displacement_scale`): 1 mm for the
/// translations, 1e-5 rad for the rotations, so that a DOF at rest is tested on
/// `|dx| <= tolerance * scale` rather than on a meaningless relative change.
const DISPLACEMENT_SCALE: [f64; 6] = [1e-3, 1e-3, 1e-3, 1e-5, 1e-5, 1e-5];

/// The most time steps a run may take: 1e7 steps keep a run's histories under 1.5 GB.
pub const MAXIMUM_STEPS: usize = 10_000_000;

/// Start-up of the wave: `r(t) = (1 - cos(pi t / T_r)) / 2` for `t < T_r`, then 1; or 1 from
/// `t = 0` for the paper's abrupt start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ramp {
    /// `T_r` (s); zero for an abrupt start.
    pub duration: f64,
}

impl Ramp {
    #[must_use]
    pub fn at(&self, t: f64) -> f64 {
        if t >= self.duration {
            1.0
        } else if t <= 0.0 {
            0.0
        } else {
            0.5 * (1.0 - (std::f64::consts::PI * t / self.duration).cos())
        }
    }
}

/// The spar as the integrator sees it: `M x'' + C x' = Q_wave + Q_s`.
pub struct SparSystem<'a> {
    spar: &'a Spar,
    states: Vec<MooringState>,
    ramp: Ramp,
    /// The surface's waterline the last load was integrated to (`None` before the first, and
    /// without stretching: [`spardyn_hydro::MorisonModel::loads_and_waterline`]).
    waterline: Option<Waterline>,
}

impl SparSystem<'_> {
    /// The Morison load at the pose `x` moving at `v` at time `t`, keeping the waterline it was
    /// integrated to (for the recorded wave elevation).
    #[inline(always)]
    fn wave_load(
        &mut self,
        t: f64,
        x: &Vector6<f64>,
        v: &Vector6<f64>,
        kinematics: &Kinematics,
    ) -> Vector6<f64> {
        let (wave, waterline) = self.spar.morison.loads_and_waterline(
            &self.spar.sea,
            self.ramp.at(t),
            t,
            x,
            v,
            kinematics,
        );
        self.waterline = waterline;
        wave
    }
}

impl StructuralSystem<6> for SparSystem<'_> {
    type Error = SimError;

    fn mass(&self) -> &Matrix6<f64> {
        &self.spar.mass
    }

    fn damping(&self) -> &Matrix6<f64> {
        &self.spar.damping
    }

    // Inlined into the integrator's step, the returned `Load` (about 600 bytes) is built in
    // place instead of copied out through two `Result`s (memcpy, 3 % of the run's time).
    // Always: a run that records its histories was left with the call and the copy.
    #[inline(always)]
    fn load(&mut self, t: f64, x: &Vector6<f64>, v: &Vector6<f64>) -> Result<Load<6>, SimError> {
        let kinematics = Kinematics::new(x);
        let wave = self.wave_load(t, x, v, &kinematics);
        let (force, stiffness) = self.spar.restoring(x, &kinematics, &mut self.states)?;
        Ok(Load {
            force: wave + force,
            stiffness,
            damping: None,
        })
    }

    /// [`SparSystem::load`]'s force alone: the mooring's tangent is the costly part of a load.
    #[inline(always)]
    fn force(
        &mut self,
        t: f64,
        x: &Vector6<f64>,
        v: &Vector6<f64>,
    ) -> Result<Vector6<f64>, SimError> {
        let kinematics = Kinematics::new(x);
        let wave = self.wave_load(t, x, v, &kinematics);
        let force = self
            .spar
            .restoring_force(x, &kinematics, &mut self.states)?;
        Ok(wave + force)
    }
}

/// Everything recorded at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Sample<'a> {
    pub index: usize,
    /// Time (s).
    pub time: f64,
    /// Response from the still-water equilibrium (m, rad).
    pub displacement: &'a Vector6<f64>,
    /// Velocity (m/s, rad/s).
    pub velocity: &'a Vector6<f64>,
    /// Fairlead tension of each line (N). A coupled run reads it off the step's last mooring
    /// evaluation, at the pose before the last correction (within the iteration tolerance of
    /// this one: 3.5e-9 of the tension in paper-A, `tests/paper_model.rs`).
    pub fairlead_tension: &'a [f64],
    /// Anchor tension of each line (N), from the same solutions as `fairlead_tension`.
    pub anchor_tension: &'a [f64],
    /// Newmark iterations of the step that reached this instant (0 for the initial state).
    pub iterations: usize,
    spar: &'a Spar,
    ramp: Ramp,
    /// The pose from the design position (m, rad).
    pose: &'a Vector6<f64>,
    /// The surface's waterline of the step's last load evaluation, where it found one.
    waterline: Option<Waterline>,
}

impl Sample<'_> {
    /// Wave elevation where the spar's displaced axis pierces the surface, ramp included (m).
    /// Where the wave load is integrated to the surface (Wheeler stretching or extrapolation)
    /// it is the waterline of the step's last load evaluation, at the pose before the last
    /// correction, as a coupled run's tensions are (within 1.8e-8 m of this pose's in paper-A,
    /// coupled or not, 2.9e-7 m at dt = 0.1 s, `tests/test_simulation.py`; 5.2e-6 m in a
    /// JONSWAP sea, paper-jonswap); without stretching, whose load stops at `z = 0`, it is found
    /// at this pose on demand.
    #[must_use]
    pub fn wave_elevation(&self) -> f64 {
        let waterline = self.waterline.unwrap_or_else(|| {
            self.spar.morison.waterline(
                &self.spar.sea,
                self.ramp.at(self.time),
                self.time,
                self.pose,
                &axis_direction(self.pose),
            )
        });
        waterline.elevation
    }
}

/// Shared flags of a run.
#[derive(Clone, Copy, Debug, Default)]
pub struct Monitor<'a> {
    /// Incremented once per completed step.
    pub steps: Option<&'a AtomicUsize>,
    /// Checked every few steps; when set the run stops with [`SimError::Cancelled`].
    pub cancel: Option<&'a AtomicBool>,
}

/// Number of samples (steps + 1) of a run; `usize::MAX` past it (a step of 1e-16 s: the run
/// itself refuses more than [`MAXIMUM_STEPS`]).
#[must_use]
pub fn sample_count(simulation: &SimulationSpec) -> usize {
    step_count(simulation).saturating_add(1)
}

/// Number of recorded instants of a run's histories: t = 0 and every
/// `simulation.record_interval`-th step after it.
#[must_use]
pub fn recorded_count(simulation: &SimulationSpec) -> usize {
    step_count(simulation) / simulation.record_interval.max(1) + 1
}

fn step_count(simulation: &SimulationSpec) -> usize {
    let steps = (simulation.duration / simulation.time_step).round();
    if steps.is_finite() && steps >= 1.0 {
        steps as usize
    } else {
        0
    }
}

/// The rules of `[simulation]` a run needs ([`validate_length`], [`validate_record`]); each
/// error names the key and the others it was judged with.
fn validate(simulation: &SimulationSpec) -> Result<(), SimError> {
    validate_length(simulation)?;
    validate_record(simulation)
}

/// `simulation.{field}`'s `value` is wrong for `reason`, judged with `involves`.
fn judged(field: &str, value: &dyn Shown, reason: &str, involves: &[&'static str]) -> SimError {
    SimError::invalid_input(format!("simulation.{field}"), value, reason, involves)
}

/// A positive step shorter than the run, and at most [`MAXIMUM_STEPS`] of them.
pub(crate) fn validate_length(s: &SimulationSpec) -> Result<(), SimError> {
    judge("simulation.time_step", "simulation.time_step", s.time_step)?;
    judge("simulation.duration", "simulation.duration", s.duration)?;
    if s.time_step >= s.duration {
        let reason = format!(
            "must be less than simulation.duration = {} s",
            shown(s.duration)
        );
        return Err(judged(
            "time_step",
            &s.time_step,
            &reason,
            &["simulation.duration"],
        ));
    }
    if step_count(s) > MAXIMUM_STEPS {
        return Err(judged(
            "duration",
            &s.duration,
            "more than 1e7 time steps (duration / time_step)",
            &["simulation.time_step"],
        ));
    }
    Ok(())
}

/// A non-negative ramp, a record interval in `[1, 1e7]` steps, an output window `[t0, t1]`
/// with `0 <= t0 < t1 <= duration` spanning at least one step (so that its statistics have a
/// sample), and the initial state's rules ([`validate_initial_state`]).
pub(crate) fn validate_record(s: &SimulationSpec) -> Result<(), SimError> {
    judge(
        "simulation.ramp_duration",
        "simulation.ramp_duration",
        s.ramp_duration,
    )?;
    judge(
        "simulation.record_interval",
        "simulation.record_interval",
        s.record_interval as f64,
    )?;
    let [t0, t1] = s.output_window;
    for (end, t) in s.output_window.iter().enumerate() {
        judge(
            "simulation.output_window[]",
            &format!("simulation.output_window[{end}]"),
            *t,
        )?;
    }
    let window = format!("[{}, {}]", shown(t0), shown(t1));
    let window = window.as_str();
    if t0 >= t1 {
        return Err(judged(
            "output_window",
            &window,
            "must be [t0, t1] with t0 < t1",
            &[],
        ));
    }
    // A window past the record, or shorter than a step, could leave its statistics without a
    // sample.
    if t1 > s.duration {
        let reason = format!("must end by simulation.duration = {} s", shown(s.duration));
        return Err(judged(
            "output_window",
            &window,
            &reason,
            &["simulation.duration"],
        ));
    }
    // Within the rounding the summary allows at the window's ends, so that [59.95, 60] spans
    // a step of 0.05 s.
    if t1 - t0 < s.time_step - 1e-9 * t1.abs().max(1.0) {
        let reason = format!(
            "must span at least one time step (simulation.time_step = {} s)",
            shown(s.time_step)
        );
        return Err(judged(
            "output_window",
            &window,
            &reason,
            &["simulation.time_step"],
        ));
    }
    validate_initial_state(s)
}

/// The initial offset and velocity: finite, and a roll or pitch offset short of the axis lying
/// flat (90 deg), where the spar is no longer a spar.
fn validate_initial_state(s: &SimulationSpec) -> Result<(), SimError> {
    let wrong = |key: &str, dof: usize, value: f64, unit: &str, rule: &str| {
        let reason = format!("the {} ({unit}) {rule}", crate::DOF_NAMES[dof]);
        SimError::invalid_input(format!("simulation.{key}[{dof}]"), value, reason, &[])
    };
    for (key, values, units) in [
        (
            "initial_displacement",
            &s.initial_displacement,
            ["m", "deg"],
        ),
        ("initial_velocity", &s.initial_velocity, ["m/s", "deg/s"]),
    ] {
        if let Some(dof) = values.iter().position(|v| !v.is_finite()) {
            return Err(wrong(
                key,
                dof,
                values[dof],
                units[dof / 3],
                "must be finite",
            ));
        }
    }
    // Roll and pitch.
    if let Some(dof) = (3..5).find(|&dof| s.initial_displacement[dof].abs() >= 90.0) {
        let value = s.initial_displacement[dof];
        return Err(wrong(
            "initial_displacement",
            dof,
            value,
            "deg",
            "must be within (-90, 90)",
        ));
    }
    Ok(())
}

/// `values` of a case (translations in m or m/s, rotations in deg or deg/s) in the core's
/// units (m, rad).
fn in_radians(values: &[f64; 6]) -> Vector6<f64> {
    Vector6::from_fn(|dof, _| {
        if dof < 3 {
            values[dof]
        } else {
            values[dof].to_radians()
        }
    })
}

/// The pose and velocity at t = 0: `simulation.initial_displacement` from the pose
/// `initial_position` gives (`at_rest`), and `simulation.initial_velocity`, in m and rad. A
/// zero offset leaves its DOF's pose as it is, the sign of a zero included, so that a case
/// without an initial state starts bit for bit where it did before these keys.
fn initial_state(
    at_rest: &Vector6<f64>,
    simulation: &SimulationSpec,
) -> (Vector6<f64>, Vector6<f64>) {
    let offset = in_radians(&simulation.initial_displacement);
    let pose = at_rest.zip_map(&offset, |x, d| if d == 0.0 { x } else { x + d });
    (pose, in_radians(&simulation.initial_velocity))
}

/// The Newmark integrator of the assembled `spar` for `simulation`, at t = 0 where the case puts
/// it (`initial_position`, offset by `initial_displacement`, moving at `initial_velocity`):
/// what [`run`] steps (benchmarks step it alone).
pub fn integrator<'a>(
    spar: &'a Spar,
    simulation: &SimulationSpec,
) -> Result<Newmark<SparSystem<'a>, 6>, SimError> {
    validate(simulation)?;
    let ramp = Ramp {
        duration: match simulation.start {
            StartSpec::Ramp => simulation.ramp_duration,
            StartSpec::Abrupt => 0.0,
        },
    };
    let config = NewmarkConfig {
        time_step: simulation.time_step,
        tolerance: simulation.tolerance,
        maximum_iterations: simulation.maximum_iterations,
        iteration: match simulation.iteration {
            IterationSpec::Newton => IterationScheme::Newton,
            IterationSpec::Paper => IterationScheme::Paper,
        },
        tangent_interval: simulation.tangent_interval,
        displacement_scale: Vector6::from_row_slice(&DISPLACEMENT_SCALE),
        ..NewmarkConfig::default()
    };
    let system = SparSystem {
        spar,
        states: spar.mooring_states(),
        ramp,
        waterline: None,
    };
    let at_rest = match simulation.initial_position {
        InitialPosition::Equilibrium => spar.equilibrium,
        InitialPosition::Design => Vector6::zeros(),
    };
    let (pose, velocity) = initial_state(&at_rest, simulation);
    Newmark::new(system, config, 0.0, pose, velocity)
        .map_err(|e| integration_error(e, 0.0, simulation.tolerance))
}

/// Runs the assembled `spar` for `simulation`, calling `observe` at every instant from t = 0,
/// and returns the response statistics.
pub fn run(
    spar: &Spar,
    simulation: &SimulationSpec,
    monitor: Monitor<'_>,
    mut observe: impl FnMut(&Sample<'_>),
) -> Result<Summary, SimError> {
    let mut newmark = integrator(spar, simulation)?;
    let ramp = newmark.system().ramp;
    let lines = spar.mooring.lines().len();
    let mut summary =
        SummaryAccumulator::new(simulation.output_window, lines, simulation.time_step);
    let mut tensions = vec![0.0; lines];
    let mut anchor_tensions = vec![0.0; lines];
    // Tensions for output: coupled runs reuse the integrator's last mooring solve; the uncoupled
    // form solves the lines once more at the converged pose.
    let mut output_state = spar.mooring.state();

    let steps = step_count(simulation);
    for index in 0..=steps {
        let iterations = if index == 0 {
            0
        } else {
            let time = newmark.state().time + simulation.time_step;
            let info = newmark
                .step()
                .map_err(|e| integration_error(e, time, simulation.tolerance))?;
            summary.add_iterations(info.iterations);
            info.iterations
        };
        let state = newmark.state();
        let states = &newmark.system().states;
        let equilibria = if spar.coupled {
            states[0].equilibria()
        } else {
            spar.mooring
                .evaluate(&state.displacement, &mut output_state)?;
            output_state.equilibria()
        };
        for ((fairlead, anchor), (equilibrium, moored)) in tensions
            .iter_mut()
            .zip(&mut anchor_tensions)
            .zip(equilibria.iter().zip(spar.mooring.lines()))
        {
            (*fairlead, *anchor) = equilibrium.map_or((f64::NAN, f64::NAN), |e| {
                (e.fairlead_tension(), moored.line.anchor_tension(&e))
            });
        }
        let response = state.displacement - spar.equilibrium;
        let sample = Sample {
            index,
            time: state.time,
            displacement: &response,
            velocity: &state.velocity,
            fairlead_tension: &tensions,
            anchor_tension: &anchor_tensions,
            iterations,
            spar,
            ramp,
            pose: &state.displacement,
            waterline: newmark.system().waterline,
        };
        let responses = Responses {
            displacement: &response,
            fairlead_tension: &tensions,
            anchor_tension: &anchor_tensions,
        };
        summary.add(state.time, &responses, || sample.wave_elevation());
        observe(&sample);
        if index > 0 {
            if let Some(counter) = monitor.steps {
                counter.fetch_add(1, Ordering::Relaxed);
            }
            if index % 256 == 0 && monitor.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(SimError::Cancelled);
            }
        }
    }
    Ok(summary.finish())
}

/// The integrator's `error` at `time` (s) as the simulation reports it; `tolerance` is the run's
/// `simulation.tolerance`, for a step that did not converge.
fn integration_error(error: NewmarkError<SimError>, time: f64, tolerance: f64) -> SimError {
    match error {
        NewmarkError::System(source) => SimError::Load {
            time,
            source: Box::new(source),
        },
        NewmarkError::NotConverged {
            time,
            dof,
            residual,
            iterations,
        } => SimError::NotConverged {
            time,
            dof: crate::DOF_NAMES[dof],
            residual,
            iterations,
            tolerance,
        },
        NewmarkError::NonFinite { time, dof } => SimError::NonFinite {
            time,
            dof: crate::DOF_NAMES[dof],
        },
        NewmarkError::SingularMass { time } | NewmarkError::SingularEffectiveStiffness { time } => {
            SimError::SingularEffectiveStiffness { time }
        }
        NewmarkError::InvalidConfig { field, value } => SimError::invalid_input(
            format!("simulation.{field}"),
            value,
            "must be positive and finite",
            &[],
        ),
    }
}

/// Time histories of a run, one row per instant.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Histories {
    pub time: Vec<f64>,
    /// Response from the equilibrium, `[surge, sway, heave, roll, pitch, yaw]` per instant, the
    /// instants one after the other (flat, so that it becomes an `(n, 6)` array uncopied).
    pub displacement: Vec<f64>,
    /// Velocity, laid out as `displacement`.
    pub velocity: Vec<f64>,
    pub wave_elevation: Vec<f64>,
    /// Fairlead tensions, `lines` values per instant (N).
    pub fairlead_tension: Vec<f64>,
    pub iterations: Vec<u32>,
    pub lines: usize,
}

impl Histories {
    fn with_capacity(samples: usize, lines: usize) -> Self {
        Self {
            time: history_buffer(samples),
            displacement: history_buffer(samples * 6),
            velocity: history_buffer(samples * 6),
            wave_elevation: history_buffer(samples),
            fairlead_tension: history_buffer(samples * lines),
            iterations: history_buffer(samples),
            lines,
        }
    }

    /// The displacement of each instant, as rows.
    #[must_use]
    pub fn displacements(&self) -> &[[f64; 6]] {
        self.displacement.as_chunks().0
    }

    /// The velocity of each instant, as rows.
    #[must_use]
    pub fn velocities(&self) -> &[[f64; 6]] {
        self.velocity.as_chunks().0
    }

    fn push(&mut self, sample: &Sample<'_>) {
        self.time.push(sample.time);
        self.displacement
            .extend_from_slice(sample.displacement.as_slice());
        self.velocity.extend_from_slice(sample.velocity.as_slice());
        self.wave_elevation.push(sample.wave_elevation());
        self.fairlead_tension
            .extend_from_slice(sample.fairlead_tension);
        self.iterations
            .push(u32::try_from(sample.iterations).unwrap_or(u32::MAX));
    }
}

/// A finished run of one case.
#[derive(Clone, Debug)]
pub struct RunOutput {
    pub summary: Summary,
    pub histories: Histories,
    /// Still-water equilibrium from the design position (m, rad).
    pub equilibrium: Vector6<f64>,
    /// The build of the hot loops the run took.
    pub instruction_set: InstructionSet,
}

/// Builds and runs a case with the hot loops built for `instruction_set` (an input error if the
/// processor does not have it), keeping its time histories.
pub fn simulate(
    spec: &CaseSpec,
    instruction_set: InstructionSet,
    monitor: Monitor<'_>,
) -> Result<RunOutput, SimError> {
    // Before the histories are allocated: a runaway step count is an error, not an abort.
    validate(&spec.simulation)?;
    within(instruction_set, || {
        let spar = Spar::build(spec)?;
        let mut histories =
            Histories::with_capacity(recorded_count(&spec.simulation), spar.mooring.lines().len());
        let interval = spec.simulation.record_interval;
        let summary = run(&spar, &spec.simulation, monitor, |sample| {
            if sample.index % interval == 0 {
                histories.push(sample);
            }
        })?;
        Ok(RunOutput {
            summary,
            histories,
            equilibrium: spar.equilibrium,
            instruction_set,
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::paper_a;

    fn rejected_field(spec: &CaseSpec) -> String {
        match simulate(spec, InstructionSet::default(), Monitor::default()) {
            Err(SimError::InvalidInput { field, .. }) => field,
            other => panic!("expected an input error, got {other:?}"),
        }
    }

    #[test]
    fn runaway_records_are_errors_not_aborts() {
        // 2e10 and 3.6e12 samples: the histories would need terabytes; the step count is
        // checked before anything is allocated.
        let mut spec = paper_a();
        spec.simulation.duration = 1e9;
        assert_eq!(rejected_field(&spec), "simulation.duration");
        let mut spec = paper_a();
        spec.simulation.time_step = 1e-9;
        assert_eq!(rejected_field(&spec), "simulation.duration");
    }

    #[test]
    fn bad_initial_states_name_the_key_and_the_dof() {
        let mut spec = paper_a();
        spec.simulation.initial_velocity[1] = f64::NAN;
        assert_eq!(rejected_field(&spec), "simulation.initial_velocity[1]");
        let mut spec = paper_a();
        spec.simulation.initial_displacement[2] = f64::INFINITY;
        assert_eq!(rejected_field(&spec), "simulation.initial_displacement[2]");
        let mut spec = paper_a();
        spec.simulation.initial_displacement[4] = -90.0;
        let error = simulate(&spec, InstructionSet::default(), Monitor::default())
            .unwrap_err()
            .to_string();
        assert_eq!(
            error,
            "simulation.initial_displacement[4]: the pitch (deg) must be within (-90, 90) (got -90)"
        );
    }

    #[test]
    fn the_run_starts_from_the_initial_state_in_radians() {
        let mut spec = paper_a();
        spec.simulation.duration = 1.0;
        spec.simulation.output_window = [0.0, 1.0];
        spec.simulation.initial_displacement = [2.0, 0.0, -0.5, 0.0, 3.0, 0.0];
        spec.simulation.initial_velocity = [0.0, 0.1, 0.0, 0.0, 0.0, -1.5];
        let run = simulate(&spec, InstructionSet::default(), Monitor::default()).unwrap();
        let first = run.histories.displacements()[0];
        let expected = [2.0, 0.0, -0.5, 0.0, 3.0_f64.to_radians(), 0.0];
        for (x, e) in first.iter().zip(expected) {
            // From the equilibrium: (x_eq + d) - x_eq, within its rounding.
            assert!(
                (x - e).abs() <= 1e-15 * (1.0 + run.equilibrium.amax()),
                "{first:?}"
            );
        }
        let velocity = run.histories.velocities()[0];
        assert_eq!(velocity, [0.0, 0.1, 0.0, 0.0, 0.0, (-1.5_f64).to_radians()]);
    }

    #[test]
    fn an_output_window_without_samples_is_an_error() {
        // Statistics over no sample would be NaN.
        for window in [[5000.0, 6000.0], [3000.0, 3000.01]] {
            let mut spec = paper_a();
            spec.simulation.output_window = window;
            assert_eq!(
                rejected_field(&spec),
                "simulation.output_window",
                "{window:?}"
            );
        }
    }

    #[test]
    fn a_record_interval_keeps_every_kth_instant_and_the_same_statistics() {
        let mut every = paper_a();
        every.simulation.duration = 101.0; // 2,020 steps: not a multiple of 7
        every.simulation.output_window = [50.0, 101.0];
        let mut sparse = every.clone();
        sparse.simulation.record_interval = 7;
        let full = simulate(&every, InstructionSet::default(), Monitor::default()).unwrap();
        let kept = simulate(&sparse, InstructionSet::default(), Monitor::default()).unwrap();
        assert_eq!(recorded_count(&sparse.simulation), 2020 / 7 + 1);
        assert_eq!(kept.histories.time.len(), 2020 / 7 + 1);
        let rows: Vec<f64> = full.histories.time.iter().step_by(7).copied().collect();
        assert_eq!(kept.histories.time, rows);
        let rows: Vec<[f64; 6]> = full
            .histories
            .displacements()
            .iter()
            .step_by(7)
            .copied()
            .collect();
        assert_eq!(kept.histories.displacements(), rows.as_slice());
        let lines = full.histories.lines;
        let rows: Vec<f64> = full
            .histories
            .fairlead_tension
            .chunks(lines)
            .step_by(7)
            .flatten()
            .copied()
            .collect();
        assert_eq!(kept.histories.fairlead_tension, rows);
        // The statistics are over every step, recorded or not.
        assert_eq!(format!("{:?}", kept.summary), format!("{:?}", full.summary));
        for bad in [0, MAXIMUM_STEPS + 1] {
            sparse.simulation.record_interval = bad;
            assert_eq!(rejected_field(&sparse), "simulation.record_interval");
        }
    }
}
