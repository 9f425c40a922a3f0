use super::*;
use crate::line::StretchModel;
use crate::test_lines::paper_a;

/// Largest errors of the table against the exact solve over a grid of points around the
/// paper's initial configuration (excursions of -40..+25 m, heights +/- 6 m): `(H and V
/// relative to the tension, stiffness relative to its largest entry, points, points solved
/// exactly)`.
fn errors(stretch: StretchModel, settings: TableSettings) -> (f64, f64, usize, usize) {
    let (line, span0, height0) = paper_a(stretch);
    let mut table = LineTable::new(settings);
    let (mut force, mut stiffness) = (0.0_f64, 0.0_f64);
    let (mut points, mut solved) = (0, 0);
    for a in 0..=130 {
        for b in 0..=24 {
            // Off the grid's nodes and centres, so that the test sees interpolated values.
            let span = span0 - 40.0 + 0.5 * f64::from(a) + 0.137;
            let height = height0 - 6.0 + 0.5 * f64::from(b) + 0.311;
            let exact = line.equilibrium(span, height, None).expect("exact");
            let mut slot = None;
            let tabulated = table
                .equilibrium(&line, span, height, &mut slot)
                .expect("table");
            let tension = exact.fairlead_tension();
            force = force
                .max((tabulated.horizontal_force - exact.horizontal_force).abs() / tension)
                .max((tabulated.vertical_force - exact.vertical_force).abs() / tension);
            stiffness = stiffness
                .max((tabulated.stiffness - exact.stiffness).amax() / exact.stiffness.amax());
            assert_eq!(tabulated.regime, exact.regime, "at ({span}, {height})");
            points += 1;
            // A cold solve takes at least one iteration; an interpolation none.
            solved += usize::from(tabulated.iterations > 0);
        }
    }
    (force, stiffness, points, solved)
}

#[test]
fn table_matches_the_exact_line() {
    for stretch in [StretchModel::Exact, StretchModel::Paper] {
        // Measured: force 5.8e-9 and 6.0e-9, stiffness 1.7e-5 and 1.4e-5, 5 and 4 of 3275
        // points solved (next to the clump's lift-off, where the response is only C1).
        let (force, stiffness, points, solved) = errors(stretch, TableSettings::default());
        assert!(force < 2e-8, "{stretch:?}: force error {force}");
        assert!(stiffness < 1e-4, "{stretch:?}: stiffness error {stiffness}");
        assert!(
            solved * 100 < points,
            "{stretch:?}: {solved} of {points} solved"
        );
    }
}

#[test]
fn a_coarse_table_refines_and_a_tight_one_solves() {
    // 0.5 m cells fail the default check next to the clump's lift-off and are refined.
    let (line, span0, height0) = paper_a(StretchModel::Exact);
    let mut table = LineTable::new(TableSettings::default());
    table
        .equilibrium(&line, span0 + 6.1, height0, &mut None)
        .expect("table");
    assert!(table.cells.values().any(|c| matches!(c, Cell::Refine)));
    // A tolerance no patch can meet makes every cell an exact solve, with the solve's answer.
    let mut tight = LineTable::new(TableSettings {
        spacing: 0.5,
        tolerance: 1e-300,
    });
    let mut slot = None;
    let e = tight
        .equilibrium(&line, span0 + 1.3, height0 - 0.7, &mut slot)
        .expect("solve");
    let exact = line
        .equilibrium(span0 + 1.3, height0 - 0.7, None)
        .expect("exact");
    assert_eq!(e.horizontal_force, exact.horizontal_force);
    // Refined down to the deepest level, where the one leaf is solved.
    let count = |f: fn(&Cell) -> bool| tight.cells.values().filter(|c| f(c)).count();
    assert_eq!(count(|c| matches!(c, Cell::Patch(_))), 0);
    assert_eq!(count(|c| matches!(c, Cell::Solve)), 1);
    assert_eq!(count(|c| matches!(c, Cell::Refine)), LEVELS as usize - 1);
}

#[test]
fn table_reports_the_solver_errors() {
    let (line, span0, height0) = paper_a(StretchModel::Exact);
    let mut table = LineTable::new(TableSettings::default());
    // Far beyond the line's reach: overstretched, as the solve says.
    let far = table
        .equilibrium(&line, span0 + 400.0, height0, &mut None)
        .map(|_| ())
        .expect_err("too far");
    assert_eq!(
        std::mem::discriminant(&far),
        std::mem::discriminant(
            &line
                .equilibrium(span0 + 400.0, height0, None)
                .expect_err("too far")
        )
    );
    // A failed evaluation leaves the slot's last solution as it was.
    let mut slot = Some(line.equilibrium(span0, height0, None).expect("exact"));
    let last = slot;
    assert!(matches!(
        table.equilibrium(&line, f64::NAN, height0, &mut slot),
        Err(MooringError::InvalidInput { field: "span", .. })
    ));
    assert!(matches!(
        table.equilibrium(&line, span0, -1.0, &mut slot),
        Err(MooringError::FairleadBelowSeabed { height: -1.0 })
    ));
    assert!(
        table
            .equilibrium(&line, span0 + 400.0, height0, &mut slot)
            .is_err()
    );
    assert_eq!(slot, last);
}

#[test]
fn a_patch_takes_its_nodes_values_and_slopes_at_the_corners() {
    // Arbitrary node data on a cell of side 0.25 m: the bicubic Hermite patch has each
    // corner's f, df/dspan and df/dheight (the C1 match of the module docs), for H and V, in
    // every build, to rounding (1e-13 of each; 1e-9 would pass a wrong coefficient of 1e-3 N).
    let h = 0.25;
    let node = |a: f64, b: f64| Node {
        values: [
            [
                1e6 + 10.0 * a - 7.0 * b,
                h * (3e3 + a),
                h * (-2e3 + 5.0 * b),
                h * h * (7.0 + a * b),
            ],
            [
                2e5 - 3.0 * a + b,
                h * (-1e3 * b),
                h * (5e2 + a),
                h * h * (-3.0 - b),
            ],
        ],
        regime: Regime::FullySuspended,
    };
    let nodes = [
        [node(0.0, 0.0), node(0.0, 1.0)],
        [node(1.0, 0.0), node(1.0, 1.0)],
    ];
    let patch = Patch::new(nodes, h).expect("one regime");
    for isa in spardyn_isa::InstructionSet::ALL {
        for (a, b) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
            let Some((forces, stiffness)) = isa.run(|| patch.evaluate(a as f64, b as f64)) else {
                continue;
            };
            for f in 0..2 {
                let [value, d_span, d_height, _] = nodes[a][b].values[f];
                let close = |x: f64, y: f64| (x - y).abs() <= 1e-13 * y.abs().max(1.0);
                assert!(close(forces[f], value), "{isa:?} ({a}, {b}) f{f}");
                assert!(
                    close(stiffness[(f, 0)], d_span / h),
                    "{isa:?} ({a}, {b}) f{f}"
                );
                assert!(
                    close(stiffness[(f, 1)], d_height / h),
                    "{isa:?} ({a}, {b}) f{f}"
                );
            }
        }
    }
}
