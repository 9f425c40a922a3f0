//! Free decay in still water: released along one eigenmode, the spar oscillates at that mode's
//! eigen period (`Spar::periods(..).eigen`, the generalized eigenproblem with added mass), and
//! with modal damping its amplitude decays at the damping ratio.
use nalgebra::Vector6;
use spardyn_sim::DOF_NAMES;
use spardyn_sim::model::Spar;
use spardyn_sim::spec::InitialPosition;

use crate::support::{
    column, crossing_period, histories, integrate_still_water, paper_a_with, peaks,
    undamped_still_water,
};

/// Amplitude of the release along each mode, on the mode's own DOF: small enough that the
/// restoring is linear to well below the tolerance (0.5 m, 2 mrad).
fn release_amplitude(dof: usize) -> f64 {
    if dof < 3 { 0.5 } else { 2e-3 }
}

/// `x_eq + a phi`, with the mode scaled to amplitude `a` on its own DOF.
fn release_along_mode(spar: &Spar, dof: usize) -> Vector6<f64> {
    let shape = spar.modes.shapes.column(dof);
    spar.equilibrium + shape * (release_amplitude(dof) / shape[dof])
}

/// Samples per period: Newmark's period elongation `(omega dt)^2 / 12` is then 8e-5.
const STEPS_PER_PERIOD: usize = 200;

/// The period average acceleration gives a linear oscillator of period `period` at the step
/// `dt`: `T omega dt / (2 atan(omega dt / 2))`.
fn newmark_period(period: f64, dt: f64) -> f64 {
    let half = std::f64::consts::PI * dt / period;
    period * half / half.atan()
}

/// Released at rest along mode `dof`, integrated for `periods` eigen periods: the times and
/// the response of the mode's DOF from the equilibrium.
fn decay(spar: &Spar, dof: usize, periods: usize) -> (Vec<f64>, Vec<f64>) {
    let period = spar.modes.periods()[dof];
    let dt = period / STEPS_PER_PERIOD as f64;
    let states = integrate_still_water(
        spar,
        release_along_mode(spar, dof),
        Vector6::zeros(),
        dt,
        periods * STEPS_PER_PERIOD,
        1e-8,
    );
    let times = states.iter().map(|s| s.time).collect();
    let response = states
        .iter()
        .map(|s| s.displacement[dof] - spar.equilibrium[dof])
        .collect();
    (times, response)
}

#[test]
fn undamped_decay_along_each_mode_has_the_eigen_period() {
    let spar = Spar::build(&paper_a_with(undamped_still_water)).expect("builds");
    let eigen = spar.periods(&spar.equilibrium).expect("periods").eigen;
    for dof in 0..6 {
        let (times, response) = decay(&spar, dof, 6);
        let measured = crossing_period(&times, &response);
        let error = measured / eigen[dof] - 1.0;
        eprintln!(
            "{}: eigen {:.4} s, measured {measured:.4} s, error {error:.2e}",
            DOF_NAMES[dof], eigen[dof]
        );
        // 1 %, the accuracy a free decay must show of the natural periods.
        assert!(error.abs() < 0.01, "{}: {error:e}", DOF_NAMES[dof]);
        // Tighter: against the scheme's own period of the linearized system, the rest is the
        // restoring's nonlinearity at these amplitudes (4e-5 in surge at 0.5 m, where the
        // catenaries stiffen; below 1e-6 elsewhere).
        let dt = eigen[dof] / STEPS_PER_PERIOD as f64;
        let nonlinear = measured / newmark_period(eigen[dof], dt) - 1.0;
        assert!(nonlinear.abs() < 1e-4, "{}: {nonlinear:e}", DOF_NAMES[dof]);
        // Undamped: the amplitude neither grows nor decays (average acceleration has no
        // numerical damping). 0.1 %: the restoring's nonlinearity over the cycle.
        let peaks = peaks(&response);
        let spread = peaks
            .iter()
            .fold(0.0_f64, |m, p| m.max((p / peaks[0] - 1.0).abs()));
        assert!(spread < 1e-3, "{}: peaks {peaks:?}", DOF_NAMES[dof]);
    }
}

#[test]
fn damped_decay_along_each_mode_has_the_damping_ratio() {
    let ratio = 0.05;
    let spar = Spar::build(&paper_a_with(|spec| {
        undamped_still_water(spec);
        spec.damping.ratio = ratio;
    }))
    .expect("builds");
    let eigen = spar.modes.periods();
    for dof in 0..6 {
        let (times, response) = decay(&spar, dof, 4);
        // Logarithmic decrement of successive peaks, delta = 2 pi xi / sqrt(1 - xi^2).
        let peaks = peaks(&response);
        let decrement = (peaks[0] / peaks[peaks.len() - 1]).ln() / (peaks.len() - 1) as f64;
        let measured =
            decrement / (4.0 * std::f64::consts::PI.powi(2) + decrement * decrement).sqrt();
        // The damped period T / sqrt(1 - xi^2).
        let damped = eigen[dof] / (1.0 - ratio * ratio).sqrt();
        let period_error = crossing_period(&times, &response) / damped - 1.0;
        eprintln!(
            "{}: damping ratio {measured:.5}, damped period error {period_error:.2e}",
            DOF_NAMES[dof]
        );
        // 0.1 % of the ratio: the scheme's amplitude error per cycle is of order
        // (omega dt)^2 xi = 1e-4 xi, the peak refinement's below 1e-6.
        assert!(
            (measured / ratio - 1.0).abs() < 1e-3,
            "{}: {measured}",
            DOF_NAMES[dof]
        );
        // 0.1 %: the scheme's elongation (8e-5) and the nonlinearity, as undamped.
        assert!(
            period_error.abs() < 1e-3,
            "{}: {period_error:e}",
            DOF_NAMES[dof]
        );
    }
}

#[test]
fn heave_decay_from_the_design_position_through_the_core_run() {
    // The core's own run (`simulate`), released at rest from the design position: 2.8 m above
    // the still-water equilibrium in heave and nothing else, so a pure heave decay.
    let spec = paper_a_with(|spec| {
        undamped_still_water(spec);
        spec.simulation.initial_position = InitialPosition::Design;
        spec.simulation.duration = 300.0;
        spec.simulation.output_window = [0.0, 300.0];
    });
    let spar = Spar::build(&spec).expect("builds");
    let eigen = spar.periods(&spar.equilibrium).expect("periods").eigen[2];
    let run = histories(&spec);
    let heave = column(&run, 2);
    assert!(
        (heave[0] + spar.equilibrium[2]).abs() < 1e-12,
        "starts at the design position"
    );
    let measured = crossing_period(&run.time, &heave);
    let error = measured / eigen - 1.0;
    eprintln!(
        "heave from the design position: eigen {eigen:.4} s, measured {measured:.4} s, error {error:.2e}"
    );
    // 1 % (the free decays' accuracy), and tighter 1e-4: dt = 0.05 s gives an elongation of
    // 1e-5, and the 2.8 m amplitude only a nonlinearity of the lines' vertical pull
    // (hydrostatics linear).
    assert!(error.abs() < 0.01, "{error:e}");
    assert!(error.abs() < 1e-4, "{error:e}");
    // Upright and symmetric: no other DOF moves (round-off of the 2.6e9 N balance only).
    for dof in [0, 1, 3, 4, 5] {
        let largest = column(&run, dof)
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!(largest < 1e-9, "{}: {largest:e}", DOF_NAMES[dof]);
    }
}
