//! The ensemble over members x threads: paper-A members (dt = 0.1 s, 120 s simulated each,
//! summary only) on a scoped rayon pool of 1 and 2 threads. The ratio of the 1-thread to the
//! 2-thread time at the same member count is the parallel speed-up (efficiency = speed-up / 2).
use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use spardyn_sim::ensemble::run_ensemble;
use spardyn_sim::parallel::Parallelism;
use spardyn_sim::reference::paper_a;

fn members(count: usize) -> Vec<Result<spardyn_sim::spec::CaseSpec, spardyn_sim::SimError>> {
    (0..count)
        .map(|i| {
            let mut spec = paper_a();
            spec.simulation.time_step = 0.1;
            spec.simulation.duration = 120.0;
            spec.simulation.ramp_duration = 40.0;
            spec.simulation.output_window = [60.0, 120.0];
            spec.waves.height = 3.0 + 4.0 * (i as f64) / (count as f64);
            Ok(spec)
        })
        .collect()
}

fn ensemble(criterion: &mut Criterion) {
    let mut group = criterion.benchmark_group("ensemble");
    group.sample_size(10);
    for count in [16, 64] {
        let specs = members(count);
        group.throughput(Throughput::Elements(count as u64));
        for threads in [1, 2] {
            group.bench_with_input(
                BenchmarkId::new(format!("{threads}_threads"), count),
                &specs,
                |bencher, specs| {
                    bencher.iter(|| {
                        let parallelism = Parallelism::with_threads(Some(threads));
                        black_box(
                            run_ensemble(specs, &parallelism, false)
                                .expect("runs")
                                .members
                                .len(),
                        )
                    });
                },
            );
        }
    }
    group.finish();
}

criterion_group!(benches, ensemble);
criterion_main!(benches);
