//! The linear case: no drag, a small wave, no stretching. The time-domain run's steady state
//! must be the frequency-domain solution of the same 6x6 system about the equilibrium,
//!
//! ```text
//! (K - omega^2 M + i omega C) X = F,     x(t) - x_eq = Re(X e^{i omega t}),
//! ```
//!
//! with `M`, `C` the model's matrices, `K` the tangent stiffness at the equilibrium and `F` the
//! wave load on the fixed upright cylinder in closed form (Airy kinematics integrated from the
//! keel at the equilibrium draft to z = 0), independent of the strip model.
use nalgebra::{Complex, Matrix6, Vector6};
use spardyn_hydro::{circle_area, keel_disk_added_mass};
use spardyn_sim::DOF_NAMES;
use spardyn_sim::frequency::{Drag, rao};
use spardyn_sim::model::Spar;
use spardyn_sim::spec::{CaseSpec, StretchingSpec};

use spardyn_sim::instruction_set::InstructionSet;
use spardyn_sim::simulate::{Histories, Monitor, simulate};
use spardyn_sim::summary::Summary;

use crate::support::{column, fourier_amplitude, paper_a_with};

const WAVE_HEIGHT: f64 = 0.1;
const DURATION: f64 = 2000.0;
/// The steady-state window: 96 wave periods after 800 s (the 400 s ramp and two surge periods).
const WINDOW: [f64; 2] = [800.0, 2000.0];
/// Strips: the midpoint rule's error (2.7 / N^2 in surge) is 7e-5 with 200.
const STRIPS: usize = 200;

fn linear_case() -> CaseSpec {
    paper_a_with(|spec| {
        spec.hydrodynamics.drag_coefficient = 0.0;
        for section in &mut spec.spar.sections {
            section.drag_coefficient = 0.0;
        }
        spec.hydrodynamics.stretching = StretchingSpec::None;
        spec.hydrodynamics.strip_count = STRIPS;
        spec.waves.height = WAVE_HEIGHT;
        spec.simulation.duration = DURATION;
        spec.simulation.output_window = WINDOW;
    })
}

/// `F` of `Q(t) = Re(F e^{i omega t})` on the upright uniform cylinder at the pose `x_eq`
/// (heave only): with `s = z + h`, `d` the draft at the equilibrium, `z_G` the CG's elevation,
///
/// ```text
/// surge  Cm rho A omega^2 a / sinh(kh) int_{h-d}^{h} cosh(ks) ds          times -sin(omega t)
/// pitch  Cm rho A omega^2 a / sinh(kh) int cosh(ks) (s - h - z_G) ds      times -sin(omega t)
/// heave  [rho g a A cosh(k(h-d))/cosh(kh) - m_keel omega^2 a sinh(k(h-d))/sinh(kh)] cos(omega t)
/// ```
///
/// (inertia strips; the dynamic pressure and the keel disc's inertia on the keel).
fn closed_form_load(spar: &Spar, spec: &CaseSpec) -> Vector6<Complex<f64>> {
    let section = &spec.spar.sections[0];
    let (rho, g, h) = (
        spec.site.water_density,
        spec.site.gravity,
        spec.site.water_depth,
    );
    let area = circle_area(section.bottom_diameter);
    let (k, omega, a) = (
        spar.regular_wave()
            .expect("a regular-wave case")
            .wavenumber(),
        spar.regular_wave()
            .expect("a regular-wave case")
            .angular_frequency(),
        spar.regular_wave()
            .expect("a regular-wave case")
            .amplitude(),
    );
    let draft = spec.spar.draft - spar.equilibrium[2];
    let z_g = spec.spar.cg_above_keel - draft;
    let scale = section.inertia_coefficient * rho * area * omega * omega * a / (k * h).sinh();
    let force = scale * ((k * h).sinh() - (k * (h - draft)).sinh()) / k;
    let c = h + z_g;
    let primitive = |s: f64| (s - c) * (k * s).sinh() / k - (k * s).cosh() / (k * k);
    let moment = scale * (primitive(h) - primitive(h - draft));
    let keel = h - draft;
    let heave = rho * g * a * area * (k * keel).cosh() / (k * h).cosh()
        - keel_disk_added_mass(&spar.fluid, section.bottom_diameter)
            * omega
            * omega
            * a
            * (k * keel).sinh()
            / (k * h).sinh();
    // -sin(omega t) = Re(i e^{i omega t}).
    let i = Complex::new(0.0, 1.0);
    let mut load = Vector6::zeros();
    load[0] = i * force;
    load[2] = Complex::from(heave);
    load[4] = i * moment;
    load
}

/// `X = (K - omega^2 M + i omega C)^-1 F`.
fn frequency_domain(
    spar: &Spar,
    stiffness: &Matrix6<f64>,
    load: &Vector6<Complex<f64>>,
) -> Vector6<Complex<f64>> {
    let omega = spar
        .regular_wave()
        .expect("a regular-wave case")
        .angular_frequency();
    let dynamic = Matrix6::from_fn(|r, c| {
        Complex::new(
            stiffness[(r, c)] - omega * omega * spar.mass[(r, c)],
            omega * spar.damping[(r, c)],
        )
    });
    dynamic.lu().solve(load).expect("regular")
}

#[test]
fn steady_state_matches_the_frequency_domain_solution() {
    let spec = linear_case();
    let spar = Spar::build(&spec).expect("builds");
    let mut state = spar.mooring.state();
    let (_, stiffness) = spar
        .static_load(&spar.equilibrium, &mut state)
        .expect("tangent");
    let load = closed_form_load(&spar, &spec);
    let expected = frequency_domain(&spar, &stiffness, &load);

    let run = simulate_linear(&spec);
    let dt = spec.simulation.time_step;
    let omega = spar
        .regular_wave()
        .expect("a regular-wave case")
        .angular_frequency();
    let first = (WINDOW[0] / dt).round() as usize;
    let count = ((WINDOW[1] - WINDOW[0]) / dt).round() as usize;
    let summary = run.1;
    // The core's frequency-domain RAO (Fourier projection of the strip model's load) times the
    // amplitude, which must give the same steady state.
    let raos = rao(&spar, &[omega], Drag::None).expect("rao")[0];
    let a = spar
        .regular_wave()
        .expect("a regular-wave case")
        .amplitude();
    for dof in [0, 2, 4] {
        let measured = fourier_amplitude(&column(&run.0, dof), dt, omega, first, count);
        let want = expected[dof];
        let from_rao = raos[dof] * a;
        let rao_error = (measured - from_rao).norm() / from_rao.norm();
        let amplitude = summary.dofs[dof].amplitude;
        eprintln!(
            "{}: a |RAO| = {:.6e}, complex error against the run {rao_error:.2e}, \
             half peak-to-peak against a |RAO| {:.2e}",
            DOF_NAMES[dof],
            from_rao.norm(),
            amplitude / from_rao.norm() - 1.0
        );
        // 1 %, the accuracy the linear case must show: on the complex amplitude and on the
        // summary's steady-state amplitude.
        assert!(rao_error < 0.01, "{}: {rao_error:e}", DOF_NAMES[dof]);
        assert!(
            (amplitude / from_rao.norm() - 1.0).abs() < 0.01,
            "{}: {amplitude:e}",
            DOF_NAMES[dof]
        );
        let error = (measured - want).norm() / want.norm();
        eprintln!(
            "{}: frequency domain |X| = {:.6e} (phase {:.5}), run {:.6e} (phase {:.5}), \
             complex error {error:.2e}; half peak-to-peak {amplitude:.6e} ({:.2e})",
            DOF_NAMES[dof],
            want.norm(),
            want.arg(),
            measured.norm(),
            measured.arg(),
            amplitude / want.norm() - 1.0,
        );
        // 1 % on the complex amplitude (magnitude and phase), as above, and tighter 1e-3:
        // Newmark's error at omega dt = 0.025 ((omega dt)^2 / 12 = 5e-5), the strips' (7e-5),
        // the leakage of the slow surge transient into a 96-period projection and the
        // second-order wave terms (k a = 1.3e-3 times small factors): 2e-4 measured.
        assert!(error < 0.01, "{}: {error:e}", DOF_NAMES[dof]);
        assert!(error < 1e-3, "{}: {error:e}", DOF_NAMES[dof]);
        // The summary's steady-state amplitude (half the peak-to-peak over the window), 1 %:
        // it also holds what is left of the surge transient (2e-3 of the surge amplitude).
        assert!(
            (amplitude / want.norm() - 1.0).abs() < 0.01,
            "{}: {amplitude:e}",
            DOF_NAMES[dof]
        );
    }
}

fn simulate_linear(spec: &CaseSpec) -> (Histories, Summary) {
    let output = simulate(spec, InstructionSet::default(), Monitor::default()).expect("runs");
    (output.histories, output.summary)
}

#[test]
fn closed_form_load_matches_the_strip_model() {
    // The Morison model at the equilibrium, at rest, in the sea the run sees (the regular wave,
    // no current), projected on e^{i omega t} over one period: the closed form above is what
    // the strip model integrates.
    let spec = linear_case();
    let spar = Spar::build(&spec).expect("builds");
    let omega = spar
        .regular_wave()
        .expect("a regular-wave case")
        .angular_frequency();
    let samples = 256;
    let dt = spar.regular_wave().expect("a regular-wave case").period() / samples as f64;
    let x = spar.equilibrium;
    let kinematics = spardyn_body::Kinematics::new(&x);
    let projected: Vector6<Complex<f64>> = (0..samples)
        .map(|n| {
            let t = n as f64 * dt;
            let q = spar
                .morison
                .loads(&spar.sea, 1.0, t, &x, &Vector6::zeros(), &kinematics);
            q.map(Complex::from) * Complex::from_polar(2.0 / samples as f64, -omega * t)
        })
        .sum();
    let closed = closed_form_load(&spar, &spec);
    for dof in [0, 2, 4] {
        let error = (projected[dof] - closed[dof]).norm() / closed[dof].norm();
        eprintln!(
            "{}: strips {:.6e}, closed form {:.6e}, error {error:.1e}",
            DOF_NAMES[dof], projected[dof], closed[dof]
        );
        // 200 midpoint strips: 7e-5 in surge, 3e-4 in pitch (the lever makes its integrand
        // vary faster).
        assert!(error < 5e-4, "{}: {error:e}", DOF_NAMES[dof]);
    }
    for dof in [1, 3, 5] {
        assert!(projected[dof].norm() < 1e-9 * projected[0].norm());
    }
}
