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

/// The elastic multi-segment catenary written out by hand: fairlead-to-anchor projections
/// `(x, z)` (m) for fairlead forces `H`, `V` (N) on a frictionless seabed, each segment
/// `(L, w, EA)` (m, N/m, N) fairlead first. A hanging piece of length `s` between vertical
/// forces `Vt` (top) and `Vb` adds `x = (H/w)[asinh(Vt/H) - asinh(Vb/H)] + H s/EA`,
/// `z = (H/w)[sqrt(1 + (Vt/H)^2) - sqrt(1 + (Vb/H)^2)] + (Vt^2 - Vb^2)/(2 w EA)`; a length on
/// the seabed adds `x = L (1 + H/EA)`. `V` above the line's weight lifts the anchor.
fn hand_closure(segments: &[(f64, f64, f64)], H: f64, V: f64) -> (f64, f64) {
    let root = |v: f64| (1.0 + (v / H).powi(2)).sqrt();
    let (mut x, mut z, mut vt) = (0.0, 0.0, V);
    for &(L, w, EA) in segments {
        let (hanging, vb) = if vt <= 0.0 {
            (0.0, 0.0)
        } else if vt < w * L {
            (vt / w, 0.0)
        } else {
            (L, vt - w * L)
        };
        x += H / w * ((vt / H).asinh() - (vb / H).asinh())
            + H * hanging / EA
            + (L - hanging) * (1.0 + H / EA);
        z += H / w * (root(vt) - root(vb)) + (vt * vt - vb * vb) / (2.0 * w * EA);
        vt = vb;
    }
    (x, z)
}

/// The root of the increasing `f` above `lo` (where `f < 0`), to adjacent floats: doubles `hi`
/// until `f(hi) > 0`, then bisects.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    assert!(f(lo) < 0.0, "not bracketed");
    while f(hi) <= 0.0 {
        (lo, hi) = (hi, 2.0 * hi);
    }
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return mid;
        }
        if f(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
}

/// `(H, V)` (N) with the fairlead `span` (m) from the anchor and `height` (m) above the seabed:
/// `z(H, V) = height` for V at each H (z rises with V), then `x = span` for H (x at fixed height
/// rises with H), both by bisection.
fn hand_forces(line: &Line, span: f64, height: f64) -> (f64, f64) {
    let segments: Vec<_> = line
        .segments()
        .iter()
        .map(|s| (s.length, s.weight_per_length, s.axial_stiffness))
        .collect();
    let weight: f64 = segments.iter().map(|(L, w, _)| L * w).sum();
    let vertical = |H: f64| bisect(|V| hand_closure(&segments, H, V).1 - height, 0.0, weight);
    let H = bisect(
        |H| hand_closure(&segments, H, vertical(H)).0 - span,
        1e-3 * weight,
        weight,
    );
    (H, vertical(H))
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
        // Every point against the hand-written catenary solved by bisection: measured within
        // 2.9e-11 (Newton stops at 1e-12 of span + height + length, 6 nm, ~1e-10 in H).
        for (point, &excursion) in curve.iter().zip(&excursions) {
            let (H, V) = hand_forces(&line, span + excursion, height);
            assert_relative_eq!(point.horizontal_force, H, max_relative = 1e-9);
            assert_relative_eq!(point.vertical_force, V, max_relative = 1e-9);
        }
        // dH/dx, dV/dx (N/m) against central differences (+-1 mm) of the hand solve every 5 m:
        // measured within 1.1e-8 (the differences' h^2 error).
        for point in curve.iter().step_by(5) {
            let h = 1e-3;
            let (Hp, Vp) = hand_forces(&line, point.span + h, height);
            let (Hm, Vm) = hand_forces(&line, point.span - h, height);
            let (dH, dV) = ((Hp - Hm) / (2.0 * h), (Vp - Vm) / (2.0 * h));
            assert_relative_eq!(point.horizontal_stiffness, dH, max_relative = 1e-6);
            assert_relative_eq!(point.vertical_stiffness, dV, max_relative = 1e-6);
        }
        // Fig. 7 reaches about 6000 kN at +60 m. At -60 m the figure shows about 1500 kN; the
        // catenary gives 571-623 kN (the inextensible closed form confirms it: H = 1500 kN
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
