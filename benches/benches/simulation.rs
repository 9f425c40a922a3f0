//! Cost of the coupled simulation of the paper's case A, and where a step's time goes.
//!
//! `paper_a_3600s`: `spardyn_sim::simulate::run` on the assembled case A (H0 = 2500 kN,
//! coupled, Wheeler stretching, drag on the relative velocity, exact elastic catenaries
//! through the default line tables, Newton at 0.01 % with its tangent every 20 steps), 3600 s
//! at dt = 0.05 s = 72,000 steps, summary only (the observer does nothing), one thread;
//! `paper_a_3600s_lines_solved` the same with every line solved at every evaluation
//! (`mooring.evaluation = "solve"`), `paper_a_3600s_tangent_every_iteration` with Newton's
//! tangent at every iteration (`simulation.tangent_interval = 1`). The
//! model is built outside the timed loop; `build` times it alone (hull, mooring initial
//! configuration, still-water equilibrium, modes, damping).
//! `integrator_3600s`: the same 72,000 Newmark steps on the same loads without `run`'s
//! per-instant output (wave elevation at the spar, fairlead tensions, running statistics), to
//! show what the output costs; its system restates the core's private one (`simulate.rs`).
//!
//! Breakdown at a pose of the steady state (surge 0.5 m, heave 4 cm, pitch 0.012 rad, moving),
//! alternating with a pose 1.5 cm away (one step's motion) so the catenaries' warm starts are
//! as in a run:
//! - `load/spar`: one load evaluation of the integrator with its tangent, as `run` makes it at
//!   an iteration that takes Newton's tangent: `Kinematics::new`, `MorisonModel::loads` on
//!   `Spar::sea` (the regular wave, no current), `Spar::restoring` (mooring evaluate and the
//!   linear terms); `load/spar_force` the force alone (`Spar::restoring_force`), as at the
//!   iterations that keep the tangent (19 steps in 20);
//! - `load/mooring`: `MooringSystem::evaluate_at`, four lines, force and 6x6 stiffness, from
//!   the line tables (filled on the first calls); `load/mooring_lines_solved` solving them;
//!   `load/mooring_force` the force alone (`MooringSystem::force_at`);
//! - `load/morison`: `MorisonModel::loads`, 22 Simpson intervals;
//! - `load/kinematics`: `Kinematics::new`;
//! - `output/waterline`: `MorisonModel::waterline` from `axis_direction`, the wave elevation
//!   `run` records at every instant without stretching (with stretching it reads the step's
//!   last load's waterline instead).

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nalgebra::Vector6;
use spardyn_body::{Kinematics, axis_direction};
use spardyn_sim::model::Spar;
use spardyn_sim::reference::paper_a;
use spardyn_sim::simulate::{Monitor, integrator, run};
use spardyn_sim::spec::{LineEvaluationSpec, SimulationSpec};

const STEPS: u64 = 72_000;

/// The paper's case A with every line solved at every evaluation (`mooring.evaluation =
/// "solve"`), the `_lines_solved` benchmarks' model.
fn lines_solved() -> Spar {
    let mut spec = paper_a();
    spec.mooring.evaluation = LineEvaluationSpec::Solve;
    Spar::build(&spec).expect("the paper's case builds")
}

fn simulation(criterion: &mut Criterion) {
    let spec = paper_a();
    assert_eq!(
        (spec.simulation.duration / spec.simulation.time_step).round() as u64,
        STEPS
    );
    let spar = Spar::build(&spec).expect("the paper's case builds");
    let mut group = criterion.benchmark_group("simulation");
    group.sample_size(10);
    group.throughput(Throughput::Elements(STEPS));
    let solved = lines_solved();
    // Newton's tangent at every iteration instead of every 20 steps.
    let every_iteration = SimulationSpec {
        tangent_interval: 1,
        ..spec.simulation.clone()
    };
    for (name, spar, simulation) in [
        ("paper_a_3600s", &spar, &spec.simulation),
        ("paper_a_3600s_lines_solved", &solved, &spec.simulation),
        (
            "paper_a_3600s_tangent_every_iteration",
            &spar,
            &every_iteration,
        ),
    ] {
        group.bench_function(name, |bencher| {
            bencher.iter(|| {
                let summary = run(spar, simulation, Monitor::default(), |_| {})
                    .expect("the paper's case runs");
                black_box(summary.mean_iterations)
            });
        });
    }
    group.bench_function("integrator_3600s", |bencher| {
        bencher.iter(|| {
            let mut newmark = integrator(&spar, &spec.simulation).expect("starts");
            let mut iterations = 0;
            for _ in 0..STEPS {
                iterations += newmark.step().expect("converges").iterations;
            }
            black_box((newmark.state().displacement, iterations))
        });
    });
    group.finish();

    let mut group = criterion.benchmark_group("simulation");
    group.sample_size(20);
    group.bench_function("build", |bencher| {
        bencher.iter(|| Spar::build(black_box(&spec)).expect("builds"));
    });
    group.finish();
}

fn breakdown(criterion: &mut Criterion) {
    let spar = Spar::build(&paper_a()).expect("the paper's case builds");
    let offset = Vector6::new(0.5, 0.0, 0.04, 0.0, 0.012, 0.0);
    let poses = [
        spar.equilibrium + offset,
        spar.equilibrium + offset + Vector6::new(0.015, 0.0, 0.0, 0.0, 0.0, 0.0),
    ];
    let v = Vector6::new(0.3, 0.0, 0.002, 0.0, 0.005, 0.0);
    let t = 3000.0;
    let mut group = criterion.benchmark_group("load");
    // With the tangent, as at an iteration that takes Newton's; the force alone, as at those
    // that keep it (`simulation.tangent_interval`).
    for (name, tangent) in [("spar", true), ("spar_force", false)] {
        group.bench_function(name, |bencher| {
            let mut states = spar.mooring_states();
            let mut n = 0;
            bencher.iter(|| {
                n += 1;
                let x = &poses[n % 2];
                let kinematics = Kinematics::new(x);
                let wave = spar
                    .morison
                    .loads(&spar.sea, 1.0, black_box(t), x, &v, &kinematics);
                if tangent {
                    let (force, stiffness) = spar
                        .restoring(x, &kinematics, &mut states)
                        .expect("mooring");
                    black_box((wave + force, Some(stiffness)))
                } else {
                    let force = spar
                        .restoring_force(x, &kinematics, &mut states)
                        .expect("mooring");
                    black_box((wave + force, None))
                }
            });
        });
    }
    let solved = lines_solved();
    for (name, spar, tangent) in [
        ("mooring", &spar, true),
        ("mooring_force", &spar, false),
        ("mooring_lines_solved", &solved, true),
    ] {
        group.bench_function(name, |bencher| {
            let kinematics = poses.each_ref().map(Kinematics::new);
            let mut state = spar.mooring.state();
            let mut n = 0;
            bencher.iter(|| {
                n += 1;
                let kinematics = &kinematics[n % 2];
                // The whole result kept, so that none of it is left out.
                if tangent {
                    let load = spar.mooring.evaluate_at(kinematics, &mut state);
                    black_box(load.expect("mooring"));
                } else {
                    let force = spar.mooring.force_at(kinematics, &mut state);
                    black_box(force.expect("mooring"));
                }
            });
        });
    }
    group.bench_function("morison", |bencher| {
        let kinematics = poses.each_ref().map(Kinematics::new);
        let mut n = 0;
        bencher.iter(|| {
            n += 1;
            spar.morison.loads(
                &spar.sea,
                1.0,
                black_box(t),
                &poses[n % 2],
                &v,
                &kinematics[n % 2],
            )
        });
    });
    group.bench_function("kinematics", |bencher| {
        bencher.iter(|| Kinematics::new(black_box(&poses[0])));
    });
    group.finish();
    let mut group = criterion.benchmark_group("output");
    // What a recorded sample's wave elevation costs: the axis and the crossing.
    group.bench_function("waterline", |bencher| {
        bencher.iter(|| {
            spar.morison.waterline(
                &spar.sea,
                1.0,
                black_box(t),
                &poses[0],
                &axis_direction(&poses[0]),
            )
        });
    });
    group.finish();
}

criterion_group!(benches, simulation, breakdown);
criterion_main!(benches);
