use approx::assert_relative_eq;

use super::*;
use crate::StretchModel;
use crate::paper;

/// The paper's line for `H0` with the strain limit relaxed to 2 %, so that Fig. 7's range
/// (+60 m needs about 1.01 % strain in the mooring line) can be traced.
fn fig7_line(H0: f64) -> (Line, f64, f64) {
    let initial = paper::initial(H0, StretchModel::Exact).expect("paper case");
    let line = initial.line.with_strain_limit(0.02).expect("valid limit");
    (line, initial.span, initial.height)
}

fn fig7_excursions() -> Vec<f64> {
    (-60..=60).map(f64::from).collect()
}

#[test]
fn reproduces_the_shape_of_fig7() {
    let excursions = fig7_excursions();
    let mut curves = Vec::new();
    for H0 in [
        paper::CASE_A_HORIZONTAL_FORCE,
        paper::CASE_B_HORIZONTAL_FORCE,
    ] {
        let (line, span, height) = fig7_line(H0);
        let curve = force_excursion(&line, span, height, &excursions).expect("traces");
        assert_eq!(curve.len(), 121);
        assert_relative_eq!(curve[60].horizontal_force, H0, max_relative = 1e-9);
        // H and V grow with the excursion, with positive slopes everywhere.
        for pair in curve.windows(2) {
            assert!(pair[1].horizontal_force > pair[0].horizontal_force);
            assert!(pair[1].vertical_force > pair[0].vertical_force);
        }
        assert!(
            curve
                .iter()
                .all(|p| p.horizontal_stiffness > 0.0 && p.vertical_stiffness > 0.0)
        );
        // Fig. 7 reaches about 6000 kN at +60 m. At -60 m the figure shows about 1500 kN; the
        // catenary gives 570-620 kN (the inextensible closed form confirms it: H = 1500 kN
        // is reached at -6.4 m for case A), so the paper's negative branch is not reproduced.
        let (low, high) = (curve[0].horizontal_force, curve[120].horizontal_force);
        assert!(low > 5.0e5 && low < 7.0e5, "{low}");
        assert!(high > 5.5e6 && high < 6.5e6, "{high}");
        // All three of the paper's states appear along the way: clump touching the seabed
        // (Condition 1), clump lifted (Condition 2), anchor line lifted.
        let regimes: Vec<_> = curve.iter().map(|p| p.touchdown_segment).collect();
        assert!(
            regimes.contains(&Some(1)) && regimes.contains(&Some(2)) && regimes.contains(&None)
        );
        curves.push(curve);
    }
    // The paper: "the horizontal force ... becomes higher, after the response goes beyond
    // 12 m, for initial horizontal force of 2000 kN than for the 2500 kN". Ours crosses
    // between +10 m and +12 m and stays above to +60 m.
    let (a, b) = (&curves[0], &curves[1]);
    let crossing = (60..121)
        .find(|&i| b[i].horizontal_force > a[i].horizontal_force)
        .map(|i| excursions[i]);
    assert_eq!(crossing, Some(11.0));
    assert!((71..121).all(|i| b[i].horizontal_force > a[i].horizontal_force));
}

#[test]
fn forces_and_slopes_are_continuous_across_regime_boundaries() {
    let (line, span, height) = fig7_line(paper::CASE_B_HORIZONTAL_FORCE);
    let at = |excursion: f64| {
        line.equilibrium(span + excursion, height, None)
            .expect("solves")
    };
    let mut boundaries = 0;
    let mut previous = (-120.0, at(-120.0));
    for k in -119..=60 {
        let current = (f64::from(k), at(f64::from(k)));
        if current.1.regime != previous.1.regime {
            // Bisect to the boundary, then compare the two sides a micrometre apart.
            let (mut lo, mut hi) = (previous.0, current.0);
            while hi - lo > 1e-9 {
                let mid = 0.5 * (lo + hi);
                if at(mid).regime == previous.1.regime {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let (before, after) = (at(lo - 1e-6), at(hi + 1e-6));
            assert_ne!(before.regime, after.regime);
            assert_relative_eq!(
                before.horizontal_force,
                after.horizontal_force,
                max_relative = 1e-7
            );
            assert_relative_eq!(
                before.vertical_force,
                after.vertical_force,
                max_relative = 1e-7
            );
            let jump = (before.stiffness - after.stiffness).norm();
            assert!(
                jump < 1e-4 * before.stiffness.norm(),
                "{} vs {}",
                before.stiffness,
                after.stiffness
            );
            boundaries += 1;
        }
        previous = current;
    }
    // Mooring line -> clump -> anchor line -> fully suspended.
    assert_eq!(boundaries, 3);
}

#[test]
fn any_order_of_excursions_gives_the_cold_solutions_in_that_order() {
    let (line, span, height) = fig7_line(paper::CASE_A_HORIZONTAL_FORCE);
    let excursions = [10.0, -5.0, 0.0, 30.0, -50.0, 2.0, 10.0];
    let curve = force_excursion(&line, span, height, &excursions).expect("traces");
    for (point, &excursion) in curve.iter().zip(&excursions) {
        assert_eq!(point.excursion, excursion);
        let cold = line
            .equilibrium(span + excursion, height, None)
            .expect("solves");
        assert_relative_eq!(
            point.horizontal_force,
            cold.horizontal_force,
            max_relative = 1e-10
        );
        assert_relative_eq!(
            point.horizontal_stiffness,
            cold.stiffness[(0, 0)],
            max_relative = 1e-8
        );
        assert_eq!(point.regime, cold.regime);
    }
    assert!(
        force_excursion(&line, span, height, &[])
            .expect("empty")
            .is_empty()
    );
}

#[test]
fn the_curve_stops_with_a_clear_error() {
    let initial = paper::initial(paper::CASE_A_HORIZONTAL_FORCE, StretchModel::Exact).expect("A");
    let (line, span, height) = (initial.line, initial.span, initial.height);
    // With the default 1 % strain limit, +60 m overstretches the mooring line.
    match force_excursion(&line, span, height, &fig7_excursions()) {
        Err(MooringError::Overstretched { segment, .. }) => assert_eq!(segment, "mooring_line"),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        force_excursion(&line, span, height, &[1.0, f64::NAN]),
        Err(MooringError::InvalidInput {
            field: "excursions",
            ..
        })
    ));
}
