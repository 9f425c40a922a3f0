//! The surrounding water: density, gravity and depth.

use crate::error::{HydroError, positive};

/// Still water of uniform density over a flat seabed at `z = -water_depth`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fluid {
    density: f64,
    gravity: f64,
    water_depth: f64,
}

impl Fluid {
    /// Water of `density` (kg/m^3) under `gravity` (m/s^2), `water_depth` (m) deep.
    ///
    /// # Errors
    /// [`HydroError::NotPositive`] naming the first quantity that is not positive and finite.
    pub fn new(density: f64, gravity: f64, water_depth: f64) -> Result<Self, HydroError> {
        Ok(Self {
            density: positive("density", density)?,
            gravity: positive("gravity", gravity)?,
            water_depth: positive("water_depth", water_depth)?,
        })
    }

    /// Density `rho` (kg/m^3).
    #[must_use]
    pub fn density(&self) -> f64 {
        self.density
    }

    /// Acceleration of gravity `g` (m/s^2).
    #[must_use]
    pub fn gravity(&self) -> f64 {
        self.gravity
    }

    /// Water depth `h` (m): the seabed is at `z = -h`.
    #[must_use]
    pub fn water_depth(&self) -> f64 {
        self.water_depth
    }

    /// Weight density `rho g` (N/m^3).
    #[must_use]
    pub fn weight_density(&self) -> f64 {
        self.density * self.gravity
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_each_non_positive_quantity_by_name() {
        assert!(Fluid::new(1025.0, 9.81, 914.4).is_ok());
        for (fluid, name) in [
            (Fluid::new(0.0, 9.81, 914.4), "density"),
            (Fluid::new(1025.0, f64::NAN, 914.4), "gravity"),
            (Fluid::new(1025.0, 9.81, -1.0), "water_depth"),
        ] {
            match fluid {
                Err(HydroError::NotPositive { field, .. }) => assert_eq!(field, name),
                other => panic!("expected an error naming {name}, got {other:?}"),
            }
        }
    }
}
