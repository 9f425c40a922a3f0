#![allow(non_snake_case)]
//! The case's lines built from `[mooring]` and `[[mooring.lines]]`: single-segment lines against
//! the elastic catenary's closed forms, random heterogeneous systems against the physics every
//! mooring has (H grows with the span; the stiffness is the symmetric derivative of the force),
//! and bad input refused with the key named.
use nalgebra::Vector6;
use proptest::prelude::*;
use spardyn_mooring::{MooringError, Regime};

use super::*;
use crate::model::build_mooring_of;
use crate::reference::paper_a;
use crate::spec::{LineSpec, MooringSpec, SegmentSpec};

/// OC3-Hywind's chain (Jonkman 2010): N/m in water, EA (N).
const CHAIN_WEIGHT: f64 = 698.094;
const CHAIN_STIFFNESS: f64 = 384.243e6;
const FAIRLEAD_DEPTH: f64 = 70.0;
const FAIRLEAD_RADIUS: f64 = 5.2;

fn segment(name: &str, length: f64, weight_per_length: f64, axial_stiffness: f64) -> SegmentSpec {
    SegmentSpec {
        name: name.to_owned(),
        length: Some(length),
        weight_per_length,
        diameter: 0.09,
        effective_area: None,
        axial_stiffness: Some(axial_stiffness),
        maximum_tension: None,
    }
}

/// paper-A's hull with a mooring given MoorDyn's way: `segments` at three headings, fairleads
/// `FAIRLEAD_DEPTH` deep at `FAIRLEAD_RADIUS`, anchors at `anchor_radius`, in `water_depth`.
fn anchored(segments: Vec<SegmentSpec>, anchor_radius: f64, water_depth: f64) -> CaseSpec {
    let mut spec = paper_a();
    spec.site.water_depth = water_depth;
    let m: &mut MooringSpec = &mut spec.mooring;
    m.initial_horizontal_force = None;
    m.fairlead_angle = None;
    m.fairlead_above_cg = None;
    m.fairlead_depth = Some(FAIRLEAD_DEPTH);
    m.fairlead_radius = Some(FAIRLEAD_RADIUS);
    m.anchor_radius = Some(anchor_radius);
    m.headings = Some(vec![180.0, 60.0, 300.0]);
    m.evaluation = LineEvaluationSpec::Solve;
    m.segments = Some(segments);
    spec
}

/// The elastic catenary of one segment (weight `w`, stiffness `EA`, unstretched length `L`)
/// whose fairlead forces are `(H, V)`, on a frictionless seabed: the span and the fairlead
/// height. Fully suspended (`V >= w L`, anchor uplift `Va = V - w L`):
/// `x = H/w [asinh(V/H) - asinh(Va/H)] + H L/EA`,
/// `z = H/w [sqrt(1 + (V/H)^2) - sqrt(1 + (Va/H)^2)] + (V L - w L^2/2)/EA`;
/// touching down (`V < w L`, hanging length `Ls = V/w`): the suspended part with `Va = 0` plus
/// the grounded `L - Ls` stretched by H.
fn closed_form(w: f64, ea: f64, length: f64, H: f64, V: f64) -> (f64, f64) {
    let hanging = (V / w).min(length);
    let below = V - w * hanging;
    let x = H / w * ((V / H).asinh() - (below / H).asinh())
        + H * hanging / ea
        + (length - hanging) * (1.0 + H / ea);
    let z = H / w * ((1.0 + (V / H).powi(2)).sqrt() - (1.0 + (below / H).powi(2)).sqrt())
        + (V * hanging - w * hanging * hanging / 2.0) / ea;
    (x, z)
}

/// Builds the case whose line has fairlead forces `(H, V)` by the closed form and checks the
/// solved line has them, with `regime`.
fn assert_closed_form(length: f64, w: f64, ea: f64, H: f64, V: f64, regime: Regime) {
    let (span, height) = closed_form(w, ea, length, H, V);
    let spec = anchored(
        vec![segment("line", length, w, ea)],
        FAIRLEAD_RADIUS + span,
        FAIRLEAD_DEPTH + height,
    );
    let (lines, system) = build_mooring_of(&spec).expect("builds");
    assert_eq!(lines.len(), 3);
    for line in &lines {
        let s = &line.solution;
        assert_eq!(s.regime, regime);
        assert!(
            (s.horizontal_force / H - 1.0).abs() < 1e-9,
            "H {} vs {H}",
            s.horizontal_force
        );
        assert!(
            (s.vertical_force / V - 1.0).abs() < 1e-9,
            "V {} vs {V}",
            s.vertical_force
        );
        assert!((line.anchor_radius - (FAIRLEAD_RADIUS + span)).abs() < 1e-9 * span);
        assert!((line.span - span).abs() < 1e-9 * span);
        assert!((line.height - height).abs() < 1e-9 * height);
    }
    // Three lines 120 deg apart pull straight down at the zero pose, by 3 V.
    let load = system
        .evaluate(&Vector6::zeros(), &mut system.state())
        .expect("evaluates");
    assert!(
        (load.force[2] / (-3.0 * V) - 1.0).abs() < 1e-9,
        "{}",
        load.force
    );
    assert!(load.force.fixed_rows::<2>(0).norm() < 1e-9 * V);
}

#[test]
fn one_segment_touching_down_is_the_closed_form() {
    // OC3's chain, 600 m hanging under 700 kN.
    assert_closed_form(
        902.2,
        CHAIN_WEIGHT,
        CHAIN_STIFFNESS,
        700e3,
        CHAIN_WEIGHT * 600.0,
        Regime::Touchdown { segment: 0 },
    );
}

#[test]
fn one_segment_just_suspended_is_the_closed_form() {
    // 20 kN of anchor uplift.
    assert_closed_form(
        902.2,
        CHAIN_WEIGHT,
        CHAIN_STIFFNESS,
        300e3,
        CHAIN_WEIGHT * 902.2 + 20e3,
        Regime::FullySuspended,
    );
}

#[test]
fn one_taut_segment_is_the_closed_form() {
    // A polyester-like taut line: light, 4 MN of tension, 8.7 % of its weight on the anchor
    // side's uplift.
    assert_closed_form(600.0, 50.0, 2.0e9, 3.0e6, 3.0e6, Regime::FullySuspended);
}

#[test]
fn oc3_all_lengths_given_matches_its_published_pretension() {
    // OC3-Hywind (Jonkman 2010, table 5-1): 902.2 m of chain from 70 m deep at 5.2 m to anchors
    // at 853.87 m in 320 m of water. Its fairlead's horizontal pretension is about 0.74 MN
    // (issue 20: H0 = 736.94 kN), with 250 m of hanging chain's weight near 0.77 MN of V.
    let spec = anchored(
        vec![segment("chain", 902.2, CHAIN_WEIGHT, CHAIN_STIFFNESS)],
        853.87,
        320.0,
    );
    let (lines, _) = build_mooring_of(&spec).expect("builds");
    let s = &lines[0].solution;
    assert!(
        (s.horizontal_force / 736.94e3 - 1.0).abs() < 2e-3,
        "H {}",
        s.horizontal_force
    );
    assert!(matches!(s.regime, Regime::Touchdown { segment: 0 }));
    assert!(lines[0].initial.is_none());
}

/// The OC3 chain written the paper's way, as two identical segments: every split of the two
/// gives the same forces, so the first length is not fixed (issue 20's first example).
#[test]
fn the_paper_way_with_identical_segments_is_refused_not_guessed() {
    let oc3 = anchored(
        vec![segment("chain", 902.2, CHAIN_WEIGHT, CHAIN_STIFFNESS)],
        853.87,
        320.0,
    );
    let (lines, _) = build_mooring_of(&oc3).expect("builds");
    let (H, V) = lines[0].forces();
    let mut spec = oc3.clone();
    let m = &mut spec.mooring;
    m.anchor_radius = None;
    m.initial_horizontal_force = Some(H);
    m.fairlead_angle = Some((V / H).atan().to_degrees());
    let mut upper = segment("chain", 902.2 - 202.2, CHAIN_WEIGHT, CHAIN_STIFFNESS);
    upper.length = None;
    m.segments = Some(vec![
        upper,
        segment("lower_chain", 202.2, CHAIN_WEIGHT, CHAIN_STIFFNESS),
    ]);
    let error = build_mooring_of(&spec).expect_err("ill-posed");
    assert!(
        matches!(
            &error,
            SimError::Mooring(MooringError::DegenerateInitialConfiguration { next: Some(next), .. })
                if next == "lower_chain"
        ),
        "{error}"
    );
    let message = error.to_string();
    assert!(
        message.contains("`chain`") && message.contains("`lower_chain`"),
        "{message}"
    );
}

/// Whatever error `spec` gives must name `key`.
fn assert_refused(spec: &CaseSpec, key: &str, words: &str) {
    match build_mooring_of(spec) {
        Err(SimError::InvalidInput { field, reason, .. }) => {
            assert_eq!(field, key, "{reason}");
            assert!(reason.contains(words), "{field}: {reason}");
        }
        Err(other) => panic!("{key}: {other}"),
        Ok(_) => panic!("{key}: accepted"),
    }
}

#[test]
fn bad_lines_are_refused_naming_the_key_and_the_numbers() {
    let oc3 = || {
        anchored(
            vec![segment("chain", 902.2, CHAIN_WEIGHT, CHAIN_STIFFNESS)],
            853.87,
            320.0,
        )
    };
    // Too short: 800 m of chain cannot reach an anchor 850 m away horizontally.
    let mut spec = oc3();
    spec.mooring.segments.as_mut().unwrap()[0].length = Some(800.0);
    assert_refused(&spec, "mooring.segments", "too short to reach its anchor");
    // So long it piles up beyond the anchor: 1200 m > 848.67 m + 250 m.
    let mut spec = oc3();
    spec.mooring.segments.as_mut().unwrap()[0].length = Some(1200.0);
    assert_refused(&spec, "mooring.segments", "pile up on the seabed");
    // The anchor inside the fairlead radius.
    let mut spec = oc3();
    spec.mooring.anchor_radius = Some(3.0);
    assert_refused(
        &spec,
        "mooring.anchor_radius",
        "inside the fairlead's radius 5.2 m",
    );
    // Fairleads above the water, below the seabed.
    let mut spec = oc3();
    spec.mooring.fairlead_depth = Some(-5.0);
    assert_refused(&spec, "mooring.fairlead_depth", "at or above the water");
    spec.mooring.fairlead_depth = Some(330.0);
    assert_refused(&spec, "mooring.fairlead_depth", "at or below the seabed");
    // Zero or negative lengths, weights, stiffness.
    for (name, value) in [
        ("length", 0.0),
        ("weight_per_length", -1.0),
        ("axial_stiffness", 0.0),
    ] {
        let mut spec = oc3();
        let s = &mut spec.mooring.segments.as_mut().unwrap()[0];
        match name {
            "length" => s.length = Some(value),
            "weight_per_length" => s.weight_per_length = value,
            _ => s.axial_stiffness = Some(value),
        }
        assert_refused(&spec, &format!("mooring.segments[0].{name}"), "must be > 0");
    }
    // Buoys that float the line.
    let mut spec = oc3();
    spec.mooring.segments = Some(vec![
        segment("upper", 451.1, CHAIN_WEIGHT, CHAIN_STIFFNESS),
        segment("lower", 451.1, CHAIN_WEIGHT, CHAIN_STIFFNESS),
    ]);
    spec.mooring.points = Some(vec![PointSpec {
        name: "float".to_owned(),
        after: "upper".to_owned(),
        mass: 0.0,
        volume: 100.0,
    }]);
    assert_refused(&spec, "mooring.points", "");
    // Both ways at once.
    let mut spec = oc3();
    spec.mooring.initial_horizontal_force = Some(7e5);
    assert_refused(
        &spec,
        "mooring.initial_horizontal_force",
        "the anchor is given too",
    );
}

#[test]
fn a_line_of_its_own_overrides_the_common_keys() {
    // Line 2 damaged: shorter chain, anchor by coordinates, fairlead by body coordinates.
    let mut spec = anchored(
        vec![segment("chain", 902.2, CHAIN_WEIGHT, CHAIN_STIFFNESS)],
        853.87,
        320.0,
    );
    spec.mooring.headings = None;
    let heading = |h: f64| LineSpec {
        heading: Some(h),
        ..LineSpec::default()
    };
    let (sin, cos) = 300f64.to_radians().sin_cos();
    spec.mooring.lines = vec![
        heading(180.0),
        heading(60.0),
        LineSpec {
            anchor: Some([853.87 * cos, 853.87 * sin]),
            fairlead: Some([5.2 * cos, 5.2 * sin, -70.0]),
            segments: Some(vec![segment("chain", 880.0, CHAIN_WEIGHT, CHAIN_STIFFNESS)]),
            ..LineSpec::default()
        },
    ];
    let (lines, system) = build_mooring_of(&spec).expect("builds");
    // Lines 0 and 1 are OC3's; line 2, shorter on the same anchor, pulls harder.
    let (h0, _) = lines[0].forces();
    assert!((lines[1].forces().0 - h0).abs() < 1e-6 * h0);
    assert!(
        lines[2].forces().0 > 1.2 * h0,
        "{} vs {h0}",
        lines[2].forces().0
    );
    assert!((lines[2].span - lines[0].span).abs() < 1e-9 * lines[0].span);
    // The unbalanced system pulls the platform toward line 2's anchor.
    let load = system
        .evaluate(&Vector6::zeros(), &mut system.state())
        .expect("evaluates");
    let toward = load.force[0] * cos + load.force[1] * sin;
    assert!(toward > 0.0, "{}", load.force);
}

/// A random heterogeneous three-line system: each line 1 to 3 segments (weights, stiffness and
/// lengths random), a clump at its first connection perhaps, its own fairlead radius and
/// anchor distance; lengths between just taut and just short of slack.
fn random_system() -> impl Strategy<Value = CaseSpec> {
    let line = (
        prop::collection::vec((100.0f64..3000.0, 2e8f64..3e9, 0.2f64..1.0), 1..=3),
        0.0f64..20.0,
        400.0f64..900.0,
        0.02f64..0.95,
        0.0f64..20e3,
        -20.0f64..20.0,
    );
    prop::collection::vec(line, 3).prop_map(|lines| {
        let mut spec = anchored(Vec::new(), 1.0, 320.0);
        spec.mooring.headings = None;
        spec.mooring.anchor_radius = None;
        spec.mooring.segments = None;
        let height = 320.0 - FAIRLEAD_DEPTH;
        spec.mooring.lines = lines
            .into_iter()
            .enumerate()
            .map(|(index, (parts, radius, span, slack, clump, turn))| {
                let chord = span.hypot(height);
                let length = chord * 1.004 + slack * ((span + height) * 0.99 - chord * 1.004);
                let total: f64 = parts.iter().map(|p| p.2).sum();
                let segments: Vec<SegmentSpec> = parts
                    .iter()
                    .enumerate()
                    .map(|(i, &(w, ea, share))| {
                        segment(&format!("s{i}"), length * share / total, w, ea)
                    })
                    .collect();
                let points = (segments.len() > 1 && clump > 1e3).then(|| {
                    vec![PointSpec {
                        name: "clump".to_owned(),
                        after: "s0".to_owned(),
                        mass: clump,
                        volume: 0.0,
                    }]
                });
                LineSpec {
                    heading: Some(120.0 * index as f64 + turn),
                    fairlead_radius: Some(radius),
                    anchor_radius: Some(radius + span),
                    segments: Some(segments),
                    points,
                    ..LineSpec::default()
                }
            })
            .collect();
        spec
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_heterogeneous_lines_are_sound(
        spec in random_system(),
        translation in prop::array::uniform3(-4.0f64..4.0),
        rotation in prop::array::uniform3(-0.02f64..0.02),
    ) {
        let (lines, system) = build_mooring_of(&spec).expect("builds");
        for line in &lines {
            // H grows with the span at a fixed height.
            let farther = line
                .line
                .solve(line.span * 1.001, line.height, Some(line.solution.guess()))
                .expect("solves");
            prop_assert!(farther.horizontal_force > line.solution.horizontal_force);
        }
        let [a, b, c] = translation;
        let [d, e, f] = rotation;
        for x in [Vector6::zeros(), Vector6::new(a, b, c, d, e, f)] {
            let mut state = system.state();
            let load = system.evaluate(&x, &mut state).expect("evaluates");
            let K = load.stiffness;
            // The exact elastic lines are conservative: K symmetric at any pose.
            prop_assert!((K - K.transpose()).norm() < 1e-8 * K.norm(), "{}", K);
            for j in 0..6 {
                let h = if j < 3 { 1e-4 } else { 1e-6 };
                let (mut xp, mut xm) = (x, x);
                xp[j] += h;
                xm[j] -= h;
                let fp = system.evaluate(&xp, &mut state.clone()).expect("evaluates").force;
                let fm = system.evaluate(&xm, &mut state.clone()).expect("evaluates").force;
                let numeric = -(fp - fm) / (2.0 * h);
                prop_assert!(
                    (numeric - K.column(j)).norm() < 1e-6 * K.norm(),
                    "column {}: {} vs {}", j, K.column(j), numeric
                );
            }
        }
    }
}
