use approx::assert_relative_eq;

use super::*;
use crate::paper;

/// The paper's inextensible initial configuration written out by hand (Table 1 data):
/// clump hanging length `Sh` from `Yc + Yh = h_f` with
/// `Yc = (H/w_c)[sqrt(1 + (V0/H)^2) - sqrt(1 + (Vj/H)^2)]`, `Yh = (H/w_cl)[sqrt(1 + (Vj/H)^2) - 1]`,
/// `Vj = Sh w_cl`, then `Sc = (V0 - Vj)/w_c` and the span `Xc + Xh + (40 - Sh) + 800`.
/// Returns `(Sh, Sc, span)`.
fn closed_form(H: f64) -> (f64, f64, f64) {
    let (w_line, w_clump, h_f) = (293.2, 25000.0, 808.8);
    let V0 = H * 30f64.to_radians().tan();
    let height = |sh: f64| {
        let vj = w_clump * sh;
        let yc = H / w_line * ((1.0 + (V0 / H).powi(2)).sqrt() - (1.0 + (vj / H).powi(2)).sqrt());
        let yh = H / w_clump * ((1.0 + (vj / H).powi(2)).sqrt() - 1.0);
        yc + yh
    };
    // More clump hanging, less mooring line: the height falls as Sh grows.
    let (mut lo, mut hi) = (0.0, 40.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if height(mid) > h_f {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let sh = 0.5 * (lo + hi);
    let vj = w_clump * sh;
    let sc = (V0 - vj) / w_line;
    let xc = H / w_line * ((V0 / H).asinh() - (vj / H).asinh());
    let xh = H / w_clump * (vj / H).asinh();
    (sh, sc, xc + xh + (40.0 - sh) + 800.0)
}

#[test]
fn paper_numbers_follow_from_the_closed_form() {
    // The brief's reading of the paper: ~35 m of clump and ~1930 m of line for 2500 kN,
    // ~22 m and ~2090 m for 2000 kN. The closed form gives 35.32 m / 1910.9 m and
    // 21.83 m / 2077.0 m; those "about" figures are 1 % and 0.6 % away.
    let (sh, sc, _) = closed_form(2.5e6);
    assert!(
        (sh - 35.0).abs() < 1.0 && (sc - 1930.0).abs() < 25.0,
        "{sh} {sc}"
    );
    let (sh, sc, _) = closed_form(2.0e6);
    assert!(
        (sh - 22.0).abs() < 1.0 && (sc - 2090.0).abs() < 15.0,
        "{sh} {sc}"
    );
}

#[test]
fn paper_stretch_initial_state_is_the_inextensible_closed_form() {
    for H0 in [
        paper::CASE_A_HORIZONTAL_FORCE,
        paper::CASE_B_HORIZONTAL_FORCE,
    ] {
        let (sh, sc, span) = closed_form(H0);
        let initial = paper::initial(H0, StretchModel::Paper).expect("solvable");
        assert_relative_eq!(initial.vertical_force, H0 * 30f64.to_radians().tan());
        assert_relative_eq!(initial.line.segments()[0].length, sc, max_relative = 1e-9);
        assert_relative_eq!(initial.suspended_lengths[0], sc, max_relative = 1e-9);
        assert_relative_eq!(initial.suspended_lengths[1], sh, max_relative = 1e-8);
        assert_eq!(initial.suspended_lengths[2], 0.0);
        assert_relative_eq!(initial.grounded_length, 840.0 - sh, max_relative = 1e-9);
        assert_relative_eq!(initial.span, span, max_relative = 1e-10);
        assert_eq!(initial.touchdown_segment, 1);
        assert_eq!(initial.solution.regime_name, "touchdown in clump");
        assert_relative_eq!(initial.solution.horizontal_force, H0, max_relative = 1e-9);
    }
}

#[test]
fn exact_elastic_initial_state_is_close_to_the_inextensible_one() {
    // The mooring line stretches by about T/EA = 0.4 %: the unstretched line is shorter by
    // about that much and the hanging clump length barely changes.
    for H0 in [
        paper::CASE_A_HORIZONTAL_FORCE,
        paper::CASE_B_HORIZONTAL_FORCE,
    ] {
        let (sh, sc, span) = closed_form(H0);
        let initial = paper::initial(H0, StretchModel::Exact).expect("solvable");
        let length = initial.line.segments()[0].length;
        assert!(length < sc && length > 0.99 * sc, "{length} vs {sc}");
        assert_relative_eq!(initial.suspended_lengths[1], sh, max_relative = 0.01);
        assert_relative_eq!(initial.span, span, max_relative = 1e-3);
        assert_relative_eq!(
            initial.solution.vertical_force,
            initial.vertical_force,
            max_relative = 1e-9
        );
        assert_eq!(initial.touchdown_segment, 1);
    }
}

fn case_a_at(angle: f64) -> Result<InitialConfiguration, MooringError> {
    let segments = paper::segments(paper::YOUNGS_MODULUS);
    initial_configuration(
        &segments,
        2.5e6,
        angle,
        paper::FAIRLEAD_HEIGHT,
        StretchModel::Exact,
    )
}

#[test]
fn an_angle_from_the_vertical_has_no_solution() {
    // 30 degrees from the vertical (60 from the horizontal): V0 = 4330 kN would need more
    // than the 40 m clump to hang.
    match case_a_at(60f64.to_radians()) {
        Err(MooringError::NoInitialConfiguration {
            vertical_force,
            minimum_height,
            fairlead_height,
            ..
        }) => {
            assert_relative_eq!(vertical_force, 2.5e6 * 3f64.sqrt(), max_relative = 1e-12);
            assert!(minimum_height > fairlead_height);
        }
        other => panic!("{other:?}"),
    }
    // Far too flat: the line with touchdown cannot climb to the fairlead.
    assert!(matches!(
        case_a_at(0.1f64.to_radians()),
        Err(MooringError::NoInitialConfiguration { .. })
    ));
}

#[test]
fn bad_inputs_are_named() {
    let segments = paper::segments(paper::YOUNGS_MODULUS);
    let run = |segments: &[Segment], H0: f64, angle: f64, height: f64| {
        initial_configuration(segments, H0, angle, height, StretchModel::Exact)
    };
    let angle = 0.5;
    let field = |r: Result<InitialConfiguration, MooringError>| match r {
        Err(MooringError::InvalidInput { field, .. }) => field,
        Err(MooringError::InvalidSegment { field, .. }) => field,
        other => panic!("{other:?}"),
    };
    assert_eq!(
        field(run(&segments, -1.0, angle, 800.0)),
        "horizontal_force"
    );
    assert_eq!(
        field(run(&segments, f64::NAN, angle, 800.0)),
        "horizontal_force"
    );
    assert_eq!(field(run(&segments, 2e6, 1.6, 800.0)), "fairlead_angle");
    assert_eq!(field(run(&segments, 2e6, 0.0, 800.0)), "fairlead_angle");
    assert_eq!(field(run(&segments, 2e6, angle, 0.0)), "fairlead_height");
    assert_eq!(field(run(&segments[..1], 2e6, angle, 800.0)), "segments");
    let mut bad = segments.clone();
    bad[2].weight_per_length = 0.0;
    assert_eq!(field(run(&bad, 2e6, angle, 800.0)), "weight_per_length");
    // The first segment's length is the unknown: whatever it holds is ignored.
    let mut ignored = segments;
    ignored[0].length = -3.0;
    assert!(run(&ignored, 2e6, angle, 808.8).is_ok());
}

#[test]
fn touchdown_can_fall_in_any_later_segment() {
    // Four segments, the third lighter than the first: the fairlead height is then not
    // monotone in the first length, and the touchdown lands beyond the second segment.
    use crate::test_lines::segment;
    let segments = [
        segment("line", 1.0, 300.0, 6e8),
        segment("chain", 100.0, 1000.0, 1e9),
        segment("wire", 300.0, 100.0, 3e8),
        segment("ground chain", 500.0, 1000.0, 1e9),
    ];
    let mut found = std::collections::BTreeSet::new();
    for H0 in [3e4, 1e5, 3e5, 1e6] {
        for angle in [0.2, 0.4, 0.6, 0.9, 1.2] {
            for height in [50.0, 100.0, 300.0, 600.0] {
                let Ok(initial) =
                    initial_configuration(&segments, H0, angle, height, StretchModel::Exact)
                else {
                    continue;
                };
                found.insert(initial.touchdown_segment);
                let s = &initial.solution;
                assert_relative_eq!(s.horizontal_force, H0, max_relative = 1e-9);
                assert_relative_eq!(s.vertical_force, H0 * angle.tan(), max_relative = 1e-9);
                assert_eq!(s.suspended_lengths[0], initial.line.segments()[0].length);
            }
        }
    }
    assert_eq!(found.into_iter().collect::<Vec<_>>(), [1, 2, 3]);
}
