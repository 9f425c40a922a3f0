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
//! that the compiler vectorizes across components (terms in blocks of four, one array per quantity). The per-line `exp` and `sin_cos` are the
//! branch-free polynomials of `fastmath` (a few ulp), which vectorize too.
//!
//! Two exact-to-rounding economies: the `F_i` terms are kept only where `e^{-k_i h}` exceeds
//! 4e-18 (`k_i h < 40`; deeper, `F_i <= e^{-k_i h}` is below the rounding of `R_i` at the
//! surface); and the `R_i` terms are sorted by decreasing `k_i`, so that walking down the line a
//! term whose `e^{k_i z}` has fallen below 1e-17 (and every shorter wave before it) is dropped
//! from the remaining points.
//!
//! The per-line state (`Z_i` and the ratios, four numbers per term) lives in a thread-local
//! buffer that grows once to the largest sea seen: no allocation per call. Blocks of rising
//! terms are dropped whole, once all four are negligible.

use std::cell::RefCell;

use nalgebra::Vector3;

use crate::error::{HydroError, positive};
use crate::fastmath::{exp, sin_cos};
use crate::spectrum::Component;
use crate::waves::{FluidKinematics, WaveField, wavenumber};

/// `F_i` terms are kept while `k_i h` is below this (`e^{-40} = 4e-18`).
const FALLING_KH_LIMIT: f64 = 40.0;
/// A block of rising terms is dropped once every `|e^{k z}|^2` in it falls below this.
const NEGLIGIBLE_SQUARED: f64 = 1e-34;
const LANES: usize = 4;
type Lanes = [f64; LANES];

/// Four exponential terms, one array per quantity (the lanes vectorize). Unused lanes of the
/// last block have zero weights.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Block {
    /// `kappa`: `k` (rising) or `-k` (falling), 1/m.
    depth_rate: Lanes,
    /// `0` (rising) or `-2 k h` (falling).
    depth_offset: Lanes,
    /// `k cos b`, `k sin b` (1/m), `omega` (rad/s), `phi` (rad).
    kx: Lanes,
    ky: Lanes,
    omega: Lanes,
    phase: Lanes,
    /// Weights of `Re Z` and `Im Z` in each output (velocity and acceleration components,
    /// pressure per unit density).
    ux: Lanes,
    uy: Lanes,
    uz: Lanes,
    ax: Lanes,
    ay: Lanes,
    az: Lanes,
    p: Lanes,
}

/// The elevation's constants, four components per block.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct SurfaceBlock {
    kx: Lanes,
    ky: Lanes,
    omega: Lanes,
    phase: Lanes,
    amplitude: Lanes,
}

/// One component's constants.
struct Wave {
    k: f64,
    omega: f64,
    cos: f64,
    sin: f64,
    phase: f64,
    amplitude: f64,
    /// `omega a / (1 - e^{-2kh})`, `omega^2 a / (1 - e^{-2kh})`, `g a / (1 + e^{-2kh})`.
    velocity: f64,
    acceleration: f64,
    pressure: f64,
}

/// A sea state of linear components (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct IrregularSea {
    components: Vec<Component>,
    water_depth: f64,
    gravity: f64,
    /// The rising terms by decreasing wavenumber, then the falling ones.
    blocks: Vec<Block>,
    /// Number of blocks of rising terms.
    rising_blocks: usize,
    surface: Vec<SurfaceBlock>,
    term_count: usize,
    /// Whether any term has a `y` velocity (heading off the X axis).
    spread: bool,
}

/// Per-line state of a block: `Z` and the ratio.
#[derive(Clone, Copy, Debug, Default)]
struct Walker {
    re: Lanes,
    im: Lanes,
    ratio_re: Lanes,
    ratio_im: Lanes,
}

thread_local! {
    /// Per-line state of [`IrregularSea::for_each_on_line`].
    static SCRATCH: RefCell<Vec<Walker>> = const { RefCell::new(Vec::new()) };
}

fn blocks_of(waves: &[&Wave], falling: bool, water_depth: f64) -> Vec<Block> {
    let sign = if falling { -1.0 } else { 1.0 };
    waves
        .chunks(LANES)
        .map(|chunk| {
            let mut b = Block::default();
            for (l, w) in chunk.iter().enumerate() {
                b.depth_rate[l] = sign * w.k;
                b.depth_offset[l] = if falling {
                    -2.0 * w.k * water_depth
                } else {
                    0.0
                };
                b.kx[l] = w.k * w.cos;
                b.ky[l] = w.k * w.sin;
                b.omega[l] = w.omega;
                b.phase[l] = w.phase;
                b.ux[l] = w.velocity * w.cos;
                b.uy[l] = w.velocity * w.sin;
                b.uz[l] = sign * w.velocity;
                b.ax[l] = w.acceleration * w.cos;
                b.ay[l] = w.acceleration * w.sin;
                b.az[l] = -sign * w.acceleration;
                b.p[l] = w.pressure;
            }
            b
        })
        .collect()
}

impl Block {
    /// `Z = e^{kappa z + offset} e^{i theta}` of each lane at `(x, y, z, t)`.
    #[inline(always)]
    fn values(&self, x: f64, y: f64, z: f64, t: f64) -> (Lanes, Lanes) {
        let mut re = [0.0; LANES];
        let mut im = [0.0; LANES];
        for l in 0..LANES {
            let theta = self.kx[l] * x + self.ky[l] * y - self.omega[l] * t + self.phase[l];
            let (sin, cos) = sin_cos(theta);
            let factor = exp(self.depth_rate[l] * z + self.depth_offset[l]);
            re[l] = factor * cos;
            im[l] = factor * sin;
        }
        (re, im)
    }

    /// The ratio `e^{kappa dz + i k d.dx}` of each lane for the step `delta`.
    #[inline(always)]
    fn ratios(&self, delta: &Vector3<f64>) -> (Lanes, Lanes) {
        let mut re = [0.0; LANES];
        let mut im = [0.0; LANES];
        for l in 0..LANES {
            let (sin, cos) = sin_cos(self.kx[l] * delta.x + self.ky[l] * delta.y);
            let ratio = exp(self.depth_rate[l] * delta.z);
            re[l] = ratio * cos;
            im[l] = ratio * sin;
        }
        (re, im)
    }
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
                amplitude: c.amplitude,
                velocity: omega * c.amplitude / sinh_denominator,
                acceleration: omega * omega * c.amplitude / sinh_denominator,
                pressure: gravity * c.amplitude / (1.0 + exp_minus_2kh),
            });
        }
        let surface = waves
            .chunks(LANES)
            .map(|chunk| {
                let mut b = SurfaceBlock::default();
                for (l, w) in chunk.iter().enumerate() {
                    b.kx[l] = w.k * w.cos;
                    b.ky[l] = w.k * w.sin;
                    b.omega[l] = w.omega;
                    b.phase[l] = w.phase;
                    b.amplitude[l] = w.amplitude;
                }
                b
            })
            .collect();
        waves.sort_by(|a, b| b.k.total_cmp(&a.k));
        let rising: Vec<&Wave> = waves.iter().collect();
        let spread = waves.iter().any(|w| w.sin != 0.0);
        let falling: Vec<&Wave> = waves
            .iter()
            .filter(|w| w.k * water_depth < FALLING_KH_LIMIT)
            .collect();
        let mut blocks = blocks_of(&rising, false, water_depth);
        let rising_blocks = blocks.len();
        blocks.extend(blocks_of(&falling, true, water_depth));
        Ok(Self {
            components,
            water_depth,
            gravity,
            blocks,
            rising_blocks,
            surface,
            term_count: rising.len() + falling.len(),
            spread,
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
        self.term_count
    }

    /// The line walk of [`WaveField::for_each_on_line`] with the state in `scratch`; `SPREAD`
    /// is false when every `k sin b` weight is zero.
    #[inline]
    fn walk<const SPREAD: bool, F>(
        &self,
        scratch: &mut Vec<Walker>,
        origin: &Vector3<f64>,
        delta: &Vector3<f64>,
        count: usize,
        t: f64,
        mut visit: F,
    ) where
        F: FnMut(usize, &FluidKinematics),
    {
        scratch.clear();
        scratch.extend(self.blocks.iter().map(|block| {
            let (re, im) = block.values(origin.x, origin.y, origin.z, t);
            let (ratio_re, ratio_im) = block.ratios(delta);
            Walker {
                re,
                im,
                ratio_re,
                ratio_im,
            }
        }));
        let mut first = 0;
        for point in 0..count {
            while first < self.rising_blocks && {
                let w = &scratch[first];
                (0..LANES).all(|l| w.re[l] * w.re[l] + w.im[l] * w.im[l] < NEGLIGIBLE_SQUARED)
            } {
                first += 1;
            }
            let mut sums = Sums::default();
            for (block, walker) in self.blocks[first..].iter().zip(&mut scratch[first..]) {
                sums.add::<SPREAD>(block, &walker.re, &walker.im);
                for l in 0..LANES {
                    let (re, im) = (walker.re[l], walker.im[l]);
                    walker.re[l] = re * walker.ratio_re[l] - im * walker.ratio_im[l];
                    walker.im[l] = re * walker.ratio_im[l] + im * walker.ratio_re[l];
                }
            }
            visit(point, &sums.finish());
        }
    }
}

/// Running sums of the outputs in `LANES` independent lanes (so the additions vectorize).
#[derive(Default)]
struct Sums {
    ux: Lanes,
    uy: Lanes,
    uz: Lanes,
    ax: Lanes,
    ay: Lanes,
    az: Lanes,
    p: Lanes,
}

impl Sums {
    /// Adds the block's terms of values `re + i im`; the `y` components only if `SPREAD`
    /// (a long-crested sea along +X has none, and five sums fit the registers where seven
    /// spill).
    #[inline(always)]
    fn add<const SPREAD: bool>(&mut self, b: &Block, re: &Lanes, im: &Lanes) {
        for l in 0..LANES {
            self.ux[l] += b.ux[l] * re[l];
            self.uz[l] += b.uz[l] * im[l];
            self.ax[l] += b.ax[l] * im[l];
            self.az[l] += b.az[l] * re[l];
            self.p[l] += b.p[l] * re[l];
            if SPREAD {
                self.uy[l] += b.uy[l] * re[l];
                self.ay[l] += b.ay[l] * im[l];
            }
        }
    }

    #[inline(always)]
    fn finish(&self) -> FluidKinematics {
        let total = |v: &Lanes| (v[0] + v[1]) + (v[2] + v[3]);
        FluidKinematics {
            velocity: Vector3::new(total(&self.ux), total(&self.uy), total(&self.uz)),
            acceleration: Vector3::new(total(&self.ax), total(&self.ay), total(&self.az)),
            dynamic_pressure: total(&self.p),
        }
    }
}

impl WaveField for IrregularSea {
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        let mut lanes = [0.0; LANES];
        for b in &self.surface {
            for (l, lane) in lanes.iter_mut().enumerate() {
                let theta = b.kx[l] * x + b.ky[l] * y - b.omega[l] * t + b.phase[l];
                *lane += b.amplitude[l] * sin_cos(theta).1;
            }
        }
        (lanes[0] + lanes[1]) + (lanes[2] + lanes[3])
    }

    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        let mut sums = Sums::default();
        for block in &self.blocks {
            let (re, im) = block.values(x, y, z, t);
            sums.add::<true>(block, &re, &im);
        }
        sums.finish()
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
        let (origin, delta, upward) = crate::waves::downward_walk(start, step, last);
        let index = |n: usize| if upward { last - n } else { n };
        SCRATCH.with(|cell| {
            // Re-entered from `visit` (not done by the Morison model): a buffer of its own.
            let mut own = Vec::new();
            let mut borrowed = cell.try_borrow_mut();
            let scratch = match borrowed.as_deref_mut() {
                Ok(scratch) => scratch,
                Err(_) => &mut own,
            };
            let visit = |n: usize, kin: &FluidKinematics| visit(index(n), kin);
            if self.spread {
                self.walk::<true, _>(scratch, &origin, &delta, count, t, visit);
            } else {
                self.walk::<false, _>(scratch, &origin, &delta, count, t, visit);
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
        sea_along(0.2, depth, spreading, seed)
    }

    fn sea_along(
        heading: f64,
        depth: f64,
        spreading: Option<Spreading>,
        seed: u64,
    ) -> IrregularSea {
        let spectrum = Spectrum::jonswap(7.0, 12.5, 3.3).unwrap();
        let components = spectrum
            .discretize(&DiscretizationOptions {
                component_count: 60,
                discretization: Discretization::EqualFrequency,
                frequency_range: Some((0.02, 0.4)),
                heading,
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
        // Oblique (seven sums) and along +X (the long-crested five-sum path).
        for (heading, depth) in [(0.2, 914.4), (0.2, 60.0), (0.0, 914.4), (0.0, 60.0)] {
            let sea = sea_along(heading, depth, None, 9);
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
