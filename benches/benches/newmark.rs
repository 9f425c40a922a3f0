//! Cost of one Newmark step on a cheap nonlinear 6-DOF system: the integrator's own overhead.
//!
//! 72,000 steps (two hours at dt = 0.1 s) of `forced_nonlinear_six_dof` (linear coupled
//! 6-DOF, cubic springs, quadratic drag, harmonic forcing): per iteration one load call (a
//! cosine and a few 6x6 products), a 6x6 LU for Newton, a 6x6 product for the paper's
//! scheme. `load_only` times the 72,000 x (mean iterations) load calls alone.

use std::hint::black_box;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use spardyn_newmark::test_models::forced_nonlinear_six_dof;
use spardyn_newmark::{IterationScheme, NewmarkConfig, StructuralSystem};

const STEPS: u64 = 72_000;

fn config(iteration: IterationScheme) -> NewmarkConfig<6> {
    NewmarkConfig {
        time_step: 0.1,
        iteration,
        ..NewmarkConfig::default()
    }
}

fn steps(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("newmark_72000_steps");
    group.sample_size(20);
    group.throughput(Throughput::Elements(STEPS));
    for (name, iteration) in [
        ("newton", IterationScheme::Newton),
        ("paper", IterationScheme::Paper),
    ] {
        group.bench_function(name, |bencher| {
            bencher.iter_batched(
                || {
                    forced_nonlinear_six_dof()
                        .integrator(config(iteration))
                        .expect("valid problem")
                },
                |mut solver| {
                    let mut iterations = 0;
                    for _ in 0..STEPS {
                        iterations += solver.step().expect("converges").iterations;
                    }
                    black_box((solver.state().displacement, iterations))
                },
                BatchSize::LargeInput,
            );
        });
    }
    // The same number of load calls as Newton makes (its mean is 1.7 per step at the default
    // tolerance), along a fixed state: the part of a step that is not the integrator's.
    let mut solver = forced_nonlinear_six_dof()
        .integrator(config(IterationScheme::Newton))
        .expect("valid problem");
    let calls: usize = (0..STEPS)
        .map(|_| solver.step().expect("converges").iterations)
        .sum();
    let state = *solver.state();
    group.bench_function("load_only", |bencher| {
        let mut system = forced_nonlinear_six_dof().system;
        bencher.iter(|| {
            let mut sum = 0.0;
            for call in 0..calls {
                let time = black_box(call as f64 * 0.06);
                let load = system
                    .load(time, &state.displacement, &state.velocity)
                    .expect("infallible");
                sum += load.force[0];
            }
            black_box(sum)
        });
    });
    group.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
