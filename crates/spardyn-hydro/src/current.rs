//! Steady current: a horizontal flow added to the wave particle velocity.
//!
//! ```text
//! U(z) = U0                              uniform
//! U(z) = U0 ((z + h) / h)^p              power law (p = 1/7 the classic tidal profile)
//! u_c  = U(z) (cos beta_c, sin beta_c, 0)
//! ```
//!
//! with `z` clamped to `[-h, 0]` (the surface value held above the still water level).
//! [`WithCurrent`] adds `u_c` to the velocity of any [`WaveField`], leaving the acceleration and
//! the dynamic pressure alone: in the Morison model the current enters the drag term only,
//! through the relative velocity `u + u_c - v_s`. **Choices:** the current is evaluated at the
//! same (stretched) height as the wave kinematics, so Wheeler stretching stretches the profile
//! with the column; and it is multiplied by the start-up ramp like the waves, so a run starts
//! from still water.

use std::ops::Range;

use nalgebra::Vector3;

use crate::error::{HydroError, finite, positive};
use crate::waves::{FluidKinematics, LineKinematics, Pressure, WaveField};

/// The current's variation over depth.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum CurrentProfile {
    /// The same speed at every depth. The default.
    #[default]
    Uniform,
    /// `U0 ((z + h)/h)^exponent`, zero at the seabed.
    PowerLaw {
        /// The exponent `p` (> 0), e.g. 1/7.
        exponent: f64,
    },
}

/// A steady current (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Current {
    speed: f64,
    direction: Vector3<f64>,
    profile: CurrentProfile,
    water_depth: f64,
}

impl Current {
    /// A current of surface `speed` U0 (m/s, >= 0) flowing toward `heading_rad` (rad, from +X
    /// toward +Y) with `profile`, in water `water_depth` (m) deep.
    ///
    /// # Errors
    /// [`HydroError::InvalidSea`] for a negative or non-finite speed,
    /// [`HydroError::NotFinite`] for the heading, [`HydroError::NotPositive`] for the depth or a
    /// power-law exponent that is not positive.
    pub fn new(
        speed: f64,
        heading_rad: f64,
        profile: CurrentProfile,
        water_depth: f64,
    ) -> Result<Self, HydroError> {
        if !(speed.is_finite() && speed >= 0.0) {
            return Err(HydroError::invalid_sea(
                "current.speed",
                speed,
                "must be finite and >= 0",
            ));
        }
        finite("current.heading", heading_rad)?;
        positive("water_depth", water_depth)?;
        if let CurrentProfile::PowerLaw { exponent } = profile {
            positive("current.exponent", exponent)?;
        }
        let (sin, cos) = heading_rad.sin_cos();
        Ok(Self {
            speed,
            direction: Vector3::new(cos, sin, 0.0),
            profile,
            water_depth,
        })
    }

    /// No current.
    #[must_use]
    pub fn none(water_depth: f64) -> Self {
        Self {
            speed: 0.0,
            direction: Vector3::x(),
            profile: CurrentProfile::Uniform,
            water_depth,
        }
    }

    /// Surface speed U0 (m/s).
    #[must_use]
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Speed `U(z)` (m/s) at the height `z` (m).
    #[must_use]
    pub fn speed_at(&self, z: f64) -> f64 {
        match self.profile {
            CurrentProfile::Uniform => self.speed,
            CurrentProfile::PowerLaw { exponent } => {
                let s = (z.min(0.0) + self.water_depth).max(0.0) / self.water_depth;
                self.speed * s.powf(exponent)
            }
        }
    }

    /// Velocity `u_c(z)` (m/s).
    #[must_use]
    pub fn velocity(&self, z: f64) -> Vector3<f64> {
        self.direction * self.speed_at(z)
    }
}

/// A wave field with a current added to its velocity (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct WithCurrent<W> {
    pub waves: W,
    pub current: Current,
}

impl<W: WaveField> WaveField for WithCurrent<W> {
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.waves.elevation(x, y, t)
    }

    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        let mut kinematics = self.waves.kinematics(x, y, z, t);
        kinematics.velocity += self.current.velocity(z);
        kinematics
    }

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
        self.waves
            .sample_line(start, step, points.clone(), t, pressure, out);
        if self.current.speed == 0.0 {
            return;
        }
        for i in points {
            let velocity = self.current.velocity(start.z + step.z * i as f64);
            for (c, component) in out.velocity.iter_mut().zip(velocity.iter()) {
                c[i] += component;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::waves::AiryWave;
    use approx::assert_relative_eq;

    #[test]
    fn profiles() {
        let uniform = Current::new(1.5, 0.0, CurrentProfile::Uniform, 100.0).unwrap();
        assert_eq!(uniform.velocity(-50.0), Vector3::new(1.5, 0.0, 0.0));
        let law = CurrentProfile::PowerLaw {
            exponent: 1.0 / 7.0,
        };
        let tidal = Current::new(2.0, std::f64::consts::FRAC_PI_2, law, 100.0).unwrap();
        assert_relative_eq!(tidal.speed_at(0.0), 2.0);
        assert_relative_eq!(tidal.speed_at(5.0), 2.0);
        assert_relative_eq!(tidal.speed_at(-50.0), 2.0 * 0.5f64.powf(1.0 / 7.0));
        assert_eq!(tidal.speed_at(-100.0), 0.0);
        assert_eq!(tidal.speed_at(-150.0), 0.0);
        let v = tidal.velocity(-10.0);
        assert!(v.x.abs() < 1e-15 && v.y > 0.0 && v.z == 0.0);
        assert!(matches!(
            Current::new(-1.0, 0.0, CurrentProfile::Uniform, 100.0),
            Err(HydroError::InvalidSea { field, .. }) if field == "current.speed"
        ));
        assert!(matches!(
            Current::new(1.0, 0.0, CurrentProfile::PowerLaw { exponent: 0.0 }, 100.0),
            Err(HydroError::NotPositive { field, .. }) if field == "current.exponent"
        ));
    }

    #[test]
    fn current_adds_to_the_velocity_only() {
        let wave = AiryWave::new(3.0, 9.0, 0.3, 80.0, 9.81).unwrap();
        for profile in [
            CurrentProfile::Uniform,
            CurrentProfile::PowerLaw { exponent: 0.2 },
        ] {
            let current = Current::new(1.2, -0.4, profile, 80.0).unwrap();
            let sea = WithCurrent {
                waves: wave,
                current,
            };
            let start = Vector3::new(1.0, 0.5, -70.0);
            let step = Vector3::new(0.1, 0.0, 1.7);
            let mut line = LineKinematics::ZERO;
            sea.sample_line(&start, &step, 0..30, 2.5, Pressure::Needed, &mut line);
            for i in 0..30 {
                let kin = line.get(i);
                let p = start + step * i as f64;
                let bare = wave.kinematics(p.x, p.y, p.z, 2.5);
                let expected = bare.velocity + current.velocity(p.z);
                assert!((kin.velocity - expected).norm() < 1e-12);
                // The line's evaluation against the pointwise one: rounding only.
                assert!((kin.acceleration - bare.acceleration).norm() < 1e-12);
                assert!((kin.dynamic_pressure - bare.dynamic_pressure).abs() < 1e-11);
                let direct = sea.kinematics(p.x, p.y, p.z, 2.5);
                assert!((direct.velocity - kin.velocity).norm() < 1e-12);
            }
            assert_eq!(sea.elevation(1.0, 2.0, 3.0), wave.elevation(1.0, 2.0, 3.0));
        }
    }
}
