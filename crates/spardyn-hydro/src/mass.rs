//! Structural mass, inertia estimates and the Morison added mass (docs/model.md section 5,
//! paper eq. 29).
//!
//! The added mass per unit length of a slender strip is `a(zeta) = (Cm - 1) rho pi D^2 / 4`,
//! acting on the strip's acceleration normal to the axis. A strip at height `z` has, at the
//! upright pose, the Jacobian rows `x: [1, 0, 0, 0, z - z_G, 0]`, `y: [0, 1, 0, -(z - z_G), 0, 0]`
//! (pitch carries a point above the CG toward +X, roll toward -Y), so `A = int a J^T P J dz` over
//! the draft, with `P` the projection normal to the axis:
//!
//! ```text
//! A11 = A22 = int a dz,   A15 = A51 = int a (z - z_G) dz,   A24 = A42 = -int a (z - z_G) dz,
//! A44 = A55 = int a (z - z_G)^2 dz,   A33 from the heave model,   A66 = 0 (slender body).
//! ```

use nalgebra::Matrix6;

use crate::error::{HydroError, positive};
use crate::fluid::Fluid;
use crate::geometry::{Hull, circle_area};

/// How the heave added mass `A33` is modelled (the paper is silent: docs/model.md section 5).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum HeaveAddedMass {
    /// `rho D_keel^3 / 6`: half the added mass `rho D^3 / 3` of a disc in infinite fluid, since
    /// only the keel face of the closed-keel hull sees the fluid. The physically sound default.
    #[default]
    KeelDisk,
    /// No heave added mass.
    None,
    /// `A33 = A11`, the lateral added mass of the draft. Physically unsound (a vertical cylinder
    /// does not entrain its lateral added mass in heave) but it is what the paper's Table 3
    /// steady-state heave period (28.04 s growing to 39.79 s) implies; kept to reproduce it.
    Lateral,
}

/// Added mass `rho D^3 / 6` (kg) of a disc of `diameter` (m) with fluid on one face only.
#[must_use]
pub fn keel_disk_added_mass(fluid: &Fluid, diameter: f64) -> f64 {
    fluid.density() * diameter.powi(3) / 6.0
}

/// Diagonal rigid-body mass matrix lumped at the CG: `diag(m, m, m, Ixx, Iyy, Izz)`
/// (kg, kg m^2).
///
/// # Errors
/// [`HydroError::NotPositive`] naming `mass` or `inertia[i]`.
pub fn rigid_body_mass(mass: f64, inertia: [f64; 3]) -> Result<Matrix6<f64>, HydroError> {
    positive("mass", mass)?;
    for (i, value) in inertia.iter().enumerate() {
        positive(format!("inertia[{i}]"), *value)?;
    }
    let [ixx, iyy, izz] = inertia;
    Ok(Matrix6::from_diagonal(&nalgebra::Vector6::new(
        mass, mass, mass, ixx, iyy, izz,
    )))
}

/// Roll, pitch and yaw moments of inertia (kg m^2) about the CG of a body of `mass` (kg)
/// spread uniformly over the hull's solid of revolution (keel to top):
///
/// ```text
/// Ixx = Iyy = int rho_s A (D^2 / 16 + (zeta - zeta_G)^2) dzeta,   Izz = int rho_s A D^2 / 8 dzeta
/// ```
///
/// with `rho_s = mass / volume`. For one cylinder of radius R and length L this is
/// `m (R^2/4 + L^2/12) + m d^2` (d the CG's offset from the centroid) and `m R^2 / 2`.
/// It is an estimate: the paper does not give the inertias (docs/model.md section 5).
///
/// # Errors
/// [`HydroError::NotPositive`] if `mass` is not positive and finite.
pub fn solid_cylinder_inertia(mass: f64, hull: &Hull) -> Result<[f64; 3], HydroError> {
    positive("mass", mass)?;
    let density = mass / hull.volume();
    let cg = hull.cg_above_keel();
    let tilt = hull.integrate(0.0, hull.height(), |zeta, _, d| {
        circle_area(d) * (d * d / 16.0 + (zeta - cg).powi(2))
    });
    let spin = hull.integrate(0.0, hull.height(), |_, _, d| circle_area(d) * d * d / 8.0);
    Ok([density * tilt, density * tilt, density * spin])
}

/// Added-mass matrix about the CG (kg, kg m, kg m^2) of the upright hull: the Morison added
/// mass `(Cm - 1) rho pi D^2 / 4` per length integrated over the draft (module docs) and the
/// heave term of `heave`.
#[must_use]
pub fn added_mass(hull: &Hull, fluid: &Fluid, heave: HeaveAddedMass) -> Matrix6<f64> {
    let rho = fluid.density();
    let cg = hull.cg_above_keel();
    let moment = |power: i32| {
        hull.integrate(0.0, hull.draft(), |zeta, section, d| {
            (section.inertia_coefficient - 1.0) * rho * circle_area(d) * (zeta - cg).powi(power)
        })
    };
    let (lateral, first, second) = (moment(0), moment(1), moment(2));
    let mut A = Matrix6::zeros();
    A[(0, 0)] = lateral;
    A[(1, 1)] = lateral;
    A[(0, 4)] = first;
    A[(4, 0)] = first;
    A[(1, 3)] = -first;
    A[(3, 1)] = -first;
    A[(3, 3)] = second;
    A[(4, 4)] = second;
    A[(2, 2)] = match heave {
        HeaveAddedMass::KeelDisk => keel_disk_added_mass(fluid, hull.keel_diameter()),
        HeaveAddedMass::None => 0.0,
        HeaveAddedMass::Lateral => lateral,
    };
    A
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Section;
    use approx::assert_relative_eq;
    use nalgebra::{Matrix3, Vector3, Vector6};
    use spardyn_body::Kinematics;
    use std::f64::consts::PI;

    fn cylinder_hull() -> Hull {
        Hull::new(
            vec![Section::cylinder(216.4, 40.52, 1.0, 2.0)],
            198.14,
            92.4,
        )
        .unwrap()
    }

    #[test]
    fn rigid_body_mass_is_diagonal_and_validated() {
        let M = rigid_body_mass(2.0, [3.0, 4.0, 5.0]).unwrap();
        assert_eq!(
            M,
            Matrix6::from_diagonal(&Vector6::new(2.0, 2.0, 2.0, 3.0, 4.0, 5.0))
        );
        let error = rigid_body_mass(2.0, [3.0, 0.0, 5.0]).unwrap_err();
        assert_eq!(
            error,
            HydroError::NotPositive {
                field: "inertia[1]".into(),
                value: 0.0
            }
        );
        assert!(matches!(
            rigid_body_mass(f64::NAN, [1.0; 3]),
            Err(HydroError::NotPositive { field, .. }) if field == "mass"
        ));
    }

    #[test]
    fn solid_cylinder_matches_the_closed_form() {
        let hull = cylinder_hull();
        let (m, r, l) = (2.6e9 / 9.81, 20.26, 216.4);
        let d = 92.4 - l / 2.0;
        let [ixx, iyy, izz] = solid_cylinder_inertia(m, &hull).unwrap();
        let tilt = m * (r * r / 4.0 + l * l / 12.0) + m * d * d;
        assert_relative_eq!(ixx, tilt, max_relative = 1e-13);
        assert_relative_eq!(iyy, tilt, max_relative = 1e-13);
        assert_relative_eq!(izz, m * r * r / 2.0, max_relative = 1e-13);
        assert!(matches!(
            solid_cylinder_inertia(-1.0, &hull),
            Err(HydroError::NotPositive { field, .. }) if field == "mass"
        ));
    }

    #[test]
    fn stepped_and_conical_solids_match_composite_closed_forms() {
        // Two cylinders: masses by volume, parallel-axis theorem about the CG.
        let hull = Hull::new(
            vec![
                Section::cylinder(10.0, 8.0, 1.0, 2.0),
                Section::cylinder(20.0, 4.0, 1.0, 2.0),
            ],
            15.0,
            9.0,
        )
        .unwrap();
        let (v1, v2) = (PI * 16.0 * 10.0, PI * 4.0 * 20.0);
        let m = 1.0e6;
        let (m1, m2) = (m * v1 / (v1 + v2), m * v2 / (v1 + v2));
        let part = |mass: f64, r: f64, l: f64, centre: f64| {
            mass * (r * r / 4.0 + l * l / 12.0) + mass * (centre - 9.0).powi(2)
        };
        let [ixx, _, izz] = solid_cylinder_inertia(m, &hull).unwrap();
        assert_relative_eq!(
            ixx,
            part(m1, 4.0, 10.0, 5.0) + part(m2, 2.0, 20.0, 20.0),
            max_relative = 1e-13
        );
        assert_relative_eq!(izz, m1 * 8.0 + m2 * 2.0, max_relative = 1e-13);

        // A cone (a frustum with a vanishing top): Izz = 3/10 m R^2, and about its centroid
        // (L/4 above the base) Ixx = 3/20 m R^2 + 3/80 m L^2.
        let (r, l) = (5.0, 12.0);
        let cone = Section {
            length: l,
            bottom_diameter: 2.0 * r,
            top_diameter: 1e-9,
            drag_coefficient: 0.0,
            inertia_coefficient: 1.0,
        };
        let hull = Hull::new(vec![cone], 6.0, l / 4.0).unwrap();
        let [ixx, _, izz] = solid_cylinder_inertia(m, &hull).unwrap();
        assert_relative_eq!(izz, 0.3 * m * r * r, max_relative = 1e-9);
        assert_relative_eq!(
            ixx,
            0.15 * m * r * r + 3.0 / 80.0 * m * l * l,
            max_relative = 1e-9
        );
    }

    #[test]
    fn cylinder_added_mass_closed_forms() {
        let hull = cylinder_hull();
        let fluid = Fluid::new(1025.0, 9.81, 914.4).unwrap();
        let (d, draft, cg) = (40.52, 198.14, 92.4);
        let a = 1025.0 * PI * d * d / 4.0; // (Cm - 1) = 1
        let A = added_mass(&hull, &fluid, HeaveAddedMass::KeelDisk);
        assert_relative_eq!(A[(0, 0)], a * draft, max_relative = 1e-14);
        assert_relative_eq!(
            A[(0, 4)],
            a * (draft * draft / 2.0 - cg * draft),
            max_relative = 1e-13
        );
        assert_relative_eq!(A[(1, 3)], -A[(0, 4)], max_relative = 1e-15);
        let second = a * ((draft - cg).powi(3) + cg.powi(3)) / 3.0;
        assert_relative_eq!(A[(3, 3)], second, max_relative = 1e-13);
        assert_relative_eq!(A[(4, 4)], second, max_relative = 1e-13);
        assert_relative_eq!(A[(2, 2)], 1025.0 * d.powi(3) / 6.0, max_relative = 1e-15);
        assert_eq!(A[(5, 5)], 0.0);
        assert_eq!(A, A.transpose());
        assert_eq!(added_mass(&hull, &fluid, HeaveAddedMass::None)[(2, 2)], 0.0);
        assert_eq!(
            added_mass(&hull, &fluid, HeaveAddedMass::Lateral)[(2, 2)],
            A[(0, 0)]
        );
        // With the paper's data the lateral added mass about equals the structure's mass:
        // the Table 3 heave period ratio 39.79 / 28.04 is sqrt(2.01).
        assert_relative_eq!(A[(0, 0)] / (2.6e9 / 9.81), 1.0, max_relative = 0.02);
    }

    #[test]
    fn added_mass_is_the_jacobian_projection_and_positive_semi_definite() {
        // A tapered, stepped hull with per-section Cm: compare every entry with
        // int a J^T P J dz built from spardyn-body's Jacobian (P drops the axial component).
        let hull = Hull::new(
            vec![
                Section::cylinder(30.0, 20.0, 1.0, 2.0),
                Section {
                    length: 20.0,
                    bottom_diameter: 20.0,
                    top_diameter: 10.0,
                    drag_coefficient: 1.0,
                    inertia_coefficient: 1.6,
                },
                Section::cylinder(25.0, 10.0, 0.7, 1.9),
            ],
            60.0,
            28.0,
        )
        .unwrap();
        let fluid = Fluid::new(1000.0, 9.81, 300.0).unwrap();
        let A = added_mass(&hull, &fluid, HeaveAddedMass::KeelDisk);
        let kinematics = Kinematics::new(&Vector6::zeros());
        let projection = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 0.0));
        for i in 0..6 {
            for j in 0..6 {
                let reference = hull.integrate(0.0, hull.draft(), |zeta, section, d| {
                    let J = kinematics.jacobian(&Vector3::new(0.0, 0.0, zeta - 28.0));
                    let a = (section.inertia_coefficient - 1.0) * 1000.0 * circle_area(d);
                    a * (J.transpose() * projection * J)[(i, j)]
                });
                let reference = if (i, j) == (2, 2) {
                    1000.0 * 20.0_f64.powi(3) / 6.0
                } else {
                    reference
                };
                assert_relative_eq!(A[(i, j)], reference, epsilon = 1e-9 * A.norm());
            }
        }
        let eigenvalues = A.symmetric_eigen().eigenvalues;
        assert!(
            eigenvalues.min() > -1e-12 * eigenvalues.max(),
            "{eigenvalues}"
        );
    }
}
