use super::*;
use crate::InstructionSet;
use crate::geometry::{AxisNode, allocate_strips};
use crate::reference::{CG_ABOVE_KEEL, DENSITY, DIAMETER, DRAFT, PaperSpar, WATER_DEPTH};
use crate::waves::{AiryWave, FluidKinematics};
use approx::assert_relative_eq;
use nalgebra::Matrix6;
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

const AREA: f64 = PI * DIAMETER * DIAMETER / 4.0;
const Z_G: f64 = CG_ABOVE_KEEL - DRAFT;

/// A spatially uniform field: a flat surface at `elevation` and the same kinematics everywhere.
struct Uniform {
    elevation: f64,
    kinematics: FluidKinematics,
}

impl WaveField for Uniform {
    fn elevation(&self, _: f64, _: f64, _: f64) -> f64 {
        self.elevation
    }
    fn kinematics(&self, _: f64, _: f64, _: f64, _: f64) -> FluidKinematics {
        self.kinematics
    }
}

/// A wave seen only through the pointwise trait methods: the generic (unspecialised) path.
struct Pointwise<'a, W>(&'a W);

impl<W: WaveField> WaveField for Pointwise<'_, W> {
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.0.elevation(x, y, t)
    }
    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        self.0.kinematics(x, y, z, t)
    }
}

fn model(
    spar: &PaperSpar,
    strip_count: usize,
    stretching: Stretching,
    heave: HeaveAddedMass,
) -> MorisonModel {
    let options = MorisonOptions {
        strip_count,
        stretching,
        heave_added_mass: heave,
        axial_drag_coefficient: 0.0,
    };
    MorisonModel::new(&spar.hull, &spar.fluid, &options).unwrap()
}

fn at_rest<W: WaveField>(model: &MorisonModel, wave: &W, t: f64) -> Vector6<f64> {
    let x = Vector6::zeros();
    model.loads(wave, 1.0, t, &x, &x, &Kinematics::new(&x))
}

fn loads_at<W: WaveField>(
    model: &MorisonModel,
    wave: &W,
    t: f64,
    x: &Vector6<f64>,
    v: &Vector6<f64>,
) -> Vector6<f64> {
    model.loads(wave, 1.0, t, x, v, &Kinematics::new(x))
}

/// Closed-form surge force and pitch moment about the CG on the fixed upright cylinder,
/// inertia only, integrated from the keel to z = 0: with s = z + h,
/// `int_{h-d}^{h} cosh(k s) ds` and `int cosh(k s) (s - h - z_G) ds`.
fn closed_form_inertia(wave: &AiryWave, cm: f64, t: f64) -> (f64, f64) {
    let (k, h, d) = (wave.wavenumber(), WATER_DEPTH, DRAFT);
    let omega = wave.angular_frequency();
    let amplitude = cm * DENSITY * AREA * omega * omega * wave.amplitude() * (-omega * t).sin()
        / (k * h).sinh();
    let force = amplitude * ((k * h).sinh() - (k * (h - d)).sinh()) / k;
    let c = h + Z_G;
    let primitive = |s: f64| (s - c) * (k * s).sinh() / k - (k * s).cosh() / (k * k);
    let moment = amplitude * (primitive(h) - primitive(h - d));
    (force, moment)
}

#[test]
fn fixed_upright_cylinder_matches_the_closed_form_inertia_load() {
    let spar = PaperSpar::new(0.0, 2.0).unwrap();
    let model = model(&spar, 4000, Stretching::None, HeaveAddedMass::None);
    for t in [0.0, 1.0, 3.7, 9.0] {
        let q = at_rest(&model, &spar.wave, t);
        let (force, moment) = closed_form_inertia(&spar.wave, 2.0, t);
        let scale = closed_form_inertia(&spar.wave, 2.0, -12.5 / 4.0);
        // Midpoint error about 2.7 / N^2 relative (see the convergence test).
        assert_relative_eq!(q[0], force, epsilon = 1e-6 * scale.0.abs());
        assert_relative_eq!(q[4], moment, epsilon = 1e-6 * scale.1.abs());
        // Heave: the dynamic pressure on the keel,
        // p = rho g a cosh(k (h - d)) / cosh(k h) cos theta.
        let k = spar.wave.wavenumber();
        let keel_pressure =
            DENSITY * 9.81 * spar.wave.amplitude() * (k * (WATER_DEPTH - DRAFT)).cosh()
                / (k * WATER_DEPTH).cosh()
                * (-spar.wave.angular_frequency() * t).cos();
        assert_relative_eq!(
            q[2],
            keel_pressure * AREA,
            max_relative = 1e-12,
            epsilon = 1.0
        );
        for i in [1, 3, 5] {
            assert!(q[i].abs() < 1e-9 * scale.0.abs(), "{q}");
        }
    }
}

#[test]
fn keel_disc_inertia_adds_its_added_mass_times_the_vertical_acceleration() {
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    // Without stretching the keel sees the linear kinematics at z = -draft.
    let with = model(&spar, 40, Stretching::None, HeaveAddedMass::KeelDisk);
    let without = model(&spar, 40, Stretching::None, HeaveAddedMass::None);
    let lateral = model(&spar, 40, Stretching::None, HeaveAddedMass::Lateral);
    let t = 2.0;
    let keel = spar.wave.kinematics(0.0, 0.0, -DRAFT, t);
    let difference = at_rest(&with, &spar.wave, t) - at_rest(&without, &spar.wave, t);
    let expected = DENSITY * DIAMETER.powi(3) / 6.0 * keel.acceleration.z;
    assert_relative_eq!(difference[2], expected, max_relative = 1e-9);
    assert_eq!(
        at_rest(&with, &spar.wave, t),
        at_rest(&lateral, &spar.wave, t)
    );
}

#[test]
fn node_integration_converges_at_fourth_order() {
    let spar = PaperSpar::new(0.0, 2.0).unwrap();
    let t = 1.3;
    let (force, moment) = closed_form_inertia(&spar.wave, 2.0, t);
    let errors: Vec<(f64, f64)> = [10, 20, 40, 80, 160]
        .iter()
        .map(|&n| {
            let q = at_rest(
                &model(&spar, n, Stretching::None, HeaveAddedMass::None),
                &spar.wave,
                t,
            );
            (
                (q[0] - force).abs() / force.abs(),
                (q[4] - moment).abs() / moment.abs(),
            )
        })
        .collect();
    // Least-squares slope of log(error) against log(N).
    let slope = |pick: fn(&(f64, f64)) -> f64| {
        let points: Vec<(f64, f64)> = [10.0_f64, 20.0, 40.0, 80.0, 160.0]
            .iter()
            .zip(&errors)
            .map(|(n, e)| (n.ln(), pick(e).ln()))
            .collect();
        let mean_x = points.iter().map(|p| p.0).sum::<f64>() / 5.0;
        let mean_y = points.iter().map(|p| p.1).sum::<f64>() / 5.0;
        points
            .iter()
            .map(|p| (p.0 - mean_x) * (p.1 - mean_y))
            .sum::<f64>()
            / points.iter().map(|p| (p.0 - mean_x).powi(2)).sum::<f64>()
    };
    assert!(slope(|e| e.0) < -3.9, "surge errors {errors:?}");
    assert!(slope(|e| e.1) < -3.9, "pitch errors {errors:?}");
    // 20 intervals: 2e-5 in surge, 8e-5 in pitch (40 midpoint strips gave 8e-4 and 1.6e-3).
    assert!(errors[1].0 < 3e-5 && errors[1].1 < 1e-4, "{errors:?}");
}

fn current(velocity: Vector3<f64>) -> Uniform {
    Uniform {
        elevation: 0.0,
        kinematics: FluidKinematics {
            velocity,
            ..FluidKinematics::default()
        },
    }
}

#[test]
fn drag_in_a_uniform_current_on_the_wetted_length() {
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    let drag = 0.5 * DENSITY * 1.0 * DIAMETER;
    let (u, hull_velocity) = (2.0, 0.5);
    for stretching in [
        Stretching::Wheeler,
        Stretching::None,
        Stretching::Extrapolation,
    ] {
        let model = model(&spar, 40, stretching, HeaveAddedMass::KeelDisk);
        let flow = current(Vector3::new(u, 0.0, 0.3));
        let q = at_rest(&model, &flow, 0.0);
        assert_relative_eq!(q[0], drag * u * u * DRAFT, max_relative = 1e-12);
        assert_eq!(q[2], 0.0, "an axial current exerts no drag");
        // Relative velocity: the hull surging at 0.5 m/s.
        let x = Vector6::zeros();
        let v = Vector6::new(hull_velocity, 0.0, 0.0, 0.0, 0.0, 0.0);
        let q = loads_at(&model, &flow, 0.0, &x, &v);
        assert_relative_eq!(
            q[0],
            drag * (u - hull_velocity).powi(2) * DRAFT,
            max_relative = 1e-12
        );
        // Against the flow.
        let q = loads_at(&model, &current(Vector3::new(-u, 0.0, 0.0)), 0.0, &x, &x);
        assert_relative_eq!(q[0], -drag * u * u * DRAFT, max_relative = 1e-12);
    }
    // A pitch rate: a point at lambda above the CG moves at lambda omega along +X, so
    // F = int drag (U - lambda omega)^2 and M = int lambda drag (U - lambda omega)^2.
    let model = model(&spar, 2000, Stretching::Wheeler, HeaveAddedMass::KeelDisk);
    let omega = 0.01;
    let v = Vector6::new(0.0, 0.0, 0.0, 0.0, omega, 0.0);
    let q = loads_at(
        &model,
        &current(Vector3::new(u, 0.0, 0.0)),
        0.0,
        &Vector6::zeros(),
        &v,
    );
    let (a, b) = (-CG_ABOVE_KEEL, DRAFT - CG_ABOVE_KEEL);
    let force = |l: f64| -(u - l * omega).powi(3) / (3.0 * omega);
    let moment = |l: f64| {
        u * u * l * l / 2.0 - 2.0 * u * omega * l.powi(3) / 3.0 + omega * omega * l.powi(4) / 4.0
    };
    assert_relative_eq!(q[0], drag * (force(b) - force(a)), max_relative = 1e-6);
    assert_relative_eq!(q[4], drag * (moment(b) - moment(a)), max_relative = 1e-6);
}

#[test]
fn mirrored_heading_gives_the_mirrored_load() {
    // Reflecting X: surge, pitch and yaw change sign, so Q' = S Q for the pose S x.
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    let backward = AiryWave::new(7.0, 12.5, PI, WATER_DEPTH, 9.81).unwrap();
    let s = Matrix6::from_diagonal(&Vector6::new(-1.0, 1.0, 1.0, 1.0, -1.0, -1.0));
    let x = Vector6::new(3.0, -1.5, 0.4, 0.02, 0.05, -0.03);
    let v = Vector6::new(0.6, 0.2, -0.1, 0.004, -0.01, 0.002);
    for stretching in [
        Stretching::Wheeler,
        Stretching::None,
        Stretching::Extrapolation,
    ] {
        let model = model(&spar, 40, stretching, HeaveAddedMass::KeelDisk);
        for t in [0.0, 2.0, 7.1] {
            let q = loads_at(&model, &spar.wave, t, &x, &v);
            let mirrored = loads_at(&model, &backward, t, &(s * x), &(s * v));
            assert!(
                (mirrored - s * q).norm() < 1e-9 * q.norm(),
                "{q} {mirrored}"
            );
        }
    }
    // A quarter turn: a wave along +Y pushes a fixed hull in sway and rolls it the other way.
    let sideways = AiryWave::new(7.0, 12.5, FRAC_PI_2, WATER_DEPTH, 9.81).unwrap();
    let model = model(&spar, 40, Stretching::Wheeler, HeaveAddedMass::KeelDisk);
    let q = at_rest(&model, &spar.wave, 1.0);
    let turned = at_rest(&model, &sideways, 1.0);
    assert_relative_eq!(turned[1], q[0], max_relative = 1e-12);
    assert_relative_eq!(turned[3], -q[4], max_relative = 1e-12);
    assert_relative_eq!(turned[2], q[2], max_relative = 1e-12);
}

#[test]
fn stretching_heights() {
    let h = 100.0;
    for eta in [-2.0, 0.0, 3.0] {
        let wheeler = |z| Stretching::Wheeler.evaluation_height(z, eta, h);
        assert_relative_eq!(wheeler(eta), 0.0, epsilon = 1e-14);
        assert_relative_eq!(wheeler(-h), -h, epsilon = 1e-12);
        assert_relative_eq!(wheeler(0.5 * (eta - h)), -0.5 * h, epsilon = 1e-12);
    }
    assert_eq!(Stretching::None.evaluation_height(-3.0, 2.0, h), -3.0);
    assert_eq!(
        Stretching::Extrapolation.evaluation_height(-3.0, 2.0, h),
        -3.0
    );
    assert_eq!(
        Stretching::Extrapolation.evaluation_height(1.5, 2.0, h),
        0.0
    );
}

/// Independent Simpson integral of the surge inertia force on the fixed upright cylinder:
/// the linear kinematics at `map(z)` for z from the keel to `top`.
fn simpson_surge(wave: &AiryWave, t: f64, top: f64, map: impl Fn(f64) -> f64) -> f64 {
    let n = 20_000;
    let (a, b) = (-DRAFT, top);
    let width = (b - a) / n as f64;
    let f = |z: f64| 2.0 * DENSITY * AREA * wave.kinematics(0.0, 0.0, map(z), t).acceleration.x;
    let inner: f64 = (1..n)
        .map(|i| f(a + width * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(a) + f(b) + inner) * width / 3.0
}

#[test]
fn stretching_variants_agree_at_a_zero_crossing_and_differ_above_still_water() {
    let spar = PaperSpar::new(0.0, 2.0).unwrap();
    let period = spar.wave.period();
    let models = [
        Stretching::Wheeler,
        Stretching::None,
        Stretching::Extrapolation,
    ]
    .map(|s| model(&spar, 2000, s, HeaveAddedMass::KeelDisk));
    // theta = -omega t = -3 pi / 2: the surface crosses z = 0 at the spar.
    let t = 0.75 * period;
    assert!(spar.wave.elevation(0.0, 0.0, t).abs() < 1e-12);
    let reference = at_rest(&models[1], &spar.wave, t);
    for model in &models {
        assert!((at_rest(model, &spar.wave, t) - reference).norm() < 1e-9 * reference.norm());
    }
    // Crest side (theta = -pi/4, eta > 0) and trough side (theta = -3 pi / 4 + pi, eta < 0).
    let h = WATER_DEPTH;
    for theta in [FRAC_PI_4, PI - FRAC_PI_4] {
        let t = theta / spar.wave.angular_frequency();
        let eta = spar.wave.elevation(0.0, 0.0, t);
        let wheeler = simpson_surge(&spar.wave, t, eta, |z| (z - eta) * h / (h + eta));
        let extrapolated = simpson_surge(&spar.wave, t, eta, |z: f64| z.min(0.0));
        let linear = simpson_surge(&spar.wave, t, 0.0, |z| z);
        let loads = models.each_ref().map(|m| at_rest(m, &spar.wave, t)[0]);
        assert_relative_eq!(loads[0], wheeler, max_relative = 1e-6);
        assert_relative_eq!(loads[1], linear, max_relative = 1e-6);
        assert_relative_eq!(loads[2], extrapolated, max_relative = 1e-6);
        // Above z = 0 extrapolation adds the z = 0 value over the crest height.
        if eta > 0.0 {
            let added =
                2.0 * DENSITY * AREA * spar.wave.kinematics(0.0, 0.0, 0.0, t).acceleration.x * eta;
            assert_relative_eq!(loads[2] - loads[1], added, max_relative = 1e-3);
        }
        assert!(
            (loads[0] - loads[1]).abs() > 1e-3 * loads[1].abs(),
            "Wheeler must differ"
        );
    }
}

#[test]
fn column_wheeler_is_close_to_pointwise_wheeler_on_a_tilted_hull() {
    // The model stretches every strip with the elevation where the axis meets the surface;
    // the field definition uses the elevation above each point. Compare the surge force over a
    // wave period for the paper's spar pitched 0.04 rad (fine strips, inertia and drag).
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    let model = model(&spar, 2000, Stretching::Wheeler, HeaveAddedMass::KeelDisk);
    let x = Vector6::new(0.0, 0.0, 0.0, 0.0, 0.04, 0.0);
    let kinematics = Kinematics::new(&x);
    let e = kinematics.R.column(2).into_owned();
    let mut largest_difference: f64 = 0.0;
    let mut largest_force: f64 = 0.0;
    for step in 0..10 {
        let t = 1.25 * step as f64;
        let column = loads_at(&model, &spar.wave, t, &x, &Vector6::zeros())[0];
        let wetted = model.wetted_length(&spar.wave, 1.0, t, &x, &kinematics);
        let n = 2000;
        let dl = wetted / n as f64;
        let pointwise: f64 = (0..n)
            .map(|i| {
                let r = Vector3::new(0.0, 0.0, (i as f64 + 0.5) * dl - CG_ABOVE_KEEL);
                let p = kinematics.point(&r) + Vector3::new(0.0, 0.0, Z_G);
                let eta = spar.wave.elevation(p.x, p.y, t);
                let z = Stretching::Wheeler.evaluation_height(p.z, eta, WATER_DEPTH);
                let fluid = spar.wave.kinematics(p.x, p.y, z, t);
                let a = fluid.acceleration - e * fluid.acceleration.dot(&e);
                let u = fluid.velocity - e * fluid.velocity.dot(&e);
                (a * (2.0 * DENSITY * AREA) + u * (0.5 * DENSITY * DIAMETER * u.norm())).x * dl
            })
            .sum();
        largest_difference = largest_difference.max((column - pointwise).abs());
        largest_force = largest_force.max(column.abs());
    }
    let relative = largest_difference / largest_force;
    assert!(relative < 4e-3, "{relative}");
    assert!(
        relative > 1e-4,
        "the two definitions should differ on a tilted hull: {relative}"
    );
}

#[test]
fn tilted_hull_keel_pressure_acts_along_the_axis_through_the_jacobian() {
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    let model = model(&spar, 40, Stretching::Wheeler, HeaveAddedMass::KeelDisk);
    let p = 150.0; // p / rho, m^2/s^2
    let field = Uniform {
        elevation: 0.0,
        kinematics: FluidKinematics {
            dynamic_pressure: p,
            ..FluidKinematics::default()
        },
    };
    let x = Vector6::new(1.0, -2.0, 0.5, 0.05, 0.1, 0.3);
    let kinematics = Kinematics::new(&x);
    let q = model.loads(&field, 1.0, 0.0, &x, &Vector6::zeros(), &kinematics);
    let axis = kinematics.R.column(2).into_owned();
    let keel = Vector3::new(0.0, 0.0, -CG_ABOVE_KEEL);
    let expected = kinematics.generalized_force(&keel, &(axis * (DENSITY * p * AREA)));
    assert!(
        (q - expected).norm() < 1e-9 * expected.norm(),
        "{q} vs {expected}"
    );
    // The force tilts with the hull; its line of action passes through the CG.
    assert!(q[0] > 0.0 && q[2] > 0.0);
    assert!(q.fixed_rows::<3>(3).norm() < 1e-9 * q.norm());
}

#[test]
fn tilted_hull_in_a_uniform_acceleration() {
    // Inertia normal to the axis over the wetted length (to z = 0) plus the keel disc's axial
    // term, against the closed forms: f = Cm rho A a_n per length, int lambda over the length.
    let spar = PaperSpar::new(0.0, 2.0).unwrap();
    let model = model(&spar, 40, Stretching::Wheeler, HeaveAddedMass::KeelDisk);
    let acceleration = Vector3::new(0.3, -0.1, 0.2);
    let field = Uniform {
        elevation: 0.0,
        kinematics: FluidKinematics {
            acceleration,
            ..FluidKinematics::default()
        },
    };
    let x = Vector6::new(0.0, 0.0, -1.0, -0.04, 0.08, 0.5);
    let kinematics = Kinematics::new(&x);
    let q = model.loads(&field, 0.5, 0.0, &x, &Vector6::zeros(), &kinematics);
    let e = kinematics.R.column(2).into_owned();
    let ramped = acceleration * 0.5;
    let normal = ramped - e * ramped.dot(&e);
    let cg_z = Z_G + x[2];
    let wetted = -cg_z / e.z; // from the CG up to z = 0
    let length = wetted + CG_ABOVE_KEEL;
    let lever_integral = (wetted * wetted - CG_ABOVE_KEEL * CG_ABOVE_KEEL) / 2.0;
    let strips = normal * (2.0 * DENSITY * AREA);
    let keel = e * (DENSITY * DIAMETER.powi(3) / 6.0 * ramped.dot(&e));
    let force = strips * length + keel;
    let lever_force = strips * lever_integral - keel * CG_ABOVE_KEEL;
    for i in 0..3 {
        assert_relative_eq!(q[i], force[i], max_relative = 1e-10);
        let rotation = kinematics.dR[i].column(2).dot(&lever_force);
        assert_relative_eq!(q[3 + i], rotation, max_relative = 1e-9);
    }
    assert_relative_eq!(
        model.wetted_length(&field, 1.0, 0.0, &x, &kinematics),
        length,
        max_relative = 1e-12
    );
}

#[test]
fn uniform_pressure_on_steps_and_tapers_sums_to_the_waterline_section() {
    // A closed body in a uniform pressure feels no net force; cut at the waterline it feels
    // p times the cross-section there (keel, step, taper and top faces all included).
    let hull = Hull::new(
        vec![
            Section::cylinder(30.0, 20.0, 1.0, 2.0),
            Section {
                length: 20.0,
                bottom_diameter: 24.0,
                top_diameter: 12.0,
                drag_coefficient: 1.0,
                inertia_coefficient: 1.5,
            },
            Section::cylinder(25.0, 9.0, 1.0, 2.0),
        ],
        40.0,
        25.0,
    )
    .unwrap();
    let fluid = Fluid::new(1000.0, 9.81, 200.0).unwrap();
    let model = MorisonModel::new(
        &hull,
        &fluid,
        &MorisonOptions {
            strip_count: 17,
            ..MorisonOptions::default()
        },
    )
    .unwrap();
    let p = 10.0;
    let x = Vector6::zeros();
    let kinematics = Kinematics::new(&x);
    let field = |elevation| Uniform {
        elevation,
        kinematics: FluidKinematics {
            dynamic_pressure: p,
            ..FluidKinematics::default()
        },
    };
    for (elevation, waterline_diameter) in [
        (0.0, 18.0),
        (-15.0, 20.0),
        (3.0, 16.2),
        (15.0, 9.0),
        (100.0, 0.0),
    ] {
        let q = model.loads(&field(elevation), 1.0, 0.0, &x, &x, &kinematics);
        let expected = 1000.0 * p * circle_area(waterline_diameter);
        assert_relative_eq!(
            q[2],
            expected,
            epsilon = 1e-9 * 1000.0 * p * circle_area(24.0)
        );
        assert!(q[0].abs() + q[1].abs() + q.fixed_rows::<3>(3).norm() < 1e-9);
    }
}

#[test]
fn waterline_of_a_tilted_hull_lies_on_the_surface() {
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    let steep = AiryWave::new(20.0, 9.0, 0.3, WATER_DEPTH, 9.81).unwrap();
    let model = model(&spar, 40, Stretching::Wheeler, HeaveAddedMass::KeelDisk);
    for (x, t) in [
        (Vector6::new(2.0, 1.0, -0.5, 0.1, -0.15, 0.4), 1.0),
        (Vector6::new(-4.0, 0.0, 1.5, 0.0, 0.2, 0.0), 3.3),
        (Vector6::zeros(), 5.0),
    ] {
        let kinematics = Kinematics::new(&x);
        let line = model.waterline(&steep, 1.0, t, &x, &kinematics.R.column(2).into_owned());
        let r = Vector3::new(0.0, 0.0, line.height_above_keel - CG_ABOVE_KEEL);
        let p = kinematics.point(&r) + Vector3::new(0.0, 0.0, Z_G);
        let eta = steep.elevation(p.x, p.y, t);
        assert!((p.z - eta).abs() < 1e-9, "gap {}", p.z - eta);
        assert!((line.elevation - eta).abs() < 1e-9);
        assert_eq!(
            model.wetted_length(&steep, 1.0, t, &x, &kinematics),
            line.height_above_keel
        );
        // The waterline the loads were integrated to is this one, bit for bit, with either
        // stretching that follows the surface, and the loads are `loads`'; without stretching
        // the loads stop at z = 0 and give none.
        let v = Vector6::new(0.3, -0.2, 0.1, 0.01, -0.02, 0.03);
        for stretching in [
            Stretching::Wheeler,
            Stretching::Extrapolation,
            Stretching::None,
        ] {
            let model = MorisonModel {
                stretching,
                ..model.clone()
            };
            let (q, integrated) = model.loads_and_waterline(&steep, 1.0, t, &x, &v, &kinematics);
            assert_eq!(q, model.loads(&steep, 1.0, t, &x, &v, &kinematics));
            let expected = (stretching != Stretching::None).then_some(line);
            assert_eq!(integrated, expected, "{stretching:?}");
            if stretching == Stretching::None {
                // Integrated to the axis' crossing of z = 0 instead.
                let wetted = model.wetted_length(&steep, 1.0, t, &x, &kinematics);
                let zero = kinematics.point(&Vector3::new(0.0, 0.0, wetted - CG_ABOVE_KEEL));
                assert!((zero.z + Z_G).abs() < 1e-9, "{}", zero.z + Z_G);
            }
        }
    }
}

#[test]
fn a_trough_below_the_seabed_wets_nothing() {
    // A sea whose trough goes below the seabed (an irregular sea's amplitudes may add up past
    // the depth): nothing is wetted below the trough (no stretching integrates to z = 0
    // whatever the surface), and the Wheeler map stays finite for a trough just above the keel.
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    let x = Vector6::zeros();
    let flow = FluidKinematics {
        velocity: Vector3::new(1.0, 0.0, 0.5),
        acceleration: Vector3::new(0.3, 0.0, 0.1),
        dynamic_pressure: 5.0,
    };
    let trough = |elevation| Uniform {
        elevation,
        kinematics: flow,
    };
    for stretching in [
        Stretching::Wheeler,
        Stretching::None,
        Stretching::Extrapolation,
    ] {
        let m = model(&spar, 40, stretching, HeaveAddedMass::KeelDisk);
        let below = loads_at(&m, &trough(-1.5 * WATER_DEPTH), 1.0, &x, &x);
        if stretching == Stretching::None {
            assert!(below.iter().all(|q| q.is_finite()), "{below}");
        } else {
            assert_eq!(below, Vector6::zeros(), "{stretching:?}");
        }
        let low = loads_at(&m, &trough(0.99 * -DRAFT), 1.0, &x, &x);
        assert!(
            low.iter().all(|q| q.is_finite()) && low[0] != 0.0,
            "{stretching:?}: {low}"
        );
    }
}

#[test]
fn degenerate_poses_give_finite_loads() {
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    let model = model(&spar, 40, Stretching::Wheeler, HeaveAddedMass::KeelDisk);
    let v = Vector6::new(1.0, 0.0, 0.5, 0.01, 0.02, 0.0);
    // Lifted out of the water: nothing.
    let lifted = Vector6::new(0.0, 0.0, 300.0, 0.0, 0.0, 0.0);
    assert_eq!(
        loads_at(&model, &spar.wave, 1.0, &lifted, &v),
        Vector6::zeros()
    );
    // Pushed under: the top face's pressure joins in; capsized and lying flat: finite.
    for x in [
        Vector6::new(0.0, 0.0, -40.0, 0.0, 0.0, 0.0),
        Vector6::new(0.0, 0.0, 0.0, 0.0, PI, 0.0),
        Vector6::new(0.0, 0.0, 0.0, FRAC_PI_2, 0.0, 0.0),
    ] {
        for stretching in [
            Stretching::Wheeler,
            Stretching::None,
            Stretching::Extrapolation,
        ] {
            let m = self::model(&spar, 40, stretching, HeaveAddedMass::KeelDisk);
            let q = loads_at(&m, &spar.wave, 1.0, &x, &v);
            assert!(q.iter().all(|q| q.is_finite()), "{x}: {q}");
        }
    }
    let submerged = Vector6::new(0.0, 0.0, -40.0, 0.0, 0.0, 0.0);
    let kinematics = Kinematics::new(&submerged);
    assert_eq!(
        model.wetted_length(&spar.wave, 1.0, 1.0, &submerged, &kinematics),
        spar.hull.height()
    );
}

#[test]
fn ramp_scales_every_wave_term() {
    let spar = PaperSpar::new(0.0, 2.0).unwrap();
    let model = model(&spar, 40, Stretching::None, HeaveAddedMass::KeelDisk);
    let x = Vector6::zeros();
    let kinematics = Kinematics::new(&x);
    let full = model.loads(&spar.wave, 1.0, 2.0, &x, &x, &kinematics);
    let half = model.loads(&spar.wave, 0.5, 2.0, &x, &x, &kinematics);
    assert!((half - full * 0.5).norm() < 1e-12 * full.norm());
    assert_eq!(
        model.loads(&spar.wave, 0.0, 2.0, &x, &x, &kinematics),
        Vector6::zeros()
    );
}

#[test]
fn intervals_are_shared_in_proportion_to_length_and_even() {
    assert_eq!(section_intervals(&[216.4], 40), vec![40]);
    assert_eq!(section_intervals(&[216.4], 13), vec![14]);
    assert_eq!(section_intervals(&[10.0, 1.0, 30.0], 8), vec![2, 2, 6]);
    assert_eq!(allocate_strips(&[216.4], 40), vec![40]);
    assert_eq!(allocate_strips(&[10.0, 1.0, 30.0], 8), vec![2, 1, 5]);
    assert_eq!(allocate_strips(&[1.0, 1.0, 100.0], 3), vec![1, 1, 1]);
    assert_eq!(
        allocate_strips(&[3.0, 3.0, 3.0], 10).iter().sum::<usize>(),
        10
    );
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    // Too few for the sections, and a runaway count: an error, not an allocation that aborts
    // the process.
    for (strip_count, expected) in [
        (
            0,
            HydroError::TooFewStrips {
                strip_count: 0,
                sections: 1,
            },
        ),
        (
            1_000_000_000,
            HydroError::TooManyStrips {
                strip_count: 1_000_000_000,
                maximum: MAXIMUM_STRIPS,
            },
        ),
    ] {
        let options = MorisonOptions {
            strip_count,
            ..MorisonOptions::default()
        };
        let error = MorisonModel::new(&spar.hull, &spar.fluid, &options);
        assert_eq!(error, Err(expected));
    }
    let shallow = Fluid::new(1025.0, 9.81, 150.0).unwrap();
    let error = MorisonModel::new(&spar.hull, &shallow, &MorisonOptions::default());
    assert_eq!(
        error,
        Err(HydroError::KeelBelowSeabed {
            draft: DRAFT,
            water_depth: 150.0
        })
    );
}

/// The loads summed node by node with spardyn-body's Jacobian, without the axis shortcuts:
/// `Q = sum J(r)^T f(r)` at each of [`Hull::nodes`] (its weight times the loads per metre) and
/// at the keel, steps and top, with the wetted length from the model and the wave pointwise,
/// multiplied by `ramp`.
fn jacobian_sum(
    hull: &Hull,
    model: &MorisonModel,
    wave: &AiryWave,
    ramp: f64,
    t: f64,
    x: &Vector6<f64>,
    v: &Vector6<f64>,
) -> Vector6<f64> {
    let (rho, depth, cg) = (DENSITY, WATER_DEPTH, hull.cg_above_keel());
    let kinematics = Kinematics::new(x);
    let e = kinematics.R.column(2).into_owned();
    let line = model.waterline(wave, ramp, t, x, &kinematics.R.column(2).into_owned());
    let wetted = model.wetted_length(wave, ramp, t, x, &kinematics);
    let eta = if model.stretching() == Stretching::None {
        0.0
    } else {
        line.elevation
    };
    let at = |height: f64| Vector3::new(0.0, 0.0, height - cg);
    let fluid_at = |r: &Vector3<f64>| {
        let p = kinematics.point(r) + Vector3::new(0.0, 0.0, hull.cg_elevation());
        let z = model.stretching().evaluation_height(p.z, eta, depth);
        let fluid = wave.kinematics(p.x, p.y, z, t);
        FluidKinematics {
            velocity: fluid.velocity * ramp,
            acceleration: fluid.acceleration * ramp,
            dynamic_pressure: fluid.dynamic_pressure * ramp,
        }
    };
    let axial = |height: f64, force_per_pressure: f64| {
        let r = at(height);
        kinematics.generalized_force(
            &r,
            &(e * (rho * force_per_pressure * fluid_at(&r).dynamic_pressure)),
        )
    };
    let mut q = Vector6::zeros();
    let mut area_below = 0.0;
    for (section, &bottom) in hull.sections().iter().zip(hull.section_bottoms()) {
        if bottom >= wetted {
            break;
        }
        // The step (or the keel face) at the section's lower end.
        q += axial(bottom, circle_area(section.bottom_diameter) - area_below);
        area_below = circle_area(section.top_diameter);
    }
    for AxisNode {
        height,
        weight,
        diameter: d,
        section,
    } in hull.nodes(model.strip_count(), wetted)
    {
        let r = at(height);
        let fluid = fluid_at(&r);
        let relative = fluid.velocity - kinematics.point_velocity(&r, v);
        let relative_n = relative - e * relative.dot(&e);
        let acceleration_n = fluid.acceleration - e * fluid.acceleration.dot(&e);
        let f = acceleration_n * (section.inertia_coefficient * rho * circle_area(d))
            + relative_n * (0.5 * rho * section.drag_coefficient * d * relative_n.norm());
        // dA/dzeta = pi D dD/dzeta / 2 on a taper.
        let slope = (section.top_diameter - section.bottom_diameter) / section.length;
        let taper = e * (rho * fluid.dynamic_pressure * PI * d * slope / 2.0);
        q += kinematics.generalized_force(&r, &((f + taper) * weight));
    }
    if wetted >= hull.height() {
        q += axial(hull.height(), -area_below);
    }
    let keel = at(0.0);
    let inertia =
        e * (rho * hull.keel_diameter().powi(3) / 6.0 * fluid_at(&keel).acceleration.dot(&e));
    q + kinematics.generalized_force(&keel, &inertia)
}

/// `loads` against the node-by-node Jacobian sum, on both hulls, every stretching, a heading
/// off the axes and three poses, with the wave ramped (0.8), in every build the processor has:
/// the axis shortcuts, the vectorized nodes, the lane sums and the line's evaluation change
/// the rounding only, and the AVX2 and AVX-512 builds give the same bits.
#[test]
fn loads_match_the_node_by_node_jacobian_sum() {
    let poses = [
        (
            Vector6::new(5.0, 0.0, -0.5, 0.0, 0.03, 0.0),
            Vector6::new(0.3, 0.0, 0.05, 0.0, 0.002, 0.0),
            3.1,
        ),
        (
            Vector6::new(-3.0, 2.0, 1.5, 0.04, -0.06, 0.2),
            Vector6::new(-0.5, 0.8, -0.2, 0.01, -0.02, 0.005),
            47.3,
        ),
        (
            Vector6::new(12.0, -7.0, -9.0, -0.12, 0.1, -0.4),
            Vector6::new(1.5, -1.0, 0.6, -0.03, 0.04, 0.02),
            1000.9,
        ),
        // The top under water: every section wholly wetted, the top pressed down.
        (
            Vector6::new(1.0, 0.5, -40.0, 0.01, 0.02, 0.0),
            Vector6::new(0.2, 0.1, -0.1, 0.0, 0.003, 0.0),
            21.7,
        ),
    ];
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    for (hull, height) in [(spar.hull.clone(), 7.0), (stepped_hull(), 16.0)] {
        let wave = AiryWave::new(height, 12.5, 2.5, WATER_DEPTH, 9.81).unwrap();
        for stretching in [
            Stretching::Wheeler,
            Stretching::None,
            Stretching::Extrapolation,
        ] {
            let options = MorisonOptions {
                strip_count: 40,
                stretching,
                heave_added_mass: HeaveAddedMass::KeelDisk,
                axial_drag_coefficient: 0.0,
            };
            let model = MorisonModel::new(&hull, &spar.fluid, &options).unwrap();
            for (x, v, t) in &poses {
                let reference = jacobian_sum(&hull, &model, &wave, 0.8, *t, x, v);
                let builds = InstructionSet::ALL
                    .map(|isa| isa.run(|| model.loads(&wave, 0.8, *t, x, v, &Kinematics::new(x))));
                for q in builds.iter().flatten() {
                    for part in [0, 3] {
                        let (q, reference) =
                            (q.fixed_rows::<3>(part), reference.fixed_rows::<3>(part));
                        assert!(
                            (q - reference).norm() <= 1e-12 * reference.norm(),
                            "{stretching:?} t {t}: {q} vs {reference}"
                        );
                    }
                }
                // The vector builds sum the same blocks of nodes in the same order.
                if let [_, Some(avx2), Some(avx512)] = builds {
                    assert_eq!(avx2, avx512, "{stretching:?} t {t}");
                }
            }
        }
    }
}

/// A stepped and tapered hull of about the paper spar's size, with per-section coefficients.
fn stepped_hull() -> Hull {
    Hull::new(
        vec![
            Section::cylinder(60.0, 44.0, 1.2, 2.0),
            Section {
                length: 40.0,
                bottom_diameter: 40.0,
                top_diameter: 30.0,
                drag_coefficient: 0.9,
                inertia_coefficient: 1.8,
            },
            Section::cylinder(90.0, 30.0, 0.7, 1.5),
            Section {
                length: 30.0,
                bottom_diameter: 30.0,
                top_diameter: 36.0,
                drag_coefficient: 1.0,
                inertia_coefficient: 2.0,
            },
        ],
        185.0,
        85.0,
    )
    .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn loads_equal_the_node_by_node_jacobian_sum_and_the_generic_path(
        pose in prop::array::uniform6(-1.0f64..1.0),
        rates in prop::array::uniform6(-1.0f64..1.0),
        t in 0.0f64..12.5,
        heading in -PI..PI,
        which in 0usize..3,
        stepped in proptest::bool::ANY,
    ) {
        let spar = PaperSpar::new(1.0, 2.0).unwrap();
        let hull = if stepped { stepped_hull() } else { spar.hull.clone() };
        // A steep wave, so that the surface sweeps through the steps and tapers near the top.
        let wave = AiryWave::new(16.0, 12.5, heading, WATER_DEPTH, 9.81).unwrap();
        let stretching = [Stretching::Wheeler, Stretching::None, Stretching::Extrapolation][which];
        let options = MorisonOptions {
            strip_count: 40,
            stretching,
            heave_added_mass: HeaveAddedMass::KeelDisk,
            axial_drag_coefficient: 0.0,
        };
        let model = MorisonModel::new(&hull, &spar.fluid, &options).unwrap();
        // Offsets up to 10 m (heave 12 m) and 0.15 rad, velocities up to 2 m/s and 0.05 rad/s.
        let x = Vector6::from_row_slice(&pose)
            .component_mul(&Vector6::new(10.0, 10.0, 12.0, 0.15, 0.15, 0.15));
        let v = Vector6::from_row_slice(&rates)
            .component_mul(&Vector6::new(2.0, 2.0, 1.0, 0.05, 0.05, 0.05));
        let q = loads_at(&model, &wave, t, &x, &v);
        let reference = jacobian_sum(&hull, &model, &wave, 1.0, t, &x, &v);
        prop_assert!((q - reference).norm() <= 1e-9 * reference.norm(), "{} vs {}", q, reference);
        let generic = loads_at(&model, &Pointwise(&wave), t, &x, &v);
        prop_assert!((q - generic).norm() <= 1e-11 * generic.norm(), "{} vs {}", q, generic);
    }
}

/// A wave that writes non-finite scratch past the points it samples, as the trait allows
/// (`WaveField::sample_line`: up to `LANES - 1` entries after the last).
struct ScratchWriting<'a>(&'a AiryWave);

impl WaveField for ScratchWriting<'_> {
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.0.elevation(x, y, t)
    }
    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        self.0.kinematics(x, y, z, t)
    }
    fn sample_line(
        &self,
        start: &Vector3<f64>,
        step: &Vector3<f64>,
        points: std::ops::Range<usize>,
        t: f64,
        pressure: Pressure,
        out: &mut LineKinematics,
    ) {
        let end = points.end;
        self.0.sample_line(start, step, points, t, pressure, out);
        let garbage = FluidKinematics {
            velocity: Vector3::repeat(f64::INFINITY),
            acceleration: Vector3::repeat(f64::NAN),
            dynamic_pressure: f64::NAN,
        };
        for i in end..end + LANES - 1 {
            out.set(i, &garbage, Pressure::Needed);
        }
    }
}

#[test]
fn the_padding_of_the_last_block_adds_nothing_whatever_the_wave_left_there() {
    // 22 intervals: 23 nodes in three blocks of eight, the last one padded with one node of
    // weight zero; on the stepped hull every section has a padded block.
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    let x = Vector6::new(5.0, 0.0, -0.5, 0.0, 0.03, 0.0);
    let v = Vector6::new(0.3, 0.0, 0.05, 0.0, 0.002, 0.0);
    for hull in [spar.hull.clone(), stepped_hull()] {
        let model = MorisonModel::new(&hull, &spar.fluid, &MorisonOptions::default()).unwrap();
        let kinematics = Kinematics::new(&x);
        let clean = model.loads(&spar.wave, 1.0, 3.1, &x, &v, &kinematics);
        let padded = model.loads(&ScratchWriting(&spar.wave), 1.0, 3.1, &x, &v, &kinematics);
        assert!(clean.iter().all(|q| q.is_finite()));
        assert_eq!(clean, padded);
    }
}

fn tapered_model(
    heave: HeaveAddedMass,
    axial_drag_coefficient: f64,
) -> (Hull, Fluid, MorisonModel) {
    let hull = crate::reference::tapered_hull();
    let fluid = Fluid::new(1025.0, 9.80665, 320.0).unwrap();
    let options = MorisonOptions {
        heave_added_mass: heave,
        axial_drag_coefficient,
        ..MorisonOptions::default()
    };
    let model = MorisonModel::new(&hull, &fluid, &options).unwrap();
    (hull, fluid, model)
}

#[test]
fn axial_drag_on_the_keel_and_the_taper_opposes_a_heave_velocity() {
    // Still water (ramp 0), the upright hull rising at 0.5 m/s: only the ends' axial drag acts,
    // -0.5 rho Cd_ax (A_keel + A_taper) |v| v with A_keel = pi 4.7^2, A_taper =
    // pi (4.7^2 - 3.25^2); along the axis, so no moment.
    let (_, _, model) = tapered_model(HeaveAddedMass::KeelDisk, 4.8);
    let x = Vector6::zeros();
    for v3 in [0.5, -0.3] {
        let v = Vector6::new(0.0, 0.0, v3, 0.0, 0.0, 0.0);
        let q = model.loads(
            &current(Vector3::zeros()),
            0.0,
            0.0,
            &x,
            &v,
            &Kinematics::new(&x),
        );
        let area = PI * (2.0 * 4.7 * 4.7 - 3.25 * 3.25);
        assert_relative_eq!(
            q[2],
            -0.5 * 1025.0 * 4.8 * area * v3.abs() * v3,
            max_relative = 1e-13
        );
        assert!(
            q.fixed_rows::<2>(0).amax() < 1e-9 && q.fixed_rows::<3>(3).amax() < 1e-6,
            "{q}"
        );
    }
    // Without the coefficient (the default) there is none.
    let (_, _, plain) = tapered_model(HeaveAddedMass::KeelDisk, 0.0);
    let v = Vector6::new(0.0, 0.0, 0.5, 0.0, 0.0, 0.0);
    let q = plain.loads(
        &current(Vector3::zeros()),
        0.0,
        0.0,
        &x,
        &v,
        &Kinematics::new(&x),
    );
    assert_eq!(q[2], 0.0);
}

#[test]
fn axial_drag_follows_the_water_relative_to_the_tilted_axis() {
    // A vertical current w_0 on a hull pitched by theta: the axial relative velocity is
    // w_0 cos theta, the axial drag c |w| w along the axis e = (sin theta, 0, cos theta).
    let (_, _, model) = tapered_model(HeaveAddedMass::KeelDisk, 1.0);
    let (_, _, none) = tapered_model(HeaveAddedMass::KeelDisk, 0.0);
    let theta: f64 = 0.05;
    let x = Vector6::new(0.0, 0.0, 0.0, 0.0, theta, 0.0);
    let still = Vector6::zeros();
    let w0 = 0.8;
    let field = current(Vector3::new(0.0, 0.0, w0));
    let kinematics = Kinematics::new(&x);
    let axial = model.loads(&field, 1.0, 0.0, &x, &still, &kinematics)
        - none.loads(&field, 1.0, 0.0, &x, &still, &kinematics);
    let c = 0.5 * 1025.0 * PI * (2.0 * 4.7 * 4.7 - 3.25 * 3.25);
    let w = w0 * theta.cos();
    assert_relative_eq!(axial[0], c * w * w * theta.sin(), max_relative = 1e-12);
    assert_relative_eq!(axial[2], c * w * w * theta.cos(), max_relative = 1e-12);
}

#[test]
fn the_ends_axial_inertia_is_their_added_mass_times_the_axial_acceleration() {
    // A uniform vertical acceleration without pressure: the strips see no normal acceleration
    // and the ends carry m_a a_z each, together A33 of the same model (`added_mass`).
    let accelerated = Uniform {
        elevation: 0.0,
        kinematics: FluidKinematics {
            acceleration: Vector3::new(0.0, 0.0, 0.7),
            ..FluidKinematics::default()
        },
    };
    for heave in [
        HeaveAddedMass::Ends(1.0),
        HeaveAddedMass::Ends(0.3),
        HeaveAddedMass::KeelDisk,
    ] {
        let (hull, fluid, model) = tapered_model(heave, 0.0);
        let q = at_rest(&model, &accelerated, 0.0);
        let a33 = crate::mass::added_mass(&hull, &fluid, heave)[(2, 2)];
        assert_relative_eq!(q[2], 0.7 * a33, max_relative = 1e-13);
    }
    // Ca_ax = 1: rho (2/3) pi (2 x 4.7^3 - 3.25^3) 0.7.
    let (_, _, model) = tapered_model(HeaveAddedMass::Ends(1.0), 0.0);
    let q = at_rest(&model, &accelerated, 0.0);
    let want = 1025.0 * 2.0 / 3.0 * PI * (2.0 * 4.7_f64.powi(3) - 3.25_f64.powi(3)) * 0.7;
    assert_relative_eq!(q[2], want, max_relative = 1e-13);
}

#[test]
fn ends_with_two_over_pi_on_a_cylinder_are_the_keel_disc_bit_for_bit_in_a_wave() {
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    let disc = model(&spar, 22, Stretching::Wheeler, HeaveAddedMass::KeelDisk);
    let ends = model(
        &spar,
        22,
        Stretching::Wheeler,
        HeaveAddedMass::Ends(std::f64::consts::FRAC_2_PI),
    );
    for t in [0.0, 3.1, 7.7] {
        let (a, b) = (at_rest(&disc, &spar.wave, t), at_rest(&ends, &spar.wave, t));
        assert_relative_eq!(a, b, max_relative = 1e-14);
    }
}

#[test]
fn negative_or_non_finite_axial_coefficients_are_named() {
    let spar = PaperSpar::new(1.0, 2.0).unwrap();
    for (options, field) in [
        (
            MorisonOptions {
                axial_drag_coefficient: -1.0,
                ..MorisonOptions::default()
            },
            "axial_drag_coefficient",
        ),
        (
            MorisonOptions {
                heave_added_mass: HeaveAddedMass::Ends(f64::NAN),
                ..MorisonOptions::default()
            },
            "axial_added_mass_coefficient",
        ),
    ] {
        assert!(matches!(
            MorisonModel::new(&spar.hull, &spar.fluid, &options),
            Err(HydroError::BelowMinimum { field: f, .. }) if f == field
        ));
    }
}
