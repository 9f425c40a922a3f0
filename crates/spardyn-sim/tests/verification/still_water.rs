//! Still water: the solved equilibrium is the initial state, and a run from it stays at rest.
use spardyn_sim::DOF_NAMES;
use spardyn_sim::model::Spar;

use crate::support::{histories, paper_a_with};

#[test]
fn a_still_water_run_stays_at_rest() {
    let spec = paper_a_with(|spec| {
        spec.waves.height = 0.0;
        spec.simulation.duration = 600.0;
        spec.simulation.output_window = [0.0, 600.0];
    });
    let spar = Spar::build(&spec).expect("builds");
    // The equilibrium is a root of the static load, to the solver's 1e-10 of the weight.
    let mut state = spar.mooring.state();
    let (residual, stiffness) = spar
        .static_load(&spar.equilibrium, &mut state)
        .expect("load");
    assert!(residual.norm() < 1e-10 * spar.weight, "residual {residual}");
    // What that residual can move: its static displacement, doubled for a load applied
    // suddenly, plus the rounding of a pose of metres (1e-13 m, 1e-15 rad).
    let drift = 2.0 * stiffness.lu().solve(&residual).expect("regular").abs();
    eprintln!(
        "static residual {:.1e} N, its displacement {:.1e}",
        residual.norm(),
        drift.amax()
    );
    let run = histories(&spec);
    for dof in 0..6 {
        let largest = |rows: &[[f64; 6]]| rows.iter().fold(0.0_f64, |m, r| m.max(r[dof].abs()));
        let (displacement, velocity) = (largest(run.displacements()), largest(run.velocities()));
        eprintln!(
            "{}: largest |x - x_eq| {displacement:.1e}, |v| {velocity:.1e}",
            DOF_NAMES[dof]
        );
        let tolerance = drift[dof] + if dof < 3 { 1e-13 } else { 1e-15 };
        assert!(
            displacement < tolerance,
            "{}: {displacement:e} > {tolerance:e}",
            DOF_NAMES[dof]
        );
        // At rest: 2 pi / T times that at most, T >= 28 s.
        assert!(velocity < tolerance, "{}: {velocity:e}", DOF_NAMES[dof]);
    }
    // Nothing to iterate: every step is accepted on its first Newton correction.
    assert!(
        run.iterations[1..].iter().all(|&n| n == 1),
        "{:?}",
        &run.iterations[..10]
    );
}
