//! Hydrostatic restoring of the upright hull (docs/model.md section 4).
//!
//! For small motions about the upright equilibrium, the restoring force of the still-water
//! pressure is `-K x` with, about the CG,
//!
//! ```text
//! K33 = rho g A_wp
//! K44 = K55 = rho g Vol (z_B - z_G) + rho g I_wp
//! ```
//!
//! `z_B - z_G` is the height of the centre of buoyancy above the CG and `I_wp` the waterplane's
//! second moment about a diameter. Moments are taken about the CG, where the weight acts, so the
//! weight adds no moment and the form holds whether or not the weight equals the buoyancy (the
//! mooring's vertical pull carries the difference and is modelled with the mooring).

use nalgebra::Matrix6;

use crate::fluid::Fluid;
use crate::geometry::Hull;

/// Hydrostatic properties of the upright hull at its draft.
#[derive(Clone, Debug, PartialEq)]
pub struct Hydrostatics {
    /// Displaced volume `Vol` (m^3).
    pub displaced_volume: f64,
    /// Buoyancy `rho g Vol` (N).
    pub buoyancy: f64,
    /// Height of the centre of buoyancy above the keel (m).
    pub centre_of_buoyancy_above_keel: f64,
    /// Waterplane area `A_wp` (m^2).
    pub waterplane_area: f64,
    /// Second moment of the waterplane about a diameter `I_wp` (m^4).
    pub waterplane_inertia: f64,
    /// Restoring stiffness about the CG (N/m, N m/rad): K33, K44 = K55, all else zero.
    pub stiffness: Matrix6<f64>,
}

impl Hydrostatics {
    /// Hydrostatics of `hull` floating upright in `fluid`.
    #[must_use]
    pub fn new(hull: &Hull, fluid: &Fluid) -> Self {
        let weight_density = fluid.weight_density();
        let displaced_volume = hull.submerged_volume();
        let centre_of_buoyancy_above_keel = hull.centre_of_buoyancy_above_keel();
        let waterplane_area = hull.waterplane_area();
        let waterplane_inertia = hull.waterplane_inertia();
        let metacentric = displaced_volume * (centre_of_buoyancy_above_keel - hull.cg_above_keel())
            + waterplane_inertia;
        let mut stiffness = Matrix6::zeros();
        stiffness[(2, 2)] = weight_density * waterplane_area;
        stiffness[(3, 3)] = weight_density * metacentric;
        stiffness[(4, 4)] = weight_density * metacentric;
        Self {
            displaced_volume,
            buoyancy: weight_density * displaced_volume,
            centre_of_buoyancy_above_keel,
            waterplane_area,
            waterplane_inertia,
            stiffness,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Section;
    use approx::assert_relative_eq;
    use std::f64::consts::PI;

    #[test]
    fn uniform_cylinder_closed_forms() {
        let (d, draft, cg, rho, g) = (12.0, 50.0, 20.0, 1025.0, 9.81);
        let hull = Hull::new(vec![Section::cylinder(70.0, d, 1.0, 2.0)], draft, cg).unwrap();
        let fluid = Fluid::new(rho, g, 300.0).unwrap();
        let h = Hydrostatics::new(&hull, &fluid);
        let area = PI * d * d / 4.0;
        let volume = area * draft;
        assert_relative_eq!(h.displaced_volume, volume, max_relative = 1e-14);
        assert_relative_eq!(h.buoyancy, rho * g * volume, max_relative = 1e-14);
        assert_relative_eq!(h.stiffness[(2, 2)], rho * g * area, max_relative = 1e-14);
        // GM = z_B - z_G + I_wp / Vol = 25 - 20 + (D^2 / 16) / draft.
        let gm = 5.0 + d * d / 16.0 / draft;
        for i in [3, 4] {
            assert_relative_eq!(
                h.stiffness[(i, i)],
                rho * g * volume * gm,
                max_relative = 1e-13
            );
        }
        let mut rest = h.stiffness;
        for i in [2, 3, 4] {
            rest[(i, i)] = 0.0;
        }
        assert_eq!(rest, Matrix6::zeros());
    }

    #[test]
    fn paper_spar() {
        let hull = Hull::new(
            vec![Section::cylinder(216.4, 40.52, 1.0, 2.0)],
            198.14,
            92.4,
        )
        .unwrap();
        let fluid = Fluid::new(1025.0, 9.81, 914.4).unwrap();
        let h = Hydrostatics::new(&hull, &fluid);
        assert_relative_eq!(
            h.centre_of_buoyancy_above_keel - hull.cg_above_keel(),
            6.67,
            epsilon = 1e-12
        );
        // rho g pi R^2 with R = 20.26 m.
        assert_relative_eq!(
            h.stiffness[(2, 2)],
            1025.0 * 9.81 * PI * 20.26 * 20.26,
            max_relative = 1e-14
        );
    }
}
