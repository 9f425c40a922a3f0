use approx::assert_relative_eq;
use nalgebra::Matrix2;
use proptest::prelude::*;

use super::*;
use crate::line::StretchModel;
use crate::test_lines::{paper_a, segment};

/// The closure of a line without point loads.
fn closure_of(segments: &[Segment], e: Elasticity<'_>, H: f64, V: f64) -> Closure {
    closure(segments, &vec![0.0; segments.len()], e, H, V)
}

fn paper_segments() -> Vec<Segment> {
    paper_a(StretchModel::Exact).0.segments().to_vec()
}

/// Central-difference Jacobian of the closure (relative steps); `None` if the steps cross a
/// regime boundary, where the second derivatives jump and the differences lose an order.
fn numerical_jacobian(
    segments: &[Segment],
    e: Elasticity<'_>,
    H: f64,
    V: f64,
) -> Option<Matrix2<f64>> {
    // The catenary varies on the scale of H in both forces; steps of 1e-5 of it keep the
    // truncation (1e-10) and the rounding of x (kilometres) small.
    let (hH, hV) = (1e-5 * H, 1e-5 * V.min(H));
    let dH = |s: f64| closure_of(segments, e, H + s * hH, V);
    let dV = |s: f64| closure_of(segments, e, H, V + s * hV);
    let (hp, hm, vp, vm) = (dH(1.0), dH(-1.0), dV(1.0), dV(-1.0));
    let centre = closure_of(segments, e, H, V).regime;
    if [hp, hm, vp, vm].iter().any(|c| c.regime != centre) {
        return None;
    }
    Some(Matrix2::new(
        (hp.x - hm.x) / (2.0 * hH),
        (vp.x - vm.x) / (2.0 * hV),
        (hp.z - hm.z) / (2.0 * hH),
        (vp.z - vm.z) / (2.0 * hV),
    ))
}

fn assert_jacobian_close(analytic: Matrix2<f64>, numeric: Matrix2<f64>) {
    let scale = analytic.norm();
    assert!(
        (analytic - numeric).norm() <= 1e-6 * scale,
        "analytic {analytic} numeric {numeric}"
    );
}

#[test]
fn uniform_segment_matches_the_textbook_catenary() {
    // A single inextensible chain with touchdown, written out by hand:
    // x = (H/w) asinh(V/H) + L - V/w, z = (H/w)(sqrt(1 + (V/H)^2) - 1).
    let (L, w, H, V): (f64, f64, f64, f64) = (1000.0, 800.0, 2.0e5, 4.0e5);
    let c = closure_of(&[segment("s", L, w, 1.0)], Elasticity::Rigid, H, V);
    assert_relative_eq!(
        c.x,
        H / w * (V / H).asinh() + L - V / w,
        max_relative = 1e-14
    );
    assert_relative_eq!(
        c.z,
        H / w * ((1.0 + (V / H).powi(2)).sqrt() - 1.0),
        max_relative = 1e-14
    );
    assert_eq!(c.regime, Regime::Touchdown { segment: 0 });
    // Fully suspended: the two-point catenary between Vt = V and Vb = V - wL.
    let V = 1.2e6;
    let c = closure_of(&[segment("s", L, w, 1.0)], Elasticity::Rigid, H, V);
    let (a, b) = (V / H, (V - w * L) / H);
    assert_relative_eq!(c.x, H / w * (a.asinh() - b.asinh()), max_relative = 1e-13);
    let z = H / w * ((1.0 + a * a).sqrt() - (1.0 + b * b).sqrt());
    assert_relative_eq!(c.z, z, max_relative = 1e-13);
    assert_eq!(c.regime, Regime::FullySuspended);
}

#[test]
fn elastic_terms_match_the_integrated_strain() {
    // Fully suspended: x gains H L/EA, z gains L (Vt + Vb)/(2 EA) over the rigid line.
    let (L, w, EA, H, V) = (500.0, 300.0, 1e8, 1e5, 2e5);
    let s = [segment("s", L, w, EA)];
    let (exact, rigid) = (
        closure_of(&s, Elasticity::Exact, H, V),
        closure_of(&s, Elasticity::Rigid, H, V),
    );
    assert_relative_eq!(exact.x - rigid.x, H * L / EA, max_relative = 1e-9);
    let vb = V - w * L;
    assert_relative_eq!(
        exact.z - rigid.z,
        L * (V + vb) / (2.0 * EA),
        max_relative = 1e-8
    );
    // Touchdown: the hanging part (V/w long) and the grounded rest both stretch.
    let V = 0.5 * w * L;
    let (exact, rigid) = (
        closure_of(&s, Elasticity::Exact, H, V),
        closure_of(&s, Elasticity::Rigid, H, V),
    );
    assert_relative_eq!(exact.x - rigid.x, H * L / EA, max_relative = 1e-9);
    assert_relative_eq!(
        exact.z - rigid.z,
        V * V / (2.0 * w * EA),
        max_relative = 1e-8
    );
}

#[test]
fn paper_stretch_scales_each_segment_by_its_mean_tension() {
    // Eq. (8): a grounded segment at tension H stretches by L (H - T0)/EA; eq. (9) keeps its
    // weight, so a hanging segment's shape scales by the same factor.
    let (L, w, EA, H) = (800.0, 293.2, 6.4e8, 3e6);
    let s = [segment("a", 100.0, w, EA), segment("b", L, w, EA)];
    let T0 = [0.0, 2e6];
    let V = 0.5 * w * 100.0;
    let paper = closure_of(&s, Elasticity::Paper(&T0), H, V);
    let rigid = closure_of(&s, Elasticity::Rigid, H, V);
    let hanging = rigid.x - L;
    let top = H.hypot(V);
    let lambda = 1.0 + (0.5 * (top + H) - T0[0]) / EA;
    let grounded = L * (1.0 + (H - T0[1]) / EA);
    assert_relative_eq!(paper.x, lambda * hanging + grounded, max_relative = 1e-13);
    assert_relative_eq!(paper.z, lambda * rigid.z, max_relative = 1e-13);
}

#[test]
fn regime_boundaries_are_c1() {
    // At V equal to the weight above a junction the touchdown moves to the next segment;
    // x, z and the Jacobian must agree from both sides (the second derivatives need not).
    let segments = paper_segments();
    let H = 2.5e6;
    let T0: Vec<f64> = vec![2.6e6, 2.55e6, 2.5e6];
    let mut boundary = 0.0;
    for segment in &segments {
        boundary += segment.weight();
        for e in [Elasticity::Exact, Elasticity::Rigid, Elasticity::Paper(&T0)] {
            let below = closure_of(&segments, e, H, boundary * (1.0 - 1e-12));
            let above = closure_of(&segments, e, H, boundary * (1.0 + 1e-12));
            assert_ne!(below.regime, above.regime);
            assert_relative_eq!(below.x, above.x, max_relative = 1e-9);
            assert_relative_eq!(below.z, above.z, max_relative = 1e-9);
            assert!((below.jacobian - above.jacobian).norm() < 1e-7 * below.jacobian.norm());
        }
    }
}

proptest! {
    #[test]
    fn jacobian_matches_central_differences(
        H in 1e4f64..2e7,
        fraction in 0.02f64..1.5,
        reference in prop::array::uniform3(0.0f64..3e6),
    ) {
        let segments = paper_segments();
        let total: f64 = segments.iter().map(Segment::weight).sum();
        let V = fraction * total;
        for e in [Elasticity::Exact, Elasticity::Rigid, Elasticity::Paper(&reference)] {
            let c = closure_of(&segments, e, H, V);
            let numeric = numerical_jacobian(&segments, e, H, V);
            prop_assume!(numeric.is_some(), "steps cross a regime boundary");
            if let Some(numeric) = numeric {
                assert_jacobian_close(c.jacobian, numeric);
            }
        }
    }

    #[test]
    fn exact_closure_is_the_gradient_of_a_convex_potential(
        H in 1e4f64..2e7,
        fraction in 0.02f64..1.5,
    ) {
        let segments = paper_segments();
        let total: f64 = segments.iter().map(Segment::weight).sum();
        let V = fraction * total;
        let c = closure_of(&segments, Elasticity::Exact, H, V);
        let (hH, hV) = (1e-5 * H, 1e-5 * V);
        let p = |H, V| closure_of(&segments, Elasticity::Exact, H, V).potential;
        let dH = (p(H + hH, V) - p(H - hH, V)) / (2.0 * hH);
        let dV = (p(H, V + hV) - p(H, V - hV)) / (2.0 * hV);
        let scale = c.x.abs() + c.z.abs();
        prop_assert!((dH - c.x).abs() < 1e-6 * scale, "dPi/dH {} x {}", dH, c.x);
        prop_assert!((dV - c.z).abs() < 1e-6 * scale, "dPi/dV {} z {}", dV, c.z);
        // Symmetric positive definite Hessian.
        let J = c.jacobian;
        prop_assert!((J[(0, 1)] - J[(1, 0)]).abs() <= 1e-12 * J.norm());
        prop_assert!(J[(0, 0)] > 0.0 && J.determinant() > 0.0);
    }
}

/// A suspended line with a point load at its connection is its two segments solved apart: the
/// upper one with the fairlead's forces, the lower one with V less the upper one's weight and
/// the point's, the projections and the complementary energy adding up.
#[test]
fn a_point_load_splits_the_line_into_independent_catenaries() {
    let upper = segment("upper", 238.5, 100.0, 2e8);
    let lower = segment("lower", 238.5, 300.0, 5e8);
    let (H, V) = (1.2e5, 1.6e5);
    for point in [17e3, -9e3] {
        let both = closure(
            &[upper.clone(), lower.clone()],
            &[point, 0.0],
            Elasticity::Exact,
            H,
            V,
        );
        let top = closure_of(std::slice::from_ref(&upper), Elasticity::Exact, H, V);
        let below = V - upper.weight() - point;
        let bottom = closure_of(std::slice::from_ref(&lower), Elasticity::Exact, H, below);
        assert_eq!(both.regime, Regime::FullySuspended);
        assert_relative_eq!(both.x, top.x + bottom.x, max_relative = 1e-13);
        assert_relative_eq!(both.z, top.z + bottom.z, max_relative = 1e-13);
        assert_relative_eq!(
            both.potential,
            top.potential + bottom.potential,
            max_relative = 1e-13
        );
        assert!(
            (both.jacobian - top.jacobian - bottom.jacobian).norm() < 1e-13 * both.jacobian.norm()
        );
    }
}

#[test]
fn asinh_matches_the_standard_library() {
    for &x in &[
        0.0, 1e-300, 1e-12, 1e-5, 0.3, 1.0, 7.5, 1e4, 1e12, 1e149, 1e151, 1e300,
    ] {
        for x in [x, -x] {
            let (ours, std) = (super::asinh(x), x.asinh());
            assert!(
                (ours - std).abs() <= 4.0 * f64::EPSILON * std.abs(),
                "asinh({x}) = {ours}, std {std}"
            );
        }
    }
}
