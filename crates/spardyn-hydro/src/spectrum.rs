//! Wave spectra and their discretization into the components of an irregular sea.
//!
//! Frequencies `f` are in Hz and spectral densities `S(f)` in m^2/Hz, so that the variance of the
//! elevation is `m0 = int S(f) df` and the significant wave height `Hs = 4 sqrt(m0)`.
//!
//! ```text
//! Pierson-Moskowitz  S_PM(f) = (5/16) Hs^2 fp^4 f^-5 exp(-5/4 (fp/f)^4)           (m0 = Hs^2/16)
//! JONSWAP            S_J(f)  = alpha(gamma) S_PM(f) gamma^r,
//!                    r = exp(-(f - fp)^2 / (2 sigma^2 fp^2)), sigma = 0.07 (f <= fp), 0.09
//! table              S(f) linear between the given points, zero outside them
//! ```
//!
//! with `fp = 1/Tp`. **Choice:** `alpha(gamma)` is computed so that `m0 = Hs^2/16` exactly
//! (over all frequencies), rather than the approximation `1 - 0.287 ln gamma` of DNV-RP-C205
//! (which is 0.1 % off at gamma = 3.3): `Hs` then means `4 sqrt(m0)` for every gamma.
//!
//! # Discretization ([`Spectrum::discretize`])
//! Between the frequency limits `[f_lo, f_hi]` (defaults `[0.5 fp, 4 fp]` for the parametric
//! spectra, 99.5 % of the Pierson-Moskowitz variance, and the table's range for a table), `N`
//! bins:
//! - [`Discretization::EqualFrequency`]: bins of equal width `df`; each component takes its
//!   bin's energy `E_i = int_bin S df` (amplitude `sqrt(2 E_i)`) at a frequency drawn uniformly
//!   within the bin. **Choice:** the energy of the bin rather than `S(f_i) df`, so the
//!   discretized variance is the target's over the limits (to quadrature precision) for every
//!   seed; the random offsets break the repetition period `1/df` of equal spacing.
//! - [`Discretization::EqualEnergy`]: bin edges where the cumulative variance reaches
//!   `i m0 / N`; each component has amplitude `sqrt(2 m0 / N)` at the frequency that halves
//!   its bin's energy (deterministic frequencies, incommensurate by construction).
//!
//! Phases are uniform on `[0, 2 pi)` from [`SplitMix64`] seeded with the case's seed: the same
//! seed gives the same components on every platform and thread count.
//!
//! # Directional spreading
//! `D(theta) = C(s) cos^{2s}((theta - theta0)/2)` on `(-pi, pi]` about the mean heading
//! `theta0`, cut into `n` direction bins of equal width `2 pi / n` symmetric about it;
//! each frequency component is split into `n` components of the bin's weight
//! `w_j = int_bin D` (amplitude `sqrt(w_j)` of the frequency's), each with its own random phase.
//! The component count is then `N n`.

use std::f64::consts::{PI, TAU};

use spardyn_report::shown;

use crate::error::{HydroError, at_least, finite, positive};

/// A deterministic 64-bit generator: SplitMix64 (Steele, Lea & Flood 2014, the seeding generator
/// of Java's `SplittableRandom` and of the xoshiro family). Its sequence is fixed by the seed.
#[derive(Clone, Debug)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The generator starting from `seed`.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform double in `[0, 1)` from the top 53 bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// A one-dimensional (frequency) wave spectrum (module docs).
#[derive(Clone, Debug, PartialEq)]
pub enum Spectrum {
    /// Pierson-Moskowitz (Bretschneider) with significant height `Hs` (m) and peak period `Tp` (s).
    PiersonMoskowitz {
        significant_height: f64,
        peak_period: f64,
    },
    /// JONSWAP with peak enhancement `gamma`; `alpha` normalizes the variance to `Hs^2/16`.
    Jonswap {
        significant_height: f64,
        peak_period: f64,
        gamma: f64,
        alpha: f64,
    },
    /// A tabulated density: frequencies (Hz, increasing) and densities (m^2/Hz).
    Table {
        frequencies: Vec<f64>,
        densities: Vec<f64>,
    },
}

/// How the spectrum is cut into components (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Discretization {
    /// Bins of equal width, a random frequency within each. The default.
    #[default]
    EqualFrequency,
    /// Bins of equal energy, each at its energy median.
    EqualEnergy,
}

/// cos-2s directional spreading about the mean heading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spreading {
    /// The exponent `s` of `cos^{2s}((theta - theta0)/2)` (> 0; larger is narrower).
    pub exponent: f64,
    /// Number of direction bins (>= 2).
    pub direction_count: usize,
}

/// How to discretize a spectrum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscretizationOptions {
    /// Number of frequency components `N` (>= 1).
    pub component_count: usize,
    pub discretization: Discretization,
    /// Lowest and highest frequency (Hz); `None` for the spectrum's default limits.
    pub frequency_range: Option<(f64, f64)>,
    /// Mean heading (rad, the direction of travel from +X toward +Y).
    pub heading: f64,
    /// `None`: long-crested.
    pub spreading: Option<Spreading>,
    /// Seed of the random phases (and frequency offsets).
    pub seed: u64,
}

/// One linear wave component: `eta_i = a_i cos(k_i (x cos b_i + y sin b_i) - 2 pi f_i t + phi_i)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Component {
    /// Frequency (Hz).
    pub frequency: f64,
    /// Amplitude (m).
    pub amplitude: f64,
    /// Direction of travel (rad, from +X toward +Y).
    pub heading: f64,
    /// Phase `phi_i` (rad).
    pub phase: f64,
}

/// `Hs` (m) whose spectrum a double holds: positive, with a variance `Hs^2 / 16` (m^2) that is a
/// normal number and an `Hs^2` a double holds (`4 sqrt(MIN_POSITIVE)` = 6e-154 <= Hs <=
/// `sqrt(MAX)` = 1.3e154 m), so that the densities neither underflow to a sea without energy
/// nor overflow into infinite amplitudes.
fn representable_height(value: f64) -> Result<f64, HydroError> {
    positive("waves.significant_height", value)?;
    let variance = value * value / 16.0;
    if variance.is_finite() && variance >= f64::MIN_POSITIVE {
        Ok(value)
    } else {
        Err(HydroError::invalid_sea(
            "waves.significant_height",
            value,
            "is beyond a double's range: its variance Hs^2 / 16 underflows or overflows",
        ))
    }
}

/// The parametric spectra's default frequency range, in units of the peak frequency.
const DEFAULT_RANGE: (f64, f64) = (0.5, 4.0);

/// Whether the dispersion relation can take the frequency `f` (Hz): `(2 pi f)^2` a normal
/// double.
fn dispersion_representable(f: f64) -> bool {
    let omega_squared = (TAU * f) * (TAU * f);
    omega_squared.is_finite() && omega_squared >= f64::MIN_POSITIVE
}

/// The reason a frequency `f` (Hz) the dispersion relation cannot take is refused.
fn beyond_dispersion(f: f64) -> String {
    format!(
        "puts the sea's frequencies at {} Hz, where the dispersion relation's (2 pi f)^2 is \
         beyond a double's range",
        shown(f)
    )
}

/// `Tp` (s), positive, whose default frequency range the dispersion relation can take.
fn representable_period(value: f64) -> Result<f64, HydroError> {
    positive("waves.peak_period", value)?;
    let (lo, hi) = (DEFAULT_RANGE.0 / value, DEFAULT_RANGE.1 / value);
    match [hi, lo].into_iter().find(|f| !dispersion_representable(*f)) {
        Some(f) => Err(HydroError::invalid_sea(
            "waves.peak_period",
            value,
            beyond_dispersion(f),
        )),
        None => Ok(value),
    }
}

/// Unit (`Hs = 1`, `fp = 1`) Pierson-Moskowitz density at `x = f / fp`.
fn unit_pm(x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let inverse4 = (1.0 / x).powi(4);
    let decay = (-1.25 * inverse4).exp();
    // Below x = 0.2 the decay underflows to 0 first, where x^-5 may overflow (0 inf = NaN).
    if decay == 0.0 {
        return 0.0;
    }
    5.0 / 16.0 * inverse4 / x * decay
}

/// The JONSWAP peak enhancement `gamma^r` at `x = f / fp`.
fn peak_enhancement(gamma: f64, x: f64) -> f64 {
    let sigma = if x <= 1.0 { 0.07 } else { 0.09 };
    gamma.powf((-(x - 1.0).powi(2) / (2.0 * sigma * sigma)).exp())
}

/// Composite Simpson's rule of `f` on `[a, b]` with `n` (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let inner: f64 = (1..n)
        .map(|i| f(a + h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(a) + f(b) + inner) * h / 3.0
}

/// `alpha(gamma)`: `int S_PM gamma^r = Hs^2/16 / alpha`. `gamma^r - 1` is below 1e-16 outside
/// `x in [0.3, 2]`, and `int S_PM = 1/16` exactly.
fn jonswap_alpha(gamma: f64) -> f64 {
    let excess = |x: f64| unit_pm(x) * (peak_enhancement(gamma, x) - 1.0);
    let extra = simpson(excess, 0.3, 1.0, 2000) + simpson(excess, 1.0, 2.0, 2000);
    (1.0 / 16.0) / (1.0 / 16.0 + extra)
}

impl Spectrum {
    /// Pierson-Moskowitz with `Hs` (m) and `Tp` (s).
    ///
    /// # Errors
    /// [`HydroError::NotPositive`] for a non-positive or non-finite input.
    pub fn pierson_moskowitz(
        significant_height: f64,
        peak_period: f64,
    ) -> Result<Self, HydroError> {
        representable_height(significant_height)?;
        representable_period(peak_period)?;
        Ok(Self::PiersonMoskowitz {
            significant_height,
            peak_period,
        })
    }

    /// JONSWAP with `Hs` (m), `Tp` (s) and the peak enhancement `gamma` (>= 1; 1 is
    /// Pierson-Moskowitz, 3.3 the North Sea mean).
    ///
    /// # Errors
    /// [`HydroError::NotPositive`], or [`HydroError::BelowMinimum`] for `gamma < 1`,
    /// [`HydroError::InvalidSea`] for `gamma > 100`.
    pub fn jonswap(
        significant_height: f64,
        peak_period: f64,
        gamma: f64,
    ) -> Result<Self, HydroError> {
        representable_height(significant_height)?;
        representable_period(peak_period)?;
        at_least("waves.gamma", gamma, 1.0)?;
        if gamma > 100.0 {
            return Err(HydroError::invalid_sea(
                "waves.gamma",
                gamma,
                "must be at most 100",
            ));
        }
        Ok(Self::Jonswap {
            significant_height,
            peak_period,
            gamma,
            alpha: jonswap_alpha(gamma),
        })
    }

    /// A tabulated spectrum, linear between the points.
    ///
    /// # Errors
    /// [`HydroError::InvalidSea`] unless there are at least two points, as many densities as
    /// frequencies, frequencies non-negative and strictly increasing, densities non-negative and
    /// finite with a positive total.
    pub fn table(frequencies: Vec<f64>, densities: Vec<f64>) -> Result<Self, HydroError> {
        if frequencies.len() < 2 {
            return Err(HydroError::invalid_sea(
                "waves.frequencies",
                frequencies.len(),
                "needs at least two points",
            ));
        }
        if densities.len() != frequencies.len() {
            return Err(HydroError::invalid_sea_judged(
                "waves.densities",
                densities.len(),
                format!(
                    "must have as many entries as waves.frequencies ({})",
                    frequencies.len()
                ),
                &["waves.frequencies"],
            ));
        }
        for (i, f) in frequencies.iter().enumerate() {
            if !(f.is_finite() && *f >= 0.0) {
                return Err(HydroError::invalid_sea(
                    format!("waves.frequencies[{i}]"),
                    f,
                    "must be finite and >= 0",
                ));
            }
            if i > 0 && *f <= frequencies[i - 1] {
                return Err(HydroError::invalid_sea(
                    format!("waves.frequencies[{i}]"),
                    f,
                    format!(
                        "frequencies must be strictly increasing: it follows {} Hz",
                        shown(frequencies[i - 1])
                    ),
                ));
            }
            if *f > 0.0 && !dispersion_representable(*f) {
                return Err(HydroError::invalid_sea(
                    format!("waves.frequencies[{i}]"),
                    f,
                    beyond_dispersion(*f),
                ));
            }
        }
        for (i, s) in densities.iter().enumerate() {
            if !(s.is_finite() && *s >= 0.0) {
                return Err(HydroError::invalid_sea(
                    format!("waves.densities[{i}]"),
                    s,
                    "must be finite and >= 0",
                ));
            }
        }
        if densities.iter().all(|s| *s == 0.0) {
            return Err(HydroError::invalid_sea(
                "waves.densities",
                "all zero",
                "the spectrum has no energy",
            ));
        }
        Ok(Self::Table {
            frequencies,
            densities,
        })
    }

    /// Spectral density `S(f)` (m^2/Hz) at the frequency `f` (Hz).
    #[must_use]
    pub fn density(&self, f: f64) -> f64 {
        match self {
            Self::PiersonMoskowitz {
                significant_height,
                peak_period,
            } => significant_height.powi(2) * peak_period * unit_pm(f * peak_period),
            Self::Jonswap {
                significant_height,
                peak_period,
                gamma,
                alpha,
            } => {
                let x = f * peak_period;
                alpha
                    * significant_height.powi(2)
                    * peak_period
                    * unit_pm(x)
                    * peak_enhancement(*gamma, x)
            }
            Self::Table {
                frequencies,
                densities,
            } => {
                let last = frequencies.len() - 1;
                if !(f >= frequencies[0] && f <= frequencies[last]) {
                    return 0.0;
                }
                let i = frequencies.partition_point(|x| *x <= f).clamp(1, last);
                let (f0, f1) = (frequencies[i - 1], frequencies[i]);
                let w = (f - f0) / (f1 - f0);
                densities[i - 1] * (1.0 - w) + densities[i] * w
            }
        }
    }

    /// The spectrum's total variance `m0` (m^2): `Hs^2/16` for the parametric spectra, the
    /// trapezoidal integral of the table.
    #[must_use]
    pub fn variance(&self) -> f64 {
        match self {
            Self::PiersonMoskowitz {
                significant_height, ..
            }
            | Self::Jonswap {
                significant_height, ..
            } => significant_height.powi(2) / 16.0,
            Self::Table {
                frequencies,
                densities,
            } => frequencies
                .windows(2)
                .zip(densities.windows(2))
                .map(|(f, s)| 0.5 * (s[0] + s[1]) * (f[1] - f[0]))
                .sum(),
        }
    }

    /// The peak period `Tp = 1 / fp` (s): the parametric spectra's own, a table's at its
    /// largest density (the lowest such frequency; infinite if that is 0 Hz).
    #[must_use]
    pub fn peak_period(&self) -> f64 {
        match self {
            Self::PiersonMoskowitz { peak_period, .. } | Self::Jonswap { peak_period, .. } => {
                *peak_period
            }
            Self::Table {
                frequencies,
                densities,
            } => {
                let mut peak = 0;
                for (i, density) in densities.iter().enumerate() {
                    if *density > densities[peak] {
                        peak = i;
                    }
                }
                1.0 / frequencies[peak]
            }
        }
    }

    /// Default frequency limits (Hz): `[0.5 fp, 4 fp]`, or the table's range.
    #[must_use]
    pub fn default_range(&self) -> (f64, f64) {
        match self {
            Self::PiersonMoskowitz { peak_period, .. } | Self::Jonswap { peak_period, .. } => {
                (DEFAULT_RANGE.0 / peak_period, DEFAULT_RANGE.1 / peak_period)
            }
            Self::Table { frequencies, .. } => (frequencies[0], frequencies[frequencies.len() - 1]),
        }
    }

    /// The rules of `options` that need no integral of the spectrum: the component count, the
    /// heading, the frequency limits (finite, ordered, within the dispersion relation's range)
    /// and the spreading; returns the frequency range `(lo, hi)` (Hz).
    ///
    /// # Errors
    /// [`HydroError::InvalidSea`] for no components, bad frequency limits, a spreading with
    /// fewer than two directions or a non-positive exponent.
    pub fn check(&self, options: &DiscretizationOptions) -> Result<(f64, f64), HydroError> {
        let n = options.component_count;
        if n == 0 || n > 100_000 {
            return Err(HydroError::invalid_sea(
                "waves.component_count",
                n,
                "must be between 1 and 100000",
            ));
        }
        finite("waves.heading", options.heading)?;
        let (lo, hi) = options
            .frequency_range
            .unwrap_or_else(|| self.default_range());
        if !(lo.is_finite() && lo >= 0.0) {
            return Err(HydroError::invalid_sea(
                "waves.frequency_min",
                lo,
                "must be finite and >= 0",
            ));
        }
        if !(hi.is_finite() && hi > lo) {
            return Err(HydroError::invalid_sea_judged(
                "waves.frequency_max",
                hi,
                format!(
                    "must be finite and above waves.frequency_min = {} Hz",
                    shown(lo)
                ),
                &["waves.frequency_min"],
            ));
        }
        // The peak period's and a table's own range are checked where they are made; given
        // limits here.
        if options.frequency_range.is_some() {
            for (f, field) in [(hi, "waves.frequency_max"), (lo, "waves.frequency_min")] {
                if f > 0.0 && !dispersion_representable(f) {
                    return Err(HydroError::invalid_sea(field, f, beyond_dispersion(f)));
                }
            }
        }
        if let Some(spreading) = options.spreading {
            check_spreading(spreading)?;
        }
        Ok((lo, hi))
    }

    /// The components of the sea state (module docs), in order of increasing frequency.
    ///
    /// # Errors
    /// [`HydroError::InvalidSea`] for a broken rule of [`Spectrum::check`] or a range without
    /// energy.
    pub fn discretize(
        &self,
        options: &DiscretizationOptions,
    ) -> Result<Vec<Component>, HydroError> {
        let n = options.component_count;
        let (lo, hi) = self.check(options)?;
        let directions = directional_weights(options.heading, options.spreading);
        let table = Cumulative::new(self, lo, hi, n);
        let total = table.total();
        if total.is_nan() || total <= 0.0 {
            return Err(HydroError::invalid_sea(
                "waves.frequency_min",
                lo,
                format!(
                    "the spectrum has no energy between {} and {} Hz",
                    shown(lo),
                    shown(hi)
                ),
            ));
        }
        // The amplitudes are `sqrt(2 E)`, `E` at most the total.
        if !(2.0 * total).is_finite() {
            // The key and its value (a table's total energy, a parametric sea's Hs).
            let (field, value) = match self {
                Self::Table { .. } => ("waves.densities", total),
                Self::PiersonMoskowitz {
                    significant_height, ..
                }
                | Self::Jonswap {
                    significant_height, ..
                } => ("waves.significant_height", *significant_height),
            };
            return Err(HydroError::invalid_sea(
                field,
                value,
                format!(
                    "the spectrum's energy between {} and {} Hz overflows a double",
                    shown(lo),
                    shown(hi)
                ),
            ));
        }
        let mut rng = SplitMix64::new(options.seed);
        let mut components = Vec::with_capacity(n * directions.len());
        for i in 0..n {
            let (frequency, energy) = match options.discretization {
                Discretization::EqualFrequency => {
                    let width = (hi - lo) / n as f64;
                    let (a, b) = (lo + width * i as f64, lo + width * (i + 1) as f64);
                    (a + width * rng.uniform(), table.between(a, b))
                }
                Discretization::EqualEnergy => {
                    let median = table.inverse(total * (i as f64 + 0.5) / n as f64);
                    (median, total / n as f64)
                }
            };
            for &(heading, weight) in &directions {
                components.push(Component {
                    frequency,
                    amplitude: (2.0 * energy * weight).sqrt(),
                    heading,
                    phase: TAU * rng.uniform(),
                });
            }
        }
        Ok(components)
    }
}

/// A spreading's exponent is positive and finite, its direction count in `[2, 360]`.
fn check_spreading(spreading: Spreading) -> Result<(), HydroError> {
    positive("waves.spreading_exponent", spreading.exponent)?;
    if !(2..=360).contains(&spreading.direction_count) {
        return Err(HydroError::invalid_sea_judged(
            "waves.direction_count",
            spreading.direction_count,
            "must be between 2 and 360 with waves.spreading_exponent",
            &["waves.spreading_exponent"],
        ));
    }
    Ok(())
}

/// `(heading, weight)` of each direction bin of a spreading that keeps its rules
/// ([`check_spreading`]), the weights summing to 1.
fn directional_weights(heading: f64, spreading: Option<Spreading>) -> Vec<(f64, f64)> {
    let Some(Spreading {
        exponent,
        direction_count,
    }) = spreading
    else {
        return vec![(heading, 1.0)];
    };
    let width = TAU / direction_count as f64;
    let density = |theta: f64| (0.5 * theta).cos().abs().powf(2.0 * exponent);
    // Bins symmetric about the mean heading (an odd count has one on it).
    let mut bins: Vec<(f64, f64)> = (0..direction_count)
        .map(|j| {
            let centre = -PI + width * (j as f64 + 0.5);
            let weight = simpson(density, centre - 0.5 * width, centre + 0.5 * width, 64);
            (heading + centre, weight)
        })
        .collect();
    let sum: f64 = bins.iter().map(|b| b.1).sum();
    for bin in &mut bins {
        bin.1 /= sum;
    }
    bins
}

/// The cumulative variance on a fine grid over `[lo, hi]`, for the bins' energies and the
/// equal-energy edges. Simpson per grid interval; a table's points are grid nodes, so its
/// piecewise-linear density is integrated exactly.
struct Cumulative<'a> {
    spectrum: &'a Spectrum,
    nodes: Vec<f64>,
    /// `C[j] = int_lo^{nodes[j]} S df`.
    cumulative: Vec<f64>,
}

impl<'a> Cumulative<'a> {
    fn new(spectrum: &'a Spectrum, lo: f64, hi: f64, components: usize) -> Self {
        let intervals = (64 * components).max(8192);
        let mut nodes: Vec<f64> = (0..=intervals)
            .map(|j| lo + (hi - lo) * j as f64 / intervals as f64)
            .collect();
        if let Spectrum::Table { frequencies, .. } = spectrum {
            nodes.extend(frequencies.iter().copied().filter(|f| *f > lo && *f < hi));
            nodes.sort_by(f64::total_cmp);
            nodes.dedup();
        }
        let mut cumulative = Vec::with_capacity(nodes.len());
        let mut sum = 0.0;
        cumulative.push(0.0);
        for pair in nodes.windows(2) {
            sum += Self::piece(spectrum, pair[0], pair[1]);
            cumulative.push(sum);
        }
        Self {
            spectrum,
            nodes,
            cumulative,
        }
    }

    fn piece(spectrum: &Spectrum, a: f64, b: f64) -> f64 {
        let s = |f| spectrum.density(f);
        (b - a) / 6.0 * (s(a) + 4.0 * s(0.5 * (a + b)) + s(b))
    }

    fn total(&self) -> f64 {
        self.cumulative[self.cumulative.len() - 1]
    }

    /// `int_lo^f S df` for `f` in the range.
    fn at(&self, f: f64) -> f64 {
        let j = self
            .nodes
            .partition_point(|x| *x <= f)
            .clamp(1, self.nodes.len() - 1);
        self.cumulative[j - 1] + Self::piece(self.spectrum, self.nodes[j - 1], f)
    }

    fn between(&self, a: f64, b: f64) -> f64 {
        self.at(b) - self.at(a)
    }

    /// The frequency where the cumulative variance reaches `target` (bisection within the grid
    /// interval holding it; the cumulative is monotone).
    fn inverse(&self, target: f64) -> f64 {
        let j = self
            .cumulative
            .partition_point(|c| *c < target)
            .clamp(1, self.nodes.len() - 1);
        let (mut a, mut b) = (self.nodes[j - 1], self.nodes[j]);
        for _ in 0..60 {
            let middle = 0.5 * (a + b);
            if self.at(middle) < target {
                a = middle;
            } else {
                b = middle;
            }
        }
        0.5 * (a + b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use spardyn_report::Shown;

    fn options(n: usize, discretization: Discretization, seed: u64) -> DiscretizationOptions {
        DiscretizationOptions {
            component_count: n,
            discretization,
            frequency_range: None,
            heading: 0.0,
            spreading: None,
            seed,
        }
    }

    fn variance(components: &[Component]) -> f64 {
        components
            .iter()
            .map(|c| 0.5 * c.amplitude * c.amplitude)
            .sum()
    }

    #[test]
    fn peak_periods() {
        assert_eq!(
            Spectrum::jonswap(7.0, 12.5, 3.3).unwrap().peak_period(),
            12.5
        );
        // A table's largest density, the first of equal ones.
        let table = Spectrum::table(
            vec![0.0, 0.05, 0.08, 0.1, 0.2],
            vec![0.0, 3.0, 5.0, 5.0, 1.0],
        );
        assert_eq!(table.unwrap().peak_period(), 1.0 / 0.08);
        let at_zero = Spectrum::table(vec![0.0, 0.1], vec![2.0, 1.0]).unwrap();
        assert_eq!(at_zero.peak_period(), f64::INFINITY);
    }

    #[test]
    fn parametric_spectra_integrate_to_hs_squared_over_16() {
        // Independent quadrature over the whole axis (the PM tail beyond 20 fp in closed form:
        // int_x^inf (5/16) x^-5 dx = 5/64 x^-4).
        for spectrum in [
            Spectrum::pierson_moskowitz(7.0, 12.5).unwrap(),
            Spectrum::jonswap(7.0, 12.5, 3.3).unwrap(),
            Spectrum::jonswap(2.0, 8.0, 7.0).unwrap(),
        ] {
            let (hs, tp, alpha) = match spectrum {
                Spectrum::PiersonMoskowitz {
                    significant_height,
                    peak_period,
                } => (significant_height, peak_period, 1.0),
                Spectrum::Jonswap {
                    significant_height,
                    peak_period,
                    alpha,
                    ..
                } => (significant_height, peak_period, alpha),
                Spectrum::Table { .. } => unreachable!(),
            };
            let upper = 20.0 / tp;
            let body = simpson(|f| spectrum.density(f), 0.05 / tp, upper, 200_000);
            let tail = alpha * 5.0 / 64.0 * hs * hs * (tp * upper).powi(-4);
            assert_relative_eq!(body + tail, hs * hs / 16.0, max_relative = 1e-6);
        }
        // The DNV approximation of the normalization is close to the exact one.
        let Spectrum::Jonswap { alpha, .. } = Spectrum::jonswap(7.0, 12.5, 3.3).unwrap() else {
            unreachable!()
        };
        assert_relative_eq!(alpha, 1.0 - 0.287 * 3.3f64.ln(), max_relative = 5e-3);
        // gamma = 1 is Pierson-Moskowitz, and the JONSWAP peak is at fp.
        let pm = Spectrum::pierson_moskowitz(3.0, 10.0).unwrap();
        let j1 = Spectrum::jonswap(3.0, 10.0, 1.0).unwrap();
        assert_relative_eq!(pm.density(0.13), j1.density(0.13), max_relative = 1e-14);
        let j = Spectrum::jonswap(3.0, 10.0, 3.3).unwrap();
        assert!(j.density(0.1) > j.density(0.099) && j.density(0.1) > j.density(0.101));
        // Far below the peak the density is 0, not 0 x^-5 = NaN where x^-5 overflows
        // (x < 1e-62), from where the decay underflows to 0 (x < 0.2); above it, it is the
        // formula's positive value.
        for spectrum in [pm, j] {
            for f in [1e-300, 1e-70, 1e-10, 0.019] {
                assert_eq!(spectrum.density(f), 0.0, "{f}");
            }
            assert!(spectrum.density(0.022) > 0.0);
        }
    }

    #[test]
    fn jonswap_matches_its_formula_point_by_point() {
        // S_J(f) = alpha S_PM(f) gamma^r, r = exp(-(f/fp - 1)^2 / (2 sigma^2)), sigma = 0.07
        // below the peak and 0.09 above. Against the whole density: alpha = 0.6557598 and
        // S(0.9 fp, fp, 1.1 fp) = 48.63723, 118.67159, 63.18901 m^2/Hz for Hs = 7 m,
        // Tp = 12.5 s, gamma = 3.3 (scipy's quad over [0, inf), outside this code); with
        // the two sigmas swapped the flanks would be 60.45 and 51.23.
        let j = Spectrum::jonswap(7.0, 12.5, 3.3).unwrap();
        let Spectrum::Jonswap { alpha, .. } = j else {
            unreachable!()
        };
        assert_relative_eq!(alpha, 0.655_759_8, max_relative = 1e-6);
        for (x, density) in [(0.9, 48.637_23), (1.0, 118.671_59), (1.1, 63.189_01)] {
            assert_relative_eq!(j.density(x / 12.5), density, max_relative = 1e-6);
        }
    }

    #[test]
    fn discretized_variance_is_the_target_within_one_percent() {
        // Target: the variance over the limits [0.5 fp, 4 fp]; for PM in closed form,
        // (Hs^2/16) [exp(-5/4 (fp/f_hi)^4) - exp(-5/4 (fp/f_lo)^4)].
        let pm = Spectrum::pierson_moskowitz(7.0, 12.5).unwrap();
        let target = 49.0 / 16.0 * ((-1.25f64 / 256.0).exp() - (-1.25f64 * 16.0).exp());
        for kind in [Discretization::EqualFrequency, Discretization::EqualEnergy] {
            for seed in [0, 1, 12345] {
                let components = pm.discretize(&options(200, kind, seed)).unwrap();
                assert_eq!(components.len(), 200);
                // Within 1 % of the target variance, and in fact to quadrature precision for
                // every seed: the bins carry their own energy.
                assert_relative_eq!(variance(&components), target, max_relative = 1e-2);
                assert_relative_eq!(variance(&components), target, max_relative = 1e-8);
            }
        }
        // JONSWAP and a table, against their own Simpson integral over the limits.
        let jonswap = Spectrum::jonswap(7.0, 12.5, 3.3).unwrap();
        let table = Spectrum::table(vec![0.05, 0.08, 0.1, 0.2], vec![0.0, 10.0, 4.0, 0.5]).unwrap();
        let table_target = 0.5 * 10.0 * 0.03 + 0.5 * 14.0 * 0.02 + 0.5 * 4.5 * 0.1;
        assert_relative_eq!(table.variance(), table_target, max_relative = 1e-14);
        for (spectrum, target) in [
            (
                &jonswap,
                simpson(|f| jonswap.density(f), 0.04, 0.32, 100_000),
            ),
            (&table, table_target),
        ] {
            for kind in [Discretization::EqualFrequency, Discretization::EqualEnergy] {
                let components = spectrum.discretize(&options(200, kind, 7)).unwrap();
                assert_relative_eq!(variance(&components), target, max_relative = 1e-2);
                assert_relative_eq!(variance(&components), target, max_relative = 1e-6);
            }
        }
    }

    #[test]
    fn components_lie_in_their_bins_and_follow_the_seed() {
        let spectrum = Spectrum::jonswap(7.0, 12.5, 3.3).unwrap();
        let a = spectrum
            .discretize(&options(50, Discretization::EqualFrequency, 3))
            .unwrap();
        let b = spectrum
            .discretize(&options(50, Discretization::EqualFrequency, 3))
            .unwrap();
        let c = spectrum
            .discretize(&options(50, Discretization::EqualFrequency, 4))
            .unwrap();
        assert_eq!(a, b);
        assert_ne!(a, c);
        let (lo, hi) = spectrum.default_range();
        let width = (hi - lo) / 50.0;
        for (i, component) in a.iter().enumerate() {
            let bin = lo + width * i as f64;
            assert!(component.frequency >= bin && component.frequency < bin + width);
            assert!((0.0..TAU).contains(&component.phase));
        }
        // Equal energy: equal amplitudes, increasing frequencies, denser near the peak.
        let e = spectrum
            .discretize(&options(50, Discretization::EqualEnergy, 3))
            .unwrap();
        assert!(e.windows(2).all(|w| w[1].frequency > w[0].frequency));
        assert_relative_eq!(e[0].amplitude, e[49].amplitude, max_relative = 1e-12);
        let near_peak = e
            .iter()
            .filter(|c| (c.frequency * 12.5 - 1.0).abs() < 0.1)
            .count();
        assert!(near_peak > 10, "{near_peak}");
        // The generator's sequence is fixed (SplitMix64 of seed 0, from the reference code).
        let mut rng = SplitMix64::new(0);
        assert_eq!(rng.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(rng.next_u64(), 0x6E78_9E6A_A1B9_65F4);
    }

    #[test]
    fn spreading_conserves_energy_and_is_centred_on_the_heading() {
        let spectrum = Spectrum::pierson_moskowitz(4.0, 10.0).unwrap();
        let mut spread = options(20, Discretization::EqualFrequency, 1);
        spread.heading = 0.3;
        spread.spreading = Some(Spreading {
            exponent: 8.0,
            direction_count: 9,
        });
        let long = spectrum
            .discretize(&options(20, Discretization::EqualFrequency, 1))
            .unwrap();
        let components = spectrum.discretize(&spread).unwrap();
        assert_eq!(components.len(), 180);
        assert_relative_eq!(variance(&components), variance(&long), max_relative = 1e-12);
        // The central bin is at the mean heading and carries the most energy; the spread is
        // symmetric about it.
        let first: Vec<&Component> = components.iter().take(9).collect();
        assert_relative_eq!(first[4].heading, 0.3, max_relative = 1e-12);
        assert!(first.iter().all(|c| c.amplitude <= first[4].amplitude));
        assert_relative_eq!(first[3].amplitude, first[5].amplitude, max_relative = 1e-10);
        // The mean of cos(theta - theta0) for cos-2s is s/(s+1); 61 bins of 5.9 degrees place
        // the energy at their centres, an O(width^2) error of about 2e-4 here.
        spread.spreading = Some(Spreading {
            exponent: 8.0,
            direction_count: 61,
        });
        let fine = spectrum.discretize(&spread).unwrap();
        let first = &fine[..61];
        let weights: f64 = first.iter().map(|c| c.amplitude.powi(2)).sum();
        let mean_cos: f64 = first
            .iter()
            .map(|c| c.amplitude.powi(2) * (c.heading - 0.3).cos())
            .sum::<f64>()
            / weights;
        assert_relative_eq!(mean_cos, 8.0 / 9.0, max_relative = 1e-3);
    }

    #[test]
    fn bad_inputs_are_rejected_by_name() {
        let field = |r: Result<Spectrum, HydroError>| match r {
            Err(
                HydroError::NotPositive { field, .. }
                | HydroError::BelowMinimum { field, .. }
                | HydroError::InvalidSea { field, .. },
            ) => field,
            other => panic!("unexpected {other:?}"),
        };
        assert_eq!(
            field(Spectrum::jonswap(-1.0, 12.5, 3.3)),
            "waves.significant_height"
        );
        assert_eq!(field(Spectrum::jonswap(7.0, 0.0, 3.3)), "waves.peak_period");
        assert_eq!(field(Spectrum::jonswap(7.0, 12.5, 0.5)), "waves.gamma");
        assert_eq!(
            field(Spectrum::pierson_moskowitz(f64::NAN, 12.5)),
            "waves.significant_height"
        );
        assert_eq!(
            field(Spectrum::table(vec![0.1], vec![1.0])),
            "waves.frequencies"
        );
        assert_eq!(
            field(Spectrum::table(vec![0.1, 0.2], vec![1.0])),
            "waves.densities"
        );
        assert_eq!(
            field(Spectrum::table(vec![0.2, 0.1], vec![1.0, 1.0])),
            "waves.frequencies[1]"
        );
        assert_eq!(
            field(Spectrum::table(vec![0.1, 0.2], vec![1.0, -1.0])),
            "waves.densities[1]"
        );
        assert_eq!(
            field(Spectrum::table(vec![0.1, 0.2], vec![0.0, 0.0])),
            "waves.densities"
        );
        let spectrum = Spectrum::pierson_moskowitz(7.0, 12.5).unwrap();
        let discretize = |o: DiscretizationOptions| match spectrum.discretize(&o) {
            Err(HydroError::InvalidSea { field, .. } | HydroError::NotPositive { field, .. }) => {
                field
            }
            other => panic!("unexpected {other:?}"),
        };
        let mut o = options(0, Discretization::EqualFrequency, 0);
        assert_eq!(discretize(o), "waves.component_count");
        o.component_count = 10;
        o.frequency_range = Some((0.2, 0.1));
        assert_eq!(discretize(o), "waves.frequency_max");
        o.frequency_range = Some((5.0, 6.0));
        assert!(
            spectrum.discretize(&o).is_ok(),
            "a far tail still has some energy"
        );
        let table = Spectrum::table(vec![0.1, 0.2], vec![1.0, 1.0]).unwrap();
        o.frequency_range = Some((0.3, 0.4));
        assert!(matches!(
            table.discretize(&o),
            Err(HydroError::InvalidSea { field, .. }) if field == "waves.frequency_min"
        ));
        o.frequency_range = None;
        o.spreading = Some(Spreading {
            exponent: 2.0,
            direction_count: 1,
        });
        assert_eq!(discretize(o), "waves.direction_count");
        o.spreading = Some(Spreading {
            exponent: 0.0,
            direction_count: 5,
        });
        assert_eq!(discretize(o), "waves.spreading_exponent");
    }

    #[test]
    fn a_significant_height_beyond_a_doubles_range_is_named() {
        // Hs^2 / 16 is normal from Hs = 4 sqrt(2.2e-308) = 6e-154, and Hs^2 finite up to
        // sqrt(1.8e308) = 1.3e154: outside, the sea had no energy (blamed on the frequency band)
        // or infinite amplitudes (blamed on a component). Just below the upper bound the
        // spectrum's energy (Hs^2 times the peak period's powers) overflows instead, named by the
        // same key with Hs's value.
        let smallest = 4.0 * f64::MIN_POSITIVE.sqrt();
        let largest = f64::MAX.sqrt();
        for hs in [1e-300, 0.99 * smallest, 1.01 * largest, 1e200] {
            for spectrum in [
                Spectrum::pierson_moskowitz(hs, 12.5),
                Spectrum::jonswap(hs, 12.5, 3.3),
            ] {
                match spectrum {
                    Err(HydroError::InvalidSea { field, .. }) => {
                        assert_eq!(field, "waves.significant_height", "{hs}");
                    }
                    other => panic!("{hs}: {other:?}"),
                }
            }
        }
        // Just inside, the components are finite.
        let o = options(200, Discretization::EqualEnergy, 0);
        // Just below the upper bound the energy overflows: the same key, with Hs's value.
        let hs = 0.99 * largest;
        match Spectrum::jonswap(hs, 12.5, 3.3)
            .and_then(|s| s.discretize(&options(200, Discretization::EqualEnergy, 0)))
        {
            Err(HydroError::InvalidSea { field, value, .. }) => {
                assert_eq!(field, "waves.significant_height");
                assert_eq!(value, hs.shown());
            }
            other => panic!("{other:?}"),
        }
        for hs in [1.01 * smallest, 1e100] {
            let components = Spectrum::jonswap(hs, 12.5, 3.3)
                .unwrap()
                .discretize(&o)
                .unwrap();
            assert!(
                components
                    .iter()
                    .all(|c| c.amplitude.is_finite() && c.amplitude > 0.0),
                "{hs}"
            );
        }
        // A peak period, a table's frequency or a given frequency limit whose (2 pi f)^2 a
        // double cannot hold is named (it was a dispersion relation "not converged" for a
        // component's period).
        // The peak period is refused where the spectrum is made, as is a table's frequency.
        for tp in [1e-300, 1e300] {
            for spectrum in [
                Spectrum::pierson_moskowitz(7.0, tp),
                Spectrum::jonswap(7.0, tp, 3.3),
            ] {
                assert!(
                    matches!(
                        spectrum,
                        Err(HydroError::InvalidSea { ref field, .. }) if field == "waves.peak_period"
                    ),
                    "{tp}: {spectrum:?}"
                );
            }
        }
        // Just inside the default range's bounds (2 pi f)^2 = MIN_POSITIVE at 0.5 / Tp and MAX
        // at 4 / Tp, the spectrum is made.
        let tp_longest = 0.5 * TAU / f64::MIN_POSITIVE.sqrt();
        let tp_shortest = 4.0 * TAU / f64::MAX.sqrt();
        for (tp, made) in [
            (0.99 * tp_longest, true),
            (1.01 * tp_longest, false),
            (1.01 * tp_shortest, true),
            (0.99 * tp_shortest, false),
        ] {
            assert_eq!(Spectrum::jonswap(7.0, tp, 3.3).is_ok(), made, "{tp}");
        }
        assert!(matches!(
            Spectrum::table(vec![0.0, 0.1, 1e300], vec![0.0, 1.0, 0.0]),
            Err(HydroError::InvalidSea { field, .. }) if field == "waves.frequencies[2]"
        ));
        let mut given = o;
        given.frequency_range = Some((0.01, 1e300));
        assert!(matches!(
            Spectrum::jonswap(7.0, 12.5, 3.3).unwrap().discretize(&given),
            Err(HydroError::InvalidSea { field, .. }) if field == "waves.frequency_max"
        ));
        given.frequency_range = Some((1e-300, 0.2));
        assert!(matches!(
            Spectrum::jonswap(7.0, 12.5, 3.3).unwrap().discretize(&given),
            Err(HydroError::InvalidSea { field, .. }) if field == "waves.frequency_min"
        ));
        // A table whose energy overflows is blamed on its densities.
        let table = Spectrum::table(vec![0.0, 1e10], vec![1e300, 1e300]).unwrap();
        assert!(matches!(
            table.discretize(&o),
            Err(HydroError::InvalidSea { field, .. }) if field == "waves.densities"
        ));
    }
}
