//! The spar simulation: from a case specification to natural periods, still-water equilibrium
//! and the time-domain response.
#![allow(non_snake_case)]

pub mod curve;
pub mod damping;
pub mod ensemble;
pub mod error;
pub mod frequency;
mod huge_pages;
pub mod instruction_set;
pub mod modal;
pub mod model;
pub mod mooring;
pub mod mooring_at;
pub mod parallel;
mod peak_period;
pub mod plausibility;
pub mod ranges;
pub mod reference;
pub mod rules;
pub mod sea;
pub mod simulate;
pub mod spec;
mod statistics;
pub mod still_water;
pub mod structure;
pub mod summary;

pub use error::{ErrorKind, SimError};

/// Names of the six degrees of freedom, in order.
pub const DOF_NAMES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];
