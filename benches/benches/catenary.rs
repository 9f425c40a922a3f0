//! Cost of the catenary mooring model on the paper's line (mooring line + clump + anchor line,
//! case A, exact elastic catenary).
//!
//! - `line_solve/warm_*`: one solve 5 cm from a neighbouring solution (a time step's fairlead
//!   motion), started from the neighbour's forces or from its stiffness prediction; `cold` for
//!   comparison.
//! - `force_excursion_121`: the Fig. 7 curve, 121 points from -60 m to +60 m (strain limit
//!   relaxed to 2 % so that +60 m is admissible).
//! - `system_evaluate/*`: force and 6x6 stiffness of the four-line system at a pose 5 cm from
//!   the previous one (both system forms), i.e. one mooring call of a time step.

use std::f64::consts::FRAC_PI_2;
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector6;
use spardyn_mooring::{MooringSystem, StretchModel, SystemForm, force_excursion, paper};

const STEP: f64 = 0.05;

fn case_a() -> spardyn_mooring::InitialConfiguration {
    paper::initial(paper::CASE_A_HORIZONTAL_FORCE, StretchModel::Exact).expect("paper case A")
}

fn line_solve(criterion: &mut Criterion) {
    let initial = case_a();
    let (line, span, height) = (&initial.line, initial.span + 3.0, initial.height);
    let neighbour = line.equilibrium(span, height, None).expect("solves");
    let target = span + STEP;
    let mut group = criterion.benchmark_group("line_solve");
    group.bench_function("warm_neighbour_forces", |bencher| {
        bencher.iter(|| {
            line.equilibrium(black_box(target), height, Some(neighbour.guess()))
                .expect("solves")
        });
    });
    group.bench_function("warm_stiffness_prediction", |bencher| {
        bencher.iter(|| {
            let guess = neighbour.predict(black_box(target), height);
            line.equilibrium(target, height, Some(guess))
                .expect("solves")
        });
    });
    group.bench_function("cold", |bencher| {
        bencher.iter(|| {
            line.equilibrium(black_box(target), height, None)
                .expect("solves")
        });
    });
    group.finish();
}

fn excursion_curve(criterion: &mut Criterion) {
    let initial = case_a();
    let line = initial.line.with_strain_limit(0.02).expect("valid limit");
    let excursions: Vec<f64> = (-60..=60).map(f64::from).collect();
    criterion.bench_function("force_excursion_121", |bencher| {
        bencher.iter(|| {
            force_excursion(&line, initial.span, initial.height, black_box(&excursions))
                .expect("traces")
        });
    });
}

fn system_evaluate(criterion: &mut Criterion) {
    let initial = case_a();
    let mut group = criterion.benchmark_group("system_evaluate");
    for (name, form) in [
        ("exact_4_lines", SystemForm::Exact),
        ("paper_springs_4_lines", SystemForm::PaperSprings),
    ] {
        let system = MooringSystem::from_headings(
            &initial.line,
            &[0.0, FRAC_PI_2, 2.0 * FRAC_PI_2, 3.0 * FRAC_PI_2],
            20.26,
            0.2,
            initial.span,
            0.2 - paper::FAIRLEAD_HEIGHT,
            paper::WATER_DEPTH,
            form,
        )
        .expect("valid system");
        let pose = |surge: f64| Vector6::new(surge, 0.5, -0.3, 0.002, 0.01, 0.001);
        let poses = [pose(8.0), pose(8.0 + STEP)];
        let mut state = system.state();
        system.evaluate(&poses[0], &mut state).expect("evaluates");
        let mut which = 0;
        group.bench_function(name, |bencher| {
            bencher.iter(|| {
                which ^= 1;
                system
                    .evaluate(black_box(&poses[which]), &mut state)
                    .expect("evaluates")
            });
        });
    }
    group.finish();
}

criterion_group!(benches, line_solve, excursion_curve, system_evaluate);
criterion_main!(benches);
