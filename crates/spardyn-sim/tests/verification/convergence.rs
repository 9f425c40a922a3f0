//! Order of accuracy in time: the full nonlinear case (drag on the relative velocity, Wheeler
//! stretching to the moving surface, exact catenary mooring) under the abrupt start, run at
//! dt, dt/2 and dt/4. For a second-order scheme the differences of successive runs shrink by
//! 2^2 = 4 per halving (so an error against the dt/4 run shrinks by 5 from dt to dt/2).
use spardyn_sim::DOF_NAMES;
use spardyn_sim::simulate::Histories;
use spardyn_sim::spec::StartSpec;

use crate::support::{histories, paper_a_with};

const COARSE: f64 = 0.2;
const DURATION: f64 = 60.0;

fn run_with(dt: f64, tolerance: f64) -> Histories {
    histories(&paper_a_with(|spec| {
        spec.simulation.start = StartSpec::Abrupt;
        spec.simulation.time_step = dt;
        spec.simulation.duration = DURATION;
        spec.simulation.output_window = [0.0, DURATION];
        spec.simulation.tolerance = tolerance;
    }))
}

/// Iteration errors far below the discretization error of the finest run.
fn run(dt: f64) -> Histories {
    run_with(dt, 1e-10)
}

/// Largest difference of one DOF between the runs at `fine` and `coarse` (whose step is
/// `ratio` times finer) at the coarse run's instants.
fn largest_difference(coarse: &Histories, fine: &Histories, ratio: usize, dof: usize) -> f64 {
    coarse
        .displacements()
        .iter()
        .enumerate()
        .map(|(n, row)| (row[dof] - fine.displacements()[n * ratio][dof]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn halving_the_time_step_converges_at_second_order() {
    let runs = [run(COARSE), run(COARSE / 2.0), run(COARSE / 4.0)];
    for dof in [0, 2, 4] {
        let first = largest_difference(&runs[0], &runs[1], 2, dof);
        let second = largest_difference(&runs[1], &runs[2], 2, dof);
        let order = (first / second).log2();
        let scale = runs[2]
            .displacements()
            .iter()
            .map(|r| r[dof].abs())
            .fold(0.0, f64::max);
        eprintln!(
            "{}: |x(dt) - x(dt/2)| = {first:.3e}, |x(dt/2) - x(dt/4)| = {second:.3e} \
             (of {scale:.3e}): ratio {:.3}, order {order:.3}",
            DOF_NAMES[dof],
            first / second
        );
        // Second order: ratio 4 (order 2) up to the higher-order terms at these steps, which
        // at omega dt <= 0.1 move the observed order by about 1e-3; first order would be 1.
        assert!(
            (order - 2.0).abs() < 0.05,
            "{}: order {order}",
            DOF_NAMES[dof]
        );
    }
}

#[test]
fn the_papers_iteration_tolerance_is_converged() {
    // The case's 0.01 % (most steps stop after one Newton correction) against 1e-10, at the
    // case's dt = 0.05 s: the accumulated iteration error stays within the paper's 0.01 % of
    // the response (1.2e-5 of it in surge, measured; for scale, the time-discretization error
    // at that step is about 5e-5 of it, from the test above).
    let (loose, tight) = (run_with(0.05, 1e-4), run(0.05));
    for dof in [0, 2, 4] {
        let difference = largest_difference(&loose, &tight, 1, dof);
        let scale = tight
            .displacements()
            .iter()
            .map(|r| r[dof].abs())
            .fold(0.0, f64::max);
        let iterations = loose.iterations[1..].iter().map(|&n| n as f64).sum::<f64>()
            / (loose.iterations.len() - 1) as f64;
        eprintln!(
            "{}: tolerance 1e-4 vs 1e-10: {difference:.2e} of {scale:.3e} ({iterations:.3} iterations per step)",
            DOF_NAMES[dof]
        );
        assert!(
            difference < 1e-4 * scale,
            "{}: {difference:e}",
            DOF_NAMES[dof]
        );
    }
}
