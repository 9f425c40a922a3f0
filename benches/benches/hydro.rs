//! Cost of one `MorisonModel::loads` call on the paper's spar (D = 40.52 m, 216.4 m long,
//! draft 198.14 m, CG 92.4 m above the keel, Cd = 1, Cm = 2) in the 7 m, 12.5 s wave over
//! 914.4 m of water, at a small offset pose (surge 5 m, heave -0.5 m, pitch 0.03 rad) moving
//! slowly.
//!
//! `strips/N`: the regular wave's recurrence along the nodes, Wheeler stretching, N Simpson
//! intervals (N + 1 nodes). `stretching/*`: 22 intervals (the paper's cases), each stretching.
//! `upright`: the hull at rest (the waterline needs
//! one elevation). `pointwise`: the same wave through the trait's per-point default, to show what
//! the recurrence buys.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector6;
use spardyn_body::Kinematics;
use spardyn_hydro::reference::PaperSpar;
use spardyn_hydro::{
    AiryWave, FluidKinematics, MorisonModel, MorisonOptions, Stretching, WaveField,
};

/// The regular wave seen only through the trait's pointwise methods.
struct Pointwise<'a>(&'a AiryWave);

impl WaveField for Pointwise<'_> {
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.0.elevation(x, y, t)
    }
    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        self.0.kinematics(x, y, z, t)
    }
}

fn model(spar: &PaperSpar, strip_count: usize, stretching: Stretching) -> MorisonModel {
    let options = MorisonOptions {
        strip_count,
        stretching,
        ..MorisonOptions::default()
    };
    MorisonModel::new(&spar.hull, &spar.fluid, &options).expect("valid model")
}

fn loads(criterion: &mut Criterion) {
    let spar = PaperSpar::new(1.0, 2.0).expect("the paper's data are valid");
    let x = Vector6::new(5.0, 0.0, -0.5, 0.0, 0.03, 0.0);
    let v = Vector6::new(0.3, 0.0, 0.05, 0.0, 0.002, 0.0);
    let kinematics = Kinematics::new(&x);
    let t = 3.1;
    let mut group = criterion.benchmark_group("morison_loads");
    for strip_count in [22, 40, 80] {
        let model = model(&spar, strip_count, Stretching::Wheeler);
        group.bench_function(format!("strips/{strip_count}"), |b| {
            b.iter(|| {
                model.loads(
                    black_box(&spar.wave),
                    1.0,
                    black_box(t),
                    black_box(&x),
                    black_box(&v),
                    &kinematics,
                )
            });
        });
    }
    for (name, stretching) in [
        ("wheeler", Stretching::Wheeler),
        ("none", Stretching::None),
        ("extrapolation", Stretching::Extrapolation),
    ] {
        let model = model(&spar, 22, stretching);
        group.bench_function(format!("stretching/{name}"), |b| {
            b.iter(|| {
                model.loads(
                    black_box(&spar.wave),
                    1.0,
                    black_box(t),
                    black_box(&x),
                    black_box(&v),
                    &kinematics,
                )
            });
        });
    }
    let model = model(&spar, 22, Stretching::Wheeler);
    let rest = Vector6::zeros();
    let upright = Kinematics::new(&rest);
    group.bench_function("upright", |b| {
        b.iter(|| {
            model.loads(
                black_box(&spar.wave),
                1.0,
                black_box(t),
                black_box(&rest),
                black_box(&rest),
                &upright,
            )
        });
    });
    let pointwise = Pointwise(&spar.wave);
    group.bench_function("pointwise", |b| {
        b.iter(|| {
            model.loads(
                black_box(&pointwise),
                1.0,
                black_box(t),
                black_box(&x),
                black_box(&v),
                &kinematics,
            )
        });
    });
    group.finish();
}

criterion_group!(benches, loads);
criterion_main!(benches);
