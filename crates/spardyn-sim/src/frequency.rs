//! The linearized frequency-domain solution of the spar's 6x6 system: the response amplitude
//! operator (RAO) per unit wave amplitude.
//!
//! About the still-water equilibrium, with `M` the mass (structural + added), `C` the damping
//! and `K` the tangent stiffness the integrator starts with ([`Spar::initial_stiffness`]):
//!
//! ```text
//! (-omega^2 M + i omega C + K) X(omega) = F(omega),     x(t) - x_eq = Re(a X e^{i omega t}),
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
//! Drag is not linearized here: the RAO is the drag-free one (the Morison drag, quadratic in the
//! relative velocity, is left out of both `F` and the damping). It matches the time domain for
//! `Cd = 0`, small waves and no stretching.
use nalgebra::{Complex, Matrix6, Vector6};
use spardyn_body::Kinematics;
use spardyn_hydro::{AiryWave, Hull, MorisonModel, MorisonOptions, Section, Stretching};

use crate::error::SimError;
use crate::model::Spar;

/// Instants per period of the load's Fourier projection: exact for the fundamental of a load
/// with harmonics below 16 (the linear load has only the fundamental).
pub const SAMPLES: usize = 32;

/// Height (m) of the probing wave: small enough that the wetted-length change at the
/// waterline (second order, `a / draft`) is negligible (1e-6 of the load for paper-A).
const PROBE_HEIGHT: f64 = 1e-3;

/// The complex RAO at each angular frequency in `omegas` (rad/s): per DOF, m/m (surge, sway,
/// heave) and rad/m (roll, pitch, yaw), relative to the elevation `cos(omega t)` at the origin,
/// for waves along the case's heading. Drag-free (module docs).
///
/// # Errors
/// [`SimError::InvalidInput`] for a non-positive or non-finite frequency; [`SimError::Hydro`]
/// if the wave cannot be built; [`SimError::SingularStiffness`] if the dynamic matrix is
/// singular at some frequency (an undamped resonance, or a DOF without restoring at zero
/// frequency).
pub fn rao(spar: &Spar, omegas: &[f64]) -> Result<Vec<[Complex<f64>; 6]>, SimError> {
    let linear = linear_morison(spar)?;
    omegas
        .iter()
        .map(|&omega| {
            if !(omega.is_finite() && omega > 0.0) {
                return Err(SimError::InvalidInput {
                    field: "frequencies".to_owned(),
                    value: omega.to_string(),
                    reason: "must be positive and finite".to_owned(),
                });
            }
            let load = wave_load(spar, &linear, omega)?;
            let dynamic = Matrix6::from_fn(|r, c| {
                Complex::new(
                    spar.initial_stiffness[(r, c)] - omega * omega * spar.mass[(r, c)],
                    omega * spar.damping[(r, c)],
                )
            });
            let x = dynamic
                .lu()
                .solve(&load)
                .ok_or(SimError::SingularStiffness)?;
            if x.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
                return Err(SimError::SingularStiffness);
            }
            Ok([x[0], x[1], x[2], x[3], x[4], x[5]])
        })
        .collect()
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
        },
    )?)
}

/// `F(omega)` per unit amplitude: the linear model's load at the equilibrium, at rest, in a
/// small Airy wave, projected on `e^{-i omega t}` over one period.
fn wave_load(
    spar: &Spar,
    linear: &MorisonModel,
    omega: f64,
) -> Result<Vector6<Complex<f64>>, SimError> {
    let period = std::f64::consts::TAU / omega;
    let wave = AiryWave::new(
        PROBE_HEIGHT,
        period,
        spar.wave_heading,
        spar.fluid.water_depth(),
        spar.fluid.gravity(),
    )?;
    let x = spar.equilibrium;
    let kinematics = Kinematics::new(&x);
    let rest = Vector6::zeros();
    let scale = 2.0 / (SAMPLES as f64 * wave.amplitude());
    Ok((0..SAMPLES)
        .map(|n| {
            let t = period * n as f64 / SAMPLES as f64;
            let q = linear.loads(&wave, 1.0, t, &x, &rest, &kinematics);
            q.map(Complex::from) * Complex::from_polar(scale, -omega * t)
        })
        .sum())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::paper_a;

    #[test]
    fn static_limit_is_the_stiffness_solution() {
        // As omega -> 0 the dynamic terms vanish and the heave load tends to the hydrostatic
        // rho g A_keel a (the keel pressure in the long-wave limit kh -> 0, cosh ratio -> 1)
        // against K33 = rho g A_wp plus the lines' small vertical stiffness: X3 -> 1, the
        // uniform spar rides the wave like a float.
        let spar = Spar::build(&paper_a()).unwrap();
        let x = rao(&spar, &[1e-3]).unwrap()[0];
        assert!((x[2].norm() - 1.0).abs() < 0.02, "heave {}", x[2]);
    }

    #[test]
    fn bad_frequency_is_an_error() {
        let spar = Spar::build(&paper_a()).unwrap();
        for omega in [0.0, -1.0, f64::NAN] {
            assert!(matches!(
                rao(&spar, &[omega]),
                Err(SimError::InvalidInput { .. })
            ));
        }
    }
}
