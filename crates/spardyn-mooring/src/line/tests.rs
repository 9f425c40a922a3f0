use approx::assert_relative_eq;
use proptest::prelude::*;

use super::*;
use crate::test_lines::{paper_a, segment, uniform};

/// Solve and panic with the error (tests only).
fn solve(line: &Line, span: f64, height: f64) -> LineSolution {
    match line.solve(span, height, None) {
        Ok(s) => s,
        Err(e) => panic!("span {span} height {height}: {e}"),
    }
}

#[test]
fn matches_moorpy_reference_catenary() {
    // NREL/MoorPy tests/test_catenary.py, case 2 (CB = 0, frictionless seabed):
    // XF = 400, ZF = 200, L = 500, EA = 7.51e12, W = 800 ->
    // HF = 96643.42815934008, VF = 237751.75535996316, LBot = 202.81030580004602
    // (MoorPy's own tolerance is 1e-6).
    let line = uniform(500.0, 800.0, 7.51e12);
    let s = solve(&line, 400.0, 200.0);
    assert_relative_eq!(s.horizontal_force, 96643.42815934008, max_relative = 2e-6);
    assert_relative_eq!(s.vertical_force, 237751.75535996316, max_relative = 2e-6);
    assert_relative_eq!(s.grounded_length, 202.81030580004602, max_relative = 2e-6);
    assert_eq!(s.regime, Regime::Touchdown { segment: 0 });
}

#[test]
fn inextensible_limit_recovers_the_closed_form_touchdown_catenary() {
    // x = (H/w) asinh(V/H) + (L - V/w), z = (H/w)(sqrt(1 + (V/H)^2) - 1).
    let (L, w, H, V): (f64, f64, f64, f64) = (1200.0, 650.0, 3.0e5, 4.2e5);
    let x = H / w * (V / H).asinh() + (L - V / w);
    let z = H / w * ((1.0 + (V / H).powi(2)).sqrt() - 1.0);
    let s = solve(&uniform(L, w, 1e15), x, z);
    assert_relative_eq!(s.horizontal_force, H, max_relative = 1e-8);
    assert_relative_eq!(s.vertical_force, V, max_relative = 1e-8);
    assert_relative_eq!(s.grounded_length, L - V / w, max_relative = 1e-8);
}

#[test]
fn inextensible_limit_recovers_the_two_point_catenary() {
    // Fully suspended: anchor end lifted with vertical force V - wL.
    let (L, w, H, V): (f64, f64, f64, f64) = (600.0, 400.0, 2.0e5, 3.0e5);
    let (a, b) = (V / H, (V - w * L) / H);
    let x = H / w * (a.asinh() - b.asinh());
    let z = H / w * ((1.0 + a * a).sqrt() - (1.0 + b * b).sqrt());
    let s = solve(&uniform(L, w, 1e15), x, z);
    assert_eq!(s.regime, Regime::FullySuspended);
    assert_relative_eq!(s.horizontal_force, H, max_relative = 1e-8);
    assert_relative_eq!(s.vertical_force, V, max_relative = 1e-8);
    assert_relative_eq!(s.anchor_vertical_force, V - w * L, max_relative = 1e-7);
    assert_relative_eq!(s.anchor_tension, H.hypot(V - w * L), max_relative = 1e-8);
}

#[test]
fn elastic_touchdown_line_recovers_its_closed_form() {
    // The exact elastic catenary with touchdown, written out directly:
    // x = (H/w) asinh(V/H) + L - V/w + H L/EA, z = (H/w)(sqrt(1+(V/H)^2) - 1) + V^2/(2 w EA).
    let (L, w, EA, H, V): (f64, f64, f64, f64, f64) = (1500.0, 1100.0, 6e8, 1.5e6, 1.2e6);
    let x = H / w * (V / H).asinh() + L - V / w + H * L / EA;
    let z = H / w * ((1.0 + (V / H).powi(2)).sqrt() - 1.0) + V * V / (2.0 * w * EA);
    let s = solve(&uniform(L, w, EA), x, z);
    assert_relative_eq!(s.horizontal_force, H, max_relative = 1e-9);
    assert_relative_eq!(s.vertical_force, V, max_relative = 1e-9);
}

#[test]
fn nearly_weightless_taut_line_is_a_straight_elastic_bar() {
    // tension = EA (chord / L - 1), H and V along the chord (V also carries half the weight).
    let (L, w, EA) = (1000.0, 1e-2, 1e8);
    let (span, height) = (800.0, 603.0);
    let chord = f64::hypot(span, height);
    let tension = EA * (chord / L - 1.0);
    let s = solve(&uniform(L, w, EA), span, height);
    assert_eq!(s.regime, Regime::FullySuspended);
    assert_relative_eq!(
        s.horizontal_force,
        tension * span / chord,
        max_relative = 1e-4
    );
    let V = tension * height / chord + 0.5 * w * L;
    assert_relative_eq!(s.vertical_force, V, max_relative = 1e-4);
}

#[test]
fn vertical_force_is_the_hanging_weight_plus_the_anchor_uplift() {
    let (line, span0, height) = paper_a(StretchModel::Exact);
    for excursion in [-50.0, -5.0, 0.0, 8.0, 15.0, 40.0] {
        let s = solve(&line, span0 + excursion, height);
        let hanging: f64 = line
            .segments()
            .iter()
            .zip(&s.suspended_lengths)
            .map(|(segment, length)| segment.weight_per_length * length)
            .sum();
        assert_relative_eq!(
            s.vertical_force,
            hanging + s.anchor_vertical_force,
            max_relative = 1e-12
        );
        let on_seabed: f64 = line.total_length() - s.suspended_lengths.iter().sum::<f64>();
        assert_relative_eq!(s.grounded_length, on_seabed, max_relative = 1e-9);
    }
}

#[test]
fn every_regime_of_the_paper_line_is_reached() {
    // Large negative excursion: the clump and part of the mooring line on the seabed; at
    // rest: touchdown in the clump (Condition 1); clump lifted, touchdown in the anchor line
    // (Condition 2); finally the anchor lifts.
    let (line, span0, height) = paper_a(StretchModel::Exact);
    let line = line.with_strain_limit(0.05).expect("valid limit");
    let cases = [
        (-300.0, Some(0), "touchdown in mooring_line"),
        (0.0, Some(1), "touchdown in clump"),
        (12.0, Some(2), "touchdown in anchor_line"),
        (40.0, None, "fully suspended"),
    ];
    for (excursion, touchdown, name) in cases {
        let s = solve(&line, span0 + excursion, height);
        assert_eq!(s.touchdown_segment, touchdown, "excursion {excursion}");
        assert_eq!(s.regime_name, name);
        assert_eq!(s.regime.touchdown_segment(), touchdown);
        if let Some(k) = touchdown {
            let hanging = s.suspended_lengths[k];
            assert!(hanging > 0.0 && hanging < line.segments()[k].length);
            assert!(s.suspended_lengths[k + 1..].iter().all(|&l| l == 0.0));
            assert_eq!(s.anchor_vertical_force, 0.0);
        } else {
            assert_relative_eq!(
                s.anchor_vertical_force,
                s.vertical_force - line.total_weight(),
                max_relative = 1e-12
            );
            assert_eq!(s.grounded_length, 0.0);
        }
    }
}

#[test]
fn profile_runs_from_the_anchor_to_the_fairlead() {
    for stretch in [StretchModel::Exact, StretchModel::Paper] {
        let (line, span0, height) = paper_a(stretch);
        for excursion in [-30.0, 0.0, 30.0] {
            let s = solve(&line, span0 + excursion, height);
            let points = line.profile(&s, 20);
            assert_eq!(points[0], (0.0, 0.0));
            let (x, z) = points[points.len() - 1];
            assert!(
                (x - s.span).abs() < 1e-6 && (z - height).abs() < 1e-6,
                "{x} {z}"
            );
            // The line never goes below the seabed and x increases toward the fairlead.
            assert!(
                points
                    .windows(2)
                    .all(|p| p[1].0 >= p[0].0 && p[1].1 >= -1e-9)
            );
            let on_seabed = points.iter().filter(|p| p.1 == 0.0).count();
            assert_eq!(on_seabed >= 2, s.grounded_length > 0.0);
        }
    }
}

#[test]
fn warm_start_converges_fast_and_to_the_same_answer() {
    let (line, span0, height) = paper_a(StretchModel::Exact);
    let near = line.equilibrium(span0, height, None).expect("solves");
    for step in [0.01, 0.5, 5.0] {
        let cold = line
            .equilibrium(span0 + step, height, None)
            .expect("solves");
        let warm = line
            .equilibrium(span0 + step, height, Some(near.guess()))
            .expect("solves");
        let predicted = line
            .equilibrium(
                span0 + step,
                height,
                Some(near.predict(span0 + step, height)),
            )
            .expect("solves");
        assert_relative_eq!(
            warm.horizontal_force,
            cold.horizontal_force,
            max_relative = 1e-9
        );
        assert_relative_eq!(
            predicted.vertical_force,
            cold.vertical_force,
            max_relative = 1e-9
        );
        // Up to the regime change near +5 m the neighbour's forces are a better start than
        // the cold guess, and the stiffness prediction better still.
        if step < 1.0 {
            assert!(warm.iterations <= cold.iterations);
            assert!(predicted.iterations <= warm.iterations && predicted.iterations <= 2);
        }
        assert!(predicted.iterations <= 5, "{}", predicted.iterations);
    }
    // A poor or invalid guess still converges.
    for (H, V) in [(1.0, 1.0), (1e12, 1e3), (f64::NAN, 1.0), (-1.0, 2.0)] {
        let guess = LineGuess {
            horizontal_force: H,
            vertical_force: V,
        };
        let e = line
            .equilibrium(span0, height, Some(guess))
            .expect("solves");
        assert_relative_eq!(e.horizontal_force, 2.5e6, max_relative = 1e-8);
    }
}

#[test]
fn paper_stretch_reproduces_its_reference_and_stays_close_to_the_exact_model() {
    let (paper, span0, height) = paper_a(StretchModel::Paper);
    let reference = solve(&paper, span0, height);
    assert_relative_eq!(reference.horizontal_force, 2.5e6, max_relative = 1e-9);
    // Reusing the same reference gives the same line.
    let again = paper
        .with_paper_stretch(&reference)
        .expect("valid reference");
    for (a, b) in again
        .reference_tensions()
        .iter()
        .zip(paper.reference_tensions())
    {
        assert_relative_eq!(*a, *b, max_relative = 1e-9);
    }
    // With T0 = 0 (lengths unstretched) the paper's uniform stretch approximates the exact
    // integrated strain; the strain is below 1 %, the difference far smaller.
    let segments = paper.segments().to_vec();
    let exact = Line::new(segments.clone(), StretchModel::Exact).expect("valid");
    let approximate = Line::new(segments, StretchModel::Paper).expect("valid");
    for excursion in [-40.0, 0.0, 30.0] {
        let e = solve(&exact, span0 + excursion, height);
        let p = solve(&approximate, span0 + excursion, height);
        assert_relative_eq!(e.horizontal_force, p.horizontal_force, max_relative = 2e-3);
    }
}

#[test]
fn errors_name_the_bad_input() {
    let good = segment("chain", 100.0, 10.0, 1e8);
    type Spoil = fn(&mut Segment);
    let fields: [(&str, Spoil); 6] = [
        ("length", |s| s.length = 0.0),
        ("weight_per_length", |s| s.weight_per_length = -1.0),
        ("axial_stiffness", |s| s.axial_stiffness = f64::NAN),
        ("diameter", |s| s.diameter = f64::INFINITY),
        ("maximum_tension", |s| s.maximum_tension = Some(0.0)),
        ("length", |s| s.length = f64::NEG_INFINITY),
    ];
    for (field, spoil) in fields {
        let mut bad = good.clone();
        spoil(&mut bad);
        match Line::new(vec![good.clone(), bad], StretchModel::Exact) {
            Err(MooringError::InvalidSegment { field: f, .. }) => assert_eq!(f, field),
            other => panic!("{field}: {other:?}"),
        }
    }
    assert!(matches!(
        Line::new(vec![], StretchModel::Exact),
        Err(MooringError::InvalidInput {
            field: "segments",
            ..
        })
    ));
    assert!(matches!(
        uniform(100.0, 10.0, 1e8).with_strain_limit(-1.0),
        Err(MooringError::InvalidInput {
            field: "strain_limit",
            ..
        })
    ));

    let line = uniform(500.0, 800.0, 7.5e8);
    let solve = |span, height| line.equilibrium(span, height, None);
    assert!(matches!(
        solve(400.0, 0.0),
        Err(MooringError::FairleadBelowSeabed { .. })
    ));
    assert!(matches!(
        solve(400.0, -5.0),
        Err(MooringError::FairleadBelowSeabed { .. })
    ));
    assert!(matches!(
        solve(400.0, f64::NAN),
        Err(MooringError::InvalidInput {
            field: "height",
            ..
        })
    ));
    assert!(matches!(
        solve(-1.0, 200.0),
        Err(MooringError::InvalidInput { field: "span", .. })
    ));
    assert!(matches!(
        solve(f64::INFINITY, 200.0),
        Err(MooringError::InvalidInput { .. })
    ));
    // Too short a span: the line would pile up slack on the seabed.
    assert!(matches!(
        solve(250.0, 200.0),
        Err(MooringError::Slack { .. })
    ));
    assert!(matches!(solve(0.0, 200.0), Err(MooringError::Slack { .. })));
    // Too long: the line could stretch to reach, but beyond 1 % strain.
    match solve(470.0, 200.0) {
        Err(MooringError::Overstretched { tension, limit, .. }) => {
            assert!(tension > limit);
            assert_relative_eq!(limit, 0.01 * 7.5e8);
        }
        other => panic!("{other:?}"),
    }
    let mut limited = segment("chain", 500.0, 800.0, 7.5e8);
    limited.maximum_tension = Some(2e5);
    let limited = Line::new(vec![limited], StretchModel::Exact).expect("valid");
    match limited.equilibrium(400.0, 200.0, None) {
        Err(MooringError::TensionLimit { tension, limit, .. }) => {
            assert_eq!(limit, 2e5);
            assert!(tension > 2.5e5);
        }
        other => panic!("{other:?}"),
    }
}

fn garbage() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>(),
        (-12.0f64..12.0).prop_map(|e| 10f64.powf(e)),
        (-12.0f64..12.0).prop_map(|e| -(10f64.powf(e))),
        Just(0.0),
    ]
}

fn strictly_increasing(values: &[f64]) -> bool {
    values.windows(2).all(|w| w[1] > w[0])
}

proptest! {
    #[test]
    fn horizontal_force_increases_with_span(
        start in -200.0f64..30.0,
        steps in prop::collection::vec(0.01f64..10.0, 2..8),
        paper_stretch in any::<bool>(),
    ) {
        let stretch = if paper_stretch { StretchModel::Paper } else { StretchModel::Exact };
        let (line, span0, height) = paper_a(stretch);
        let line = line.with_strain_limit(0.05).expect("valid limit");
        let mut span = span0 + start;
        let mut forces = Vec::new();
        let mut guess = None;
        for step in steps {
            span += step;
            let e = line.equilibrium(span, height, guess).expect("solves");
            prop_assert!(e.stiffness[(0, 0)] > 0.0);
            forces.push(e.horizontal_force);
            guess = Some(e.guess());
        }
        prop_assert!(strictly_increasing(&forces), "{:?}", forces);
    }

    #[test]
    fn stiffness_matches_central_differences_of_the_solve(
        excursion in -150.0f64..45.0,
        dheight in -30.0f64..30.0,
        paper_stretch in any::<bool>(),
    ) {
        let stretch = if paper_stretch { StretchModel::Paper } else { StretchModel::Exact };
        let (line, span0, height0) = paper_a(stretch);
        let (span, height) = (span0 + excursion, height0 + dheight);
        let e = line.equilibrium(span, height, None).expect("solves");
        let h = 1e-3;
        let solve = |s: f64, z: f64| line.equilibrium(s, z, Some(e.guess())).expect("solves");
        let [sp, sm, hp, hm] = [
            solve(span + h, height),
            solve(span - h, height),
            solve(span, height + h),
            solve(span, height - h),
        ];
        // Across a regime boundary the second derivatives jump and the differences lose an
        // order; the boundaries have their own continuity test.
        prop_assume!([sp, sm, hp, hm].iter().all(|n| n.regime == e.regime));
        let at = |e: Equilibrium| nalgebra::Vector2::new(e.horizontal_force, e.vertical_force);
        let dspan = (at(sp) - at(sm)) / (2.0 * h);
        let dheight = (at(hp) - at(hm)) / (2.0 * h);
        let numeric = Matrix2::from_columns(&[dspan, dheight]);
        prop_assert!(
            (numeric - e.stiffness).norm() < 1e-4 * e.stiffness.norm(),
            "analytic {} numeric {}", e.stiffness, numeric
        );
        if stretch == StretchModel::Exact {
            let K = e.stiffness;
            prop_assert!((K[(0, 1)] - K[(1, 0)]).abs() < 1e-9 * K.norm());
        }
    }

    #[test]
    fn solves_random_three_segment_lines_from_a_cold_start(
        length in 50.0f64..3000.0,
        w in 1.0f64..5000.0,
        stiffness_ratio in 3.0f64..9.0,
        height_fraction in 0.05f64..0.95,
        reach in 0.0f64..1.0,
        middle in 0.01f64..100.0,
        bottom in 0.01f64..100.0,
    ) {
        // Spans between the slack limit (L - z) and the taut chord (hypot = 1.002 L), for
        // any weight ratios (a heavy clump or a light middle). EA is 1e3 to 1e9 times the
        // line's weight, so that the hanging weight's stretch (at most 0.1 %) cannot move the
        // slack limit past the 0.1 % margin.
        let weight = w * length * (0.5 + 0.2 * middle + 0.3 * bottom);
        let EA = 10f64.powf(stiffness_ratio) * weight;
        let height = height_fraction * length;
        let slack = length - height;
        let taut = ((1.002 * length).powi(2) - height * height).sqrt();
        let span = slack + reach * (taut - slack) + 1e-3 * length;
        let segments = vec![
            segment("top", 0.5 * length, w, EA),
            segment("middle", 0.2 * length, middle * w, EA),
            segment("bottom", 0.3 * length, bottom * w, EA),
        ];
        let line = Line::new(segments, StretchModel::Exact)
            .expect("valid")
            .with_strain_limit(1.0)
            .expect("valid limit");
        match line.equilibrium(span, height, None) {
            Ok(e) => {
                prop_assert!(e.horizontal_force > 0.0 && e.vertical_force > 0.0);
                prop_assert!(e.residual <= 1e-9 * (span + height + length));
            }
            Err(other) => prop_assert!(false, "span {} height {}: {}", span, height, other),
        }
    }

    #[test]
    fn garbage_inputs_give_results_or_errors_never_panics_or_nans(
        length in garbage(), w in garbage(), EA in garbage(),
        span in garbage(), height in garbage(),
        guess in prop::option::of((garbage(), garbage())),
        paper_stretch in any::<bool>(),
    ) {
        let stretch = if paper_stretch { StretchModel::Paper } else { StretchModel::Exact };
        if let Ok(line) = Line::new(vec![segment("s", length, w, EA)], stretch) {
            let guess = guess.map(|(H, V)| LineGuess { horizontal_force: H, vertical_force: V });
            if let Ok(s) = line.solve(span, height, guess) {
                prop_assert!(s.horizontal_force.is_finite() && s.horizontal_force > 0.0);
                prop_assert!(s.vertical_force.is_finite());
                prop_assert!(s.stiffness.iter().all(|k| k.is_finite()));
                let points = line.profile(&s, 5);
                prop_assert!(points.iter().all(|p| p.0.is_finite() && p.1.is_finite()));
            }
        }
    }
}
