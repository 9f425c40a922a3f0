//! The irregular sea: a sum of linear (Airy) components, each as in [`crate::waves`].
//!
//! With the components `i` of amplitude `a_i`, angular frequency `omega_i`, wavenumber `k_i`
//! (finite-depth dispersion), heading `b_i` and phase `phi_i` ([`crate::spectrum`]), the phase
//! `theta_i = k_i (x cos b_i + y sin b_i) - omega_i t + phi_i`, and the depth exponentials
//! `R_i = e^{k_i z}`, `F_i = e^{-k_i (z + 2h)}`:
//!
//! ```text
//! eta     = sum a_i cos theta_i
//! u_h,i   = omega_i a_i (R_i + F_i) / (1 - e^{-2 k_i h}) cos theta_i      (along b_i)
//! w       = sum omega_i a_i (R_i - F_i) / (1 - e^{-2 k_i h}) sin theta_i
//! du_h,i/dt = omega_i^2 a_i (R_i + F_i) / (1 - e^{-2 k_i h}) sin theta_i
//! dw/dt   = -sum omega_i^2 a_i (R_i - F_i) / (1 - e^{-2 k_i h}) cos theta_i
//! p/rho   = sum g a_i (R_i + F_i) / (1 + e^{-2 k_i h}) cos theta_i
//! ```
//!
//! The stretching is the Morison model's: with Wheeler, the column's elevation `eta` is this
//! total elevation.
//!
//! # How the sum is made fast
//! The Morison model samples the wave at evenly spaced points of a line (its strips,
//! [`WaveField::for_each_on_line`]). Each exponential term `c_i e^{kappa_i z + i theta_i}`
//! (`kappa_i = k_i` for `R`, `-k_i` for `F`) is then a geometric sequence along the line: its
//! complex value `Z_i` at the first point costs one `exp` and one `sin_cos`, and it advances to
//! the next point by one complex multiplication with the ratio `e^{kappa_i dz + i k_i d.dx}`
//! (another `exp` and `sin_cos` per term and line, none per point). Per point and term the work
//! is that multiplication and seven multiply-adds into the velocity, acceleration and pressure
//! sums, on arrays laid out per quantity (structure of arrays) and accumulated in four lanes so
//! that the compiler vectorizes across components. The per-line `exp` and `sin_cos` are the
//! branch-free polynomials of `fastmath` (a few ulp), which vectorize too.
//!
//! Two exact-to-rounding economies: the `F_i` terms are kept only where `e^{-k_i h}` exceeds
//! 4e-18 (`k_i h < 40`; deeper, `F_i <= e^{-k_i h}` is below the rounding of `R_i` at the
//! surface); and the `R_i` terms are sorted by decreasing `k_i`, so that walking down the line a
//! term whose `e^{k_i z}` has fallen below 1e-17 (and every shorter wave before it) is dropped
//! from the remaining points.
//!
//! The per-line state (`Z_i` and the ratios, four numbers per term) lives in a thread-local
//! buffer that grows once to the largest sea seen: no allocation per call.

use std::cell::RefCell;

use nalgebra::Vector3;

use crate::error::{HydroError, positive};
use crate::fastmath::{exp, sin_cos};
use crate::spectrum::Component;
use crate::waves::{FluidKinematics, WaveField, wavenumber};

/// `F_i` terms are kept while `k_i h` is below this (`e^{-40} = 4e-18`).
const FALLING_KH_LIMIT: f64 = 40.0;
/// A rising term is dropped once `e^{k z}` falls below this along a line.
const NEGLIGIBLE_SQUARED: f64 = 1e-34;
const LANES: usize = 4;

/// The exponential terms of all components, one entry per quantity (structure of arrays); the
/// rising terms first, by decreasing wavenumber, then the falling ones.
#[derive(Clone, Debug, Default, PartialEq)]
struct Terms {
    /// `kappa`: `k` (rising) or `-k` (falling), 1/m.
    depth_rate: Vec<f64>,
    /// `0` (rising) or `-2 k h` (falling).
    depth_offset: Vec<f64>,
    /// `k cos b`, `k sin b` (1/m).
    kx: Vec<f64>,
    ky: Vec<f64>,
    omega: Vec<f64>,
    phase: Vec<f64>,
    /// Weights of `Re Z` and `Im Z` in each output (velocity and acceleration components,
    /// pressure per unit density).
    ux: Vec<f64>,
    uy: Vec<f64>,
    uz: Vec<f64>,
    ax: Vec<f64>,
    ay: Vec<f64>,
    az: Vec<f64>,
    p: Vec<f64>,
    rising: usize,
}

impl Terms {
    fn len(&self) -> usize {
        self.kx.len()
    }

    fn push(&mut self, wave: &Wave, falling: bool, water_depth: f64) {
        let sign = if falling { -1.0 } else { 1.0 };
        self.depth_rate.push(sign * wave.k);
        self.depth_offset.push(if falling {
            -2.0 * wave.k * water_depth
        } else {
            0.0
        });
        self.kx.push(wave.k * wave.cos);
        self.ky.push(wave.k * wave.sin);
        self.omega.push(wave.omega);
        self.phase.push(wave.phase);
        self.ux.push(wave.velocity * wave.cos);
        self.uy.push(wave.velocity * wave.sin);
        self.uz.push(sign * wave.velocity);
        self.ax.push(wave.acceleration * wave.cos);
        self.ay.push(wave.acceleration * wave.sin);
        self.az.push(-sign * wave.acceleration);
        self.p.push(wave.pressure);
    }
}

/// One component's constants.
struct Wave {
    k: f64,
    omega: f64,
    cos: f64,
    sin: f64,
    phase: f64,
    /// `omega a / (1 - e^{-2kh})`, `omega^2 a / (1 - e^{-2kh})`, `g a / (1 + e^{-2kh})`.
    velocity: f64,
    acceleration: f64,
    pressure: f64,
}

/// The elevation's constants per component (structure of arrays).
#[derive(Clone, Debug, Default, PartialEq)]
struct Surface {
    kx: Vec<f64>,
    ky: Vec<f64>,
    omega: Vec<f64>,
    phase: Vec<f64>,
    amplitude: Vec<f64>,
}

/// A sea state of linear components (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct IrregularSea {
    components: Vec<Component>,
    water_depth: f64,
    gravity: f64,
    terms: Terms,
    surface: Surface,
}

thread_local! {
    /// Per-line state of [`IrregularSea::for_each_on_line`]: `Z` and the ratio, per term.
    static SCRATCH: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
}

impl IrregularSea {
    /// The sea of `components` in water `water_depth` (m) deep under `gravity` (m/s^2).
    /// Components of zero amplitude or zero frequency (a level shift) are left out.
    ///
    /// # Errors
    /// [`HydroError::NotPositive`] for the depth or gravity; [`HydroError::InvalidSea`] for a
    /// component with a negative or non-finite amplitude, frequency, heading or phase, or when
    /// the amplitudes add up to the water depth (a trough could reach the seabed).
    pub fn new(
        components: Vec<Component>,
        water_depth: f64,
        gravity: f64,
    ) -> Result<Self, HydroError> {
        positive("water_depth", water_depth)?;
        positive("gravity", gravity)?;
        let bad = |i: usize, what: &str, value: f64| HydroError::InvalidSea {
            field: format!("waves component {i} {what}"),
            value: value.to_string(),
            reason: "must be finite and non-negative".into(),
        };
        for (i, c) in components.iter().enumerate() {
            for (what, value, ok) in [
                ("frequency", c.frequency, c.frequency >= 0.0),
                ("amplitude", c.amplitude, c.amplitude >= 0.0),
                ("heading", c.heading, true),
                ("phase", c.phase, true),
            ] {
                if !(value.is_finite() && ok) {
                    return Err(bad(i, what, value));
                }
            }
        }
        let total: f64 = components.iter().map(|c| c.amplitude).sum();
        if total >= water_depth {
            return Err(HydroError::InvalidSea {
                field: "waves".into(),
                value: format!("{total} m of summed amplitudes"),
                reason: format!("must be below the water depth {water_depth} m"),
            });
        }
        let mut waves = Vec::with_capacity(components.len());
        for c in components
            .iter()
            .filter(|c| c.amplitude > 0.0 && c.frequency > 0.0)
        {
            let omega = std::f64::consts::TAU * c.frequency;
            let k = wavenumber(omega, water_depth, gravity)?;
            let exp_minus_2kh = (-2.0 * k * water_depth).exp();
            let sinh_denominator = -(-2.0 * k * water_depth).exp_m1();
            let (sin, cos) = c.heading.sin_cos();
            waves.push(Wave {
                k,
                omega,
                cos,
                sin,
                phase: c.phase,
                velocity: omega * c.amplitude / sinh_denominator,
                acceleration: omega * omega * c.amplitude / sinh_denominator,
                pressure: gravity * c.amplitude / (1.0 + exp_minus_2kh),
            });
        }
        let mut surface = Surface::default();
        for (wave, c) in waves.iter().zip(
            components
                .iter()
                .filter(|c| c.amplitude > 0.0 && c.frequency > 0.0),
        ) {
            surface.kx.push(wave.k * wave.cos);
            surface.ky.push(wave.k * wave.sin);
            surface.omega.push(wave.omega);
            surface.phase.push(wave.phase);
            surface.amplitude.push(c.amplitude);
        }
        waves.sort_by(|a, b| b.k.total_cmp(&a.k));
        let mut terms = Terms::default();
        for wave in &waves {
            terms.push(wave, false, water_depth);
        }
        terms.rising = terms.len();
        for wave in waves
            .iter()
            .filter(|w| w.k * water_depth < FALLING_KH_LIMIT)
        {
            terms.push(wave, true, water_depth);
        }
        Ok(Self {
            components,
            water_depth,
            gravity,
            terms,
            surface,
        })
    }

    /// The components as given.
    #[must_use]
    pub fn components(&self) -> &[Component] {
        &self.components
    }

    /// Water depth h (m).
    #[must_use]
    pub fn water_depth(&self) -> f64 {
        self.water_depth
    }

    /// Gravity g (m/s^2).
    #[must_use]
    pub fn gravity(&self) -> f64 {
        self.gravity
    }

    /// The variance of the elevation, `sum a_i^2 / 2` (m^2).
    #[must_use]
    pub fn variance(&self) -> f64 {
        self.components
            .iter()
            .map(|c| 0.5 * c.amplitude.powi(2))
            .sum()
    }

    /// Number of exponential terms the kinematics sum (components, plus their finite-depth
    /// halves where those matter).
    #[must_use]
    pub fn term_count(&self) -> usize {
        self.terms.len()
    }

    /// The kinematics at one point: every term evaluated directly.
    fn point(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        let s = &self.terms;
        let mut sums = Sums::default();
        for i in 0..s.len() {
            let theta = s.kx[i] * x + s.ky[i] * y - s.omega[i] * t + s.phase[i];
            let (sin, cos) = sin_cos(theta);
            let factor = exp(s.depth_rate[i] * z + s.depth_offset[i]);
            sums.add(s, i, i % LANES, factor * cos, factor * sin);
        }
        sums.finish()
    }

    /// The line walk of [`WaveField::for_each_on_line`] with the state in `scratch`.
    #[inline]
    fn walk<F>(
        &self,
        scratch: &mut Vec<f64>,
        origin: &Vector3<f64>,
        delta: &Vector3<f64>,
        count: usize,
        t: f64,
        mut visit: F,
    ) where
        F: FnMut(usize, &FluidKinematics),
    {
        let s = &self.terms;
        let n = s.len();
        scratch.resize(4 * n, 0.0);
        let (z_re, rest) = scratch.split_at_mut(n);
        let (z_im, rest) = rest.split_at_mut(n);
        let (r_re, r_im) = rest.split_at_mut(n);
        for i in 0..n {
            let theta = s.kx[i] * origin.x + s.ky[i] * origin.y - s.omega[i] * t + s.phase[i];
            let (sin, cos) = sin_cos(theta);
            let factor = exp(s.depth_rate[i] * origin.z + s.depth_offset[i]);
            z_re[i] = factor * cos;
            z_im[i] = factor * sin;
            let (sin, cos) = sin_cos(s.kx[i] * delta.x + s.ky[i] * delta.y);
            let ratio = exp(s.depth_rate[i] * delta.z);
            r_re[i] = ratio * cos;
            r_im[i] = ratio * sin;
        }
        let mut first = 0;
        for point in 0..count {
            while first < s.rising
                && z_re[first] * z_re[first] + z_im[first] * z_im[first] < NEGLIGIBLE_SQUARED
            {
                first += 1;
            }
            let mut sums = Sums::default();
            let chunks = (n - first) / LANES;
            for chunk in 0..chunks {
                let base = first + chunk * LANES;
                for lane in 0..LANES {
                    let i = base + lane;
                    let (re, im) = (z_re[i], z_im[i]);
                    sums.add(s, i, lane, re, im);
                    z_re[i] = re * r_re[i] - im * r_im[i];
                    z_im[i] = re * r_im[i] + im * r_re[i];
                }
            }
            for i in first + chunks * LANES..n {
                let (re, im) = (z_re[i], z_im[i]);
                sums.add(s, i, 0, re, im);
                z_re[i] = re * r_re[i] - im * r_im[i];
                z_im[i] = re * r_im[i] + im * r_re[i];
            }
            visit(point, &sums.finish());
        }
    }
}

/// Running sums of the outputs in `LANES` independent lanes (so the additions vectorize).
#[derive(Default)]
struct Sums {
    ux: [f64; LANES],
    uy: [f64; LANES],
    uz: [f64; LANES],
    ax: [f64; LANES],
    ay: [f64; LANES],
    az: [f64; LANES],
    p: [f64; LANES],
}

impl Sums {
    /// Adds term `i` of value `re + i im` into `lane`.
    #[inline(always)]
    fn add(&mut self, s: &Terms, i: usize, lane: usize, re: f64, im: f64) {
        self.ux[lane] += s.ux[i] * re;
        self.uy[lane] += s.uy[i] * re;
        self.uz[lane] += s.uz[i] * im;
        self.ax[lane] += s.ax[i] * im;
        self.ay[lane] += s.ay[i] * im;
        self.az[lane] += s.az[i] * re;
        self.p[lane] += s.p[i] * re;
    }

    #[inline(always)]
    fn finish(&self) -> FluidKinematics {
        let total = |v: &[f64; LANES]| (v[0] + v[1]) + (v[2] + v[3]);
        FluidKinematics {
            velocity: Vector3::new(total(&self.ux), total(&self.uy), total(&self.uz)),
            acceleration: Vector3::new(total(&self.ax), total(&self.ay), total(&self.az)),
            dynamic_pressure: total(&self.p),
        }
    }
}

impl WaveField for IrregularSea {
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        let s = &self.surface;
        let mut lanes = [0.0; LANES];
        for i in 0..s.kx.len() {
            let theta = s.kx[i] * x + s.ky[i] * y - s.omega[i] * t + s.phase[i];
            lanes[i % LANES] += s.amplitude[i] * sin_cos(theta).1;
        }
        (lanes[0] + lanes[1]) + (lanes[2] + lanes[3])
    }

    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        self.point(x, y, z, t)
    }

    /// Geometric sequences along the line (module docs), walked downward so that the rising
    /// exponentials only shrink.
    #[inline]
    fn for_each_on_line<F>(
        &self,
        start: &Vector3<f64>,
        step: &Vector3<f64>,
        count: usize,
        t: f64,
        mut visit: F,
    ) where
        F: FnMut(usize, &FluidKinematics),
    {
        if count == 0 {
            return;
        }
        let last = count - 1;
        let upward = step.z > 0.0;
        let (origin, delta) = if upward {
            (start + step * last as f64, -step)
        } else {
            (*start, *step)
        };
        let index = |n: usize| if upward { last - n } else { n };
        SCRATCH.with(|cell| match cell.try_borrow_mut() {
            Ok(mut scratch) => {
                self.walk(&mut scratch, &origin, &delta, count, t, |n, kin| {
                    visit(index(n), kin);
                });
            }
            // Re-entered from `visit` (not done by the Morison model): a buffer of its own.
            Err(_) => {
                let mut scratch = Vec::new();
                self.walk(&mut scratch, &origin, &delta, count, t, |n, kin| {
                    visit(index(n), kin);
                });
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectrum::{Discretization, DiscretizationOptions, Spectrum, Spreading};
    use crate::waves::AiryWave;
    use approx::assert_relative_eq;

    fn sea(depth: f64, spreading: Option<Spreading>, seed: u64) -> IrregularSea {
        let spectrum = Spectrum::jonswap(7.0, 12.5, 3.3).unwrap();
        let components = spectrum
            .discretize(&DiscretizationOptions {
                component_count: 60,
                discretization: Discretization::EqualFrequency,
                frequency_range: Some((0.02, 0.4)),
                heading: 0.2,
                spreading,
                seed,
            })
            .unwrap();
        IrregularSea::new(components, depth, 9.81).unwrap()
    }

    /// The same sea as a sum of `AiryWave`s, each with its phase as a time shift.
    fn reference(sea: &IrregularSea, x: f64, y: f64, z: f64, t: f64) -> (f64, FluidKinematics) {
        let mut eta = 0.0;
        let mut sum = FluidKinematics::default();
        for c in sea.components() {
            let wave = AiryWave::new(
                2.0 * c.amplitude,
                1.0 / c.frequency,
                c.heading,
                sea.water_depth(),
                9.81,
            )
            .unwrap();
            let shifted = t - c.phase / wave.angular_frequency();
            eta += wave.elevation(x, y, shifted);
            let k = wave.kinematics(x, y, z, shifted);
            sum.velocity += k.velocity;
            sum.acceleration += k.acceleration;
            sum.dynamic_pressure += k.dynamic_pressure;
        }
        (eta, sum)
    }

    fn close(a: &FluidKinematics, b: &FluidKinematics, tolerance: f64) -> bool {
        let scale = b.velocity.norm() + b.acceleration.norm() + 1e-3;
        (a.velocity - b.velocity).norm() <= tolerance * scale
            && (a.acceleration - b.acceleration).norm() <= tolerance * scale
            && (a.dynamic_pressure - b.dynamic_pressure).abs() <= tolerance * 9.81 * scale
    }

    #[test]
    fn the_sum_is_the_sum_of_airy_waves() {
        let spread = Some(Spreading {
            exponent: 4.0,
            direction_count: 5,
        });
        // Deep water (the paper's) and intermediate depth, where the F terms matter.
        for (depth, spreading) in [(914.4, None), (60.0, None), (60.0, spread)] {
            let sea = sea(depth, spreading, 5);
            for (x, y, z, t) in [
                (0.0, 0.0, 0.0, 0.0),
                (3.0, -2.0, -10.0, 123.4),
                (-7.0, 1.0, -55.0, 10_000.0),
            ] {
                let (eta, kin) = reference(&sea, x, y, z, t);
                // The reference's time shift t - phi/omega rounds the phase at omega t eps,
                // 4e-12 rad at t = 1e4 s: the tolerance is that, summed over 60 components.
                assert_relative_eq!(sea.elevation(x, y, t), eta, epsilon = 1e-10);
                assert!(
                    close(&sea.kinematics(x, y, z, t), &kin, 1e-10),
                    "{depth} {z}"
                );
            }
        }
    }

    #[test]
    fn line_walk_matches_pointwise_evaluation() {
        for depth in [914.4, 60.0] {
            let sea = sea(depth, None, 9);
            let start = Vector3::new(1.0, -2.0, -0.5);
            for step in [
                Vector3::new(0.05, 0.01, -1.4),
                Vector3::new(-0.02, 0.0, 1.2),
                Vector3::new(0.3, 0.1, 0.0),
            ] {
                let count = 40;
                let mut seen = [false; 40];
                let t = 3456.7;
                let start = if step.z > 0.0 {
                    start - step * 39.0
                } else {
                    start
                };
                sea.for_each_on_line(&start, &step, count, t, |i, kin| {
                    let p = start + step * i as f64;
                    assert!(close(kin, &sea.kinematics(p.x, p.y, p.z, t), 1e-12), "{i}");
                    seen[i] = true;
                });
                assert!(seen.iter().all(|s| *s));
            }
        }
    }

    #[test]
    fn elevation_follows_the_seed() {
        let a = sea(914.4, None, 1);
        let b = sea(914.4, None, 1);
        let c = sea(914.4, None, 2);
        let record = |s: &IrregularSea| {
            (0..200)
                .map(|i| s.elevation(0.0, 0.0, i as f64))
                .collect::<Vec<_>>()
        };
        assert_eq!(record(&a), record(&b));
        let (ra, rc) = (record(&a), record(&c));
        let difference: f64 = ra.iter().zip(&rc).map(|(x, y)| (x - y).powi(2)).sum();
        assert!(difference > 1.0, "{difference}");
    }

    #[test]
    fn bad_components_are_rejected() {
        let component = Component {
            frequency: 0.1,
            amplitude: 1.0,
            heading: 0.0,
            phase: 0.0,
        };
        let mut bad = component;
        bad.amplitude = -1.0;
        assert!(matches!(
            IrregularSea::new(vec![component, bad], 100.0, 9.81),
            Err(HydroError::InvalidSea { field, .. }) if field == "waves component 1 amplitude"
        ));
        let tall = Component {
            amplitude: 60.0,
            ..component
        };
        assert!(matches!(
            IrregularSea::new(vec![tall, tall], 100.0, 9.81),
            Err(HydroError::InvalidSea { .. })
        ));
        // Still water: no components is a calm sea.
        let calm = IrregularSea::new(Vec::new(), 100.0, 9.81).unwrap();
        assert_eq!(calm.elevation(1.0, 2.0, 3.0), 0.0);
        assert_eq!(
            calm.kinematics(1.0, 2.0, -3.0, 3.0),
            FluidKinematics::default()
        );
    }
}
