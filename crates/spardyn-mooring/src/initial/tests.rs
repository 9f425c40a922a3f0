use approx::assert_relative_eq;

use super::*;
use crate::paper;

/// Axial stiffness of the mooring and anchor lines, `E A` = 2e11 Pa x 0.0032 m^2 (N).
const EA_LINE: f64 = 6.4e8;
/// Axial stiffness of the clump, 2e11 Pa x 0.8742 m^2 (N).
const EA_CLUMP: f64 = 1.7484e11;

/// The paper's initial configuration written out by hand (Table 1 data) as an elastic
/// catenary, EA (N) `ea_line` for the mooring and anchor lines and `ea_clump` for the clump
/// (`f64::INFINITY`: the paper's inextensible one). A hanging piece with vertical forces `Vt`
/// on top and `Vb` below rises `z = (H/w)[sqrt(1 + (Vt/H)^2) - sqrt(1 + (Vb/H)^2)]
/// + (Vt^2 - Vb^2)/(2 w EA)` and reaches `x = (H/w)[asinh(Vt/H) - asinh(Vb/H)] + H L/EA`;
/// on the seabed `x = L (1 + H/EA)`. The clump hangs `Sh` from `z_line + z_clump = h_f` with
/// `Vj = Sh w_clump` and `Vb = 0` at the touchdown; the unstretched line length is
/// `Sc = (V0 - Vj)/w_line`. Returns `(Sh, Sc, span)` (m).
fn closed_form(H: f64, ea_line: f64, ea_clump: f64) -> (f64, f64, f64) {
    let (w_line, w_clump, h_f) = (293.2, 25000.0, 808.8);
    let V0 = H * 30f64.to_radians().tan();
    let root = |v: f64| (1.0 + (v / H).powi(2)).sqrt();
    let height = |sh: f64| {
        let vj = w_clump * sh;
        let yc =
            H / w_line * (root(V0) - root(vj)) + (V0 * V0 - vj * vj) / (2.0 * w_line * ea_line);
        let yh = H / w_clump * (root(vj) - 1.0) + vj * vj / (2.0 * w_clump * ea_clump);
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
    let xc = H / w_line * ((V0 / H).asinh() - (vj / H).asinh()) + H * sc / ea_line;
    let xh = H / w_clump * (vj / H).asinh() + H * sh / ea_clump;
    let grounded = (40.0 - sh) * (1.0 + H / ea_clump) + 800.0 * (1.0 + H / ea_line);
    (sh, sc, xc + xh + grounded)
}

/// The initial state's unstretched line length and hanging lengths, grounded length and span
/// against the closed form's `(Sh, Sc, span)` (m), to `tolerance` (relative).
fn assert_geometry(
    initial: &InitialConfiguration,
    (sh, sc, span): (f64, f64, f64),
    tolerance: f64,
) {
    assert_relative_eq!(
        initial.line.segments()[0].length,
        sc,
        max_relative = tolerance
    );
    assert_relative_eq!(initial.suspended_lengths[0], sc, max_relative = tolerance);
    assert_relative_eq!(initial.suspended_lengths[1], sh, max_relative = tolerance);
    assert_eq!(initial.suspended_lengths[2], 0.0);
    assert_relative_eq!(
        initial.grounded_length,
        840.0 - sh,
        max_relative = tolerance
    );
    assert_relative_eq!(initial.span, span, max_relative = tolerance);
}

#[test]
fn paper_stretch_initial_state_is_the_inextensible_closed_form() {
    for H0 in [
        paper::CASE_A_HORIZONTAL_FORCE,
        paper::CASE_B_HORIZONTAL_FORCE,
    ] {
        let initial = paper::initial(H0, StretchModel::Paper).expect("solvable");
        assert_relative_eq!(initial.vertical_force, H0 * 30f64.to_radians().tan());
        // Measured within 5e-13.
        assert_geometry(
            &initial,
            closed_form(H0, f64::INFINITY, f64::INFINITY),
            1e-9,
        );
        assert_eq!(initial.touchdown_segment, 1);
        assert_eq!(initial.solution.regime_name, "touchdown in clump");
        assert_relative_eq!(initial.solution.horizontal_force, H0, max_relative = 1e-9);
        // The brief's reading of the paper: ~35 m of clump and ~1930 m of line for 2500 kN,
        // ~22 m and ~2090 m for 2000 kN. The crate gives 35.32 m / 1910.9 m and
        // 21.83 m / 2077.0 m; those "about" figures are 1 % and 0.6 % away.
        let (paper_sh, paper_sc, slack) = if H0 == paper::CASE_A_HORIZONTAL_FORCE {
            (35.0, 1930.0, 25.0)
        } else {
            (22.0, 2090.0, 15.0)
        };
        let (sh, sc) = (initial.suspended_lengths[1], initial.suspended_lengths[0]);
        assert!(
            (sh - paper_sh).abs() < 1.0 && (sc - paper_sc).abs() < slack,
            "{sh} {sc}"
        );
    }
}

#[test]
fn exact_elastic_initial_state_is_the_elastic_closed_form() {
    // The elastic terms move Sc by -0.5 %, Sh by +0.35 % (A) and +0.57 % (B), the span by
    // +2.5e-4 (A) and -4.4e-4 (B) from the inextensible state. Measured agreement with the closed
    // form: 1.8e-15 (A), 5.2e-13 (B); the crate's root stops at 1e-11 of h_f in height:
    // tolerance 1e-10. `expected` records the closed form's values (m).
    for (H0, expected) in [
        (
            paper::CASE_A_HORIZONTAL_FORCE,
            [1900.43554, 35.446719, 2571.12100],
        ),
        (
            paper::CASE_B_HORIZONTAL_FORCE,
            [2066.43982, 21.952815, 2746.56410],
        ),
    ] {
        let (sh, sc, span) = closed_form(H0, EA_LINE, EA_CLUMP);
        assert_relative_eq!(&[sc, sh, span][..], &expected[..], max_relative = 1e-7);
        let initial = paper::initial(H0, StretchModel::Exact).expect("solvable");
        assert_geometry(&initial, (sh, sc, span), 1e-10);
        assert_relative_eq!(initial.solution.horizontal_force, H0, max_relative = 1e-9);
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

/// A line whose fairlead height first rises then falls with the first segment's length (a
/// light chain over a lighter link and a heavy anchor piece, H0 = 58 kN, V0 = 400 kN): a
/// height between the end of the range and its maximum is reached by two lines. Written out
/// as inextensible catenaries (`z = (H/w)[sqrt(1 + (Vt/H)^2) - sqrt(1 + (Vb/H)^2)]` per
/// piece, EA here 1e15 N) the height 631.224 m is met at first lengths 669.17 m and 709.91 m
/// (found on a 20,000-point grid): both are listed, none is picked.
#[test]
fn two_lines_with_the_same_forces_and_height_are_refused_with_both_listed() {
    use crate::test_lines::segment;
    let segments = [
        segment("chain", 1.0, 550.0, 1e15),
        segment("link", 36.0, 240.0, 1e15),
        segment("anchor", 34.0, 3500.0, 1e15),
    ];
    let (H0, V0) = (58e3, 400e3);
    match initial_configuration(
        &segments,
        H0,
        (V0 / H0).atan(),
        631.2241397056762,
        StretchModel::Exact,
    ) {
        Err(MooringError::AmbiguousInitialConfiguration { segment, solutions }) => {
            assert_eq!(segment, "chain");
            let lengths: Vec<f64> = solutions.iter().map(|s| s.first_length).collect();
            assert_eq!(lengths.len(), 2, "{lengths:?}");
            // The grid's spacing is 0.036 m.
            assert!((lengths[0] - 669.17).abs() < 0.05, "{lengths:?}");
            assert!((lengths[1] - 709.91).abs() < 0.05, "{lengths:?}");
            let message =
                MooringError::AmbiguousInitialConfiguration { segment, solutions }.to_string();
            assert!(
                message.contains("with 2 lengths of segment `chain`"),
                "{message}"
            );
        }
        other => panic!("{other:?}"),
    }
    // Above the maximum there is none, and the refusal says how far above.
    match initial_configuration(&segments, H0, (V0 / H0).atan(), 640.0, StretchModel::Exact) {
        Err(MooringError::NoInitialConfiguration {
            maximum_height,
            fairlead_height,
            ..
        }) => {
            assert!((maximum_height - 633.024).abs() < 0.01, "{maximum_height}");
            assert_eq!(fairlead_height, 640.0);
        }
        other => panic!("{other:?}"),
    }
}
