//! Nonlinear systems: the Duffing oscillator, a forced 6-DOF system with drag, both schemes.

use nalgebra::SVector;
use spardyn_newmark::test_models::{duffing_oscillator, forced_nonlinear_six_dof};
use spardyn_newmark::{IterationScheme, NewmarkConfig, StructuralSystem};

fn config<const N: usize>(
    time_step: f64,
    tolerance: f64,
    iteration: IterationScheme,
) -> NewmarkConfig<N> {
    NewmarkConfig {
        time_step,
        tolerance,
        iteration,
        ..NewmarkConfig::default()
    }
}

/// Largest relative energy deviation of the free Duffing oscillator over `[0, duration]`, split
/// into the first and the last tenth of the run; and the largest iteration count of a step.
fn duffing_energy(time_step: f64, duration: f64) -> (f64, f64, usize) {
    let (problem, energy) = duffing_oscillator();
    let mut solver = problem
        .integrator(config(time_step, 1e-4, IterationScheme::Newton))
        .unwrap();
    let steps = (duration / time_step).round() as usize;
    let (mut first, mut last, mut iterations) = (0.0_f64, 0.0_f64, 0);
    for step in 0..steps {
        iterations = iterations.max(solver.step().unwrap().iterations);
        let state = solver.state();
        let deviation =
            (solver.system().energy(&state.displacement, &state.velocity) / energy - 1.0).abs();
        if step < steps / 10 {
            first = first.max(deviation);
        } else if step >= steps - steps / 10 {
            last = last.max(deviation);
        }
    }
    (first, last, iterations)
}

#[test]
fn duffing_energy_is_conserved_by_newton() {
    // About 35 periods (the stiffness goes from 1 to 16 N/m over a cycle).
    let (first, last, iterations) = duffing_energy(0.01, 100.0);
    assert!(iterations <= 2, "{iterations} Newton iterations");
    // Average acceleration keeps a nonlinear energy only to O(dt^2), but without drift:
    // the oscillation at the end of the run is the one at its start.
    assert!(first < 2e-4, "energy deviation {first:e}");
    assert!(
        (last / first - 1.0).abs() < 1e-3,
        "drift: {first:e} then {last:e}"
    );
    let (half_step, _, _) = duffing_energy(0.005, 100.0);
    let order = (first / half_step).log2();
    assert!((1.9..=2.1).contains(&order), "energy error order {order}");
}

#[test]
fn paper_scheme_converges_to_newton_with_more_iterations() {
    for (tolerance, bound) in [(1e-4, 30.0 * 1e-4), (1e-8, 30.0 * 1e-8)] {
        let run = |iteration| {
            let (problem, _) = duffing_oscillator();
            let mut solver = problem
                .integrator(config(0.1, tolerance, iteration))
                .unwrap();
            let mut total = 0;
            let path: Vec<f64> = (0..30)
                .map(|_| {
                    total += solver.step().unwrap().iterations;
                    solver.state().displacement[0]
                })
                .collect();
            (path, total)
        };
        let (newton, newton_iterations) = run(IterationScheme::Newton);
        let (paper, paper_iterations) = run(IterationScheme::Paper);
        // Each step agrees to the tolerance (amplitude 1 m); 30 steps may add up.
        let difference = newton
            .iter()
            .zip(&paper)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            difference < bound,
            "tolerance {tolerance:e}: {difference:e}"
        );
        assert!(
            paper_iterations > newton_iterations,
            "tolerance {tolerance:e}: paper {paper_iterations}, Newton {newton_iterations}"
        );
    }
}

/// With average acceleration, `x_{n+1} - x_n = dt (v_n + v_{n+1}) / 2` and
/// `M (v_{n+1} - v_n) = dt (M a_n + M a_{n+1}) / 2`, so a converged step balances
/// `v'Mv/2 + x'Kx/2` exactly against the trapezoidal work `dx . (g_n + g_{n+1}) / 2` of
/// `g = L + K x - C v` (drag, cubic spring, damping, forcing).
#[test]
fn forced_drag_system_balances_work_and_energy() {
    for iteration in [IterationScheme::Newton, IterationScheme::Paper] {
        let problem = forced_nonlinear_six_dof();
        let stiffness = problem.system.stiffness;
        let damping = problem.system.damping;
        let quadratic_energy = |x: &SVector<f64, 6>, v: &SVector<f64, 6>| {
            0.5 * x.dot(&(stiffness * x)) + 0.5 * v.dot(&(problem.system.mass * v))
        };
        let mut solver = problem
            .clone()
            .integrator(config(0.1, 1e-10, iteration))
            .unwrap();
        let other_force = |solver: &mut spardyn_newmark::Newmark<_, 6>| {
            let state = *solver.state();
            let system: &mut spardyn_newmark::test_models::NonlinearOscillator<6> =
                solver.system_mut();
            let load = system
                .load(state.time, &state.displacement, &state.velocity)
                .unwrap();
            load.force + stiffness * state.displacement - damping * state.velocity
        };
        let mut previous = *solver.state();
        let mut previous_force = other_force(&mut solver);
        let start_energy = quadratic_energy(&previous.displacement, &previous.velocity);
        let mut work = 0.0;
        let mut largest_energy = 0.0_f64;
        let mut largest_gap = 0.0_f64;
        let mut most_iterations = 0;
        for _ in 0..2000 {
            most_iterations = most_iterations.max(solver.step().unwrap().iterations);
            let state = *solver.state();
            let force = other_force(&mut solver);
            work +=
                (state.displacement - previous.displacement).dot(&(previous_force + force)) / 2.0;
            let energy = quadratic_energy(&state.displacement, &state.velocity);
            largest_energy = largest_energy.max(energy);
            largest_gap = largest_gap.max((energy - start_energy - work).abs());
            previous = state;
            previous_force = force;
        }
        assert!(
            largest_gap < 1e-9 * largest_energy,
            "{iteration:?}: gap {largest_gap:e} for an energy of {largest_energy:e} J"
        );
        // Newton with the drag tangent converges quadratically: a few iterations even at 1e-10.
        if iteration == IterationScheme::Newton {
            assert!(most_iterations <= 3, "{most_iterations} Newton iterations");
        }
    }
}

/// Newton with its tangent kept between steps (`tangent_interval > 1`): a tangent at the
/// first iteration of the first step and of every `interval`-th step after it and at every
/// iteration after a step's first, the kept inverse otherwise, and the solution of Newton
/// proper to the tolerance.
#[test]
fn a_kept_tangent_is_refreshed_on_schedule_and_reaches_newtons_solution() {
    let tolerance = 1e-8;
    let run = |interval: usize| {
        let mut solver = forced_nonlinear_six_dof()
            .integrator(NewmarkConfig {
                tangent_interval: interval,
                ..config(0.1, tolerance, IterationScheme::Newton)
            })
            .unwrap();
        let mut path = Vec::new();
        let mut later_iterations = 0;
        for step in 0..400 {
            let info = solver.step().unwrap();
            let fresh_first = step % interval == 0;
            let expected = info.iterations - usize::from(!fresh_first);
            assert_eq!(
                info.tangents, expected,
                "interval {interval}, step {step}: {info:?}"
            );
            if !fresh_first && info.iterations > 1 {
                later_iterations += 1;
            }
            path.push(solver.state().displacement);
        }
        (path, later_iterations)
    };
    let (newton, _) = run(1);
    let (kept, refreshed) = run(5);
    // The forced system's tangent changes enough at this tight tolerance that a kept one does
    // not pass the test at once: those steps took a fresh one at their second iteration (all
    // 320 of them, measured).
    assert!(refreshed > 0, "no step needed a fresh tangent");
    let scale = newton.iter().map(|x| x.amax()).fold(0.0, f64::max);
    let difference = newton
        .iter()
        .zip(&kept)
        .map(|(a, b)| (a - b).amax())
        .fold(0.0, f64::max);
    // Measured 9.9e-16 (2.4e-7 of `tolerance * scale`): each step ends on a correction from
    // a fresh tangent either way, so the paths part by rounding, not by the tolerance.
    assert!(difference > 0.0, "the kept tangent changed nothing");
    assert!(
        difference < 1e-3 * tolerance * scale,
        "{difference:e} of {scale:e}"
    );
}

/// The paper's scheme never takes a tangent after the start, whatever `tangent_interval` says.
#[test]
fn the_paper_scheme_ignores_the_tangent_interval() {
    let run = |interval: usize| {
        let mut solver = forced_nonlinear_six_dof()
            .integrator(NewmarkConfig {
                tangent_interval: interval,
                ..config(0.1, 1e-8, IterationScheme::Paper)
            })
            .unwrap();
        (0..100)
            .map(|_| {
                let info = solver.step().unwrap();
                assert_eq!(info.tangents, 0);
                solver.state().displacement
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(run(1), run(7));
}
