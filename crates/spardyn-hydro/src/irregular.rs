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
//! Each component is carried as two complex numbers (m/s), its rising and falling halves
//! weighted by the velocity amplitude `v_i = omega_i a_i / (1 - e^{-2 k_i h})`:
//!
//! ```text
//! W_i  = v_i R_i e^{+i theta_i}                   (rising)
//! W'_i = v_i F_i e^{-i theta_i}                  (falling, the conjugate phase)
//! ```
//!
//! so that, with `S = W + W'` and `D = W - W'`, every output is one addition or one
//! multiply-add per component:
//!
//! ```text
//! u_h = sum Re S (along b_i)     w = sum Im S
//! du_h/dt = sum omega_i Im D     dw/dt = -sum omega_i Re D     p/rho = sum c_i Re S
//! ```
//!
//! with `c_i = (g / omega_i) tanh(k_i h)` (m/s). The falling half needs no transcendental of its
//! own: `W'_i = v_i e^{-2 k_i h} (cos theta_i - i sin theta_i) / R_i`.
//!
//! The Morison model samples the wave at evenly spaced points of a line (its strips,
//! [`IrregularSea::for_each_on_line`]). Along the line, `W_i` is a geometric sequence of ratio
//! `r_i = e^{k_i dz + i k_i d.dx}` for the step `d`, and `W'_i` one of ratio `1 / r_i`: the
//! line's set-up is one `exp` and one `sin_cos` for `W_i` at its first point and another pair
//! for `r_i`, per component; each further point costs per component one complex
//! multiplication per half and the five sums above (seven in a spread sea, where `u_h` and
//! `du_h/dt` are split along X and Y per component; a long-crested sea projects the two
//! horizontal sums once; one fewer where the caller needs no pressure, [`Pressure`]). The components are laid out in blocks of `LANES` = 8, one array per
//! quantity, so that the compiler vectorizes across components. The loops over components
//! (the set-up, the sums, the elevation) are each compiled for the baseline, for AVX2 with FMA
//! and for AVX-512, and run the calling thread's ([`crate::InstructionSet::current`]: the
//! caller's choice, else the best the processor has); with
//! AVX-512, whose 32 registers hold the sums of four points (two in a spread sea), the sums
//! take that many points a pass, so that each component's state is loaded and stored once for
//! them. The set-up's `exp` and `sin_cos`, and the elevation's `cos`, are the branch-free
//! polynomials of `fastmath` (a few ulp).
//!
//! # What is left out, and the bound on it
//! The components are sorted by increasing `k_i`. Walking down a line, a rising half whose
//! `R_i` has fallen below `1e-17` is dropped from the remaining points (blocks of short waves
//! are dropped whole, once every lane is negligible, checked every fourth point whatever the
//! build, and those negligible at the first point are not even set up); a falling half is
//! kept only on lines
//! whose deepest point `z_min` has `k_i (2h + z_min) < 40`, so that the dropped `F_i` are below
//! `e^{-40} = 4e-18` on the whole line (and a falling half goes with its rising one). Each
//! output is thus short of the full sum by less than `1e-17 sum_i |w_i|` (`w_i` the output's
//! weight of component `i`: `v_i`, `omega_i v_i` or `c_i v_i`), far below its rounding.
//!
//! The per-line state (`W`, `W'` and their ratios, eight numbers per component) lives in a
//! thread-local buffer that grows once to the largest sea seen: no allocation per call.

use std::cell::RefCell;
use std::ops::Range;

use nalgebra::Vector3;

use spardyn_isa::fastmath::{cos, exp, sin_cos};
use spardyn_isa::{InstructionSet, LANES, Lanes, MulAdd, lane_total, multiversion};

use crate::error::{HydroError, positive};
use crate::spectrum::Component;
use crate::waves::{FluidKinematics, LineKinematics, Pressure, WaveField, wavenumber};

/// A falling half is kept while `k (2h + z_min)` is below this (`e^{-40} = 4e-18`).
const FALLING_EXPONENT_LIMIT: f64 = 40.0;
/// A rising half is dropped once `e^{k z}` is below this, `e^{LN_NEGLIGIBLE}`.
const NEGLIGIBLE: f64 = 1e-17;
const LN_NEGLIGIBLE: f64 = -39.143_946_580_898_78;

/// The components' constants by increasing wavenumber, one vector per quantity (structure of
/// arrays), padded to whole blocks of `LANES` with components of zero weight.
#[derive(Clone, Debug, Default, PartialEq)]
struct Terms {
    /// `k` (1/m), and `k cos b`, `k sin b`.
    k: Vec<f64>,
    kx: Vec<f64>,
    ky: Vec<f64>,
    /// `omega` (rad/s), `phi` (rad), `a` (m).
    omega: Vec<f64>,
    phase: Vec<f64>,
    amplitude: Vec<f64>,
    /// `v = omega a / (1 - e^{-2kh})` (m/s).
    velocity: Vec<f64>,
    /// `v e^{-2kh}` (m/s) where `k h < 40`, else 0: the falling half's weight.
    falling: Vec<f64>,
    /// `c = (g / omega) tanh(kh)` (m/s): pressure per unit density and of velocity weight.
    pressure: Vec<f64>,
    /// `cos b`, `sin b`, `omega cos b`, `omega sin b` (for a spread sea).
    cos: Vec<f64>,
    sin: Vec<f64>,
    omega_cos: Vec<f64>,
    omega_sin: Vec<f64>,
    /// `(1e-17 v)^2`: `|W|^2` below this means `e^{kz} < 1e-17`. Infinite in the padding.
    negligible: Vec<f64>,
}

/// A sea state of linear components (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct IrregularSea {
    components: Vec<Component>,
    water_depth: f64,
    gravity: f64,
    terms: Terms,
    /// Number of leading blocks with a falling half (`k h < 40` in some lane).
    falling_blocks: usize,
    term_count: usize,
    /// `(cos b, sin b)` of a long-crested sea (every component along `b`); `None` when spread.
    heading: Option<(f64, f64)>,
}

/// Per-line state, laid out as [`Terms`]: `W`, `W'` and their ratios along the line.
#[derive(Debug, Default)]
struct State {
    re: Vec<f64>,
    im: Vec<f64>,
    ratio_re: Vec<f64>,
    ratio_im: Vec<f64>,
    falling_re: Vec<f64>,
    falling_im: Vec<f64>,
    falling_ratio_re: Vec<f64>,
    falling_ratio_im: Vec<f64>,
}

thread_local! {
    /// Per-line state of [`IrregularSea::for_each_on_line`].
    static SCRATCH: RefCell<State> = RefCell::new(State::default());
}

/// One component's constants.
struct Wave {
    k: f64,
    omega: f64,
    cos: f64,
    sin: f64,
    phase: f64,
    amplitude: f64,
    velocity: f64,
    falling: f64,
    pressure: f64,
}

impl Terms {
    /// `waves` sorted by increasing `k`.
    fn new(waves: &[Wave]) -> Self {
        let mut terms = Self::default();
        let padding = waves.len().next_multiple_of(LANES) - waves.len();
        let zero = Wave {
            k: 0.0,
            omega: 0.0,
            cos: 0.0,
            sin: 0.0,
            phase: 0.0,
            amplitude: 0.0,
            velocity: 0.0,
            falling: 0.0,
            pressure: 0.0,
        };
        for w in waves.iter().chain(std::iter::repeat_n(&zero, padding)) {
            terms.k.push(w.k);
            terms.kx.push(w.k * w.cos);
            terms.ky.push(w.k * w.sin);
            terms.omega.push(w.omega);
            terms.phase.push(w.phase);
            terms.amplitude.push(w.amplitude);
            terms.velocity.push(w.velocity);
            terms.falling.push(w.falling);
            terms.pressure.push(w.pressure);
            terms.cos.push(w.cos);
            terms.sin.push(w.sin);
            terms.omega_cos.push(w.omega * w.cos);
            terms.omega_sin.push(w.omega * w.sin);
            terms.negligible.push(if w.velocity > 0.0 {
                (NEGLIGIBLE * w.velocity).powi(2)
            } else {
                f64::INFINITY
            });
        }
        terms
    }

    fn len(&self) -> usize {
        self.k.len()
    }
}

/// `v[range]`.
#[inline(always)]
fn cut<'a>(v: &'a [f64], range: &std::ops::Range<usize>) -> &'a [f64] {
    &v[range.clone()]
}

/// `theta = k (x cos b + y sin b) - omega t + phi` (rad) of a component with `kx = k cos b`,
/// `ky = k sin b` (1/m), at `(x, y)` (m) and time `t` (s).
#[inline(always)]
fn phase(kx: f64, ky: f64, omega: f64, phi: f64, x: f64, y: f64, t: f64) -> f64 {
    kx * x + ky * y - omega * t + phi
}

multiversion! {
    /// `eta = sum a cos theta` at `(x, y)` (m) and time `t` (s), summed in `LANES` lanes.
    fn elevation_lanes<M>(terms: &Terms, x: f64, y: f64, t: f64) -> Lanes {
        let (kx, ky, omega, phi) = (
            blocks(&terms.kx),
            blocks(&terms.ky),
            blocks(&terms.omega),
            blocks(&terms.phase),
        );
        let amplitude = blocks(&terms.amplitude);
        let n = kx.len();
        let (ky, omega, phi, amplitude) = (&ky[..n], &omega[..n], &phi[..n], &amplitude[..n]);
        let mut lanes = [0.0; LANES];
        for j in 0..n {
            for l in 0..LANES {
                let theta = phase(kx[j][l], ky[j][l], omega[j][l], phi[j][l], x, y, t);
                lanes[l] += amplitude[j][l] * cos::<M>(theta);
            }
        }
        lanes
    }
}

multiversion! {
    /// `W` of the components `range` at `origin` (m) at time `t` (s), and `W'` if `FALLING`.
    /// The loop over components vectorizes.
    fn start<M, const FALLING: bool>(
        terms: &Terms,
        s: &mut State,
        range: std::ops::Range<usize>,
        origin: &Vector3<f64>,
        t: f64,
    ) {
        let part = |v| cut(v, &range);
        let (k, kx, ky) = (part(&terms.k), part(&terms.kx), part(&terms.ky));
        let (omega, phi) = (part(&terms.omega), part(&terms.phase));
        let (velocity, falling) = (part(&terms.velocity), part(&terms.falling));
        let (re, im) = (&mut s.re[range.clone()], &mut s.im[range.clone()]);
        let falling_re = &mut s.falling_re[range.clone()];
        let falling_im = &mut s.falling_im[range];
        let (x, y) = (origin.x, origin.y);
        for j in 0..k.len() {
            let (sin, cos) = sin_cos::<M>(phase(kx[j], ky[j], omega[j], phi[j], x, y, t));
            let rising = exp::<M>(k[j] * origin.z);
            let weight = velocity[j] * rising;
            re[j] = weight * cos;
            im[j] = weight * sin;
            if FALLING {
                // v e^{-2kh} / R (R is not below e^{-40} where v e^{-2kh} is not zero; the
                // floor only keeps an underflowed R of a short wave from giving 0/0).
                let weight = falling[j] / rising.max(f64::MIN_POSITIVE);
                falling_re[j] = weight * cos;
                falling_im[j] = -weight * sin;
            }
        }
    }
}

multiversion! {
    /// The ratios `r` of the components `range` for the step `delta` (m), and `1/r` if
    /// `FALLING`.
    fn set_ratios<M, const FALLING: bool>(
        terms: &Terms,
        s: &mut State,
        range: std::ops::Range<usize>,
        delta: &Vector3<f64>,
    ) {
        let part = |v| cut(v, &range);
        let (k, kx, ky) = (part(&terms.k), part(&terms.kx), part(&terms.ky));
        let ratio_re = &mut s.ratio_re[range.clone()];
        let ratio_im = &mut s.ratio_im[range.clone()];
        let falling_re = &mut s.falling_ratio_re[range.clone()];
        let falling_im = &mut s.falling_ratio_im[range];
        for j in 0..k.len() {
            let (sin, cos) = sin_cos::<M>(kx[j] * delta.x + ky[j] * delta.y);
            let ratio = exp::<M>(k[j] * delta.z);
            ratio_re[j] = ratio * cos;
            ratio_im[j] = ratio * sin;
            if FALLING {
                // As in `start`: the floor keeps 1/r finite where it multiplies a zero `W'`.
                let inverse = 1.0 / ratio.max(f64::MIN_POSITIVE);
                falling_re[j] = inverse * cos;
                falling_im[j] = -inverse * sin;
            }
        }
    }
}

impl State {
    /// Sizes the vectors for `n` components (growing them once to the largest sea seen).
    fn resize(&mut self, n: usize) {
        for v in [
            &mut self.re,
            &mut self.im,
            &mut self.ratio_re,
            &mut self.ratio_im,
            &mut self.falling_re,
            &mut self.falling_im,
            &mut self.falling_ratio_re,
            &mut self.falling_ratio_im,
        ] {
            v.resize(n, 0.0);
        }
    }

    /// Whether every rising half of block `j` is negligible (`e^{kz} < 1e-17`).
    fn negligible(&self, terms: &Terms, j: usize) -> bool {
        let lanes = j * LANES..(j + 1) * LANES;
        lanes
            .clone()
            .all(|i| self.re[i] * self.re[i] + self.im[i] * self.im[i] < terms.negligible[i])
    }
}

/// `(re, im) * (ratio_re, ratio_im)`.
#[inline(always)]
fn rotate<M: MulAdd>(re: f64, im: f64, ratio_re: f64, ratio_im: f64) -> (f64, f64) {
    (
        M::mul_add(re, ratio_re, -(im * ratio_im)),
        M::mul_add(re, ratio_im, im * ratio_re),
    )
}

/// Running sums of the outputs in `LANES` independent lanes (so the additions vectorize): the
/// horizontal ones along X and Y in a spread sea, along the heading in a long-crested one.
#[derive(Clone, Copy, Default)]
struct Sums {
    ux: Lanes,
    uy: Lanes,
    uz: Lanes,
    ax: Lanes,
    ay: Lanes,
    /// `sum omega Re D = -dw/dt`.
    minus_az: Lanes,
    p: Lanes,
}

/// `slice` as blocks of `LANES`.
fn blocks(slice: &[f64]) -> &[Lanes] {
    slice.as_chunks().0
}

fn blocks_mut(slice: &mut [f64]) -> &mut [Lanes] {
    slice.as_chunks_mut().0
}

/// The constants the sums weigh the state with, per block.
#[derive(Clone, Copy)]
struct Weights<'a> {
    omega: &'a [Lanes],
    pressure: &'a [Lanes],
    cos: &'a [Lanes],
    sin: &'a [Lanes],
    omega_cos: &'a [Lanes],
    omega_sin: &'a [Lanes],
}

impl<'a> Weights<'a> {
    fn of(terms: &'a Terms, range: std::ops::Range<usize>) -> Self {
        let part = |v: &'a [f64]| &blocks(v)[range.clone()];
        Self {
            omega: part(&terms.omega),
            pressure: part(&terms.pressure),
            cos: part(&terms.cos),
            sin: part(&terms.sin),
            omega_cos: part(&terms.omega_cos),
            omega_sin: part(&terms.omega_sin),
        }
    }
}

/// Adds to `sums[p]` the components of blocks `range` at `POINTS` successive points from the
/// state `s`, the falling halves if `FALLING`, advancing the state between the points and, if
/// `ADVANCE`, past the last one. `SPREAD` splits the horizontal sums per component; the
/// pressure is summed only if `PRESSURE`.
#[inline(always)]
fn add_points<
    const SPREAD: bool,
    const PRESSURE: bool,
    const FALLING: bool,
    const POINTS: usize,
    const ADVANCE: bool,
>(
    sums: &mut [Sums; POINTS],
    terms: &Terms,
    s: &mut State,
    range: std::ops::Range<usize>,
) {
    let w = Weights::of(terms, range.clone());
    fn part(v: &mut [f64], range: std::ops::Range<usize>) -> &mut [Lanes] {
        &mut blocks_mut(v)[range]
    }
    let ratios = [
        &blocks(&s.ratio_re)[range.clone()],
        &blocks(&s.ratio_im)[range.clone()],
        &blocks(&s.falling_ratio_re)[range.clone()],
        &blocks(&s.falling_ratio_im)[range.clone()],
    ];
    let (re, im) = (
        part(&mut s.re, range.clone()),
        part(&mut s.im, range.clone()),
    );
    let falling_re = part(&mut s.falling_re, range.clone());
    let falling_im = part(&mut s.falling_im, range);
    add_blocks::<SPREAD, PRESSURE, FALLING, POINTS, ADVANCE>(
        sums, w, re, im, falling_re, falling_im, ratios,
    );
}

impl Sums {
    /// The kinematics, the horizontal sums projected on `heading` in a long-crested sea.
    fn finish(&self, heading: Option<(f64, f64)>) -> FluidKinematics {
        let (ux, uy, ax, ay) = match heading {
            Some((cos, sin)) => {
                let (u, a) = (lane_total(&self.ux), lane_total(&self.ax));
                (cos * u, sin * u, cos * a, sin * a)
            }
            None => (
                lane_total(&self.ux),
                lane_total(&self.uy),
                lane_total(&self.ax),
                lane_total(&self.ay),
            ),
        };
        FluidKinematics {
            velocity: Vector3::new(ux, uy, lane_total(&self.uz)),
            acceleration: Vector3::new(ax, ay, -lane_total(&self.minus_az)),
            dynamic_pressure: lane_total(&self.p),
        }
    }
}

multiversion! {
    /// [`add_points`] on the blocks' slices: a function of its own, so that the compiler knows
    /// the slices apart (they are distinct arguments) and vectorizes across the lanes. Each
    /// component's state is loaded and stored once for the `POINTS` points.
    fn add_blocks<
        M,
        const SPREAD: bool,
        const PRESSURE: bool,
        const FALLING: bool,
        const POINTS: usize,
        const ADVANCE: bool,
    >(
        totals: &mut [Sums; POINTS],
        w: Weights<'_>,
        re: &mut [Lanes],
        im: &mut [Lanes],
        falling_re: &mut [Lanes],
        falling_im: &mut [Lanes],
        ratios: [&[Lanes]; 4],
    ) {
        let [ratio_re, ratio_im, falling_ratio_re, falling_ratio_im] = ratios;
        let n = re.len();
        let (im, falling_re, falling_im) =
            (&mut im[..n], &mut falling_re[..n], &mut falling_im[..n]);
        let (ratio_re, ratio_im) = (&ratio_re[..n], &ratio_im[..n]);
        let (falling_ratio_re, falling_ratio_im) = (&falling_ratio_re[..n], &falling_ratio_im[..n]);
        let (omega, pressure) = (&w.omega[..n], &w.pressure[..n]);
        let (cos, sin, omega_cos, omega_sin) = (
            &w.cos[..n],
            &w.sin[..n],
            &w.omega_cos[..n],
            &w.omega_sin[..n],
        );
        let mut all = *totals;
        for j in 0..n {
            for l in 0..LANES {
                let (mut w_re, mut w_im) = (re[j][l], im[j][l]);
                let (mut f_re, mut f_im) = if FALLING {
                    (falling_re[j][l], falling_im[j][l])
                } else {
                    (0.0, 0.0)
                };
                for (point, sums) in all.iter_mut().enumerate() {
                    let (sum_re, sum_im, difference_re, difference_im) = if FALLING {
                        (w_re + f_re, w_im + f_im, w_re - f_re, w_im - f_im)
                    } else {
                        (w_re, w_im, w_re, w_im)
                    };
                    if SPREAD {
                        sums.ux[l] = M::mul_add(cos[j][l], sum_re, sums.ux[l]);
                        sums.uy[l] = M::mul_add(sin[j][l], sum_re, sums.uy[l]);
                        sums.ax[l] = M::mul_add(omega_cos[j][l], difference_im, sums.ax[l]);
                        sums.ay[l] = M::mul_add(omega_sin[j][l], difference_im, sums.ay[l]);
                    } else {
                        sums.ux[l] += sum_re;
                        sums.ax[l] = M::mul_add(omega[j][l], difference_im, sums.ax[l]);
                    }
                    sums.uz[l] += sum_im;
                    sums.minus_az[l] = M::mul_add(omega[j][l], difference_re, sums.minus_az[l]);
                    if PRESSURE {
                        sums.p[l] = M::mul_add(pressure[j][l], sum_re, sums.p[l]);
                    }
                    if ADVANCE || point + 1 < POINTS {
                        (w_re, w_im) = rotate::<M>(w_re, w_im, ratio_re[j][l], ratio_im[j][l]);
                        if FALLING {
                            (f_re, f_im) = rotate::<M>(
                                f_re,
                                f_im,
                                falling_ratio_re[j][l],
                                falling_ratio_im[j][l],
                            );
                        }
                    }
                }
                if ADVANCE {
                    (re[j][l], im[j][l]) = (w_re, w_im);
                    if FALLING {
                        (falling_re[j][l], falling_im[j][l]) = (f_re, f_im);
                    }
                }
            }
        }
        *totals = all;
    }
}

impl IrregularSea {
    /// The sea of `components` in water `water_depth` (m) deep under `gravity` (m/s^2).
    /// Components of zero amplitude or zero frequency (a level shift) are left out.
    ///
    /// # Errors
    /// [`HydroError::NotPositive`] for the depth or gravity; [`HydroError::InvalidSea`] for a
    /// component with a negative or non-finite amplitude, frequency, heading or phase, or a
    /// frequency the dispersion relation cannot take in this depth (`omega^2 h / g` beyond a
    /// double's range, [`wavenumber`]).
    ///
    /// The amplitudes may add up past the depth: their sum is the elevation only when every
    /// phase lines up, and it grows as the square root of the component count for a given
    /// sea (the paper's sea as 100,000 components in 16 directions sums to 1.5 km), whereas
    /// the elevation's spread is `Hs / 4` however fine the discretization. The Wheeler map
    /// stays finite for any trough (`StretchMap`), and a trough below the keel wets no strip.
    pub fn new(
        components: Vec<Component>,
        water_depth: f64,
        gravity: f64,
    ) -> Result<Self, HydroError> {
        positive("water_depth", water_depth)?;
        positive("gravity", gravity)?;
        let bad = |i: usize, what: &str, value: f64| {
            HydroError::invalid_sea(
                format!("waves component {i} {what}"),
                value,
                "must be finite and non-negative",
            )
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
        let mut waves = Vec::with_capacity(components.len());
        for (i, c) in components
            .iter()
            .enumerate()
            .filter(|(_, c)| c.amplitude > 0.0 && c.frequency > 0.0)
        {
            let omega = std::f64::consts::TAU * c.frequency;
            let k = wavenumber(omega, water_depth, gravity).map_err(|e| {
                e.dispersion_blamed_on(format!("waves component {i} frequency"), c.frequency)
            })?;
            let kh = k * water_depth;
            let exp_minus_2kh = (-2.0 * kh).exp();
            let velocity = omega * c.amplitude / -(-2.0 * kh).exp_m1();
            let (sin, cos) = c.heading.sin_cos();
            waves.push(Wave {
                k,
                omega,
                cos,
                sin,
                phase: c.phase,
                amplitude: c.amplitude,
                velocity,
                falling: if kh < FALLING_EXPONENT_LIMIT {
                    velocity * exp_minus_2kh
                } else {
                    0.0
                },
                pressure: gravity / omega * kh.tanh(),
            });
        }
        waves.sort_by(|a, b| a.k.total_cmp(&b.k));
        let heading = match waves.first() {
            None => Some((1.0, 0.0)),
            Some(first) => waves
                .iter()
                .all(|w| (w.cos, w.sin) == (first.cos, first.sin))
                .then_some((first.cos, first.sin)),
        };
        let falling = waves.iter().filter(|w| w.falling > 0.0).count();
        Ok(Self {
            components,
            water_depth,
            gravity,
            terms: Terms::new(&waves),
            falling_blocks: falling.div_ceil(LANES),
            term_count: waves.len() + falling,
            heading,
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

    /// The walk down the `count` points `origin + n delta` (`delta.z <= 0`) of
    /// [`IrregularSea::for_each_on_line`] with the state in `s`; `SPREAD` when the components do
    /// not share one heading, and `PRESSURE` when the visitor reads the pressure (else zero).
    #[inline]
    fn walk<const SPREAD: bool, const PRESSURE: bool, F>(
        &self,
        s: &mut State,
        origin: &Vector3<f64>,
        delta: &Vector3<f64>,
        count: usize,
        t: f64,
        mut visit: F,
    ) where
        F: FnMut(usize, &FluidKinematics),
    {
        let terms = &self.terms;
        let deepest = origin.z + delta.z * (count - 1) as f64;
        let exponent = 2.0 * self.water_depth + deepest;
        let falling = (0..self.falling_blocks)
            .take_while(|j| terms.k[j * LANES] * exponent < FALLING_EXPONENT_LIMIT)
            .count();
        // Blocks already negligible at the first point (`k z < ln 1e-17` in lane 0, the
        // block's longest wave) are left out of the set-up too.
        let mut end = (0..terms.len() / LANES)
            .take_while(|j| terms.k[j * LANES] * origin.z >= LN_NEGLIGIBLE)
            .count();
        // The falling halves are set up only where they are paired with a rising half.
        let paired = falling.min(end) * LANES;
        s.resize(terms.len());
        start::<true>(terms, s, 0..paired, origin, t);
        start::<false>(terms, s, paired..end * LANES, origin, t);
        if count > 1 {
            set_ratios::<true>(terms, s, 0..paired, delta);
            set_ratios::<false>(terms, s, paired..end * LANES, delta);
        }
        // Where the registers hold the sums of several points (AVX-512's 32: four points' five
        // sums, two points' seven in a spread sea), that many points a pass: each component's
        // state is loaded and stored once for them. (More spill: four points of a spread sea
        // take 2.6 times as long as one.)
        let per_pass = match InstructionSet::current() {
            InstructionSet::Avx512 if SPREAD => 2,
            InstructionSet::Avx512 => 4,
            _ => 1,
        };
        let mut point = 0;
        while point < count {
            // Dropped at every fourth point whatever the pass, so that the builds sum the same
            // terms.
            if point % 4 == 0 {
                while end > 0 && s.negligible(terms, end - 1) {
                    end -= 1;
                }
            }
            let paired = falling.min(end);
            let (s, visit) = (&mut *s, &mut visit);
            point += match per_pass {
                4 if point + 4 <= count => {
                    self.pass::<SPREAD, PRESSURE, 4>(s, point, count, paired, end, visit)
                }
                2 if point + 2 <= count => {
                    self.pass::<SPREAD, PRESSURE, 2>(s, point, count, paired, end, visit)
                }
                _ => self.pass::<SPREAD, PRESSURE, 1>(s, point, count, paired, end, visit),
            };
        }
    }

    /// The points `point..point + P` of [`IrregularSea::walk`], with the blocks `..paired`
    /// summed with their falling halves and `paired..end` without; the number of points.
    #[inline(always)]
    fn pass<const SPREAD: bool, const PRESSURE: bool, const P: usize>(
        &self,
        s: &mut State,
        point: usize,
        count: usize,
        paired: usize,
        end: usize,
        visit: &mut impl FnMut(usize, &FluidKinematics),
    ) -> usize {
        let terms = &self.terms;
        let mut sums = [Sums::default(); P];
        if point + P < count {
            add_points::<SPREAD, PRESSURE, true, P, true>(&mut sums, terms, s, 0..paired);
            add_points::<SPREAD, PRESSURE, false, P, true>(&mut sums, terms, s, paired..end);
        } else {
            add_points::<SPREAD, PRESSURE, true, P, false>(&mut sums, terms, s, 0..paired);
            add_points::<SPREAD, PRESSURE, false, P, false>(&mut sums, terms, s, paired..end);
        }
        for (i, sum) in sums.iter().enumerate() {
            visit(point + i, &sum.finish(self.heading));
        }
        P
    }

    /// `f` with the thread's scratch state (or a state of its own if re-entered from a
    /// visitor, which the Morison model does not do).
    #[inline]
    fn with_scratch<R>(f: impl FnOnce(&mut State) -> R) -> R {
        SCRATCH.with(|cell| match cell.try_borrow_mut() {
            Ok(mut scratch) => f(&mut scratch),
            Err(_) => f(&mut State::default()),
        })
    }

    /// [`IrregularSea::walk`] with the thread's scratch state.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn walk_with_scratch<F>(
        &self,
        origin: &Vector3<f64>,
        delta: &Vector3<f64>,
        count: usize,
        t: f64,
        pressure: Pressure,
        visit: F,
    ) where
        F: FnMut(usize, &FluidKinematics),
    {
        Self::with_scratch(|s| {
            let spread = self.heading.is_none();
            match (spread, pressure) {
                (false, Pressure::Needed) => {
                    self.walk::<false, true, _>(s, origin, delta, count, t, visit)
                }
                (false, Pressure::Unneeded) => {
                    self.walk::<false, false, _>(s, origin, delta, count, t, visit)
                }
                (true, Pressure::Needed) => {
                    self.walk::<true, true, _>(s, origin, delta, count, t, visit)
                }
                (true, Pressure::Unneeded) => {
                    self.walk::<true, false, _>(s, origin, delta, count, t, visit)
                }
            }
        });
    }
}

/// The points `start + n step`, `n = 0..=last`, walked from the top down: the first point, the
/// step (pointing down or level) and whether the walk runs against `step` (point `n` of the walk
/// is then point `last - n` of the line). Recurrences of `e^{kz}` walked downward only shrink, so
/// an underflow is harmless.
fn downward_walk(
    start: &Vector3<f64>,
    step: &Vector3<f64>,
    last: usize,
) -> (Vector3<f64>, Vector3<f64>, bool) {
    if step.z > 0.0 {
        (start + step * last as f64, -step, true)
    } else {
        (*start, *step, false)
    }
}

impl IrregularSea {
    /// Calls `visit(i, kinematics)` for the `count` evenly spaced points `start + i step` (m),
    /// in any order, with the dynamic pressure if `pressure` is [`Pressure::Needed`]: geometric
    /// sequences along the line (module docs), walked downward so that the rising exponentials
    /// only shrink.
    #[inline]
    pub fn for_each_on_line<F>(
        &self,
        start: &Vector3<f64>,
        step: &Vector3<f64>,
        count: usize,
        t: f64,
        pressure: Pressure,
        mut visit: F,
    ) where
        F: FnMut(usize, &FluidKinematics),
    {
        if count == 0 {
            return;
        }
        let last = count - 1;
        let (origin, delta, upward) = downward_walk(start, step, last);
        let index = |n: usize| if upward { last - n } else { n };
        self.walk_with_scratch(&origin, &delta, count, t, pressure, |n, kin| {
            visit(index(n), kin);
        });
    }
}

impl WaveField for IrregularSea {
    /// Summed in `LANES` lanes by a loop over the components that vectorizes.
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        lane_total(&elevation_lanes(&self.terms, x, y, t))
    }

    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        let mut kinematics = FluidKinematics::default();
        let point = Vector3::new(x, y, z);
        let no_step = Vector3::zeros();
        self.walk_with_scratch(&point, &no_step, 1, t, Pressure::Needed, |_, k| {
            kinematics = *k;
        });
        kinematics
    }

    /// The line walk of [`IrregularSea::for_each_on_line`].
    fn sample_line(
        &self,
        start: &Vector3<f64>,
        step: &Vector3<f64>,
        points: Range<usize>,
        t: f64,
        pressure: Pressure,
        out: &mut LineKinematics,
    ) {
        let first = points.start;
        let origin = start + step * first as f64;
        self.for_each_on_line(&origin, step, points.len(), t, pressure, |i, kinematics| {
            out.set(first + i, kinematics, pressure);
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::InstructionSet;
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

    /// `check()` with every build the processor supports.
    fn with_each_build(check: impl Fn(InstructionSet)) {
        for isa in InstructionSet::ALL {
            isa.run(|| check(isa));
        }
    }

    #[test]
    fn the_sum_is_the_sum_of_airy_waves() {
        let spread = Some(Spreading {
            exponent: 4.0,
            direction_count: 5,
        });
        with_each_build(|isa| {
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
                        "{isa:?} {depth} {z}"
                    );
                }
            }
        });
    }

    /// `(start, step, count)` of lines down, up and level, of 1 to 40 points (the walk takes
    /// four or two points a pass with AVX-512, one otherwise, and ones at the end).
    fn lines(depth: f64) -> impl Iterator<Item = (Vector3<f64>, Vector3<f64>, usize)> {
        let top = Vector3::new(1.0, -2.0, -0.5);
        // The first goes down 195 m (in deep water only), where short waves' blocks are dropped
        // on the way.
        let steps = [
            Vector3::new(0.05, 0.01, -5.0),
            Vector3::new(0.05, 0.01, -1.4),
            Vector3::new(-0.02, 0.0, 1.2),
            Vector3::new(0.3, 0.1, 0.0),
        ];
        steps
            .into_iter()
            .flat_map(move |step| {
                [1, 2, 5, 39, 40].map(|count| {
                    let start = if step.z > 0.0 {
                        top - step * (count - 1) as f64
                    } else {
                        top
                    };
                    (start, step, count)
                })
            })
            .filter(move |(start, step, count)| (start + step * (count - 1) as f64).z > -depth)
    }

    #[test]
    fn line_walk_matches_pointwise_evaluation() {
        // Long-crested seas (the five-sum path) at two headings, and a spread sea (seven sums).
        let spread = Some(Spreading {
            exponent: 2.0,
            direction_count: 5,
        });
        with_each_build(|isa| {
            for (heading, depth, spreading) in [
                (0.2, 914.4, None),
                (0.2, 60.0, None),
                (0.0, 914.4, None),
                (0.0, 60.0, None),
                (0.2, 914.4, spread),
                (0.2, 60.0, spread),
            ] {
                let sea = sea_along(heading, depth, spreading, 9);
                for (start, step, count) in lines(depth) {
                    let mut seen = vec![false; count];
                    let t = 3456.7;
                    sea.for_each_on_line(&start, &step, count, t, Pressure::Needed, |i, kin| {
                        let p = start + step * i as f64;
                        let pointwise = sea.kinematics(p.x, p.y, p.z, t);
                        assert!(close(kin, &pointwise, 1e-12), "{isa:?} {count} {i}");
                        seen[i] = true;
                    });
                    assert!(seen.iter().all(|s| *s));
                }
            }
        });
    }

    #[test]
    fn the_builds_agree_and_the_vector_ones_bit_for_bit() {
        // A long-crested sea and a spread one (AVX-512 takes four and two points a pass).
        let spread = Some(Spreading {
            exponent: 2.0,
            direction_count: 5,
        });
        let seas = [None, spread].map(|spreading| sea_along(0.2, 914.4, spreading, 9));
        let record = |isa: InstructionSet| {
            isa.run(|| {
                let mut values = Vec::new();
                for (sea, (start, step, count)) in seas
                    .iter()
                    .flat_map(|sea| lines(sea.water_depth()).map(move |l| (sea, l)))
                {
                    sea.for_each_on_line(
                        &start,
                        &step,
                        count,
                        3456.7,
                        Pressure::Needed,
                        |_, kin| {
                            values.extend(kin.velocity.iter().chain(&kin.acceleration));
                            values.push(kin.dynamic_pressure);
                        },
                    );
                    values.push(sea.elevation(start.x, start.y, 3456.7));
                }
                values
            })
        };
        let baseline = record(InstructionSet::Baseline).expect("always supported");
        let scale = baseline.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let vector = [InstructionSet::Avx2, InstructionSet::Avx512].map(record);
        for values in vector.iter().flatten() {
            // One rounding instead of two per multiply-add: measured 8.7e-16 of the largest
            // output (AVX2 and AVX-512 alike); the bound leaves a factor 10 for other lines.
            let worst = values
                .iter()
                .zip(&baseline)
                .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(worst <= 1e-14 * scale, "{worst:e} of {scale}");
        }
        if let [Some(avx2), Some(avx512)] = &vector {
            assert_eq!(avx2, avx512);
        }
    }

    #[test]
    fn a_walk_without_the_pressure_gives_the_same_motion() {
        let spread = Some(Spreading {
            exponent: 2.0,
            direction_count: 5,
        });
        with_each_build(|isa| {
            for spreading in [None, spread] {
                let sea = sea_along(0.2, 914.4, spreading, 9);
                for (start, step, count) in lines(sea.water_depth()) {
                    let walk = |pressure| {
                        let mut seen = Vec::new();
                        sea.for_each_on_line(&start, &step, count, 77.7, pressure, |i, kin| {
                            seen.push((i, *kin));
                        });
                        seen
                    };
                    let with = walk(Pressure::Needed);
                    let without = walk(Pressure::Unneeded);
                    assert_eq!(with.len(), count);
                    for ((i, a), (j, b)) in with.iter().zip(&without) {
                        assert_eq!(i, j);
                        assert_eq!(a.velocity, b.velocity, "{isa:?} {count} {i}");
                        assert_eq!(a.acceleration, b.acceleration, "{isa:?} {count} {i}");
                        assert_eq!(b.dynamic_pressure, 0.0);
                    }
                    assert!(with.iter().any(|(_, k)| k.dynamic_pressure != 0.0));
                }
            }
        });
    }

    #[test]
    fn the_negligible_exponent_is_its_logarithm() {
        assert_relative_eq!(LN_NEGLIGIBLE, NEGLIGIBLE.ln(), max_relative = 1e-15);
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
        // A frequency whose omega^2 h / g a double cannot hold is named by its component (it
        // was a dispersion relation "not converged" with a NaN residual).
        let mut fast = component;
        fast.frequency = 0.99 * f64::MAX.sqrt() / std::f64::consts::TAU;
        // So is one whose angular frequency 2 pi f overflows.
        let mut infinite = component;
        infinite.frequency = f64::MAX / 2.0;
        for bad in [fast, infinite] {
            assert!(
                matches!(
                    IrregularSea::new(vec![component, component, bad], 100.0, 9.81),
                    Err(HydroError::InvalidSea { field, reason, .. })
                        if field == "waves component 2 frequency" && reason.contains("no wave number")
                ),
                "{bad:?}"
            );
        }
        // Amplitudes that add up past the depth are accepted (the doc comment of `new`): at
        // half a period their trough is 120 m down in 100 m of water (the Morison loads of
        // such a trough: `morison::tests::a_trough_below_the_seabed_wets_nothing`).
        let tall = Component {
            amplitude: 60.0,
            ..component
        };
        let sea = IrregularSea::new(vec![tall, tall], 100.0, 9.81).unwrap();
        assert!((sea.elevation(0.0, 0.0, 5.0) + 120.0).abs() < 1e-9);
        // Still water: no components is a calm sea.
        let calm = IrregularSea::new(Vec::new(), 100.0, 9.81).unwrap();
        assert_eq!(calm.elevation(1.0, 2.0, 3.0), 0.0);
        assert_eq!(
            calm.kinematics(1.0, 2.0, -3.0, 3.0),
            FluidKinematics::default()
        );
    }
}
