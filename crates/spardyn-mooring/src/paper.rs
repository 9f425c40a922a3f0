//! The mooring data of Agarwal & Jain (2003), Table 1, for tests, benches and examples.
//! (The case file is the source of truth for runs; this mirrors `paper-A.toml` but for the
//! fairlead height, Table 1's here, the geometry's in the case: see [`FAIRLEAD_HEIGHT`].
//! `spardyn-sim`'s `tests/reference_case.rs` checks both.)

use crate::error::MooringError;
use crate::initial::{InitialConfiguration, initial_configuration};
use crate::line::StretchModel;
use crate::segment::Segment;

/// Water depth (m).
pub const WATER_DEPTH: f64 = 914.4;
/// Fairlead height above the seabed (m), as Table 1 gives it. The case derives it from Table 2's
/// geometry, 914.4 - (198.14 - 92.4 - 0.2) = 808.86 m: the tables disagree by 6 cm
/// (docs/validation.md, "Fairlead height").
pub const FAIRLEAD_HEIGHT: f64 = 808.8;
/// Line angle at the fairlead, from the horizontal (deg).
pub const FAIRLEAD_ANGLE_DEGREES: f64 = 30.0;
/// Young's modulus of steel, the project's choice (Pa).
pub const YOUNGS_MODULUS: f64 = 2.0e11;
/// Initial horizontal force of case A (N).
pub const CASE_A_HORIZONTAL_FORCE: f64 = 2.5e6;
/// Initial horizontal force of case B (N).
pub const CASE_B_HORIZONTAL_FORCE: f64 = 2.0e6;

/// Mooring line, clump weight and anchor line with `EA = youngs_modulus x effective area`.
/// The mooring line's length is unknown (`NaN`): [`initial_configuration`] derives it.
#[must_use]
pub fn segments(youngs_modulus: f64) -> Vec<Segment> {
    let segment = |name: &str, length, weight_per_length, diameter, area: f64| Segment {
        name: name.to_owned(),
        length,
        weight_per_length,
        axial_stiffness: youngs_modulus * area,
        diameter,
        maximum_tension: None,
    };
    vec![
        segment("mooring_line", f64::NAN, 293.2, 0.0889, 0.0032),
        segment("clump", 40.0, 25000.0, 1.055, 0.8742),
        segment("anchor_line", 800.0, 293.2, 0.0889, 0.0032),
    ]
}

/// The paper's initial configuration for `horizontal_force` H0 (N) with steel lines.
pub fn initial(
    horizontal_force: f64,
    stretch: StretchModel,
) -> Result<InitialConfiguration, MooringError> {
    initial_configuration(
        &segments(YOUNGS_MODULUS),
        horizontal_force,
        FAIRLEAD_ANGLE_DEGREES.to_radians(),
        FAIRLEAD_HEIGHT,
        stretch,
    )
}
