//! Cost of a mooring evaluation with lines given MoorDyn's way against the paper's.
//!
//! - `general_lines/paper_a_*`: paper-A's four lines (derived from H0 and the fairlead angle);
//! - `general_lines/by_lengths_*`: the same four lines given by every length and the anchor
//!   (the same line: the per-evaluation cost must not grow);
//! - `general_lines/heterogeneous_*`: four different lines: OC3's single chain, a
//!   chain-wire-chain line with a clump, one with a buoy, one damaged (shorter).
//!
//! Each: force and 6x6 stiffness of the system at a pose 5 cm from the previous one (one
//! mooring call of a time step), `solve` (every line solved, warm-started) and `table`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector6;
use spardyn_sim::model::build_mooring_of;
use spardyn_sim::reference::paper_a;
use spardyn_sim::spec::{CaseSpec, LineEvaluationSpec, LineSpec, PointSpec, SegmentSpec};

const STEP: f64 = 0.05;

fn segment(name: &str, length: f64, weight_per_length: f64, axial_stiffness: f64) -> SegmentSpec {
    SegmentSpec {
        name: name.to_owned(),
        length: Some(length),
        weight_per_length,
        diameter: 0.1,
        effective_area: None,
        axial_stiffness: Some(axial_stiffness),
        maximum_tension: None,
    }
}

/// paper-A's lines, each given by its lengths (the first one as derived) and its anchor.
fn by_lengths() -> CaseSpec {
    let mut spec = paper_a();
    let (lines, _) = build_mooring_of(&spec).expect("paper-A");
    let m = &mut spec.mooring;
    m.initial_horizontal_force = None;
    m.fairlead_angle = None;
    m.anchor_radius = Some(lines[0].anchor_radius);
    m.segments.as_mut().expect("segments")[0].length = Some(lines[0].line.segments()[0].length);
    spec
}

/// Four lines of their own on paper-A's hull in its 914.4 m of water.
fn heterogeneous() -> CaseSpec {
    let mut spec = paper_a();
    let m = &mut spec.mooring;
    m.initial_horizontal_force = None;
    m.fairlead_angle = None;
    m.headings = None;
    m.segments = None;
    m.anchor_radius = Some(1500.0);
    let line =
        |heading: f64, segments: Vec<SegmentSpec>, points: Option<Vec<PointSpec>>| LineSpec {
            heading: Some(heading),
            segments: Some(segments),
            points,
            ..LineSpec::default()
        };
    let chain = |name: &str, length| segment(name, length, 1500.0, 1.5e9);
    let wire = |length| segment("wire", length, 300.0, 8e8);
    let point = |name: &str, after: &str, mass: f64, volume: f64| {
        Some(vec![PointSpec {
            name: name.to_owned(),
            after: after.to_owned(),
            mass,
            volume,
        }])
    };
    m.lines = vec![
        line(0.0, vec![chain("chain", 1850.0)], None),
        line(
            90.0,
            vec![chain("top", 200.0), wire(1200.0), chain("bottom", 450.0)],
            point("clump", "wire", 30e3, 0.0),
        ),
        line(
            180.0,
            vec![chain("top", 300.0), wire(1300.0), chain("bottom", 250.0)],
            point("buoy", "top", 0.0, 10.0),
        ),
        line(270.0, vec![chain("chain", 1780.0)], None),
    ];
    spec
}

fn evaluation(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("general_lines");
    for (name, spec) in [
        ("paper_a", paper_a()),
        ("by_lengths", by_lengths()),
        ("heterogeneous", heterogeneous()),
    ] {
        for (how, evaluation) in [
            ("solve", LineEvaluationSpec::Solve),
            ("table", LineEvaluationSpec::Table),
        ] {
            let mut spec = spec.clone();
            spec.mooring.evaluation = evaluation;
            let (_, system) = build_mooring_of(&spec).expect("builds");
            let pose = |surge: f64| Vector6::new(surge, 0.5, -0.3, 0.002, 0.01, 0.001);
            let poses = [pose(8.0), pose(8.0 + STEP)];
            let mut state = system.state();
            for pose in &poses {
                system.evaluate(pose, &mut state).expect("evaluates");
            }
            let mut which = 0;
            group.bench_function(format!("{name}_{how}"), |bencher| {
                bencher.iter(|| {
                    which ^= 1;
                    system
                        .evaluate(black_box(&poses[which]), &mut state)
                        .expect("evaluates")
                });
            });
        }
    }
    group.finish();
}

criterion_group!(benches, evaluation);
criterion_main!(benches);
