//! Axial (end) hydrodynamics: the loads along the hull axis on its horizontal-facing areas,
//! the keel face, the annular step between two sections of different diameters and the annular
//! face of a taper (a frustum seen along its axis), as Morison-type models of moored spars
//! (HydroDyn's member ends) write them.
//!
//! An end between the radii `r_1` and `r_2` (`r_2 = 0` for the keel) has the face area
//! `A = pi |r_1^2 - r_2^2|` and carries, along the axis `e`,
//!
//! ```text
//! added mass  m_a = Ca_ax rho (2/3) pi |r_1^3 - r_2^3|     (kg; a hemisphere of fluid per face)
//! drag        f_d = 0.5 rho Cd_ax A |w| w                  (N; w = e . (u - v), axial relative velocity)
//! ```
//!
//! `m_a` enters the heave added mass `A33` (at the upright pose an axis point's axial motion is
//! the heave alone, so it couples with nothing) and, as the diffraction part of the axial
//! inertia, the wave load `m_a e . du/dt` at the end. The Froude-Krylov pressure on the same
//! faces is the Morison model's already ([`crate::morison`]). With `Ca_ax = 2 / pi` the keel's
//! `m_a` is `rho D^3 / 6`, the keel disc's ([`crate::HeaveAddedMass::KeelDisk`]): half the
//! potential-flow added mass `(8/3) rho r^3` of a disc in an infinite fluid.
//!
//! Every point of the axis moves along it at the CG's axial velocity (a rotation moves axis
//! points normal to it), so `w` needs no lever. A step acts at its height; a taper's face,
//! spread over the frustum, is lumped at the middle of its wetted part (in a wave the error is
//! of second order in the wetted length times the wave number).

use std::f64::consts::PI;

use crate::fluid::Fluid;
use crate::geometry::{Hull, circle_area};

/// One horizontal-facing area of the hull, lumped at a point of the axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct End {
    /// Height above the keel (m) where its loads act.
    pub height: f64,
    /// `|r_1^3 - r_2^3|` (m^3).
    pub cube: f64,
    /// Face area `pi |r_1^2 - r_2^2|` (m^2).
    pub area: f64,
}

impl End {
    /// The face between the diameters `d1` and `d2` (m) at `height` (m above the keel).
    #[must_use]
    pub fn between(height: f64, d1: f64, d2: f64) -> Self {
        Self {
            height,
            cube: (d1.powi(3) - d2.powi(3)).abs() / 8.0,
            area: (circle_area(d1) - circle_area(d2)).abs(),
        }
    }

    /// Axial added mass `Ca_ax rho (2/3) pi |r_1^3 - r_2^3|` (kg) with the coefficient
    /// `coefficient`.
    #[must_use]
    pub fn added_mass(&self, fluid: &Fluid, coefficient: f64) -> f64 {
        end_added_mass_per_cube(fluid, coefficient) * self.cube
    }

    /// The constant `0.5 rho Cd_ax A` (kg/m) of the axial drag `f_d = c |w| w`.
    #[must_use]
    pub fn drag(&self, fluid: &Fluid, coefficient: f64) -> f64 {
        0.5 * fluid.density() * coefficient * self.area
    }
}

/// `Ca_ax rho (2/3) pi` (kg/m^3): times `|r_1^3 - r_2^3|`, an end's axial added mass.
#[must_use]
pub fn end_added_mass_per_cube(fluid: &Fluid, coefficient: f64) -> f64 {
    coefficient * fluid.density() * 2.0 / 3.0 * PI
}

/// The ends of the hull below `top` (m above the keel): the keel, every step at a section's
/// lower end, and every taper's part below `top` (at its middle); faces of zero area left out.
#[must_use]
pub fn ends(hull: &Hull, top: f64) -> Vec<End> {
    let mut ends = Vec::new();
    let mut below = 0.0;
    for (section, &bottom) in hull.sections().iter().zip(hull.section_bottoms()) {
        if bottom >= top {
            break;
        }
        ends.push(End::between(bottom, section.bottom_diameter, below));
        let upper = top.min(bottom + section.length);
        let upper_diameter = section.diameter_at(upper - bottom);
        ends.push(End::between(
            0.5 * (bottom + upper),
            section.bottom_diameter,
            upper_diameter,
        ));
        below = section.top_diameter;
    }
    ends.retain(|end| end.area > 0.0);
    ends
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Section;
    use crate::mass::{HeaveAddedMass, added_mass, keel_disk_added_mass};
    use approx::assert_relative_eq;
    use std::f64::consts::FRAC_2_PI;

    fn fluid() -> Fluid {
        Fluid::new(1025.0, 9.80665, 320.0).unwrap()
    }

    #[test]
    fn the_keel_disc_is_the_end_with_two_over_pi() {
        let hull = Hull::new(vec![Section::cylinder(50.0, 12.0, 1.0, 2.0)], 40.0, 20.0).unwrap();
        let ends = ends(&hull, hull.draft());
        assert_eq!(ends.len(), 1);
        assert_eq!(ends[0].height, 0.0);
        assert_relative_eq!(
            ends[0].added_mass(&fluid(), FRAC_2_PI),
            keel_disk_added_mass(&fluid(), 12.0),
            max_relative = 1e-15
        );
        // rho D^3 / 6 = 1025 * 1728 / 6.
        assert_relative_eq!(keel_disk_added_mass(&fluid(), 12.0), 295_200.0);
        assert_relative_eq!(ends[0].drag(&fluid(), 1.0), 0.5 * 1025.0 * PI * 36.0);
    }

    #[test]
    fn a_tapered_hull_has_its_keel_and_its_taper_face() {
        let hull = crate::reference::tapered_hull();
        let ends = ends(&hull, hull.draft());
        // The keel (r = 4.7 m) and the taper's annulus 4.7 m to 3.25 m at its middle, 112 m up;
        // no step (the diameters agree at the joints).
        assert_eq!(ends.len(), 2);
        let (keel, taper) = (ends[0], ends[1]);
        assert_eq!((keel.height, taper.height), (0.0, 112.0));
        assert_relative_eq!(keel.cube, 4.7_f64.powi(3), max_relative = 1e-15);
        assert_relative_eq!(
            taper.cube,
            4.7_f64.powi(3) - 3.25_f64.powi(3),
            max_relative = 1e-14
        );
        assert_relative_eq!(
            taper.area,
            PI * (4.7 * 4.7 - 3.25 * 3.25),
            max_relative = 1e-14
        );
        // A33 with Ca_ax = 1: rho (2/3) pi (4.7^3 + 4.7^3 - 3.25^3) = 1025 * 2.0944 * 173.3.
        let a33 = added_mass(&hull, &fluid(), HeaveAddedMass::Ends(1.0))[(2, 2)];
        let want = 1025.0 * 2.0 / 3.0 * PI * (2.0 * 103.823 - 34.328_125);
        assert_relative_eq!(a33, want, max_relative = 1e-14);
        assert_relative_eq!(a33, 372_071.0, max_relative = 1e-6);
    }

    #[test]
    fn a_cut_taper_and_a_step_count_their_wetted_faces() {
        // Draft 114 m: the taper is wetted over 6 m of its 8 (up to D = 7.225 m), lumped at 111 m.
        let hull = crate::reference::tapered_hull();
        let cut = ends(&hull, 114.0);
        assert_eq!(cut.len(), 2);
        assert_relative_eq!(cut[1].height, 111.0);
        assert_relative_eq!(
            cut[1].cube,
            4.7_f64.powi(3) - 3.6125_f64.powi(3),
            max_relative = 1e-14
        );
        // A downward-facing step (a wider section above) counts its annulus too.
        let stepped = Hull::new(
            vec![
                Section::cylinder(10.0, 4.0, 1.0, 2.0),
                Section::cylinder(20.0, 10.0, 1.0, 2.0),
            ],
            25.0,
            10.0,
        )
        .unwrap();
        let faces = ends(&stepped, 25.0);
        assert_eq!(faces.len(), 2);
        assert_eq!(faces[1].height, 10.0);
        assert_relative_eq!(faces[1].cube, 125.0 - 8.0, max_relative = 1e-15);
        assert_relative_eq!(faces[1].area, PI * (25.0 - 4.0), max_relative = 1e-15);
        // Below the step, only the keel.
        assert_eq!(ends(&stepped, 5.0).len(), 1);
    }
}
