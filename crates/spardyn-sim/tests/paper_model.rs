//! The assembled paper case A: its still-water equilibrium against a hand force balance, and a
//! full run (3600 s at dt = 0.05 s, every nonlinear term on) that stays finite and symmetric
//! and records the fairlead tensions of its poses.
use std::f64::consts::PI;

use spardyn_body::axis_direction;
use spardyn_sim::DOF_NAMES;
use spardyn_sim::instruction_set::InstructionSet;
use spardyn_sim::model::Spar;
use spardyn_sim::reference::paper_a;
use spardyn_sim::simulate::{Monitor, Ramp, simulate};

#[test]
fn paper_a_equilibrium_balances_weight_buoyancy_and_mooring_pull() {
    // The lines solved at every evaluation: the checks below are at the solver's precision,
    // finer than the table's 1e-8 (`tests/verification/line_table.rs` compares the two).
    let mut spec = paper_a();
    spec.mooring.evaluation = spardyn_sim::spec::LineEvaluationSpec::Solve;
    let spar = Spar::build(&spec).expect("builds");
    let x = spar.equilibrium;
    // Upright and centred by symmetry (four lines at right angles, wave-free).
    for dof in [0, 1, 3, 4, 5] {
        assert!(x[dof].abs() < 1e-12, "{}: {}", DOF_NAMES[dof], x[dof]);
    }
    // Heave: the uniform cylinder's buoyancy at the equilibrium draft carries the weight and
    // the lines' downward pull, rho g (pi D^2 / 4) (d - x3) = W - F_z.
    let site = &spec.site;
    let diameter = spec.spar.sections[0].bottom_diameter;
    let draft = spec.spar.draft - x[2];
    let buoyancy = site.water_density * site.gravity * PI * diameter * diameter / 4.0 * draft;
    let mut state = spar.mooring.state();
    let pull = spar
        .mooring
        .evaluate(&x, &mut state)
        .expect("mooring")
        .force[2];
    // 1e-9 of the weight: the equilibrium solve stops at 1e-10 of it.
    assert!(
        (buoyancy + pull - spec.spar.weight).abs() < 1e-9 * spec.spar.weight,
        "buoyancy {buoyancy} + pull {pull} vs weight {}",
        spec.spar.weight
    );
    // At the design pose each line hangs in its initial configuration (V0 = H0 tan 30 deg);
    // sinking by x3 the lines pull less, by their vertical tangent stiffness, to first order.
    let design = spar
        .mooring
        .evaluate(&nalgebra::Vector6::zeros(), &mut state)
        .expect("mooring");
    let initial = 4.0 * spar.lines[0].forces().1;
    assert!(
        (-design.force[2] / initial - 1.0).abs() < 1e-9,
        "{} vs {initial}",
        design.force[2]
    );
    let linear = design.force[2] - design.stiffness[(2, 2)] * x[2];
    // 1 %: the lines' vertical stiffness changes little over 2.8 m (0.15 % measured).
    assert!(
        (pull / linear - 1.0).abs() < 0.01,
        "pull {pull} vs linear {linear}"
    );
    // The paper's data do not balance at the design draft (docs/model.md section 9). By hand:
    // W + 4 H0 tan 30 deg - rho g (pi D^2 / 4) d = 2600 + 5.774 - 2569.18 = 36.60 MN over the
    // waterplane stiffness rho g pi D^2 / 4 = 12.966 MN/m is a sink of 2.8225 m; the lines' pull
    // falls as the spar sinks (their vertical tangent, under 1 % of the waterplane's), which
    // lowers it (measured 0.78 %): 2 % bounds it.
    let waterplane = site.water_density * site.gravity * PI * diameter * diameter / 4.0;
    let (h0, angle) = (
        spec.mooring
            .initial_horizontal_force
            .expect("paper-A gives H0"),
        spec.mooring
            .fairlead_angle
            .expect("paper-A gives the fairlead angle"),
    );
    let v0 = h0 * angle.to_radians().tan();
    let hand = (spec.spar.weight + 4.0 * v0 - waterplane * spec.spar.draft) / waterplane;
    assert!((hand - 2.8225).abs() < 1e-4, "hand {hand}");
    assert!(
        (-x[2] / hand - 1.0).abs() < 0.02,
        "heave {} vs {hand}",
        x[2]
    );
}

#[test]
fn paper_a_full_run_is_finite_converged_and_symmetric() {
    let spec = paper_a();
    let output = simulate(&spec, InstructionSet::default(), Monitor::default()).expect("runs");
    let summary = &output.summary;
    assert_eq!(output.histories.time.len(), 72_001);
    for (name, dof) in DOF_NAMES.iter().zip(&summary.dofs) {
        for value in [
            dof.window.max,
            dof.window.min,
            dof.window.mean,
            dof.window.std,
            dof.amplitude,
            dof.record_max,
            dof.record_min,
        ] {
            assert!(value.is_finite(), "{name}: {dof:?}");
        }
    }
    // A head sea moves only surge, heave and pitch; sway, roll and yaw stay at round-off of
    // the 2.6e9 N balance (1e-12 m, 1e-15 rad measured) where the wave gives centimetres and
    // centiradians.
    for (dof, limit) in [(1, 1e-9), (3, 1e-12), (5, 1e-12)] {
        let d = summary.dofs[dof];
        assert!(
            d.record_max.abs().max(d.record_min.abs()) < limit,
            "{}: {d:?}",
            DOF_NAMES[dof]
        );
    }
    // Surge and heave against the rigid cylinder's closed forms in deep water (k = w^2 / g,
    // a = H / 2, A = pi D^2 / 4, draft d, dry mass m): surge, mass dominated (300 s against
    // 12.5 s), x1 = Cm rho A a (1 - e^{-kd}) / k / (m + (Cm - 1) rho A d) = 0.68 m; heave, the
    // Froude-Krylov pressure on the keel above the heave resonance (28 s), x3 = rho g a e^{-kd}
    // A / |rho g A - (m + rho D^3 / 6) w^2| = 4.8e-3 m. Ours leave out neither the pitch coupling
    // nor the keel's Morison terms: measured 6 % (surge) and 14 % (heave) below; 25 % bounds
    // both. Pitch is the wave's centicradians (more than 1e-3 rad).
    let (rho, g) = (spec.site.water_density, spec.site.gravity);
    let diameter = spec.spar.sections[0].bottom_diameter;
    let omega = 2.0 * PI / spec.waves.period;
    let (k, a) = (omega * omega / g, spec.waves.height / 2.0);
    let area = PI * diameter * diameter / 4.0;
    let (m, d, cm) = (
        spec.spar.weight / g,
        spec.spar.draft,
        spec.hydrodynamics.inertia_coefficient,
    );
    let surge =
        cm * rho * area * a * (1.0 - (-k * d).exp()) / k / (m + (cm - 1.0) * rho * area * d);
    let keel_added = rho * diameter.powi(3) / 6.0;
    let heave = rho * g * a * (-k * d).exp() * area
        / (rho * g * area - (m + keel_added) * omega * omega).abs();
    for (dof, closed_form) in [(0, surge), (2, heave)] {
        let amplitude = summary.dofs[dof].amplitude;
        assert!(
            (amplitude / closed_form - 1.0).abs() < 0.25,
            "{}: {amplitude} vs {closed_form}",
            DOF_NAMES[dof]
        );
    }
    assert!(summary.dofs[4].amplitude > 1e-3, "{:?}", summary.dofs[4]);
    // 0.01 % per step: Newton needs one or two corrections; more would mean a wrong tangent.
    assert!(
        summary.mean_iterations >= 1.0 && summary.mean_iterations < 1.5,
        "{}",
        summary.mean_iterations
    );
    // Fairlead tensions: four per instant, those of the recorded pose. The run reads them off
    // the step's last mooring evaluation, at the pose before its last correction (at most
    // 0.01 % of the displacement); evaluated afresh at the pose they are within 3.5e-9 of them
    // (measured), where the tension of the step before is up to 8.8e-4 away.
    // So is the wave elevation (Wheeler stretching): within 1.8e-8 m of the waterline found
    // afresh at the recorded pose (measured), where a step's change is up to 0.09 m.
    let histories = &output.histories;
    assert_eq!(histories.fairlead_tension.len(), 4 * 72_001);
    let spec = paper_a();
    let spar = Spar::build(&spec).expect("builds");
    let ramp = Ramp {
        duration: spec.simulation.ramp_duration,
    };
    let mut state = spar.mooring.state();
    for (((response, recorded), elevation), &t) in histories
        .displacements()
        .iter()
        .zip(histories.fairlead_tension.chunks(4))
        .zip(&histories.wave_elevation)
        .zip(&histories.time)
    {
        let pose = nalgebra::Vector6::from_row_slice(response) + spar.equilibrium;
        let waterline =
            spar.morison
                .waterline(&spar.sea, ramp.at(t), t, &pose, &axis_direction(&pose));
        assert!(
            (elevation - waterline.elevation).abs() < 1e-7,
            "recorded {elevation} m against {} m at t = {t} s",
            waterline.elevation
        );
        spar.mooring.evaluate(&pose, &mut state).expect("mooring");
        for (equilibrium, recorded) in state.equilibria().iter().zip(recorded) {
            let tension = equilibrium.expect("evaluated").fairlead_tension();
            assert!(
                (recorded / tension - 1.0).abs() < 1e-7,
                "recorded {recorded} N against {tension} N at the recorded pose"
            );
        }
    }
}

/// The force alone that the integrator evaluates between tangents is the full evaluation's, bit
/// for bit, coupled and uncoupled; and a run with Newton's tangent at every iteration
/// (`tangent_interval = 1`) reaches the default run's response to far below the 0.01 % test.
#[test]
fn paper_a_kept_tangent_changes_nothing_that_matters() {
    use spardyn_body::Kinematics;
    for coupled in [true, false] {
        let mut spec = paper_a();
        spec.stiffness.coupled = coupled;
        let spar = Spar::build(&spec).expect("builds");
        let pose = spar.equilibrium + nalgebra::Vector6::new(3.0, -0.5, 0.2, 0.002, -0.01, 0.003);
        let kinematics = Kinematics::new(&pose);
        let (mut full, mut alone) = (spar.mooring_states(), spar.mooring_states());
        let (force, _) = spar
            .restoring(&pose, &kinematics, &mut full)
            .expect("evaluates");
        let force_alone = spar
            .restoring_force(&pose, &kinematics, &mut alone)
            .expect("evaluates");
        assert_eq!(force_alone, force, "coupled: {coupled}");
    }
    let default = paper_a();
    assert!(default.simulation.tangent_interval > 1);
    let mut newton = paper_a();
    newton.simulation.tangent_interval = 1;
    let kept = simulate(&default, InstructionSet::default(), Monitor::default())
        .expect("runs")
        .summary;
    let every = simulate(&newton, InstructionSet::default(), Monitor::default())
        .expect("runs")
        .summary;
    assert_eq!(kept.mean_iterations, every.mean_iterations);
    let mut largest = 0.0_f64;
    for dof in [0, 2, 4] {
        let (a, b) = (kept.dofs[dof], every.dofs[dof]);
        for (x, y) in [
            (a.window.max, b.window.max),
            (a.window.min, b.window.min),
            (a.window.mean, b.window.mean),
            (a.amplitude, b.amplitude),
        ] {
            largest = largest.max((x - y).abs() / y.abs());
        }
    }
    // 1.2e-11 measured; not 0, or the option would not reach the integrator.
    assert!(largest > 0.0 && largest < 1e-9, "{largest:e}");
}
