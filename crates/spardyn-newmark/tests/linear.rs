//! Linear systems, against closed forms and exact conservation laws.

use nalgebra::{Matrix2, Vector2};
use proptest::prelude::*;
use spardyn_newmark::test_models::{
    NonlinearOscillator, Problem, coupled_six_dof, forced_oscillator, free_oscillator,
};
use spardyn_newmark::{Newmark, NewmarkConfig};

fn config<const N: usize>(time_step: f64) -> NewmarkConfig<N> {
    NewmarkConfig {
        time_step,
        ..NewmarkConfig::default()
    }
}

#[test]
fn free_vibration_is_the_exact_discrete_solution() {
    // omega dt = 1: a 7.8 % period elongation, no amplitude decay.
    let (problem, reference) = free_oscillator();
    let time_step = 0.5;
    let mut solver = problem.integrator(config(time_step)).unwrap();
    let mut largest_phase_error = 0.0_f64;
    let (mut previous, mut crossings) = (solver.state().displacement[0], Vec::new());
    for step in 1..=2000 {
        let info = solver.step().unwrap();
        // Linear: the first Newton correction solves the step, the second confirms it.
        assert_eq!(info.iterations, 2);
        let x = solver.state().displacement[0];
        let expected = reference.average_acceleration_displacement(step, time_step);
        assert!(
            (x - expected).abs() <= 1e-10 * reference.amplitude,
            "step {step}: {x} vs {expected}"
        );
        largest_phase_error =
            largest_phase_error.max((x - reference.displacement(solver.state().time)).abs());
        if previous < 0.0 && x >= 0.0 {
            // Upward zero crossing, interpolated linearly within the step.
            crossings.push(solver.state().time - time_step * x / (x - previous));
        }
        previous = x;
    }
    // The discrete solution really is not the continuous one (the test above is not trivial).
    assert!(largest_phase_error > 0.5 * reference.amplitude);
    // Its period, measured over the 295 periods of the run, is the continuous one lengthened by
    // the average acceleration scheme's elongation w dt / (2 atan(w dt / 2)), by hand 1 / (2 atan
    // 0.5) = 1 / 0.9272952 = 1.0784052 at w dt = 1. The interpolation's error in a crossing (a
    // fraction of dt) is divided by the number of periods: 1e-5 holds it (measured 2.4e-6).
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let period = 2.0 * std::f64::consts::PI / reference.natural_frequency;
    assert!((reference.natural_frequency * time_step - 1.0).abs() < 1e-12);
    assert!(
        (measured / period - 1.078_405_2).abs() < 1e-5,
        "{}",
        measured / period
    );
}

#[test]
fn linear_energy_is_conserved_over_ten_thousand_steps() {
    let (problem, energy) = coupled_six_dof();
    let mut solver = problem.integrator(config(0.05)).unwrap();
    let mut drift = 0.0_f64;
    for _ in 0..10_000 {
        solver.step().unwrap();
        let state = solver.state();
        let current = solver.system().energy(&state.displacement, &state.velocity);
        drift = drift.max((current / energy - 1.0).abs());
    }
    // Exact in exact arithmetic: what is left is rounding, a few ulps per step.
    assert!(drift < 1e-11, "relative energy drift {drift:e}");
}

/// Largest displacement error of the forced damped oscillator on `0 <= t <= 10 s`.
fn forced_error(time_step: f64) -> f64 {
    let (problem, reference) = forced_oscillator();
    let mut solver = problem.integrator(config(time_step)).unwrap();
    let steps = (10.0 / time_step).round() as usize;
    (0..steps)
        .map(|_| {
            solver.step().unwrap();
            let state = solver.state();
            (state.displacement[0] - reference.displacement(state.time)).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn error_is_second_order_in_the_time_step() {
    let errors: Vec<f64> = [0.04, 0.02, 0.01].into_iter().map(forced_error).collect();
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!(
            (1.8..=2.2).contains(&order),
            "observed order {order} ({errors:?})"
        );
    }
    // Small in absolute terms too (steady amplitude 0.33 m).
    assert!(errors[2] < 1e-4, "{errors:?}");
}

#[test]
fn steady_state_amplitude_matches_the_closed_form() {
    let (problem, reference) = forced_oscillator();
    let frequency = problem.system.force_frequency;
    // |F| / sqrt((k - m w^2)^2 + (c w)^2) with m = 1, c = 0.4, k = 4, w = 1.5, F = 1, by hand:
    // 1 / sqrt(1.75^2 + 0.6^2) = 1 / sqrt(3.4225) = 1 / 1.85 = 20 / 37.
    let expected = 20.0 / 37.0;
    assert!((reference.steady_state_amplitude() - expected).abs() < 1e-15);
    let mut solver = problem.integrator(config(0.01)).unwrap();
    // The transient decays as exp(-0.2 t): below 1e-12 after 150 s.
    for _ in 0..15_000 {
        solver.step().unwrap();
    }
    // In steady state x = X cos(w t - phi), so sqrt(x^2 + (v/w)^2) = X at every instant.
    for _ in 0..1_000 {
        solver.step().unwrap();
        let state = solver.state();
        let amplitude = state.displacement[0].hypot(state.velocity[0] / frequency);
        assert!(
            (amplitude / expected - 1.0).abs() < 1e-3,
            "t = {}: {amplitude} vs {expected}",
            state.time
        );
    }
}

fn two_dof(mass: [f64; 2], springs: [f64; 3]) -> NonlinearOscillator<2> {
    let [k1, k2, k3] = springs;
    NonlinearOscillator {
        mass: Matrix2::from_diagonal(&Vector2::from(mass)),
        damping: Matrix2::zeros(),
        stiffness: Matrix2::new(k1 + k2, -k2, -k2, k2 + k3),
        cubic_stiffness: Vector2::zeros(),
        quadratic_damping: Vector2::zeros(),
        force_amplitude: Vector2::zeros(),
        force_frequency: 0.0,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Energy conservation holds for any mass and spring values and any time step, even far
    /// beyond the highest period (unconditional stability).
    #[test]
    fn energy_is_conserved_for_any_two_dof_chain(
        mass in proptest::array::uniform2(0.1_f64..100.0),
        springs in proptest::array::uniform3(0.1_f64..1000.0),
        start in proptest::array::uniform4(-1.0_f64..1.0),
        time_step in 0.001_f64..10.0,
    ) {
        let system = two_dof(mass, springs);
        let problem = Problem {
            displacement: Vector2::new(start[0], start[1]),
            velocity: Vector2::new(start[2], start[3]),
            time: 0.0,
            system,
        };
        let energy = problem.system.energy(&problem.displacement, &problem.velocity);
        prop_assume!(energy > 1e-6);
        let mut solver: Newmark<_, 2> = problem.integrator(config(time_step)).unwrap();
        for _ in 0..500 {
            solver.step().unwrap();
        }
        let state = solver.state();
        let end = solver.system().energy(&state.displacement, &state.velocity);
        prop_assert!((end / energy - 1.0).abs() < 1e-11, "{end} vs {energy}");
    }
}

#[test]
fn the_predictor_extrapolates_the_acceleration() {
    // omega dt = 0.1. The step's first correction is the predictor's error: about
    // (omega dt)^3 / 4 of the amplitude for a constant acceleration, (omega dt)^4 / 4 when the
    // acceleration is extrapolated linearly, against the 0.01 % tolerance.
    let (problem, reference) = free_oscillator();
    let time_step = 0.05;
    let mut solver = problem.integrator(config(time_step)).unwrap();
    let mut single = 0;
    for step in 1..=1000 {
        let info = solver.step().unwrap();
        single += usize::from(info.iterations == 1);
        let expected = reference.average_acceleration_displacement(step, time_step);
        assert!((solver.state().displacement[0] - expected).abs() <= 1e-10 * reference.amplitude);
    }
    // Measured: 985 of 1000 steps (the rest near the zero crossings, where the relative
    // tolerance is strictest); 239 with the constant-acceleration predictor.
    assert!(single > 900, "{single} of 1000 steps in one iteration");
}
