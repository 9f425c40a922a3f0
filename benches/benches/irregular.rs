//! Cost of the irregular sea: paper-A in the JONSWAP sea of `paper-jonswap`
//! (Hs = 7 m, Tp = 12.5 s, gamma = 3.3, 200 components, 914.4 m of water).
//!
//! `loads/*`: one `MorisonModel::loads` call (22 intervals, Wheeler) at a small offset pose, in the
//! irregular sea and, for scale, in the paper's regular wave. `elevation`: one surface
//! elevation (200 components). `run_3h`: the whole time-domain run of `paper-jonswap`, 112,000
//! steps of 0.1 s (400 s ramp plus three hours), summary only (target 1 s).

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector6;
use spardyn_body::Kinematics;
use spardyn_hydro::WaveField;
use spardyn_sim::model::Spar;
use spardyn_sim::reference::{paper_a, paper_jonswap};
use spardyn_sim::simulate::{Monitor, run};

fn loads(criterion: &mut Criterion) {
    let irregular = Spar::build(&paper_jonswap()).expect("valid case");
    let regular = Spar::build(&paper_a()).expect("valid case");
    let x = Vector6::new(5.0, 0.0, -0.5, 0.0, 0.03, 0.0);
    let v = Vector6::new(0.3, 0.0, 0.05, 0.0, 0.002, 0.0);
    let kinematics = Kinematics::new(&x);
    let mut group = criterion.benchmark_group("irregular");
    for (name, spar) in [
        ("loads/jonswap_200", &irregular),
        ("loads/regular", &regular),
    ] {
        group.bench_function(name, |b| {
            let mut t = 1000.0;
            b.iter(|| {
                t += 0.1;
                spar.morison
                    .loads(black_box(&spar.sea), 1.0, t, black_box(&x), &v, &kinematics)
            });
        });
    }
    group.bench_function("elevation", |b| {
        let mut t = 1000.0;
        b.iter(|| {
            t += 0.1;
            irregular.sea.elevation(black_box(1.0), 0.0, t)
        });
    });
    group.finish();
}

fn run_3h(criterion: &mut Criterion) {
    let spec = paper_jonswap();
    let spar = Spar::build(&spec).expect("valid case");
    let mut group = criterion.benchmark_group("irregular");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(30));
    group.bench_function("run_3h", |b| {
        b.iter(|| run(&spar, &spec.simulation, Monitor::default(), |_| {}).expect("runs"));
    });
    group.finish();
}

criterion_group!(benches, loads, run_3h);
criterion_main!(benches);
