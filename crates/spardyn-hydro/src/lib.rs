//! placeholder
#![allow(non_snake_case)]
pub mod error;
pub mod fluid;
pub mod geometry;
pub mod hydrostatics;
pub mod mass;
pub mod morison;
pub mod reference;
pub mod waves;

pub use error::HydroError;
pub use fluid::Fluid;
pub use geometry::{Hull, Section, circle_area};
pub use hydrostatics::Hydrostatics;
pub use mass::{HeaveAddedMass, added_mass, keel_disk_added_mass, rigid_body_mass, solid_cylinder_inertia};
pub use morison::{MorisonModel, MorisonOptions, Stretching, Waterline};
pub use waves::{AiryWave, FluidKinematics, WaveField, wavenumber};
