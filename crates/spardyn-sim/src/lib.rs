//! The spar simulation: from a case specification to natural periods, still-water equilibrium
//! and the time-domain response.
#![allow(non_snake_case)]

pub mod damping;
pub mod error;
pub mod modal;
pub mod parallel;
pub mod spec;
pub mod summary;

pub use error::SimError;
