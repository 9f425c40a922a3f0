//! The linearized frequency-domain solution of the spar's 6x6 system: the response amplitude
//! operator (RAO) per unit wave amplitude.
//!
//! About the still-water equilibrium, with `M` the mass (structural + added), `C` the damping
//! and `K` the tangent stiffness the integrator starts with ([`Spar::initial_stiffness`]):
//!
//! ```text
//! (-omega^2 M + i omega (C + B) + K) X(omega) = F(omega) + F_d(omega),
//! x(t) - x_eq = Re(a X e^{i omega t}),
//! ```
//!
//! for a regular wave of amplitude `a` whose elevation at the origin is `a cos(omega t)`.
//! `F` is the linear wave load per unit amplitude of the model's own Morison strips, obtained
//! without separate physics: the hull's Morison model, rebuilt with `Cd = 0` and no stretching
//! (its inertia, dynamic-pressure and keel-disc terms, all linear in the wave), is evaluated
//! at the equilibrium pose at rest in an Airy wave of small height over one period at
//! [`SAMPLES`] instants, and projected on `e^{-i omega t}`:
//! `F = 2 / (N a) sum_n Q(t_n) e^{-i omega t_n}`.
//!
//! # Drag ([`Drag`])
//! [`Drag::None`] leaves the drag out (`B = 0`, `F_d = 0`): the RAO of the `Cd = 0` case.
//! [`Drag::Linearized`] replaces the drag `c_s |r_s| r_s` of each strip `s` (`c_s = 1/2 rho
//! Cd D ds`, kg/m; `r_s` the relative velocity normal to the axis, wave particle velocity minus
//! strip velocity) by the linear `b_s r_s`, the equivalent for the case's sea state:
//!
//! ```text
//! irregular sea (Borgman):   b_s = sqrt(8/pi) sigma_s c_s
//! regular wave (Lorentz):    b_s = 8/(3 pi) A_s c_s = 8/(3 pi) sqrt(2) sigma_s c_s
//! sigma_s^2 = sum_j (a_j^2 / 2) |u_s(omega_j) - i omega_j N_s X(omega_j)|^2
//! ```
//!
//! `sigma_s` the standard deviation (`A_s` the amplitude) of `r_s` (m/s), the sum over the
//! sea's components `j` of amplitude `a_j` (one for a regular wave), `u_s` the wave particle
//! velocity normal to the axis at the strip per unit amplitude and `N_s = P J_s` the normal part
//! of the strip's point Jacobian (`P = I - e e^T`, `e` the axis), the time domain's
//! integration nodes, each the strip of its quadrature weight `ds`, and lever arms about the
//! CG ([`Hull::nodes`], up to the still water level: the linear model's
//! [`MorisonModel::wetted_length`]). In the RAO they give the damping and the drag excitation
//!
//! ```text
//! B = sum_s b_s N_s^T N_s   (symmetric, positive semidefinite),   F_d = sum_s b_s N_s^T u_s.
//! ```
//!
//! `sigma_s` depends on `X`, so the `b_s` are iterated to a fixed point from `b_s = 0`: until
//! their largest change is below [`TOLERANCE`] of the largest `b_s`, at most
//! [`MAXIMUM_ITERATIONS`] times ([`SimError::DragNotLinearized`] otherwise).
//!
//! **Choices:** a spread sea is linearized as long-crested along `waves.heading` (the
//! components of one frequency pooled); the steady current is ignored (the linearization is of
//! the wave-frequency drag about a zero mean flow). Both are exact for the shipped cases, which
//! have neither. It matches the time domain for small waves and no stretching.
use std::str::FromStr;

use nalgebra::{Complex, Matrix3, Matrix3x6, Matrix6, SVector, Vector3, Vector6};
use spardyn_body::Kinematics;
use spardyn_hydro::{AiryWave, Hull, MorisonModel, MorisonOptions, Section, Stretching, WaveField};

use crate::error::SimError;
use crate::model::Spar;
use crate::sea::Waves;

/// Instants per period of the load's Fourier projection: exact for the fundamental of a load
/// with harmonics below 16 (the linear load has only the fundamental).
pub const SAMPLES: usize = 32;

/// Height (m) of the probing wave: small enough that the wetted-length change at the
/// waterline (second order, `a / draft`) is negligible (1e-6 of the load for paper-A).
const PROBE_HEIGHT: f64 = 1e-3;

/// Relative change of the strip coefficients `b_s` below which the linearization has converged.
pub const TOLERANCE: f64 = 1e-4;

/// Fixed-point iterations the linearization may take.
pub const MAXIMUM_ITERATIONS: usize = 100;

/// `sqrt(8/pi)`: `E[|r| r] ~ sqrt(8/pi) sigma r` for a Gaussian `r` of zero mean (Borgman).
const GAUSSIAN: f64 = std::f64::consts::FRAC_2_SQRT_PI * std::f64::consts::SQRT_2;

/// `8/(3 pi) sqrt(2)`: the harmonic (Lorentz) `8/(3 pi) A` of `|r| r` for `r = A cos(omega t)`,
/// in terms of its standard deviation `sigma = A / sqrt(2)`.
const HARMONIC: f64 = 8.0 / (3.0 * std::f64::consts::PI) * std::f64::consts::SQRT_2;

/// How the Morison drag enters the RAO (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Drag {
    /// Left out: the RAO of the `Cd = 0` case.
    None,
    /// Linearized for the case's sea state: stochastic (Borgman) for an irregular sea,
    /// harmonic (Lorentz) for a regular wave.
    #[default]
    Linearized,
}

impl FromStr for Drag {
    type Err = SimError;

    /// `"none"` or `"linearized"`.
    fn from_str(name: &str) -> Result<Self, SimError> {
        match name {
            "none" => Ok(Self::None),
            "linearized" => Ok(Self::Linearized),
            other => Err(SimError::invalid_input(
                "drag",
                other,
                "must be \"linearized\" or \"none\"",
                &[],
            )),
        }
    }
}

/// One drag strip at the equilibrium pose.
#[derive(Clone, Debug)]
struct DragStrip {
    /// Global position of the strip's node (m).
    position: Vector3<f64>,
    /// `N = P J`: the strip's velocity normal to the axis per unit generalized velocity.
    normal_jacobian: Matrix3x6<f64>,
    /// `c = 1/2 rho Cd D ds` (kg/m).
    drag: f64,
}

/// The linearized drag of the case's sea state.
#[derive(Clone, Debug, PartialEq)]
struct LinearDrag {
    /// `b_s` of each strip (N s/m), keel up.
    coefficients: Vec<f64>,
    /// `B = sum_s b_s N_s^T N_s` (N s/m, N s, N m s).
    damping: Matrix6<f64>,
}

/// The linear wave loads and strip velocities at one frequency, per unit amplitude.
struct Excitation {
    /// rad/s.
    omega: f64,
    /// `F` (N, N m per m).
    load: Vector6<Complex<f64>>,
    /// `u_s` normal to the axis (m/s per m), one per drag strip.
    velocities: Vec<Vector3<Complex<f64>>>,
}

/// The frequency-domain model of one case: the drag-free linear Morison model and the drag
/// strips, from which the [`Excitation`]s, the linearized drag and the responses follow.
struct Linearization<'a> {
    spar: &'a Spar,
    linear: MorisonModel,
    /// `P = I - e e^T`, the projection normal to the axis `e` at the equilibrium pose: the same
    /// for every strip of the straight hull.
    normal: Matrix3<f64>,
    strips: Vec<DragStrip>,
}

impl<'a> Linearization<'a> {
    fn new(spar: &'a Spar) -> Result<Self, SimError> {
        let linear = linear_morison(spar)?;
        let (normal, strips) = drag_strips(spar, &linear);
        Ok(Self {
            spar,
            linear,
            normal,
            strips,
        })
    }

    /// `F` per unit amplitude in `wave`: the linear model's load at the equilibrium pose at rest.
    fn load(&self, wave: &AiryWave) -> Vector6<Complex<f64>> {
        let x = self.spar.equilibrium;
        let kinematics = Kinematics::new(&x);
        let rest = Vector6::zeros();
        project(wave, |t| {
            self.linear.loads(wave, 1.0, t, &x, &rest, &kinematics)
        })
    }

    /// The drag-free `X` at `omega` (rad/s): `F` alone, without the strips' velocities.
    fn drag_free_response(&self, omega: f64) -> Result<Vector6<Complex<f64>>, SimError> {
        let load = self.load(&probe_wave(self.spar, omega)?);
        solve(self.spar, omega, &self.spar.damping, &load)
    }

    /// The [`Excitation`] at `omega` (rad/s), at the equilibrium pose at rest.
    fn excitation(&self, omega: f64) -> Result<Excitation, SimError> {
        let wave = probe_wave(self.spar, omega)?;
        let load = self.load(&wave);
        let velocities = self
            .strips
            .iter()
            .map(|s| {
                project(&wave, |t| {
                    let p = s.position;
                    self.normal * wave.kinematics(p.x, p.y, p.z, t).velocity
                })
            })
            .collect();
        Ok(Excitation {
            omega,
            load,
            velocities,
        })
    }

    /// `X` with the linearized drag `drag`.
    fn response(
        &self,
        excitation: &Excitation,
        drag: &LinearDrag,
    ) -> Result<Vector6<Complex<f64>>, SimError> {
        let damping = self.spar.damping + drag.damping;
        let load = excitation.load + self.drag_load(drag, &excitation.velocities);
        solve(self.spar, excitation.omega, &damping, &load)
    }

    /// `F_d = sum_s b_s N_s^T u_s` for the strips' normal wave velocities `u_s`.
    fn drag_load(
        &self,
        drag: &LinearDrag,
        velocities: &[Vector3<Complex<f64>>],
    ) -> Vector6<Complex<f64>> {
        self.strips
            .iter()
            .zip(&drag.coefficients)
            .zip(velocities)
            .map(|((strip, &b), u)| (strip.normal_jacobian * b).map(Complex::from).transpose() * u)
            .sum()
    }

    /// `LinearDrag` with the coefficients `b_s`.
    fn assemble(&self, coefficients: Vec<f64>) -> LinearDrag {
        let damping = self
            .strips
            .iter()
            .zip(&coefficients)
            .map(|(s, &b)| s.normal_jacobian.transpose() * s.normal_jacobian * b)
            .sum();
        LinearDrag {
            coefficients,
            damping,
        }
    }

    /// The linearized drag for the case's sea: its regular wave, or its irregular sea's
    /// components pooled by frequency.
    fn drag(&self) -> Result<LinearDrag, SimError> {
        match &self.spar.sea.waves {
            Waves::Regular(wave) => self.fixed_point(
                &[(wave.angular_frequency(), 0.5 * wave.amplitude().powi(2))],
                HARMONIC,
            ),
            Waves::Irregular(sea) => self.fixed_point(&pooled(sea.components()), GAUSSIAN),
        }
    }

    /// The fixed point of `b_s = factor sigma_s(b) c_s` over the sea `components` (rad/s,
    /// variance m^2), from `b = 0`.
    fn fixed_point(&self, components: &[(f64, f64)], factor: f64) -> Result<LinearDrag, SimError> {
        let excitations = components
            .iter()
            .map(|&(omega, _)| self.excitation(omega))
            .collect::<Result<Vec<_>, _>>()?;
        let mut drag = self.assemble(vec![0.0; self.strips.len()]);
        let mut change = f64::INFINITY;
        for _ in 0..MAXIMUM_ITERATIONS {
            let mut variances = vec![0.0; self.strips.len()];
            for (excitation, &(_, variance)) in excitations.iter().zip(components) {
                let x = self.response(excitation, &drag)?;
                let body = x * Complex::new(0.0, excitation.omega);
                for ((sum, strip), u) in variances
                    .iter_mut()
                    .zip(&self.strips)
                    .zip(&excitation.velocities)
                {
                    let relative = u - strip.normal_jacobian.map(Complex::from) * body;
                    *sum += variance * relative.norm_squared();
                }
            }
            let next: Vec<f64> = variances
                .iter()
                .zip(&self.strips)
                .map(|(v, s)| factor * v.sqrt() * s.drag)
                .collect();
            let largest = next.iter().fold(0.0_f64, |m, b| m.max(*b));
            let step = next
                .iter()
                .zip(&drag.coefficients)
                .fold(0.0_f64, |m, (b, old)| m.max((b - old).abs()));
            drag = self.assemble(next);
            change = if largest > 0.0 { step / largest } else { 0.0 };
            if change < TOLERANCE {
                return Ok(drag);
            }
        }
        Err(SimError::DragNotLinearized {
            iterations: MAXIMUM_ITERATIONS,
            change,
        })
    }
}

/// `(omega, variance)` (rad/s, m^2) of each frequency of `components`, the variances `a^2 / 2`
/// of consecutive components of one frequency (the directions of a spread sea) summed.
fn pooled(components: &[spardyn_hydro::Component]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(components.len());
    for c in components {
        let omega = std::f64::consts::TAU * c.frequency;
        let variance = 0.5 * c.amplitude * c.amplitude;
        match out.last_mut() {
            Some((last, sum)) if *last == omega => *sum += variance,
            _ => out.push((omega, variance)),
        }
    }
    out
}

/// The complex RAO at each angular frequency in `omegas` (rad/s): per DOF, m/m (surge, sway,
/// heave) and rad/m (roll, pitch, yaw), relative to the elevation `cos(omega t)` at the origin,
/// for waves along the case's heading, with the drag as `drag` says (module docs).
///
/// # Errors
/// [`SimError::InvalidInput`] for a non-positive or non-finite frequency; [`SimError::Hydro`]
/// if the wave cannot be built; [`SimError::SingularStiffness`] if the dynamic matrix is
/// singular at some frequency (an undamped resonance, or a DOF without restoring at zero
/// frequency); [`SimError::DragNotLinearized`].
pub fn rao(spar: &Spar, omegas: &[f64], drag: Drag) -> Result<Vec<[Complex<f64>; 6]>, SimError> {
    for &omega in omegas {
        check_frequency(omega)?;
    }
    let linearization = Linearization::new(spar)?;
    let linearized = match drag {
        Drag::None => None,
        Drag::Linearized => Some(linearization.drag()?),
    };
    omegas
        .iter()
        .map(|&omega| {
            let x = match &linearized {
                None => linearization.drag_free_response(omega)?,
                Some(drag) => linearization.response(&linearization.excitation(omega)?, drag)?,
            };
            Ok([x[0], x[1], x[2], x[3], x[4], x[5]])
        })
        .collect()
}

fn check_frequency(omega: f64) -> Result<(), SimError> {
    if omega.is_finite() && omega > 0.0 {
        Ok(())
    } else {
        Err(SimError::invalid_input(
            "frequencies",
            omega,
            "must be positive and finite",
            &[],
        ))
    }
}

/// `X = (-omega^2 M + i omega damping + K)^-1 load`.
fn solve(
    spar: &Spar,
    omega: f64,
    damping: &Matrix6<f64>,
    load: &Vector6<Complex<f64>>,
) -> Result<Vector6<Complex<f64>>, SimError> {
    let dynamic = Matrix6::from_fn(|r, c| {
        Complex::new(
            spar.initial_stiffness[(r, c)] - omega * omega * spar.mass[(r, c)],
            omega * damping[(r, c)],
        )
    });
    let x = dynamic
        .lu()
        .solve(load)
        .ok_or(SimError::SingularStiffness)?;
    if x.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
        return Err(SimError::SingularStiffness);
    }
    Ok(x)
}

/// The spar's Morison model with the drag removed and no stretching: linear in the wave.
fn linear_morison(spar: &Spar) -> Result<MorisonModel, SimError> {
    let sections = spar
        .hull
        .sections()
        .iter()
        .map(|s| Section {
            drag_coefficient: 0.0,
            ..*s
        })
        .collect();
    let hull = Hull::new(sections, spar.hull.draft(), spar.hull.cg_above_keel())?;
    Ok(MorisonModel::new(
        &hull,
        &spar.fluid,
        &MorisonOptions {
            strip_count: spar.morison.strip_count(),
            stretching: Stretching::None,
            heave_added_mass: spar.heave_added_mass,
            axial_drag_coefficient: 0.0,
        },
    )?)
}

/// The projection `P` normal to the axis and the hull's strips at the equilibrium pose, from
/// the keel to where the axis crosses the still water level `z = 0`: the wetted length of the
/// `linear` model ([`MorisonModel::wetted_length`], still water), so the drag strips end where
/// its loads do.
fn drag_strips(spar: &Spar, linear: &MorisonModel) -> (Matrix3<f64>, Vec<DragStrip>) {
    let hull = &spar.hull;
    let x = spar.equilibrium;
    let kinematics = Kinematics::new(&x);
    let axis = kinematics.R.column(2).into_owned();
    let cg = Vector3::new(0.0, 0.0, hull.cg_elevation());
    // Ramped to zero the case's waves are still water (and the linear model does not stretch).
    let wetted = linear.wetted_length(&spar.sea.waves, 0.0, 0.0, &x, &kinematics);
    let normal = Matrix3::identity() - axis * axis.transpose();
    let density = spar.fluid.density();
    let strips = hull
        .nodes(spar.morison.strip_count(), wetted)
        .iter()
        .map(|node| {
            let r = Vector3::new(0.0, 0.0, node.height - hull.cg_above_keel());
            DragStrip {
                position: cg + kinematics.point(&r),
                normal_jacobian: normal * kinematics.jacobian(&r),
                drag: 0.5 * density * node.section.drag_coefficient * node.diameter * node.weight,
            }
        })
        .collect();
    (normal, strips)
}

/// A small Airy wave of angular frequency `omega` along the case's heading.
fn probe_wave(spar: &Spar, omega: f64) -> Result<AiryWave, SimError> {
    Ok(AiryWave::new(
        PROBE_HEIGHT,
        std::f64::consts::TAU / omega,
        spar.wave_heading,
        spar.fluid.water_depth(),
        spar.fluid.gravity(),
    )?)
}

/// The complex amplitude per unit wave amplitude of a quantity `q(t)` linear in `wave`, from
/// [`SAMPLES`] instants over one period: `2 / (N a) sum_n q(t_n) e^{-i omega t_n}`.
fn project<const D: usize>(
    wave: &AiryWave,
    q: impl Fn(f64) -> SVector<f64, D>,
) -> SVector<Complex<f64>, D> {
    let (period, omega) = (wave.period(), wave.angular_frequency());
    let scale = 2.0 / (SAMPLES as f64 * wave.amplitude());
    (0..SAMPLES)
        .map(|n| {
            let t = period * n as f64 / SAMPLES as f64;
            q(t).map(Complex::from) * Complex::from_polar(scale, -omega * t)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    use crate::reference::paper_a;
    use crate::spec::WaveKind;

    #[test]
    fn static_limit_is_the_stiffness_solution() {
        // As omega -> 0 the dynamic terms vanish and the heave load tends to the hydrostatic
        // rho g A_keel a (the keel pressure in the long-wave limit kh -> 0, cosh ratio -> 1)
        // against K33 = rho g A_wp plus the lines' vertical stiffness, decoupled from surge
        // and pitch at the symmetric equilibrium: X3 -> rho g A / K33 (0.9924), lagging the
        // crest by the heave mode's damping, Im X3 / Re X3 = -2 xi omega / omega_3 (xi = 5 %,
        // omega_3^2 = K33 / M33). At omega = 1e-3 rad/s the inertia (omega / omega_3)^2 and the
        // depth ratio (kh = 0.01) leave 2e-5 (measured 2.0e-6 and 2.1e-5 for the lag).
        let spec = paper_a();
        let spar = Spar::build(&spec).unwrap();
        let omega = 1e-3;
        let x = rao(&spar, &[omega], Drag::None).unwrap()[0];
        let (_, k) = spar
            .static_load(&spar.equilibrium, &mut spar.mooring.state())
            .unwrap();
        let diameter = spec.spar.sections[0].bottom_diameter;
        let buoyancy_per_metre =
            spec.site.water_density * spec.site.gravity * PI * diameter * diameter / 4.0;
        let expected = buoyancy_per_metre / k[(2, 2)];
        assert!(
            (x[2].re / expected - 1.0).abs() < 1e-4,
            "heave {} vs {expected}",
            x[2]
        );
        let lag = -2.0 * spec.damping.ratio * omega / (k[(2, 2)] / spar.mass[(2, 2)]).sqrt();
        assert!(
            (x[2].im / x[2].re / lag - 1.0).abs() < 1e-3,
            "heave {} vs {lag}",
            x[2]
        );
    }

    #[test]
    fn bad_frequency_is_an_error() {
        let spar = Spar::build(&paper_a()).unwrap();
        for omega in [0.0, -1.0, f64::NAN] {
            for drag in [Drag::None, Drag::Linearized] {
                assert!(matches!(
                    rao(&spar, &[omega], drag),
                    Err(SimError::InvalidInput { .. })
                ));
            }
        }
        assert!(matches!(
            "quadratic".parse::<Drag>(),
            Err(SimError::InvalidInput { .. })
        ));
    }

    #[test]
    fn without_drag_coefficients_the_linearized_rao_is_the_drag_free_one() {
        let mut spec = paper_a();
        for section in &mut spec.spar.sections {
            section.drag_coefficient = 0.0;
        }
        let spar = Spar::build(&spec).unwrap();
        let omegas = [0.02, 0.3, 0.5, 0.8];
        assert_eq!(
            rao(&spar, &omegas, Drag::Linearized).unwrap(),
            rao(&spar, &omegas, Drag::None).unwrap()
        );
    }

    #[test]
    fn the_still_water_wetted_length_is_where_the_axis_crosses_z_0() {
        // The drag strips end at the linear model's wetted length in still water; against the
        // geometry: the draft for the spar upright at rest, and `cg_above_keel - (z_G + t_z) /
        // e_z` at the equilibrium pose and tilted from it (z_G the CG's elevation at rest, t_z
        // the heave, e_z the axis' vertical component). On a flat surface the model's secant
        // step is exact (the gap is linear along the axis), so only rounding is left: 1e-9 m.
        let spar = Spar::build(&paper_a()).unwrap();
        let linear = linear_morison(&spar).unwrap();
        let hull = &spar.hull;
        let still = &spar.sea.waves;
        let rest = Vector6::zeros();
        let at_rest = linear.wetted_length(still, 0.0, 0.0, &rest, &Kinematics::new(&rest));
        assert!((at_rest - hull.draft()).abs() < 1e-9, "{at_rest}");
        let mut tilted = spar.equilibrium;
        tilted[4] += 0.05;
        for x in [spar.equilibrium, tilted] {
            let kinematics = Kinematics::new(&x);
            let crossing = hull.cg_above_keel()
                - (hull.cg_elevation() + kinematics.translation.z) / kinematics.R[(2, 2)];
            let wetted = linear.wetted_length(still, 0.0, 0.0, &x, &kinematics);
            assert!(
                (wetted - crossing).abs() < 1e-9,
                "{wetted} against {crossing} at {x}"
            );
        }
    }

    /// Angular wavenumber (rad/m) of `omega` (rad/s) in water of depth `h` (m): the root of
    /// `omega^2 = g k tanh(k h)` by Newton's method from the deep-water `omega^2 / g`.
    fn wavenumber(omega: f64, g: f64, h: f64) -> f64 {
        let mut k = omega * omega / g;
        for _ in 0..50 {
            let residual = g * k * (k * h).tanh() - omega * omega;
            let slope = g * (k * h).tanh() + g * k * h / (k * h).cosh().powi(2);
            k -= residual / slope;
        }
        k
    }

    /// The linearized drag of paper-A, a uniform cylinder upright at its equilibrium in head
    /// seas, in closed form from the public RAO and Airy theory, strip by strip: with
    /// `ds = L / n` the hull's strip spacing, the wetted length `d = draft - t_z`, strip `i`
    /// spanning `[i ds, min((i + 1) ds, d)]` above the keel with centre `zeta_i`, lever
    /// `l_i = zeta_i - cg_above_keel` about the CG, elevation `z_i = zeta_i - d` and
    /// `c_i = 1/2 rho Cd D ds_i`, and, per unit wave amplitude at `omega`,
    ///
    /// ```text
    /// r_i(omega) = omega cosh(k (z_i + h)) / sinh(k h) - i omega (X_1 + l_i X_5)
    /// b_i = 8/(3 pi) a |r_i| c_i                     (regular wave of amplitude a, Lorentz)
    /// b_i = sqrt(8/pi) sqrt(sum_j a_j^2/2 |r_i(omega_j)|^2) c_i      (irregular, Borgman)
    /// B11 = B22 = sum b_i,  B15 = -B24 = sum b_i l_i,  B55 = B44 = sum b_i l_i^2,
    /// ```
    ///
    /// the other entries zero (heave is along the axis, yaw moves no strip).
    #[test]
    fn linearized_drag_of_a_uniform_cylinder_is_its_closed_form() {
        let mut jonswap = paper_a();
        jonswap.waves.kind = WaveKind::Jonswap;
        jonswap.waves.significant_height = 7.0;
        jonswap.waves.peak_period = 12.5;
        for (name, spec) in [
            ("paper-A, H = 7 m", paper_a()),
            ("JONSWAP Hs = 7 m", jonswap),
        ] {
            let spar = Spar::build(&spec).unwrap();
            let x = spar.equilibrium;
            assert!(
                x[0].abs() < 1e-9 && x[1].abs() < 1e-9 && x.rows(3, 3).amax() < 1e-12,
                "{name}: not upright at the origin: {x}"
            );
            let (rho, g, h) = (
                spec.site.water_density,
                spec.site.gravity,
                spec.site.water_depth,
            );
            let section = &spec.spar.sections[0];
            let (diameter, cd) = (section.bottom_diameter, section.drag_coefficient);
            let wetted = spec.spar.draft - x[2];
            // (lever l_i, elevation z_i, c_i) of each wetted node: Simpson's rule on the even
            // count, written out (weights spacing/3 (1, 4, 2, ..., 4, 1)).
            let intervals = spec.hydrodynamics.strip_count.next_multiple_of(2);
            let spacing = wetted / intervals as f64;
            let strips: Vec<(f64, f64, f64)> = (0..=intervals)
                .map(|j| {
                    let height = j as f64 * spacing;
                    let weight = match j {
                        0 => 1.0,
                        j if j == intervals => 1.0,
                        j if j % 2 == 1 => 4.0,
                        _ => 2.0,
                    } * spacing
                        / 3.0;
                    let lever = height - spec.spar.cg_above_keel;
                    (lever, height - wetted, 0.5 * rho * cd * diameter * weight)
                })
                .collect();
            // (omega, a^2 / 2) of the sea's components.
            let components: Vec<(f64, f64)> = match &spar.sea.waves {
                Waves::Regular(wave) => {
                    vec![(wave.angular_frequency(), 0.5 * wave.amplitude().powi(2))]
                }
                Waves::Irregular(sea) => sea
                    .components()
                    .iter()
                    .map(|c| {
                        (
                            std::f64::consts::TAU * c.frequency,
                            0.5 * c.amplitude.powi(2),
                        )
                    })
                    .collect(),
            };
            let omegas: Vec<f64> = components.iter().map(|c| c.0).collect();
            let raos = rao(&spar, &omegas, Drag::Linearized).unwrap();
            let expected: Vec<f64> = strips
                .iter()
                .map(|&(lever, z, drag)| {
                    let variance: f64 = components
                        .iter()
                        .zip(&raos)
                        .map(|(&(omega, variance), x)| {
                            let k = wavenumber(omega, g, h);
                            let wave = omega * (k * (z + h)).cosh() / (k * h).sinh();
                            let body = Complex::new(0.0, omega) * (x[0] + x[4] * lever);
                            variance * (wave - body).norm_sqr()
                        })
                        .sum();
                    match spar.sea.waves {
                        // b = 8/(3 pi) A c with the amplitude A = sqrt(2) sigma.
                        Waves::Regular(_) => 8.0 / (3.0 * PI) * (2.0 * variance).sqrt() * drag,
                        Waves::Irregular(_) => (8.0 / PI).sqrt() * variance.sqrt() * drag,
                    }
                })
                .collect();
            let drag = Linearization::new(&spar).unwrap().drag().unwrap();
            assert_eq!(drag.coefficients.len(), strips.len(), "{name}");
            // The core returns b = G(b_prev), the closed form is G(b) (G the fixed-point map, a
            // contraction), so they differ by less than the last step, which is below
            // TOLERANCE times the largest b. Measured: 1e-9 (regular), 7e-8 (JONSWAP) relative.
            let step = TOLERANCE * expected.iter().fold(0.0_f64, |m, &b| m.max(b));
            for (i, (b, want)) in drag.coefficients.iter().zip(&expected).enumerate() {
                assert!(
                    (b - want).abs() < step,
                    "{name}, strip {i}: {b} against {want}"
                );
            }
            // sum_i b_i l_i^p, and the bound sum_i step |l_i|^p on its error.
            let sum = |power: i32| -> (f64, f64) {
                strips
                    .iter()
                    .zip(&expected)
                    .map(|(&(lever, ..), b)| {
                        (b * lever.powi(power), step * lever.abs().powi(power))
                    })
                    .fold((0.0, 0.0), |(s, e), (b, d)| (s + b, e + d))
            };
            let (mut closed, mut bound) = (Matrix6::zeros(), Matrix6::zeros());
            for (r, c, power, sign) in [
                (0, 0, 0, 1.0),
                (1, 1, 0, 1.0),
                (0, 4, 1, 1.0),
                (4, 0, 1, 1.0),
                (1, 3, 1, -1.0),
                (3, 1, 1, -1.0),
                (3, 3, 2, 1.0),
                (4, 4, 2, 1.0),
            ] {
                let (value, error) = sum(power);
                closed[(r, c)] = sign * value;
                bound[(r, c)] = error;
            }
            let b = drag.damping;
            for r in 0..6 {
                for c in 0..6 {
                    let (got, want) = (b[(r, c)], closed[(r, c)]);
                    // The entries zero in closed form are rounding: the equilibrium's rotations
                    // are 1e-19 rad, not exactly zero.
                    let tolerance = if want == 0.0 {
                        1e-12 * b.amax()
                    } else {
                        bound[(r, c)]
                    };
                    assert!(
                        (got - want).abs() <= tolerance,
                        "{name}: B[{r}{c}] = {got} against {want}"
                    );
                }
            }
            eprintln!(
                "{name}: B11 = {:.6e} N s/m (closed form {:.6e}), B55 = {:.6e} N m s ({:.6e})",
                b[(0, 0)],
                closed[(0, 0)],
                b[(4, 4)],
                closed[(4, 4)],
            );
        }
    }
}
