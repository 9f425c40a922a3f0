//! The paper's spar, water and wave (Agarwal & Jain 2003, Tables 1-2; docs/model.md section
//! 14), shared by the tests and the benches.

use crate::error::HydroError;
use crate::fluid::Fluid;
use crate::geometry::{Hull, Section};
use crate::waves::AiryWave;

/// Spar diameter (m): radius 20.26 m.
pub const DIAMETER: f64 = 40.52;
/// Spar height, keel to top (m).
pub const HEIGHT: f64 = 216.4;
/// Draft (m): twice the centre of buoyancy's height 92.4 + 6.67 m (not given by the paper).
pub const DRAFT: f64 = 198.14;
/// Height of the CG above the keel (m).
pub const CG_ABOVE_KEEL: f64 = 92.4;
/// Water depth (m).
pub const WATER_DEPTH: f64 = 914.4;
/// Sea water density (kg/m^3, not given by the paper).
pub const DENSITY: f64 = 1025.0;
/// Gravity (m/s^2).
pub const GRAVITY: f64 = 9.81;
/// Wave height (m) and period (s).
pub const WAVE_HEIGHT: f64 = 7.0;
/// Wave period (s).
pub const WAVE_PERIOD: f64 = 12.5;

/// The paper's single-cylinder spar with the given Morison coefficients, its water, and the
/// 7 m, 12.5 s wave travelling along +X.
#[derive(Clone, Debug, PartialEq)]
pub struct PaperSpar {
    /// The hull (one cylinder).
    pub hull: Hull,
    /// Sea water over 914.4 m.
    pub fluid: Fluid,
    /// The regular wave.
    pub wave: AiryWave,
}

impl PaperSpar {
    /// The spar with drag coefficient `Cd` and inertia coefficient `Cm` (the paper's base case
    /// is `Cd = 1`, `Cm = 2`).
    ///
    /// # Errors
    /// [`HydroError`] if the coefficients are invalid (`Cd < 0`, `Cm < 1`).
    pub fn new(drag_coefficient: f64, inertia_coefficient: f64) -> Result<Self, HydroError> {
        Ok(Self {
            hull: Hull::new(
                vec![Section::cylinder(
                    HEIGHT,
                    DIAMETER,
                    drag_coefficient,
                    inertia_coefficient,
                )],
                DRAFT,
                CG_ABOVE_KEEL,
            )?,
            fluid: Fluid::new(DENSITY, GRAVITY, WATER_DEPTH)?,
            wave: AiryWave::new(WAVE_HEIGHT, WAVE_PERIOD, 0.0, WATER_DEPTH, GRAVITY)?,
        })
    }
}

/// An OC3-like tapered hull for the tests of the axial (end) loads: a 108 m cylinder of 9.4 m,
/// an 8 m taper to 6.5 m and 14 m of 6.5 m (Cd 0.6, Cm 1.969954), draft 120 m (the top 10 m
/// above the water), CG 30 m above the keel.
#[cfg(test)]
pub(crate) fn tapered_hull() -> Hull {
    Hull::new(
        vec![
            Section::cylinder(108.0, 9.4, 0.6, 1.969954),
            Section {
                length: 8.0,
                bottom_diameter: 9.4,
                top_diameter: 6.5,
                drag_coefficient: 0.6,
                inertia_coefficient: 1.969954,
            },
            Section::cylinder(14.0, 6.5, 0.6, 1.969954),
        ],
        120.0,
        30.0,
    )
    .unwrap()
}
