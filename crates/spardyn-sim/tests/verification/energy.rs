//! Energy of the undamped spar in still water, released from a displaced pose in all six DOF.
//!
//! The restoring load `Q_s` (hydrostatics, weight, buoyancy and the exact catenary mooring) is
//! conservative, `Q_s = -grad U`, and the model's kinetic energy is `T = v^T M v / 2`.
//! Average acceleration satisfies `x_{n+1} - x_n = dt (v_n + v_{n+1}) / 2` and
//! `M (v_{n+1} - v_n) = dt (Q_n + Q_{n+1}) / 2`, hence exactly
//! `T_{n+1} - T_n = (Q_n + Q_{n+1}) . (x_{n+1} - x_n) / 2` (the discrete work-energy balance),
//! and `T + U` is conserved up to the trapezoidal rule's error in that work, second order in
//! dt and bounded (no drift).
use nalgebra::Vector6;
use spardyn_sim::model::Spar;

use crate::support::{integrate_still_water, paper_a_with, undamped_still_water};

/// `U(x) - U(x_eq) = -int_0^1 Q_s(x_eq + s (x - x_eq)) . (x - x_eq) ds`, composite Simpson on
/// 64 intervals (its error, ~1e-9 of U here, is far below the tolerances).
fn potential(spar: &Spar, x: &Vector6<f64>) -> f64 {
    let mut state = spar.mooring.state();
    let offset = x - spar.equilibrium;
    let intervals = 64;
    let work: f64 = (0..=intervals)
        .map(|i| {
            let s = i as f64 / intervals as f64;
            let weight = if i == 0 || i == intervals {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let (q, _) = spar
                .static_load(&(spar.equilibrium + offset * s), &mut state)
                .expect("static load");
            weight * q.dot(&offset)
        })
        .sum();
    -work / (3.0 * intervals as f64)
}

#[test]
fn undamped_free_motion_conserves_energy() {
    let spar = Spar::build(&paper_a_with(undamped_still_water)).expect("builds");
    let release = Vector6::new(3.0, -2.0, 0.8, 0.01, -0.015, 0.02);
    let dt = 0.1;
    // 1000 s: three surge periods, fifteen pitch periods, 35 heave periods.
    let states = integrate_still_water(
        &spar,
        spar.equilibrium + release,
        Vector6::zeros(),
        dt,
        10_000,
        1e-10,
    );
    let kinetic = |v: &Vector6<f64>| 0.5 * v.dot(&(spar.mass * v));
    let initial = potential(&spar, &states[0].displacement);
    assert!(initial > 0.0, "the release stores energy: {initial}");

    let mut state = spar.mooring.state();
    let mut load = |x: &Vector6<f64>| spar.static_load(x, &mut state).expect("static load").0;
    let mut work = 0.0;
    let mut previous_load = load(&states[0].displacement);
    let (mut worst_balance, mut worst_energy, mut largest_kinetic) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (n, pair) in states.windows(2).enumerate() {
        let (a, b) = (&pair[0], &pair[1]);
        let next_load = load(&b.displacement);
        work += 0.5 * (previous_load + next_load).dot(&(b.displacement - a.displacement));
        previous_load = next_load;
        let kinetic_energy = kinetic(&b.velocity);
        largest_kinetic = largest_kinetic.max(kinetic_energy);
        worst_balance = worst_balance.max((kinetic_energy - work).abs());
        // The exact potential is 65 load evaluations: every 20th instant is enough.
        if n % 20 == 19 {
            let total = kinetic_energy + potential(&spar, &b.displacement);
            worst_energy = worst_energy.max((total / initial - 1.0).abs());
        }
    }
    eprintln!(
        "initial energy {initial:.6e} J, largest kinetic {largest_kinetic:.3e} J, \
         work-energy defect {:.2e}, energy error {worst_energy:.2e}",
        worst_balance / initial
    );
    // Most of the energy passes through the kinetic form (the test is not of a body at rest).
    assert!(largest_kinetic > 0.5 * initial);
    // The discrete balance is an identity of the scheme: it holds to the Newton tolerance
    // (1e-10 of the step) and round-off, accumulated over 10,000 steps (2e-12 measured).
    assert!(
        worst_balance < 1e-10 * initial,
        "work-energy defect {:e}",
        worst_balance / initial
    );
    // T + U: the trapezoidal work's error, (omega dt)^2 / 12 = 4e-5 of the nonlinear part of
    // the restoring only (a linear system conserves it exactly), bounded: 2e-8 measured,
    // where a damping ratio of 1e-4 would dissipate 2 xi omega t = 4e-3 of the surge energy.
    assert!(worst_energy < 1e-7, "energy error {worst_energy:e}");
}
