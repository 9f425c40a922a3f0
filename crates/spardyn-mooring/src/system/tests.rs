use std::f64::consts::FRAC_PI_2;

use approx::assert_relative_eq;
use proptest::prelude::*;

use super::*;
use crate::StretchModel;
use crate::paper;

const FAIRLEAD_RADIUS: f64 = 20.26;
const FAIRLEAD_ABOVE_CG: f64 = 0.2;
const SEABED_Z: f64 = FAIRLEAD_ABOVE_CG - paper::FAIRLEAD_HEIGHT;

/// The paper's four perpendicular lines (case A).
fn paper_system(form: SystemForm, stretch: StretchModel) -> (MooringSystem, Line, f64) {
    let initial = paper::initial(paper::CASE_A_HORIZONTAL_FORCE, stretch).expect("case A");
    let system = MooringSystem::from_headings(
        &initial.line,
        &[0.0, FRAC_PI_2, 2.0 * FRAC_PI_2, 3.0 * FRAC_PI_2],
        FAIRLEAD_RADIUS,
        FAIRLEAD_ABOVE_CG,
        initial.span,
        SEABED_Z,
        paper::WATER_DEPTH,
        form,
    )
    .expect("valid system");
    (system, initial.line, initial.span)
}

fn pose(values: [f64; 6]) -> Vector6<f64> {
    Vector6::from_row_slice(&values)
}

fn evaluate(system: &MooringSystem, x: &Vector6<f64>) -> MooringLoad {
    let mut state = system.state();
    system.evaluate(x, &mut state).expect("evaluates")
}

#[test]
fn symmetric_system_at_rest_pulls_straight_down() {
    for form in [SystemForm::Exact, SystemForm::PaperSprings] {
        let (system, line, span) = paper_system(form, StretchModel::Exact);
        let e = line
            .equilibrium(span, paper::FAIRLEAD_HEIGHT, None)
            .expect("solves");
        let load = evaluate(&system, &Vector6::zeros());
        let V = e.vertical_force;
        assert_relative_eq!(load.force[2], -4.0 * V, max_relative = 1e-12);
        for k in [0, 1, 3, 4, 5] {
            assert!(
                load.force[k].abs() < 1e-6 * V,
                "force[{k}] = {}",
                load.force[k]
            );
        }
        let K = load.stiffness;
        // Surge: the two lines along X stiffen by dH/dspan; the two across it turn their pull
        // (H / span each) -- the exact form only.
        let (dH, dV) = (e.stiffness[(0, 0)], e.stiffness[(1, 1)]);
        // Yaw: each pull H at the fairlead radius r turns with the body, H r per line; the
        // exact lines also turn toward their anchors, by (r / span) of that again.
        let (H, r) = (e.horizontal_force, FAIRLEAD_RADIUS);
        match form {
            SystemForm::Exact => {
                let turn = e.horizontal_force / span;
                assert_relative_eq!(K[(0, 0)], 2.0 * dH + 2.0 * turn, max_relative = 1e-10);
                assert_relative_eq!(K[(2, 2)], 4.0 * dV, max_relative = 1e-10);
                assert_relative_eq!(
                    K[(5, 5)],
                    4.0 * H * r * (1.0 + r / span),
                    max_relative = 1e-10
                );
                assert!((K - K.transpose()).norm() < 1e-9 * K.norm(), "{K}");
            }
            SystemForm::PaperSprings => {
                assert_relative_eq!(K[(0, 0)], 2.0 * dH, max_relative = 1e-10);
                assert_relative_eq!(K[(5, 5)], 4.0 * H * r, max_relative = 1e-10);
                assert_eq!(K[(2, 2)], 0.0);
                // The springs' vertical forces vary with surge but their horizontal ones do
                // not vary with heave: surge-heave and heave-surge differ (eq. 17).
                assert_eq!(K[(0, 2)], 0.0);
            }
        }
        assert_relative_eq!(K[(0, 0)], K[(1, 1)], max_relative = 1e-10);
    }
}

#[test]
fn one_line_gives_its_catenary_forces_at_the_fairlead() {
    let initial = paper::initial(paper::CASE_A_HORIZONTAL_FORCE, StretchModel::Exact).expect("A");
    let fairlead = Vector3::new(5.0, 0.0, 0.2);
    let anchor = Vector3::new(5.0 + initial.span, 0.0, SEABED_Z);
    let moored = MooredLine {
        line: initial.line.clone(),
        fairlead,
        anchor,
    };
    let system = MooringSystem::new(
        vec![moored],
        SEABED_Z,
        paper::WATER_DEPTH,
        SystemForm::Exact,
    )
    .expect("valid");
    let load = evaluate(&system, &Vector6::zeros());
    let (H, V) = (initial.horizontal_force, initial.vertical_force);
    let expected_moment = fairlead.cross(&Vector3::new(H, 0.0, -V));
    assert_relative_eq!(load.force[0], H, max_relative = 1e-9);
    assert_relative_eq!(load.force[2], -V, max_relative = 1e-9);
    for k in 0..3 {
        assert_relative_eq!(load.force[3 + k], expected_moment[k], epsilon = 1e-6 * H);
    }
}

#[test]
fn paper_springs_at_a_surge_stretch_the_lines_along_it() {
    // Eqs. 15-16: at a surge d the lines ahead and behind (headings 0 and 180 deg) have spans
    // s - d and s + d at the reference height, the side lines keep s, and every pull keeps its
    // heading: Q_x = H(s - d) - H(s + d), Q_y = 0, Q_z = -(V(s - d) + V(s + d) + 2 V(s)).
    let (system, line, span) = paper_system(SystemForm::PaperSprings, StretchModel::Paper);
    let d = 8.0;
    let load = evaluate(&system, &pose([d, 0.0, 0.0, 0.0, 0.0, 0.0]));
    let [ahead, behind, side] = [span - d, span + d, span].map(|s| {
        line.equilibrium(s, paper::FAIRLEAD_HEIGHT, None)
            .expect("solves")
    });
    let (H, V) = (
        |e: &Equilibrium| e.horizontal_force,
        |e: &Equilibrium| e.vertical_force,
    );
    assert_relative_eq!(load.force[0], H(&ahead) - H(&behind), max_relative = 1e-9);
    assert!(load.force[1].abs() < 1e-9 * H(&side), "{}", load.force[1]);
    assert_relative_eq!(
        load.force[2],
        -(V(&ahead) + V(&behind) + 2.0 * V(&side)),
        max_relative = 1e-12
    );
}

#[test]
fn paper_springs_ignore_heave() {
    let (system, _, _) = paper_system(SystemForm::PaperSprings, StretchModel::Paper);
    let mut state = system.state();
    let x = pose([8.0, -3.0, 0.0, 0.01, -0.02, 0.03]);
    let load = system.evaluate(&x, &mut state).expect("evaluates");
    let forces = |state: &MooringState| -> Vec<(f64, f64)> {
        let solved = state.equilibria().iter().flatten();
        solved
            .map(|e| (e.horizontal_force, e.vertical_force))
            .collect()
    };
    let before = forces(&state);
    let mut heaved = x;
    heaved[2] = -2.0;
    let moved = system.evaluate(&heaved, &mut state).expect("evaluates");
    assert_eq!(load.force, moved.force);
    assert_eq!(before, forces(&state));
}

#[test]
fn warm_state_is_reused() {
    let (system, _, _) = paper_system(SystemForm::Exact, StretchModel::Exact);
    let mut state = system.state();
    assert!(state.equilibria().iter().all(Option::is_none));
    system
        .evaluate(&pose([5.0, 0.0, 0.0, 0.0, 0.01, 0.0]), &mut state)
        .expect("evaluates");
    system
        .evaluate(&pose([5.01, 0.0, 0.0, 0.0, 0.01, 0.0]), &mut state)
        .expect("evaluates");
    for e in state.equilibria().iter().flatten() {
        assert!(e.iterations <= 2, "{}", e.iterations);
    }
}

#[test]
fn bad_inputs_and_poses_are_errors() {
    let (system, line, span) = paper_system(SystemForm::Exact, StretchModel::Exact);
    let mut state = system.state();
    let x = |heave| pose([0.0, 0.0, heave, 0.0, 0.0, 0.0]);
    let line_error = |r: Result<MooringLoad, MooringError>| match r {
        Err(MooringError::InLine { line, source }) => (line, *source),
        other => panic!("{other:?}"),
    };
    // 808.8 m above the seabed in 914.4 m of water: 106 m of heave lifts the fairlead out.
    let (index, source) = line_error(system.evaluate(&x(110.0), &mut state));
    assert_eq!(index, 0);
    assert!(matches!(source, MooringError::FairleadAboveWater { .. }));
    let (_, source) = line_error(system.evaluate(&x(-900.0), &mut state));
    assert!(matches!(source, MooringError::FairleadBelowSeabed { .. }));
    // Surge of -80 m overstretches line 0, whose anchor is at +X.
    let (index, source) =
        line_error(system.evaluate(&pose([-80.0, 0.0, 0.0, 0.0, 0.0, 0.0]), &mut state));
    assert_eq!(index, 0);
    assert!(matches!(source, MooringError::Overstretched { .. }));
    assert!(matches!(
        system.evaluate(&pose([f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0]), &mut state),
        Err(MooringError::InvalidInput { field: "pose", .. })
    ));
    let mut wrong = MooringSystem::from_headings(
        &line,
        &[0.0],
        20.0,
        0.2,
        span,
        SEABED_Z,
        914.4,
        SystemForm::Exact,
    )
    .expect("valid")
    .state();
    assert!(matches!(
        system.evaluate(&Vector6::zeros(), &mut wrong),
        Err(MooringError::InvalidInput { field: "state", .. })
    ));

    let moored = |anchor: Vector3<f64>| MooredLine {
        line: line.clone(),
        fairlead: Vector3::new(0.0, 0.0, 0.2),
        anchor,
    };
    let build = |anchor, seabed, depth| {
        MooringSystem::new(vec![moored(anchor)], seabed, depth, SystemForm::Exact)
    };
    let on_seabed = Vector3::new(span, 0.0, SEABED_Z);
    let field = |r: Result<MooringSystem, MooringError>| match r {
        Err(MooringError::InvalidInput { field, .. }) => field,
        Err(MooringError::InLine { source, .. }) => match *source {
            MooringError::InvalidInput { field, .. } => field,
            MooringError::FairleadAboveWater { .. } => "above water",
            other => panic!("{other:?}"),
        },
        other => panic!("{other:?}"),
    };
    assert_eq!(field(build(on_seabed, 10.0, 914.4)), "seabed_z");
    assert_eq!(field(build(on_seabed, SEABED_Z, f64::NAN)), "water_depth");
    assert_eq!(
        field(build(Vector3::new(span, 0.0, -10.0), SEABED_Z, 914.4)),
        "anchor.z"
    );
    assert_eq!(
        field(build(Vector3::new(0.0, 0.0, SEABED_Z), SEABED_Z, 914.4)),
        "anchor"
    );
    assert_eq!(field(build(on_seabed, SEABED_Z, 500.0)), "above water");
    assert!(matches!(
        MooringSystem::from_headings(
            &line,
            &[f64::NAN],
            20.0,
            0.2,
            span,
            SEABED_Z,
            914.4,
            SystemForm::Exact
        ),
        Err(MooringError::InvalidInput {
            field: "headings",
            ..
        })
    ));
}

/// Checks `K = -dQ/dx` column by column against central differences of the force.
fn assert_stiffness_consistent(system: &MooringSystem, x: &Vector6<f64>) -> Matrix6<f64> {
    let mut state = system.state();
    let load = system.evaluate(x, &mut state).expect("evaluates");
    for j in 0..6 {
        let h = if j < 3 { 1e-4 } else { 1e-6 };
        let (mut xp, mut xm) = (*x, *x);
        xp[j] += h;
        xm[j] -= h;
        let fp = system
            .evaluate(&xp, &mut state.clone())
            .expect("evaluates")
            .force;
        let fm = system
            .evaluate(&xm, &mut state.clone())
            .expect("evaluates")
            .force;
        let numeric = -(fp - fm) / (2.0 * h);
        let analytic = load.stiffness.column(j);
        let scale = load.stiffness.norm();
        assert!(
            (numeric - analytic).norm() < 1e-6 * scale,
            "column {j}: analytic {analytic} numeric {numeric}"
        );
    }
    load.stiffness
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn stiffness_is_the_derivative_of_the_force(
        translation in prop::array::uniform3(-15.0f64..15.0),
        rotation in prop::array::uniform3(-0.08f64..0.08),
        paper_springs in any::<bool>(),
        paper_stretch in any::<bool>(),
    ) {
        let form = if paper_springs { SystemForm::PaperSprings } else { SystemForm::Exact };
        let stretch = if paper_stretch { StretchModel::Paper } else { StretchModel::Exact };
        let (system, _, _) = paper_system(form, stretch);
        let [a, b, c] = translation;
        let [d, e, f] = rotation;
        let K = assert_stiffness_consistent(&system, &pose([a, b, 0.3 * c, d, e, f]));
        // Exact geometry with the exact elastic line is conservative: symmetric at any pose.
        if form == SystemForm::Exact && stretch == StretchModel::Exact {
            prop_assert!((K - K.transpose()).norm() < 1e-8 * K.norm(), "{}", K);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn the_force_alone_has_the_bits_of_the_full_evaluation(
        translation in prop::array::uniform3(-15.0f64..15.0),
        rotation in prop::array::uniform3(-0.08f64..0.08),
        paper_springs in any::<bool>(),
        table in any::<bool>(),
    ) {
        let form = if paper_springs { SystemForm::PaperSprings } else { SystemForm::Exact };
        let (mut system, _, _) = paper_system(form, StretchModel::Exact);
        if table {
            system = system
                .with_evaluation(LineEvaluation::Table(TableSettings::default()))
                .expect("valid settings");
        }
        let [a, b, c] = translation;
        let [d, e, f] = rotation;
        let kinematics = Kinematics::new(&pose([a, b, 0.3 * c, d, e, f]));
        // From the same warm start, as the integrator's iterations are.
        let mut warm = system.state();
        system.evaluate_at(&Kinematics::new(&pose([a, b, 0.0, 0.0, 0.0, 0.0])), &mut warm).expect("evaluates");
        let (mut full, mut alone) = (warm.clone(), warm);
        let load = system.evaluate_at(&kinematics, &mut full).expect("evaluates");
        let force = system.force_at(&kinematics, &mut alone).expect("evaluates");
        prop_assert_eq!(force, load.force);
        prop_assert_eq!(alone.equilibria(), full.equilibria());
    }
}
