//! The structure's mass: the platform (`spar.weight`, `spar.cg_above_keel`, `spar.inertia`)
//! and the lumped masses of `[[spar.masses]]` (tower, rotor-nacelle assembly, ballast), each
//! with its CG and inertia about its own CG, assembled into the system's mass, CG and inertia
//! tensor by the parallel-axis theorem ([`MassProperties::combined`]).
//!
//! Frame: the body frame at the zero pose, origin at the still-water level on the hull's axis
//! (the reference point), z up; the platform's CG is at `(0, 0, cg_above_keel - draft)`. The
//! DOFs are taken at the system's CG, and the hull's strips, the hydrostatics and the
//! fairleads are placed along the axis relative to it, so the system's CG must lie on the
//! axis: masses off the axis must balance about it (an error names `spar.masses` otherwise).
//! Products of inertia are kept in the mass matrix.
//!
//! Also the point the additional matrices act about (`spar.additional_about`).
use nalgebra::{Matrix6, Vector3};
use spardyn_hydro::{Hull, MassProperties, solid_cylinder_inertia};

use crate::error::{SimError, shown};
use crate::model::section_of;
use crate::spec::{AdditionalPoint, CaseSpec, Imbalance, InertiaSpec};

/// The keys the platform's inertia estimate is judged with.
pub(crate) const INERTIA_INPUTS: &[&str] = &[
    "spar.weight",
    "site.gravity",
    "spar.sections",
    "site.water_density",
    "hydrodynamics.inertia_coefficient",
];

/// The case key of the platform's rotational inertia `k` (roll, pitch, yaw): its own when
/// `given`, else `spar.inertia` (the estimate's name).
pub(crate) fn inertia_key(given: bool, k: usize) -> &'static str {
    if given {
        [
            "spar.inertia.roll",
            "spar.inertia.pitch",
            "spar.inertia.yaw",
        ][k]
    } else {
        "spar.inertia"
    }
}

/// The platform's roll, pitch and yaw inertias about its CG (kg m2) for its `mass` (kg) on
/// `hull` (whose CG is the platform's): given, or the `"solid_cylinder"` estimate.
pub(crate) fn platform_inertia(
    spec: &CaseSpec,
    mass: f64,
    hull: &Hull,
) -> Result<[f64; 3], SimError> {
    let inertia = match &spec.spar.inertia {
        InertiaSpec::Named(name) if name == "solid_cylinder" => solid_cylinder_inertia(mass, hull)?,
        InertiaSpec::Named(name) => {
            return Err(SimError::invalid_input(
                "spar.inertia",
                name.as_str(),
                "must be \"solid_cylinder\" or a {roll, pitch, yaw} table",
                &[],
            ));
        }
        InertiaSpec::Given { roll, pitch, yaw } => [*roll, *pitch, *yaw],
    };
    let given = matches!(spec.spar.inertia, InertiaSpec::Given { .. });
    for (k, value) in inertia.iter().enumerate() {
        if !(value.is_finite() && *value > 0.0) {
            return Err(SimError::invalid_input(
                inertia_key(given, k),
                *value,
                "must be positive and finite",
                INERTIA_INPUTS,
            ));
        }
    }
    Ok(inertia)
}

/// The lumped masses of `spar.masses` as rigid parts: names unique and non-empty, positions
/// finite (the masses' and inertias' ranges are [`crate::ranges`]').
fn lumped_masses(spec: &CaseSpec) -> Result<Vec<MassProperties>, SimError> {
    let mut parts = Vec::with_capacity(spec.spar.masses.len());
    for (index, lumped) in spec.spar.masses.iter().enumerate() {
        let key = |field: &str| format!("spar.masses[{index}].{field}");
        let bad = |field: &str, value: String, reason: &str| {
            SimError::invalid_input(key(field), value.as_str(), reason, &[])
        };
        if lumped.name.is_empty() {
            return Err(bad("name", "\"\"".into(), "must not be empty"));
        }
        if let Some(earlier) = spec.spar.masses[..index]
            .iter()
            .position(|other| other.name == lumped.name)
        {
            return Err(SimError::stated(
                key("name"),
                format!(
                    "duplicate name \"{}\": spar.masses[{earlier}] has it too",
                    lumped.name
                ),
                Vec::new(),
            ));
        }
        if lumped.position.iter().any(|p| !p.is_finite()) {
            return Err(bad(
                "position",
                format!("{:?}", lumped.position),
                "must be finite",
            ));
        }
        let inertia = lumped
            .inertia
            .map_or([0.0; 3], |i| [i.roll, i.pitch, i.yaw]);
        parts.push(MassProperties::principal(
            lumped.mass,
            Vector3::from(lumped.position),
            inertia,
        ));
    }
    Ok(parts)
}

/// The case's structure: the platform's hull (its CG the platform's) and the system of the
/// platform and `spar.masses` (the platform alone without them), its CG anywhere, off the axis
/// too (reference frame, module docs).
///
/// # Errors
/// An input error naming the key: a value out of its range ([`crate::ranges`]), the hull, the
/// platform's inertia, a lumped mass's field.
pub fn system_mass_properties(spec: &CaseSpec) -> Result<(Hull, MassProperties), SimError> {
    crate::ranges::check(spec)?;
    platform_and_masses(spec)
}

/// [`system_mass_properties`] of a case whose values are in range (its callers checked them).
fn platform_and_masses(spec: &CaseSpec) -> Result<(Hull, MassProperties), SimError> {
    let sections = spec.spar.sections.iter().map(section_of).collect();
    let hull = Hull::new(sections, spec.spar.draft, spec.spar.cg_above_keel)?;
    let mass = spec.spar.weight / spec.site.gravity;
    let mut parts = vec![MassProperties::principal(
        mass,
        Vector3::new(0.0, 0.0, hull.cg_elevation()),
        platform_inertia(spec, mass, &hull)?,
    )];
    parts.extend(lumped_masses(spec)?);
    let system = MassProperties::combined(&parts);
    Ok((hull, system))
}

/// The hull's rules across fields, judged before it is built: the draft within the hull's
/// length and above the seabed, the platform's CG within the hull and, with `spar.masses`,
/// the platform's weight given (`imbalance = "ballast"` would move the system's CG, which
/// places the hull and the fairleads).
fn spar_rules(spec: &CaseSpec) -> Result<(), SimError> {
    let spar = &spec.spar;
    let length: f64 = spar.sections.iter().map(|section| section.length).sum();
    if !(spar.draft < length) {
        return Err(SimError::invalid_input(
            "spar.draft",
            spar.draft,
            format!(
                "must be less than the spar's length {} m (the sum of the section lengths)",
                shown(length)
            ),
            &["spar.sections"],
        ));
    }
    let depth = spec.site.water_depth;
    if !(spar.draft < depth) {
        return Err(SimError::invalid_input(
            "spar.draft",
            spar.draft,
            format!(
                "must be less than site.water_depth = {} m (keel above the seabed)",
                shown(depth)
            ),
            &["site.water_depth"],
        ));
    }
    if !(spar.cg_above_keel < length) {
        return Err(SimError::invalid_input(
            "spar.cg_above_keel",
            spar.cg_above_keel,
            format!("must be less than the spar's length {} m", shown(length)),
            &["spar.sections"],
        ));
    }
    if !spar.masses.is_empty() && spar.imbalance == Imbalance::Ballast {
        return Err(SimError::invalid_input(
            "spar.imbalance",
            "ballast",
            "cannot be used with spar.masses: give the platform's weight (the ballast is the \
             platform's, and the system's CG, which places the hull and the fairleads, would \
             move with it)",
            &["spar.masses"],
        ));
    }
    Ok(())
}

/// The hull with its CG at the system's, and the system of the platform and `spar.masses`
/// (`None` without lumped masses: the platform is the system, whose weight `imbalance` may
/// still change), after [`spar_rules`]; the values' ranges are its callers' to check first
/// ([`crate::ranges::check`]).
///
/// # Errors
/// An input error naming the key: a rule of the hull's fields, the hull, `spar.weight`, the
/// platform's inertia, a lumped mass, the system's CG.
pub(crate) fn structure_of(spec: &CaseSpec) -> Result<(Hull, Option<MassProperties>), SimError> {
    spar_rules(spec)?;
    let (platform_hull, system) = platform_and_masses(spec)?;
    if spec.spar.masses.is_empty() {
        return Ok((platform_hull, None));
    }
    let above_keel = cg_on_the_axis(&system, &platform_hull)?;
    let hull = Hull::new(
        platform_hull.sections().to_vec(),
        spec.spar.draft,
        above_keel,
    )?;
    Ok((hull, Some(system)))
}

/// The height above the keel (m) of the `system`'s CG, which must lie on the axis of `hull`
/// (within 1e-9 of its height) and within its height: an error naming `spar.masses` otherwise.
fn cg_on_the_axis(system: &MassProperties, hull: &Hull) -> Result<f64, SimError> {
    let centre = system.centre;
    let off_axis = centre.x.hypot(centre.y);
    if off_axis > 1e-9 * hull.height() {
        return Err(SimError::invalid_input(
            "spar.masses",
            format!(
                "[{}, {}, {}] m",
                shown(centre.x),
                shown(centre.y),
                shown(centre.z)
            )
            .as_str(),
            &format!(
                "put the system's CG {} m off the hull's axis: the DOFs are taken at the CG, \
                 with the hull's strips, hydrostatics and fairleads placed along the axis from \
                 it, so masses off the axis must balance about it",
                shown(off_axis)
            ),
            &["spar.weight", "spar.cg_above_keel"],
        ));
    }
    let above_keel = centre.z + hull.draft();
    if !(above_keel > 0.0 && above_keel < hull.height()) {
        return Err(SimError::stated(
            "spar.masses",
            format!(
                "put the system's CG {} m above the keel, outside the hull's height (0, {}) m",
                shown(above_keel),
                shown(hull.height())
            ),
            [
                "spar.weight",
                "spar.cg_above_keel",
                "spar.draft",
                "spar.sections",
            ]
            .map(str::to_owned)
            .to_vec(),
        ));
    }
    Ok(above_keel)
}

/// The 6x6 matrix `given` (stiffness or damping) moved to the CG from the point it acts
/// about: unchanged about the CG; about the reference point O, `T^T given T` with `T` the
/// map from the CG's motion to O's, `u_O = u_G + theta x r`, `r = O - G = (0, 0, -z_G)`
/// (`z_G` the CG's height, m): `T = [[1, -[r]x], [0, 1]]`. Exact for the linear motions
/// about the zero pose, where the matrices are given.
pub(crate) fn additional_about_cg(
    given: &Matrix6<f64>,
    about: AdditionalPoint,
    cg_elevation: f64,
) -> Matrix6<f64> {
    match about {
        AdditionalPoint::Cg => *given,
        AdditionalPoint::ReferencePoint => {
            let r = Vector3::new(0.0, 0.0, -cg_elevation);
            let mut t = Matrix6::identity();
            t.fixed_view_mut::<3, 3>(0, 3).copy_from(&-r.cross_matrix());
            t.transpose() * given * t
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn a_surge_spring_at_the_reference_point_couples_surge_and_pitch_at_the_cg() {
        // A spring k on the surge of O, h = 78 m above the CG: u_O = u_G + h pitch, so the
        // energy k (u + h theta)^2 / 2 gives K11 = k, K15 = K51 = k h, K55 = k h^2; roll
        // alike with sway (v_O = v_G - h roll): K22 = k, K24 = -k h, K44 = k h^2.
        let (k, h) = (1e5, 78.0);
        let mut spring = Matrix6::zeros();
        spring[(0, 0)] = k;
        spring[(1, 1)] = k;
        let at_cg = additional_about_cg(&spring, AdditionalPoint::ReferencePoint, -h);
        let mut want = Matrix6::zeros();
        want[(0, 0)] = k;
        want[(1, 1)] = k;
        want[(0, 4)] = k * h;
        want[(4, 0)] = k * h;
        want[(4, 4)] = k * h * h;
        want[(1, 3)] = -k * h;
        want[(3, 1)] = -k * h;
        want[(3, 3)] = k * h * h;
        assert_relative_eq!(at_cg, want, epsilon = 1e-6);
        // Heave and yaw (OC3's B33, B66, C66) are the same about any point of the axis.
        let mut axial = Matrix6::zeros();
        axial[(2, 2)] = 1.3e5;
        axial[(5, 5)] = 9.834e7;
        assert_eq!(
            additional_about_cg(&axial, AdditionalPoint::ReferencePoint, -h),
            axial
        );
        assert_eq!(
            additional_about_cg(&spring, AdditionalPoint::Cg, -h),
            spring
        );
    }
}
