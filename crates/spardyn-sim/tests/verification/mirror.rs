//! Symmetry of the whole nonlinear run (drag, Wheeler stretching, exact mooring, abrupt start)
//! under the wave's heading. The four lines at 0, 90, 180 and 270 degrees are symmetric under
//! the reflection X -> -X and under the quarter turn about Z:
//! - heading 180 degrees: surge, pitch and yaw change sign, sway, heave and roll do not, and
//!   the lines at 0 and 180 degrees swap their tensions;
//! - heading 90 degrees: the turn takes surge to sway, pitch to minus roll (a rotation about
//!   +Y becomes one about -X), and each line's tension to the line 90 degrees further on.
use spardyn_sim::DOF_NAMES;
use spardyn_sim::simulate::Histories;
use spardyn_sim::spec::StartSpec;

use crate::support::{histories, paper_a_with};

fn run(heading: f64) -> Histories {
    histories(&paper_a_with(|spec| {
        spec.waves.heading = heading;
        spec.simulation.start = StartSpec::Abrupt;
        spec.simulation.time_step = 0.1;
        spec.simulation.duration = 150.0;
        spec.simulation.output_window = [0.0, 150.0];
    }))
}

/// Largest `|mapped(a) - b|` over the record, relative to the largest `|b|`.
fn mismatch(a: &Histories, b: &Histories, from: usize, to: usize, sign: f64) -> f64 {
    let scale = b
        .displacements()
        .iter()
        .map(|r| r[to].abs())
        .fold(0.0, f64::max);
    let worst = a
        .displacements()
        .iter()
        .zip(b.displacements())
        .map(|(ra, rb)| (sign * ra[from] - rb[to]).abs())
        .fold(0.0, f64::max);
    worst / scale
}

fn largest(run: &Histories, dof: usize) -> f64 {
    run.displacements()
        .iter()
        .map(|r| r[dof].abs())
        .fold(0.0, f64::max)
}

/// Largest relative difference of line `from` in `a` and line `to` in `b`.
fn tension_mismatch(a: &Histories, b: &Histories, from: usize, to: usize) -> f64 {
    let lines = a.lines;
    (0..a.time.len())
        .map(|n| {
            let (ta, tb) = (
                a.fairlead_tension[n * lines + from],
                b.fairlead_tension[n * lines + to],
            );
            (ta - tb).abs() / tb
        })
        .fold(0.0, f64::max)
}

/// Round-off of the mirrored arithmetic (sin(pi) = 1.2e-16, a different summation order of
/// the lines) accumulated over 1500 steps: 1e-14 measured, 1e-11 allowed; a genuine asymmetry
/// (a sign, a heading-dependent term) shows at the 1e-3 level and above.
const TOLERANCE: f64 = 1e-11;

#[test]
fn the_opposite_heading_mirrors_the_response() {
    let (ahead, astern) = (run(0.0), run(180.0));
    for (dof, sign) in [(0, -1.0), (2, 1.0), (4, -1.0)] {
        let error = mismatch(&ahead, &astern, dof, dof, sign);
        eprintln!(
            "{}: mirror mismatch {error:.1e} of {:.3e}",
            DOF_NAMES[dof],
            largest(&ahead, dof)
        );
        assert!(error < TOLERANCE, "{}: {error:e}", DOF_NAMES[dof]);
    }
    // The response is not trivial: the abrupt start's surge transient and the wave's pitch.
    assert!(largest(&ahead, 0) > 1.0 && largest(&ahead, 4) > 0.01);
    for dof in [1, 3, 5] {
        let scale = if dof == 1 {
            largest(&ahead, 0)
        } else {
            largest(&ahead, 4)
        };
        assert!(
            largest(&astern, dof) < TOLERANCE * scale,
            "{}",
            DOF_NAMES[dof]
        );
    }
    for (from, to) in [(0, 2), (1, 1), (2, 0), (3, 3)] {
        let error = tension_mismatch(&ahead, &astern, from, to);
        assert!(error < TOLERANCE, "line {from} -> {to}: {error:e}");
    }
}

#[test]
fn a_beam_wave_turns_surge_into_sway_and_pitch_into_roll() {
    let (ahead, beam) = (run(0.0), run(90.0));
    for (from, to, sign) in [(0, 1, 1.0), (2, 2, 1.0), (4, 3, -1.0)] {
        let error = mismatch(&ahead, &beam, from, to, sign);
        eprintln!(
            "{} -> {}: mismatch {error:.1e}",
            DOF_NAMES[from], DOF_NAMES[to]
        );
        assert!(
            error < TOLERANCE,
            "{} -> {}: {error:e}",
            DOF_NAMES[from],
            DOF_NAMES[to]
        );
    }
    for dof in [0, 4, 5] {
        let scale = if dof == 0 {
            largest(&ahead, 0)
        } else {
            largest(&ahead, 4)
        };
        assert!(
            largest(&beam, dof) < TOLERANCE * scale,
            "{}",
            DOF_NAMES[dof]
        );
    }
    for (from, to) in [(0, 1), (1, 2), (2, 3), (3, 0)] {
        let error = tension_mismatch(&ahead, &beam, from, to);
        assert!(error < TOLERANCE, "line {from} -> {to}: {error:e}");
    }
}
