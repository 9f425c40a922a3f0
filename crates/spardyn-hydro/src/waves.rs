//! Wave fields: the free-surface elevation and the fluid kinematics below it.
//!
//! [`WaveField`] is what the Morison model needs from a sea state, so irregular seas can be
//! added later; [`AiryWave`] is the regular linear (Airy) wave of the paper's eqs. 24-28
//! (docs/model.md section 6.1) travelling along the heading `beta` (from +X toward +Y). With
//! `s = z + h` the height above the seabed, `a = H/2`, the unit direction
//! `d = (cos beta, sin beta, 0)` and the phase
//! `theta = k (x cos beta + y sin beta) - omega t`:
//!
//! ```text
//! eta       = a cos theta
//! u_h       = omega a cosh(k s)/sinh(k h) cos theta       (horizontal, along d)
//! w         = omega a sinh(k s)/sinh(k h) sin theta
//! du_h/dt   = omega^2 a cosh(k s)/sinh(k h) sin theta
//! dw/dt     = -omega^2 a sinh(k s)/sinh(k h) cos theta
//! p / rho   = g a cosh(k s)/cosh(k h) cos theta            (dynamic pressure)
//! omega^2   = g k tanh(k h)                                (dispersion)
//! ```
//!
//! The hyperbolic ratios are evaluated as
//! `cosh(k s)/sinh(k h) = (e^{k z} + e^{-k (z + 2h)}) / (1 - e^{-2 k h})` (and alike), which
//! cannot overflow however deep the water: `e^{k z} <= 1` for `z <= 0`.

use std::ops::Range;

use nalgebra::Vector3;
use spardyn_isa::{LANE_OFFSETS, LANES, fastmath, multiversion};

use crate::error::{HydroError, finite, positive};

/// Fluid velocity, acceleration and dynamic pressure at a point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FluidKinematics {
    /// Fluid velocity (m/s).
    pub velocity: Vector3<f64>,
    /// Fluid acceleration, the local `du/dt` of linear theory (m/s^2).
    pub acceleration: Vector3<f64>,
    /// Dynamic pressure per unit density, `p / rho` (m^2/s^2 = Pa per kg/m^3): a wave field is
    /// kinematic and does not know the density; multiply by `rho` for Pa.
    pub dynamic_pressure: f64,
}

/// Whether the caller of a line's sampling reads the dynamic pressure
/// ([`WaveField::sample_line`]): a Morison strip of a straight section needs only the
/// velocity and acceleration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pressure {
    /// The kinematics carry `dynamic_pressure`.
    Needed,
    /// A field may leave `dynamic_pressure` unwritten.
    Unneeded,
}

/// Wave kinematics at up to [`LineKinematics::POINTS`] points, one array per component, as
/// [`WaveField::sample_line`] writes them: the layout that the Morison model's loop over the
/// strips reads in packed registers.
#[derive(Clone, Debug, PartialEq)]
pub struct LineKinematics {
    /// Fluid velocity, `[x, y, z]` each indexed by point (m/s).
    pub velocity: [[f64; LineKinematics::LENGTH]; 3],
    /// Fluid acceleration (m/s^2).
    pub acceleration: [[f64; LineKinematics::LENGTH]; 3],
    /// Dynamic pressure per unit density (m^2/s^2), where [`Pressure::Needed`].
    pub dynamic_pressure: [f64; LineKinematics::LENGTH],
}

impl LineKinematics {
    /// The most points of one line.
    pub const POINTS: usize = 64;
    /// Each array's length: [`LineKinematics::POINTS`] and the scratch that a field writing
    /// whole blocks of [`LANES`] points may fill past the last one.
    const LENGTH: usize = Self::POINTS + LANES;

    /// All zero.
    pub const ZERO: Self = Self {
        velocity: [[0.0; Self::LENGTH]; 3],
        acceleration: [[0.0; Self::LENGTH]; 3],
        dynamic_pressure: [0.0; Self::LENGTH],
    };

    /// Stores `kinematics` at the point `i`, the pressure only if it is `Needed`.
    #[inline(always)]
    pub fn set(&mut self, i: usize, kinematics: &FluidKinematics, pressure: Pressure) {
        for c in 0..3 {
            self.velocity[c][i] = kinematics.velocity[c];
            self.acceleration[c][i] = kinematics.acceleration[c];
        }
        if pressure == Pressure::Needed {
            self.dynamic_pressure[i] = kinematics.dynamic_pressure;
        }
    }

    /// The kinematics at the point `i`.
    #[must_use]
    pub fn get(&self, i: usize) -> FluidKinematics {
        FluidKinematics {
            // By reference: `self.velocity.map` would copy the whole arrays first.
            velocity: Vector3::from_fn(|c, _| self.velocity[c][i]),
            acceleration: Vector3::from_fn(|c, _| self.acceleration[c][i]),
            dynamic_pressure: self.dynamic_pressure[i],
        }
    }

    /// Zeroes the entries from `count` to the end of its block of [`LANES`] (`count` at most
    /// [`LineKinematics::POINTS`]): the padding of a block that a caller reads whole.
    pub fn clear_padding(&mut self, count: usize) {
        let end = count.next_multiple_of(LANES);
        assert!(end <= Self::LENGTH, "at most POINTS points");
        // Point by point across the seven arrays: a loop along one array (or a `fill`) is a
        // `memset` call for the few entries.
        for i in count..end {
            for c in 0..3 {
                self.velocity[c][i] = 0.0;
                self.acceleration[c][i] = 0.0;
            }
            self.dynamic_pressure[i] = 0.0;
        }
    }
}

/// A sea state: the free-surface elevation and the fluid kinematics below it, in the global
/// frame (X, Y horizontal, Z up, z = 0 the still water level).
pub trait WaveField {
    /// Free-surface elevation `eta` (m) above the still water level at `(x, y)` (m), time `t` (s).
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64;

    /// Kinematics at `(x, y, z)` (m) and time `t` (s). In linear theory they are meant for
    /// `-h <= z <= 0`; above `z = 0` the caller applies a stretching (see `morison`).
    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics;

    /// Writes the kinematics at the evenly spaced points `start + i step` (m), for `i` in
    /// `points` (`points.end <= LineKinematics::POINTS`), into entry `i` of `out`, with the
    /// dynamic pressure if `pressure` is [`Pressure::Needed`]. A field may also overwrite the
    /// `LANES - 1` entries after `points.end` (scratch of its last block): a caller filling one
    /// array from several lines fills them in increasing order. The Morison model samples its
    /// strips through this; the default calls [`WaveField::kinematics`] per point, and a field
    /// may override it with a cheaper bulk evaluation.
    fn sample_line(
        &self,
        start: &Vector3<f64>,
        step: &Vector3<f64>,
        points: Range<usize>,
        t: f64,
        pressure: Pressure,
        out: &mut LineKinematics,
    ) {
        for i in points {
            let p = start + step * i as f64;
            out.set(i, &self.kinematics(p.x, p.y, p.z, t), pressure);
        }
    }
}

/// Wavenumber `k` (rad/m) of the finite-depth dispersion relation `omega^2 = g k tanh(k h)` for
/// the angular frequency `omega` (rad/s), depth `h` (m) and gravity `g` (m/s^2).
///
/// Newton's method on `x tanh x = omega^2 h / g` (x = k h) from the explicit approximation of
/// Fenton & McKee (1990), `x0 = y / tanh(y^(3/4))^(2/3)` (within 2 %), to machine precision.
///
/// # Errors
/// [`HydroError::NotPositive`] for a non-positive or NaN `omega` and a non-positive or
/// non-finite depth or gravity; [`HydroError::DispersionOutOfRange`] where `omega^2 h / g` or
/// `k` is beyond a double's range (not finite, or below the smallest normal double: an infinite
/// `omega` among them); [`HydroError::DispersionNotConverged`] if Newton stalls (not observed
/// in practice).
pub fn wavenumber(omega: f64, water_depth: f64, gravity: f64) -> Result<f64, HydroError> {
    if omega.is_nan() || omega <= 0.0 {
        return Err(HydroError::NotPositive {
            field: "angular_frequency".into(),
            value: omega,
        });
    }
    positive("water_depth", water_depth)?;
    positive("gravity", gravity)?;
    let y = omega * omega * water_depth / gravity;
    let normal = |v: f64| v.is_finite() && v >= f64::MIN_POSITIVE;
    let out_of_range = || HydroError::DispersionOutOfRange {
        period: std::f64::consts::TAU / omega,
        water_depth,
        depth_ratio: y,
    };
    if !normal(y) {
        return Err(out_of_range());
    }
    let mut x = y / y.powf(0.75).tanh().powf(2.0 / 3.0);
    for _ in 0..50 {
        let tanh = x.tanh();
        // d(x tanh x)/dx = tanh x + x sech^2 x, with sech^2 = 1 - tanh^2 (no overflow).
        let step = (x * tanh - y) / (tanh + x * (1.0 - tanh * tanh));
        x -= step;
        if step.abs() <= 4.0 * f64::EPSILON * x {
            break;
        }
    }
    let residual = (x * x.tanh() - y).abs() / y;
    if x.is_finite() && x > 0.0 && residual <= 1e-13 {
        let k = x / water_depth;
        if normal(k) {
            Ok(k)
        } else {
            Err(out_of_range())
        }
    } else {
        Err(HydroError::DispersionNotConverged {
            period: std::f64::consts::TAU / omega,
            water_depth,
            residual,
        })
    }
}

/// A regular linear (Airy) wave of finite depth (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AiryWave {
    height: f64,
    period: f64,
    heading: f64,
    water_depth: f64,
    gravity: f64,
    omega: f64,
    k: f64,
    cos_heading: f64,
    sin_heading: f64,
    /// `omega a / (1 - e^{-2kh})`: velocity amplitude over the depth factor (m/s).
    velocity_scale: f64,
    /// `velocity_scale (cos beta, sin beta)`: its horizontal components (m/s).
    horizontal_velocity_scale: [f64; 2],
    /// `omega^2 a / (1 - e^{-2kh})` (m/s^2).
    acceleration_scale: f64,
    /// `acceleration_scale (cos beta, sin beta)` (m/s^2).
    horizontal_acceleration_scale: [f64; 2],
    /// `g a / (1 + e^{-2kh})` (m^2/s^2).
    pressure_scale: f64,
    /// `e^{-2kh}`.
    exp_minus_2kh: f64,
}

impl AiryWave {
    /// The wave of `height` H (m, crest to trough) and `period` T (s) travelling along
    /// `heading_rad` (rad, from +X toward +Y) in water `water_depth` (m) deep under `gravity`
    /// (m/s^2).
    ///
    /// # Errors
    /// [`HydroError::NotPositive`] for a non-positive period, depth or gravity;
    /// [`HydroError::InvalidSea`] for a height outside `[0, 2 h)` (the trough must stay above
    /// the seabed; `height = 0` is still water) or a period beyond a double's range for the
    /// dispersion relation; [`HydroError::NotFinite`] for the heading.
    pub fn new(
        height: f64,
        period: f64,
        heading_rad: f64,
        water_depth: f64,
        gravity: f64,
    ) -> Result<Self, HydroError> {
        positive("waves.period", period)?;
        positive("water_depth", water_depth)?;
        positive("gravity", gravity)?;
        finite("heading", heading_rad)?;
        // 0 is still water; a wave is below twice the depth (its trough above the seabed).
        if !(height == 0.0 || height > 0.0 && height < 2.0 * water_depth) {
            return Err(HydroError::invalid_sea(
                "waves.height",
                height,
                format!(
                    "must be 0 (still water) or positive and below twice the water depth, {} m",
                    spardyn_report::shown(2.0 * water_depth)
                ),
            ));
        }
        let omega = std::f64::consts::TAU / period;
        let k = wavenumber(omega, water_depth, gravity)
            .map_err(|e| e.dispersion_blamed_on("waves.period", period))?;
        let amplitude = 0.5 * height;
        // 1 - e^{-2kh} without cancellation in shallow water.
        let sinh_denominator = -(-2.0 * k * water_depth).exp_m1();
        let exp_minus_2kh = (-2.0 * k * water_depth).exp();
        let cosh_denominator = 1.0 + exp_minus_2kh;
        let (sin_heading, cos_heading) = heading_rad.sin_cos();
        let velocity_scale = omega * amplitude / sinh_denominator;
        let acceleration_scale = omega * omega * amplitude / sinh_denominator;
        Ok(Self {
            height,
            period,
            heading: heading_rad,
            water_depth,
            gravity,
            omega,
            k,
            cos_heading,
            sin_heading,
            velocity_scale,
            horizontal_velocity_scale: [velocity_scale * cos_heading, velocity_scale * sin_heading],
            acceleration_scale,
            horizontal_acceleration_scale: [
                acceleration_scale * cos_heading,
                acceleration_scale * sin_heading,
            ],
            pressure_scale: gravity * amplitude / cosh_denominator,
            exp_minus_2kh,
        })
    }

    /// Wave height H (m).
    #[must_use]
    pub fn height(&self) -> f64 {
        self.height
    }

    /// Amplitude `a = H/2` (m).
    #[must_use]
    pub fn amplitude(&self) -> f64 {
        0.5 * self.height
    }

    /// Period T (s).
    #[must_use]
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Heading (rad): the direction of travel, from +X toward +Y.
    #[must_use]
    pub fn heading(&self) -> f64 {
        self.heading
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

    /// Angular frequency `omega = 2 pi / T` (rad/s).
    #[must_use]
    pub fn angular_frequency(&self) -> f64 {
        self.omega
    }

    /// Wavenumber k (rad/m).
    #[must_use]
    pub fn wavenumber(&self) -> f64 {
        self.k
    }

    /// Wavelength `2 pi / k` (m).
    #[must_use]
    pub fn wavelength(&self) -> f64 {
        std::f64::consts::TAU / self.k
    }

    fn phase(&self, x: f64, y: f64, t: f64) -> f64 {
        self.k * (x * self.cos_heading + y * self.sin_heading) - self.omega * t
    }

    /// `e^{k z}` (given) and `e^{-k (z + 2h)} = e^{-2kh} / e^{k z}`, the two halves of the depth
    /// factors. Where `e^{k z}` underflows (k h > 708 at the seabed) so does `e^{-2kh}`, and the
    /// second half, at most `e^{-kh}`, is zero to machine precision.
    #[inline(always)]
    fn depth_exponentials(&self, rising: f64) -> (f64, f64) {
        let falling = if rising > 0.0 {
            self.exp_minus_2kh / rising
        } else {
            0.0
        };
        (rising, falling)
    }

    /// The kinematics from `sin theta`, `cos theta` and the numerators `cosh = e^{kz} +
    /// e^{-k(z + 2h)}`, `sinh = e^{kz} - e^{-k(z + 2h)}` of the depth factors: the one place
    /// the formulas of the module docs are written.
    #[inline(always)]
    fn kinematics_from(&self, sin: f64, cos: f64, cosh: f64, sinh: f64) -> FluidKinematics {
        let cosh_cos = cosh * cos;
        let cosh_sin = cosh * sin;
        let [velocity_x, velocity_y] = self.horizontal_velocity_scale;
        let [acceleration_x, acceleration_y] = self.horizontal_acceleration_scale;
        FluidKinematics {
            velocity: Vector3::new(
                velocity_x * cosh_cos,
                velocity_y * cosh_cos,
                self.velocity_scale * (sinh * sin),
            ),
            acceleration: Vector3::new(
                acceleration_x * cosh_sin,
                acceleration_y * cosh_sin,
                -self.acceleration_scale * (sinh * cos),
            ),
            dynamic_pressure: self.pressure_scale * cosh_cos,
        }
    }
}

multiversion! {
    /// `cos phase` by [`fastmath::cos`].
    fn phase_cos<M>(phase: f64) -> f64 {
        fastmath::cos::<M>(phase)
    }
}

impl WaveField for AiryWave {
    /// With [`fastmath::cos`] (`phase_cos`): the waterline's secant evaluates it three times
    /// a load, where libm's `cos` is a call of about a hundred instructions.
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.amplitude() * phase_cos(self.phase(x, y, t))
    }

    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        let (sin, cos) = self.phase(x, y, t).sin_cos();
        let (rising, falling) = self.depth_exponentials((self.k * z).exp());
        self.kinematics_from(sin, cos, rising + falling, rising - falling)
    }

    /// In blocks of [`LANES`] points that the processor evaluates side by side, one block
    /// directly and the others by a short recurrence (`airy_line`).
    #[inline]
    fn sample_line(
        &self,
        start: &Vector3<f64>,
        step: &Vector3<f64>,
        points: Range<usize>,
        t: f64,
        pressure: Pressure,
        out: &mut LineKinematics,
    ) {
        assert!(points.end <= LineKinematics::POINTS, "too many points");
        match pressure {
            Pressure::Needed => airy_line::<true>(self, start, step, points, t, out),
            Pressure::Unneeded => airy_line::<false>(self, start, step, points, t, out),
        }
    }
}

multiversion! {
    /// [`AiryWave::sample_line`], the pressure only if `PRESSURE`, in blocks of [`LANES`]
    /// points evaluated side by side: lane `l` of the block at `first` holds the point
    /// `first + l`, `first` stepping by `LANES` from `points.start` (so the last block may fill
    /// up to `LANES - 1` entries past `points.end`). The highest block is evaluated directly
    /// with the [`fastmath`] reductions (no libm call); walking down from it, each further
    /// block advances its lanes by `LANES` points, the phase by a rotation and the depth
    /// exponentials by constant factors. `e^{kz}` then only shrinks, so where it underflows it
    /// is negligible, whereas a recurrence growing from an underflowed value would stay zero.
    fn airy_line<M, const PRESSURE: bool>(
        wave: &AiryWave,
        start: &Vector3<f64>,
        step: &Vector3<f64>,
        points: Range<usize>,
        t: f64,
        out: &mut LineKinematics,
    ) {
        let blocks = points.len().div_ceil(LANES);
        if blocks == 0 {
            return;
        }
        let phase = wave.phase(start.x, start.y, t);
        let phase_step = wave.k * (step.x * wave.cos_heading + step.y * wave.sin_heading);
        // Blocks in decreasing order of height: from the last when the points rise.
        let rising_points = step.z > 0.0;
        let shift = if rising_points { -(LANES as f64) } else { LANES as f64 };
        let block_first = |b: usize| {
            points.start + LANES * if rising_points { blocks - 1 - b } else { b }
        };
        // The rotation and the factors from one block to the next (down): e^{k dz} <= 1, and
        // its inverse zero where it would overflow (both halves are then below 1e-307 a block
        // down).
        let ((block_sin, block_cos), rising_factor) = if blocks > 1 {
            (
                fastmath::sin_cos::<M>(shift * phase_step),
                fastmath::exp::<M>(shift * wave.k * step.z),
            )
        } else {
            ((0.0, 1.0), 1.0)
        };
        let falling_factor = if rising_factor >= f64::MIN_POSITIVE {
            rising_factor.recip()
        } else {
            0.0
        };
        let (mut sin, mut cos) = ([0.0; LANES], [0.0; LANES]);
        let (mut rising, mut falling) = ([0.0; LANES], [0.0; LANES]);
        let top = block_first(0) as f64;
        for l in 0..LANES {
            let n = top + LANE_OFFSETS[l];
            (sin[l], cos[l]) = fastmath::sin_cos::<M>(M::mul_add(n, phase_step, phase));
            let height = M::mul_add(n, step.z, start.z);
            (rising[l], falling[l]) = wave.depth_exponentials(fastmath::exp::<M>(wave.k * height));
        }
        for b in 0..blocks {
            if b > 0 {
                for l in 0..LANES {
                    (sin[l], cos[l]) = (
                        M::mul_add(sin[l], block_cos, cos[l] * block_sin),
                        M::mul_add(cos[l], block_cos, -(sin[l] * block_sin)),
                    );
                    rising[l] *= rising_factor;
                    falling[l] *= falling_factor;
                }
            }
            let first = block_first(b);
            let block = first..first + LANES;
            let [ux, uy, uz] = out.velocity.each_mut().map(|c| &mut c[block.clone()]);
            let [ax, ay, az] = out.acceleration.each_mut().map(|c| &mut c[block.clone()]);
            let pressure = &mut out.dynamic_pressure[block];
            for l in 0..LANES {
                let (r, f) = (rising[l], falling[l]);
                let k = wave.kinematics_from(sin[l], cos[l], r + f, r - f);
                (ux[l], uy[l], uz[l]) = (k.velocity.x, k.velocity.y, k.velocity.z);
                (ax[l], ay[l], az[l]) = (k.acceleration.x, k.acceleration.y, k.acceleration.z);
                if PRESSURE {
                    pressure[l] = k.dynamic_pressure;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::InstructionSet;
    use approx::assert_relative_eq;
    use std::f64::consts::{PI, TAU};

    fn paper_wave(heading: f64) -> AiryWave {
        AiryWave::new(7.0, 12.5, heading, 914.4, 9.81).unwrap()
    }

    #[test]
    fn dispersion_is_solved_to_machine_precision_over_all_depths() {
        for period in [0.5, 3.0, 12.5, 40.0, 300.0] {
            for depth in [0.05, 1.0, 30.0, 914.4, 1.0e5] {
                let omega = TAU / period;
                let k = wavenumber(omega, depth, 9.81).unwrap();
                let residual = (omega * omega - 9.81 * k * (k * depth).tanh()).abs();
                assert!(
                    residual <= 4e-15 * omega * omega,
                    "T {period} h {depth}: {residual}"
                );
            }
        }
    }

    #[test]
    fn dispersion_limits() {
        // Deep water: k = omega^2 / g.
        let omega = TAU / 12.5;
        assert_relative_eq!(
            wavenumber(omega, 1.0e4, 9.81).unwrap(),
            omega * omega / 9.81,
            max_relative = 1e-15
        );
        // Shallow water: k h -> 0, omega = k sqrt(g h) (1 - (kh)^2 / 6 + ...).
        let (omega, depth) = (TAU / 500.0, 1.0);
        let k = wavenumber(omega, depth, 9.81).unwrap();
        let shallow = omega / (9.81 * depth).sqrt();
        assert!((k * depth) < 1e-2);
        assert_relative_eq!(
            k,
            shallow * (1.0 + (shallow * depth).powi(2) / 6.0),
            max_relative = 1e-8
        );
        // Beyond a double's range there is no wave number: omega^2 h / g overflows (it gave a
        // residual NaN "not converged"), underflows, or k = omega^2 / g does while omega^2 h / g
        // = 0.025 MAX does not (g below 1, h below g), or omega itself is infinite.
        for (omega, depth, gravity) in [
            (f64::MAX.sqrt(), 320.0, 9.81),
            (f64::MIN_POSITIVE.sqrt(), 1e-3, 9.81),
            (0.5 * f64::MAX.sqrt(), 1e-3, 0.01),
            (f64::INFINITY, 320.0, 9.81),
        ] {
            assert!(
                matches!(
                    wavenumber(omega, depth, gravity),
                    Err(HydroError::DispersionOutOfRange { water_depth, .. }) if water_depth == depth
                ),
                "{omega} {depth} {gravity}"
            );
        }
        // Just inside, k is normal and solves the relation.
        for (omega, depth) in [
            (1e-3 * f64::MAX.sqrt(), 320.0),
            (1e3 * f64::MIN_POSITIVE.sqrt(), 1.0),
        ] {
            let k = wavenumber(omega, depth, 9.81).unwrap();
            assert_relative_eq!(
                9.81 * k * (k * depth).tanh(),
                omega * omega,
                max_relative = 1e-13
            );
        }
        // The paper's wave: deep water, lambda = g T^2 / (2 pi) = 243.96 m.
        assert_relative_eq!(
            paper_wave(0.0).wavelength(),
            9.81 * 12.5 * 12.5 / TAU,
            max_relative = 1e-12
        );
    }

    #[test]
    fn deep_water_profile_is_exponential_and_overflow_free() {
        let wave = AiryWave::new(2.0, 8.0, 0.0, 500.0, 9.81).unwrap();
        let k = wave.wavenumber();
        let surface = wave.kinematics(0.0, 0.0, 0.0, 0.0);
        for z in [-1.0, -10.0, -40.0, -100.0] {
            let below = wave.kinematics(0.0, 0.0, z, 0.0);
            assert_relative_eq!(
                below.velocity.x / surface.velocity.x,
                (k * z).exp(),
                max_relative = 1e-12
            );
        }
        // k h = 1e4: no overflow, no NaN, and the seabed is still.
        let depth = 914.4;
        let k: f64 = 1.0e4 / depth;
        let period = TAU / (9.81 * k).sqrt();
        let wave = AiryWave::new(0.1, period, 0.3, depth, 9.81).unwrap();
        assert_relative_eq!(wave.wavenumber() * depth, 1.0e4, max_relative = 1e-12);
        for z in [0.0, -0.01, -1.0, -depth / 2.0, -depth] {
            let kin = wave.kinematics(1.0, 2.0, z, 0.7);
            let values = [
                kin.velocity.norm(),
                kin.acceleration.norm(),
                kin.dynamic_pressure,
            ];
            assert!(values.iter().all(|v| v.is_finite()), "z {z}: {kin:?}");
        }
        let seabed = wave.kinematics(1.0, 2.0, -depth, 0.7);
        assert_eq!(seabed.velocity.norm(), 0.0);
        let surface = wave.kinematics(0.0, 0.0, 0.0, 0.0);
        assert_relative_eq!(
            surface.velocity.norm(),
            wave.angular_frequency() * 0.05,
            max_relative = 1e-12
        );
    }

    /// Central difference of `f` at `x` with step `h`.
    fn derivative(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    #[test]
    fn kinematics_are_consistent_with_linear_theory() {
        // Intermediate depth and an oblique heading exercise every term.
        let wave = AiryWave::new(3.0, 9.0, 0.6, 40.0, 9.81).unwrap();
        let (x, y, t) = (13.0, -7.0, 2.3);
        for z in [0.0, -5.0, -22.0, -39.0] {
            let kin = wave.kinematics(x, y, z, t);
            let scale = kin.velocity.norm() + 1e-3;
            // Acceleration is the time derivative of the velocity.
            for i in 0..3 {
                let fd = derivative(|t| wave.kinematics(x, y, z, t).velocity[i], t, 1e-4);
                assert_relative_eq!(kin.acceleration[i], fd, epsilon = 1e-7 * scale);
            }
            // Continuity: du/dx + dv/dy + dw/dz = 0.
            let divergence = derivative(|x| wave.kinematics(x, y, z, t).velocity.x, x, 1e-3)
                + derivative(|y| wave.kinematics(x, y, z, t).velocity.y, y, 1e-3)
                + derivative(|z| wave.kinematics(x, y, z, t).velocity.z, z, 1e-3);
            assert!(divergence.abs() < 1e-7 * scale, "z {z}: {divergence}");
            // Linearized Euler: du/dt = -grad(p / rho).
            let gradient = [
                derivative(|x| wave.kinematics(x, y, z, t).dynamic_pressure, x, 1e-3),
                derivative(|y| wave.kinematics(x, y, z, t).dynamic_pressure, y, 1e-3),
                derivative(|z| wave.kinematics(x, y, z, t).dynamic_pressure, z, 1e-3),
            ];
            for (acceleration, gradient) in kin.acceleration.iter().zip(gradient) {
                assert_relative_eq!(*acceleration, -gradient, epsilon = 1e-6 * scale);
            }
        }
        // Free surface: w = d eta / dt (kinematic) and p / rho = g eta (dynamic), at z = 0.
        let surface = wave.kinematics(x, y, 0.0, t);
        let deta_dt = derivative(|t| wave.elevation(x, y, t), t, 1e-4);
        assert_relative_eq!(surface.velocity.z, deta_dt, max_relative = 1e-7);
        assert_relative_eq!(
            surface.dynamic_pressure,
            9.81 * wave.elevation(x, y, t),
            max_relative = 1e-12
        );
        // The seabed is impermeable.
        assert!(wave.kinematics(x, y, -40.0, t).velocity.z.abs() < 1e-14);
    }

    #[test]
    fn the_elevation_is_the_amplitude_times_the_cosine_of_the_phase_in_every_build() {
        // Against the standard library's cos, over three hours of a record (phases to 5.4e3
        // rad) at points up to 500 m away: a few ulp of the amplitude.
        let wave = AiryWave::new(7.0, 12.5, 0.3, 914.4, 9.81).unwrap();
        for isa in InstructionSet::ALL {
            for i in 0..2000 {
                let (x, y, t) = (
                    f64::from(i) * 0.517 - 500.0,
                    f64::from(i % 7) * 3.1,
                    f64::from(i) * 5.4,
                );
                let expected = wave.amplitude() * wave.phase(x, y, t).cos();
                let Some(eta) = isa.run(|| wave.elevation(x, y, t)) else {
                    continue;
                };
                assert!(
                    (eta - expected).abs() <= 4.0 * f64::EPSILON * wave.amplitude(),
                    "{isa:?} at ({x}, {y}, {t}): {eta} against {expected}"
                );
            }
        }
    }

    #[test]
    fn heading_turns_the_horizontal_motion() {
        let along_x = paper_wave(0.0);
        let along_y = paper_wave(PI / 2.0);
        let a = along_x.kinematics(5.0, 0.0, -10.0, 1.0);
        let b = along_y.kinematics(0.0, 5.0, -10.0, 1.0);
        assert_relative_eq!(a.velocity.x, b.velocity.y, max_relative = 1e-12);
        assert!(b.velocity.x.abs() < 1e-12 * a.velocity.x.abs());
        assert_relative_eq!(a.velocity.z, b.velocity.z, max_relative = 1e-12);
        assert_relative_eq!(
            along_x.elevation(5.0, 0.0, 1.0),
            along_y.elevation(0.0, 5.0, 1.0),
            max_relative = 1e-12
        );
    }

    /// The module docs' formulas with the standard library's `cosh`, `sinh`, `sin_cos`.
    fn closed_form(wave: &AiryWave, p: &Vector3<f64>, t: f64) -> FluidKinematics {
        let (k, h, omega, a) = (wave.k, wave.water_depth, wave.omega, wave.amplitude());
        let (sin, cos) = wave.phase(p.x, p.y, t).sin_cos();
        let s = p.z + h;
        let (ch, sh) = (
            (k * s).cosh() / (k * h).sinh(),
            (k * s).sinh() / (k * h).sinh(),
        );
        let d = Vector3::new(wave.cos_heading, wave.sin_heading, 0.0);
        FluidKinematics {
            velocity: d * (omega * a * ch * cos) + Vector3::z() * (omega * a * sh * sin),
            acceleration: d * (omega * omega * a * ch * sin)
                - Vector3::z() * (omega * omega * a * sh * cos),
            dynamic_pressure: wave.gravity * a * (k * s).cosh() / (k * h).cosh() * cos,
        }
    }

    #[test]
    fn line_sampling_matches_the_closed_form_in_every_build() {
        for wave in [
            paper_wave(0.4),
            AiryWave::new(1.0, 6.0, -2.0, 20.0, 9.81).unwrap(),
        ] {
            let start = Vector3::new(3.0, -2.0, -19.5);
            for step in [
                Vector3::new(0.2, 0.1, 0.45),
                Vector3::new(-0.3, 0.05, -0.002),
            ] {
                for isa in InstructionSet::ALL {
                    isa.run(|| {
                        // Two lines into one array, in increasing order; a sentinel shows what
                        // the first wrote past its end.
                        let mut line = LineKinematics::ZERO;
                        line.dynamic_pressure.fill(-1.0);
                        wave.sample_line(&start, &step, 0..13, 4.2, Pressure::Needed, &mut line);
                        assert!(
                            line.dynamic_pressure[13 + LANES - 1..]
                                .iter()
                                .all(|&p| p == -1.0)
                        );
                        wave.sample_line(&start, &step, 13..40, 4.2, Pressure::Needed, &mut line);
                        for i in 0..40 {
                            let p = start + step * i as f64;
                            let exact = closed_form(&wave, &p, 4.2);
                            let scale = exact.velocity.norm() + exact.acceleration.norm();
                            for kin in [line.get(i), wave.kinematics(p.x, p.y, p.z, 4.2)] {
                                assert!((kin.velocity - exact.velocity).norm() <= 1e-14 * scale);
                                assert!(
                                    (kin.acceleration - exact.acceleration).norm() <= 1e-14 * scale
                                );
                                assert!(
                                    (kin.dynamic_pressure - exact.dynamic_pressure).abs()
                                        <= 1e-14 * 9.81 * scale
                                );
                            }
                        }
                    });
                }
            }
        }
        // Very deep water (k h = 1e4): the deep points' exponentials underflow to zero, not NaN,
        // and the recurrence does not grow from them. The heights are whole metres (-936 m up
        // to 0 in steps of 24 m), exact in every build, so that the lines and the pointwise
        // evaluations see the same points.
        let k: f64 = 1.0e4 / 1000.0;
        let wave = AiryWave::new(0.1, TAU / (9.81 * k).sqrt(), 0.0, 1000.0, 9.81).unwrap();
        let start = Vector3::new(0.0, 0.0, -936.0);
        let step = Vector3::new(0.0, 0.0, 24.0);
        let surface = wave.kinematics(0.0, 0.0, 0.0, 0.0).velocity.x;
        for isa in InstructionSet::ALL {
            isa.run(|| {
                let mut line = LineKinematics::ZERO;
                wave.sample_line(&start, &step, 0..40, 0.0, Pressure::Needed, &mut line);
                assert_eq!(line.velocity[0][0], 0.0);
                for i in 0..40 {
                    let direct = wave.kinematics(0.0, 0.0, -936.0 + 24.0 * i as f64, 0.0);
                    // Relative to the surface value: deeper values underflow in both.
                    assert!((line.velocity[0][i] - direct.velocity.x).abs() <= 1e-13 * surface);
                }
                assert_relative_eq!(line.velocity[0][39], surface, max_relative = 1e-13);
            });
        }
    }

    #[test]
    fn invalid_waves_are_rejected_by_name() {
        let name = |r: Result<AiryWave, HydroError>| match r {
            Err(
                HydroError::NotPositive { field, .. }
                | HydroError::OutOfRange { field, .. }
                | HydroError::NotFinite { field, .. }
                | HydroError::InvalidSea { field, .. },
            ) => field,
            other => panic!("unexpected {other:?}"),
        };
        // Periods whose omega^2 h / g a double cannot hold (a dispersion relation "not
        // converged" before); well inside (omega^2 h / g = 4e203 and 4e-197), the wave is built.
        for period in [1e-300, 1e-160, 1e160, 1e300] {
            assert_eq!(
                name(AiryWave::new(7.0, period, 0.0, 914.4, 9.81)),
                "waves.period",
                "{period}"
            );
        }
        for period in [1e-100, 1e100] {
            assert!(
                AiryWave::new(7.0, period, 0.0, 914.4, 9.81).is_ok(),
                "{period}"
            );
        }
        assert_eq!(
            name(AiryWave::new(7.0, 0.0, 0.0, 914.4, 9.81)),
            "waves.period"
        );
        assert_eq!(
            name(AiryWave::new(-7.0, 12.5, 0.0, 914.4, 9.81)),
            "waves.height"
        );
        assert_eq!(
            name(AiryWave::new(30.0, 12.5, 0.0, 10.0, 9.81)),
            "waves.height"
        );
        assert_eq!(
            name(AiryWave::new(7.0, 12.5, f64::NAN, 914.4, 9.81)),
            "heading"
        );
        assert_eq!(
            name(AiryWave::new(7.0, 12.5, 0.0, 0.0, 9.81)),
            "water_depth"
        );
        assert_eq!(name(AiryWave::new(7.0, 12.5, 0.0, 914.4, -9.81)), "gravity");
        let calm = AiryWave::new(0.0, 12.5, 0.0, 914.4, 9.81).unwrap();
        assert_eq!(
            calm.kinematics(0.0, 0.0, -3.0, 1.0),
            FluidKinematics::default()
        );
    }
}
