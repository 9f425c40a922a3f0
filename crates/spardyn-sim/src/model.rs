//! The assembled spar: hull, mass, hydrostatics, mooring and wave loads of one case, and its
//! still-water equilibrium, damping and natural periods.
//!
//! Equation of motion (paper eq. 18), `x` the pose from the design position (m, rad):
//!
//! ```text
//! M x'' + C x' = Q_wave(t, x, x') + Q_s(x)
//! Q_s(x) = Q_mooring(x) + (B0 - W) e_z - K_hs x - K_add x
//! ```
//!
//! `M` = rigid-body mass + Morison added mass (constant), `B0` the buoyancy at the design draft,
//! `W` the weight, `K_hs` the hydrostatic stiffness of the upright hull, `K_add` the case's
//! additional stiffness. The still-water equilibrium `Q_s(x_eq) = 0` is solved by Newton with
//! the tangent `K_s = -dQ_s/dx`; the time-domain run starts from it at rest.
//!
//! With `stiffness.coupled = false` (the paper's uncoupled stiffness) each DOF is restored by
//! its own displacement from the equilibrium only: `Q_s,i(x_eq + (x_i - x_eq,i) e_i)`, with the
//! diagonal tangent.
use nalgebra::{Matrix6, Vector3, Vector6};
use spardyn_body::Kinematics;
use spardyn_hydro::{
    AiryWave, Fluid, HeaveAddedMass, Hull, Hydrostatics, MassProperties, MorisonModel,
    MorisonOptions, Section, Stretching, added_mass, rigid_body_mass,
};
use spardyn_mooring::{MooringState, MooringSystem};

use crate::damping::{modal_damping, rayleigh_damping, rules as damping_rules};
use crate::error::{Shown, SimError, shown};
use crate::modal::{Modes, diagonal_periods, modes};
use crate::mooring::{LineSetup, build_mooring};
use crate::sea::{Sea, Waves, sea_of};
use crate::spec::{
    CaseSpec, DampingForm, HeaveAddedMassSpec, Imbalance, InertiaSpec, StretchingSpec,
};
use crate::structure::{
    INERTIA_INPUTS, additional_about_cg, inertia_key, platform_inertia, structure_of,
};

/// Natural periods (s) at one pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Periods {
    /// The paper's way: `2 pi sqrt(m_ii / K_ii)` with the dry (structural) mass.
    pub diagonal: Vector6<f64>,
    /// The same with the added mass on the diagonal.
    pub diagonal_added_mass: Vector6<f64>,
    /// The generalized eigenproblem with the full mass (added mass included) and stiffness.
    pub eigen: Vector6<f64>,
    /// Its mode shapes, column i the mode of `eigen[i]` ([`Modes::normalised_shapes`]).
    pub modes: Matrix6<f64>,
}

/// One case, assembled.
#[derive(Clone, Debug)]
pub struct Spar {
    pub fluid: Fluid,
    pub hull: Hull,
    pub hydrostatics: Hydrostatics,
    /// Weight carried in the model (N), the system's (platform and `spar.masses`); differs
    /// from the case's with `imbalance = "ballast"`.
    pub weight: f64,
    /// The structure's mass, CG (reference frame: the still-water level on the axis at the
    /// zero pose) and inertia tensor about the CG ([`crate::structure`]).
    pub mass_properties: MassProperties,
    pub structural_mass: Matrix6<f64>,
    pub added_mass: Matrix6<f64>,
    /// `M` = structural + added.
    pub mass: Matrix6<f64>,
    /// Each line at the zero pose (the paper's initial configuration where it was given so).
    pub lines: Vec<LineSetup>,
    pub mooring: MooringSystem,
    pub morison: MorisonModel,
    /// The heave added-mass model `morison` was built with (the keel disc's inertia).
    pub heave_added_mass: HeaveAddedMass,
    /// Direction the waves travel (rad from +X).
    pub wave_heading: f64,
    /// Waves (regular or irregular) and current: what the run sees.
    pub sea: Sea,
    /// The hydrostatic plus the additional stiffness (`spar.additional_stiffness`), summed once
    /// here rather than at every load evaluation.
    pub linear_stiffness: Matrix6<f64>,
    pub coupled: bool,
    /// Still-water equilibrium from the design position (m, rad).
    pub equilibrium: Vector6<f64>,
    /// Tangent stiffness the integrator starts with (coupled, or its diagonal).
    pub initial_stiffness: Matrix6<f64>,
    /// `C` (structural, from the initial M and K, plus the case's additional damping).
    pub damping: Matrix6<f64>,
    /// Modes at the equilibrium.
    pub modes: Modes,
}

/// A value wrong on its own ([`SimError::invalid_input`]).
fn invalid(field: &str, value: impl Shown, reason: &str) -> SimError {
    SimError::invalid_input(field, value, reason, &[])
}

/// The smallest rotational entry `M_ii` (structural inertia plus added mass) the mass matrix
/// may have, relative to its largest entry (the scale the integrator's pivot test takes,
/// whatever the entries' units): below it the matrix's condition number passes 1e9 and soon
/// working precision (`6 eps`, where the integrator cannot start), so that DOF's acceleration
/// is the others' rounding magnified. It catches a nearly zero inertia (the hull has no yaw
/// added mass to hide it); a real spar's rotational entries are 1e-3 of its largest or more.
const SMALLEST_RELATIVE_INERTIA: f64 = 1e-9;

fn check_inertias(
    full_mass: &Matrix6<f64>,
    inertia: [f64; 3],
    given: bool,
) -> Result<(), SimError> {
    let threshold = SMALLEST_RELATIVE_INERTIA * full_mass.amax();
    for k in 0..3 {
        let entry = full_mass[(3 + k, 3 + k)];
        if entry <= threshold {
            // The largest entry (the scale) is on the diagonal of a positive definite matrix.
            let largest = (0..6)
                .max_by(|&a, &b| full_mass[(a, a)].total_cmp(&full_mass[(b, b)]))
                .unwrap_or(0);
            // Too small, or the largest entry too large: both are judged.
            let mut involves = INERTIA_INPUTS.to_vec();
            if largest >= 3 {
                involves.push(inertia_key(given, largest - 3));
            }
            return Err(SimError::invalid_input(
                inertia_key(given, k),
                inertia[k],
                format!(
                    "gives, with the added mass {} kg m2, a {} mass matrix entry of {} kg m2, at \
                     most {} ({SMALLEST_RELATIVE_INERTIA:e} of its largest entry, {}'s {}): the \
                     mass matrix is nearly singular",
                    shown(entry - inertia[k]),
                    crate::DOF_NAMES[3 + k],
                    shown(entry),
                    shown(threshold),
                    crate::DOF_NAMES[largest],
                    shown(full_mass[(largest, largest)])
                ),
                &involves,
            ));
        }
    }
    Ok(())
}

fn matrix6(field: &str, rows: Option<&Vec<Vec<f64>>>) -> Result<Matrix6<f64>, SimError> {
    let Some(rows) = rows else {
        return Ok(Matrix6::zeros());
    };
    if rows.len() != 6 || rows.iter().any(|r| r.len() != 6) {
        return Err(invalid(
            field,
            format!("{} rows", rows.len()).as_str(),
            "must be a 6x6 matrix",
        ));
    }
    let m = Matrix6::from_fn(|i, j| rows[i][j]);
    if m.iter().any(|v| !v.is_finite()) {
        return Err(invalid(
            field,
            "a non-finite entry",
            "entries must be finite",
        ));
    }
    Ok(m)
}

impl Spar {
    /// The case's hull with its CG at the system's ([`crate::structure`]): what the strips,
    /// the hydrostatics and the fairleads are placed from.
    ///
    /// # Errors
    /// An input error naming the key (a value out of its range, the hull, the lumped masses,
    /// the platform's inertia).
    pub fn build_hull(spec: &CaseSpec) -> Result<Hull, SimError> {
        crate::ranges::check(spec)?;
        Ok(structure_of(spec)?.0)
    }

    /// Assembles the case and solves its still-water equilibrium.
    pub fn build(spec: &CaseSpec) -> Result<Self, SimError> {
        crate::ranges::check(spec)?;
        let site = &spec.site;
        let fluid = Fluid::new(site.water_density, site.gravity, site.water_depth)?;
        let (hull, system) = structure_of(spec)?;
        let hydrostatics = Hydrostatics::new(&hull, &fluid);
        strip_count_rule(spec)?;
        let (heave, axial_drag) = axial_models(spec)?;
        let added = added_mass(&hull, &fluid, heave);
        let morison = MorisonModel::new(
            &hull,
            &fluid,
            &MorisonOptions {
                strip_count: spec.hydrodynamics.strip_count,
                stretching: match spec.hydrodynamics.stretching {
                    StretchingSpec::Wheeler => Stretching::Wheeler,
                    StretchingSpec::None => Stretching::None,
                    StretchingSpec::Extrapolation => Stretching::Extrapolation,
                },
                heave_added_mass: heave,
                axial_drag_coefficient: axial_drag,
            },
        )?;
        let waves = &spec.waves;
        let sea = sea_of(spec)?;
        let (lines, mooring) = build_mooring(spec, &hull)?;

        let mut weight = system
            .as_ref()
            .map_or(spec.spar.weight, |system| system.mass * site.gravity);
        let about = spec.spar.additional_about;
        let additional_stiffness = additional_about_cg(
            &matrix6(
                "spar.additional_stiffness",
                spec.spar.additional_stiffness.as_ref(),
            )?,
            about,
            hull.cg_elevation(),
        );
        let additional_damping = additional_about_cg(
            &matrix6(
                "spar.additional_damping",
                spec.spar.additional_damping.as_ref(),
            )?,
            about,
            hull.cg_elevation(),
        );
        if spec.spar.imbalance == Imbalance::Ballast {
            let mut state = mooring.state();
            let pull = mooring.evaluate(&Vector6::zeros(), &mut state)?.force[2];
            weight = hydrostatics.buoyancy + pull;
            if weight <= 0.0 {
                return Err(SimError::invalid_input(
                    "spar.imbalance",
                    "ballast",
                    "the mooring pull exceeds the buoyancy",
                    &[
                        "mooring.initial_horizontal_force",
                        "mooring.fairlead_angle",
                        "mooring.segments",
                        "spar.draft",
                        "spar.sections",
                        "site.water_density",
                        "site.gravity",
                    ],
                ));
            }
        }
        // The equilibrium solve would sink such a spar until its fairleads leave the water
        // (a mooring error that names the wrong cause).
        let whole_hull = site.water_density * site.gravity * hull.volume();
        if weight >= whole_hull {
            let reason = format!(
                "is at least the buoyancy of the whole hull ({} N): the spar cannot float",
                shown(whole_hull)
            );
            let hull_and_water = ["spar.sections", "site.water_density", "site.gravity"];
            return Err(match spec.spar.imbalance {
                Imbalance::Sink => {
                    SimError::invalid_input("spar.weight", weight, reason, &hull_and_water)
                }
                // The weight is the one ballast gives (buoyancy plus mooring pull).
                Imbalance::Ballast => SimError::invalid_input(
                    "spar.imbalance",
                    "ballast",
                    format!("gives a weight of {} N, which {reason}", shown(weight)),
                    &hull_and_water,
                ),
            });
        }
        let lumped = system.is_some();
        let mass_properties = match system {
            Some(system) => system,
            None => {
                let mass = weight / site.gravity;
                MassProperties::principal(
                    mass,
                    Vector3::new(0.0, 0.0, hull.cg_elevation()),
                    platform_inertia(spec, mass, &hull)?,
                )
            }
        };
        let inertia = [3, 4, 5].map(|k| mass_properties.matrix()[(k, k)]);
        let structural_mass = if lumped {
            mass_properties.matrix()
        } else {
            rigid_body_mass(mass_properties.mass, inertia)?
        };
        let full_mass = structural_mass + added;
        let given = matches!(spec.spar.inertia, InertiaSpec::Given { .. });
        check_inertias(&full_mass, inertia, given)?;

        let linear_stiffness = hydrostatics.stiffness + additional_stiffness;
        let mut spar = Self {
            fluid,
            hull,
            hydrostatics,
            weight,
            mass_properties,
            structural_mass,
            added_mass: added,
            mass: full_mass,
            lines,
            mooring,
            morison,
            heave_added_mass: heave,
            wave_heading: waves.heading.to_radians(),
            sea,
            linear_stiffness,
            coupled: spec.stiffness.coupled,
            equilibrium: Vector6::zeros(),
            initial_stiffness: Matrix6::zeros(),
            damping: Matrix6::zeros(),
            modes: Modes {
                omega: Vector6::zeros(),
                shapes: Matrix6::identity(),
            },
        };
        spar.equilibrium = spar.solve_equilibrium()?;
        let mut state = spar.mooring.state();
        let tangent = spar.static_load(&spar.equilibrium, &mut state)?.1;
        spar.initial_stiffness = if spar.coupled {
            tangent
        } else {
            Matrix6::from_diagonal(&tangent.diagonal())
        };
        spar.modes = modes(&spar.mass, &spar.initial_stiffness)?;
        let periods = damping_rules(&spec.damping)?;
        let ratio = spec.damping.ratio;
        let structural_damping = match spec.damping.form {
            DampingForm::Modal => modal_damping(&spar.mass, &spar.modes, ratio),
            DampingForm::Rayleigh => {
                let (w1, w2) = match periods {
                    Some([t1, t2]) => (std::f64::consts::TAU / t2, std::f64::consts::TAU / t1),
                    None => {
                        let positive = spar.modes.omega.iter().copied().filter(|w| *w > 0.0);
                        let low = positive.clone().fold(f64::INFINITY, f64::min);
                        let high = positive.fold(0.0, f64::max);
                        if !(low.is_finite() && high > low) {
                            return Err(invalid(
                                "damping.form",
                                "rayleigh",
                                "needs two distinct natural frequencies",
                            ));
                        }
                        (low, high)
                    }
                };
                rayleigh_damping(&spar.mass, &spar.initial_stiffness, ratio, w1, w2)
            }
        };
        spar.damping = structural_damping + additional_damping;
        Ok(spar)
    }

    /// The static (still-water) load `Q_s(x)` and its tangent `K_s = -dQ_s/dx`, coupled.
    pub fn static_load(
        &self,
        x: &Vector6<f64>,
        state: &mut MooringState,
    ) -> Result<(Vector6<f64>, Matrix6<f64>), SimError> {
        self.static_load_at(x, &Kinematics::new(x), state)
    }

    /// [`Spar::static_load`] with the pose's kinematics already computed.
    pub fn static_load_at(
        &self,
        x: &Vector6<f64>,
        kinematics: &Kinematics,
        state: &mut MooringState,
    ) -> Result<(Vector6<f64>, Matrix6<f64>), SimError> {
        let mooring = self.mooring.evaluate_at(kinematics, state)?;
        let linear = &self.linear_stiffness;
        Ok((self.with_hull(mooring.force, x), mooring.stiffness + linear))
    }

    /// [`Spar::static_load_at`]'s force alone (its bits), without the tangent.
    pub fn static_force_at(
        &self,
        x: &Vector6<f64>,
        kinematics: &Kinematics,
        state: &mut MooringState,
    ) -> Result<Vector6<f64>, SimError> {
        let mooring = self.mooring.force_at(kinematics, state)?;
        Ok(self.with_hull(mooring, x))
    }

    /// The mooring's generalized force plus the hull's: `Q_m - K_lin x + (B - W) e_z` (N, N m).
    #[inline(always)]
    fn with_hull(&self, mooring: Vector6<f64>, x: &Vector6<f64>) -> Vector6<f64> {
        let mut force = mooring - self.linear_stiffness * x;
        force[2] += self.hydrostatics.buoyancy - self.weight;
        force
    }

    /// The static load the integrator sees: [`Spar::static_load`] when coupled, else each DOF
    /// from its own displacement about the equilibrium (`states` holds one mooring state per
    /// DOF; the first is used when coupled).
    pub fn restoring(
        &self,
        x: &Vector6<f64>,
        kinematics: &Kinematics,
        states: &mut [MooringState],
    ) -> Result<(Vector6<f64>, Matrix6<f64>), SimError> {
        if self.coupled {
            return self.static_load_at(x, kinematics, &mut states[0]);
        }
        let mut force = Vector6::zeros();
        let mut stiffness = Matrix6::zeros();
        for (i, state) in states.iter_mut().enumerate().take(6) {
            let (q, k) = self.static_load(&self.alone(i, x), state)?;
            force[i] = q[i];
            stiffness[(i, i)] = k[(i, i)];
        }
        Ok((force, stiffness))
    }

    /// [`Spar::restoring`]'s force alone (its bits), without the tangent: for an iteration
    /// that reuses an earlier tangent.
    pub fn restoring_force(
        &self,
        x: &Vector6<f64>,
        kinematics: &Kinematics,
        states: &mut [MooringState],
    ) -> Result<Vector6<f64>, SimError> {
        if self.coupled {
            return self.static_force_at(x, kinematics, &mut states[0]);
        }
        let mut force = Vector6::zeros();
        for (i, state) in states.iter_mut().enumerate().take(6) {
            let alone = self.alone(i, x);
            force[i] = self.static_force_at(&alone, &Kinematics::new(&alone), state)?[i];
        }
        Ok(force)
    }

    /// The equilibrium with DOF `i` alone displaced to `x_i` (the uncoupled form).
    fn alone(&self, i: usize, x: &Vector6<f64>) -> Vector6<f64> {
        let mut alone = self.equilibrium;
        alone[i] = x[i];
        alone
    }

    /// The regular wave of a `waves.kind = "regular"` case, `None` for the irregular kinds.
    #[must_use]
    pub fn regular_wave(&self) -> Option<&AiryWave> {
        match &self.sea.waves {
            Waves::Regular(wave) => Some(wave),
            Waves::Irregular(_) => None,
        }
    }

    /// Mooring states for [`Spar::restoring`].
    #[must_use]
    pub fn mooring_states(&self) -> Vec<MooringState> {
        (0..if self.coupled { 1 } else { 6 })
            .map(|_| self.mooring.state())
            .collect()
    }

    /// Newton on `Q_s(x) = 0` from the design position, with backtracking. The step is the
    /// least-squares solution of `K_s dx = Q_s` (SVD), so a DOF without restoring (a yaw with all
    /// fairleads on the axis) stays where it is instead of making the matrix singular; the
    /// iteration ends when the residual force is below 1e-9 of the weight.
    fn solve_equilibrium(&self) -> Result<Vector6<f64>, SimError> {
        let mut state = self.mooring.state();
        let mut x = Vector6::zeros();
        let (mut q, mut k) = self.static_load(&x, &mut state)?;
        let tolerance = 1e-9 * self.weight.max(1.0);
        for _ in 0..100 {
            if q.norm() <= tolerance {
                return Ok(x);
            }
            let step = k
                .svd(true, true)
                .solve(&q, 1e-12 * k.norm())
                .map_err(|_| SimError::SingularStiffness)?;
            // Backtrack while the full Newton step increases the residual (strongly nonlinear lines).
            let mut factor = 1.0;
            loop {
                let (q_trial, k_trial) = self.static_load(&(x + step * factor), &mut state)?;
                if q_trial.norm() < q.norm() || factor < 1e-3 {
                    x += step * factor;
                    q = q_trial;
                    k = k_trial;
                    break;
                }
                factor *= 0.5;
            }
        }
        Err(SimError::NoEquilibrium { residual: q.norm() })
    }

    /// Natural periods at the pose `x` (from the design position).
    pub fn periods(&self, x: &Vector6<f64>) -> Result<Periods, SimError> {
        let mut states = self.mooring_states();
        let (_, tangent) = self.restoring(x, &Kinematics::new(x), &mut states)?;
        let K = if self.coupled {
            tangent
        } else {
            Matrix6::from_diagonal(&tangent.diagonal())
        };
        let eigen = modes(&self.mass, &K)?;
        Ok(Periods {
            diagonal: diagonal_periods(&self.structural_mass, &K),
            diagonal_added_mass: diagonal_periods(&self.mass, &K),
            eigen: eigen.periods(),
            modes: eigen.normalised_shapes(),
        })
    }

    /// Fairlead positions relative to the CG, for output.
    #[must_use]
    pub fn fairleads(&self) -> Vec<Vector3<f64>> {
        self.mooring.lines().iter().map(|l| l.fairlead).collect()
    }
}

/// The case's lines at the zero pose and mooring system, without the rest of the model.
pub fn build_mooring_of(spec: &CaseSpec) -> Result<(Vec<LineSetup>, MooringSystem), SimError> {
    build_mooring(spec, &Spar::build_hull(spec)?)
}

/// `hydrodynamics.strip_count` against the hull: at least one Morison interval a section.
///
/// # Errors
/// [`SimError::InvalidInput`] naming the strip count.
pub(crate) fn strip_count_rule(spec: &CaseSpec) -> Result<(), SimError> {
    let (strips, sections) = (spec.hydrodynamics.strip_count, spec.spar.sections.len());
    if strips >= sections {
        return Ok(());
    }
    Err(SimError::invalid_input(
        "hydrodynamics.strip_count",
        strips,
        format!("must be at least the number of hull sections ({sections}: one interval each)"),
        &["spar.sections"],
    ))
}

/// The axial models of `[hydrodynamics]`: the heave added mass, `"ends"` with
/// `axial_added_mass_coefficient` (>= 0, required then and only then), and the axial drag
/// coefficient (>= 0).
///
/// # Errors
/// [`SimError::InvalidInput`] naming the coefficient.
pub(crate) fn axial_models(spec: &CaseSpec) -> Result<(HeaveAddedMass, f64), SimError> {
    let h = &spec.hydrodynamics;
    let coefficient = h.axial_added_mass_coefficient;
    let with_the_model = &["hydrodynamics.heave_added_mass"];
    let heave = match (h.heave_added_mass, coefficient) {
        (HeaveAddedMassSpec::Ends, Some(c)) if c.is_finite() && c >= 0.0 => HeaveAddedMass::Ends(c),
        (HeaveAddedMassSpec::Ends, Some(c)) => {
            return Err(invalid(
                "hydrodynamics.axial_added_mass_coefficient",
                c,
                "must be >= 0",
            ));
        }
        (HeaveAddedMassSpec::Ends, None) => {
            return Err(SimError::invalid_input(
                "hydrodynamics.axial_added_mass_coefficient",
                "missing",
                "is required with heave_added_mass = \"ends\", which takes each end's added \
                 mass with it",
                with_the_model,
            ));
        }
        (model, Some(c)) => {
            return Err(SimError::invalid_input(
                "hydrodynamics.axial_added_mass_coefficient",
                c,
                format!(
                    "is used only with heave_added_mass = \"ends\", not \"{}\": leave it out \
                     or set that",
                    model.name()
                ),
                with_the_model,
            ));
        }
        (HeaveAddedMassSpec::KeelDisk, None) => HeaveAddedMass::KeelDisk,
        (HeaveAddedMassSpec::None, None) => HeaveAddedMass::None,
        (HeaveAddedMassSpec::Lateral, None) => HeaveAddedMass::Lateral,
    };
    let axial_drag = h.axial_drag_coefficient;
    if !(axial_drag.is_finite() && axial_drag >= 0.0) {
        return Err(invalid(
            "hydrodynamics.axial_drag_coefficient",
            axial_drag,
            "must be >= 0",
        ));
    }
    Ok((heave, axial_drag))
}

pub(crate) fn section_of(s: &crate::spec::SectionSpec) -> Section {
    Section {
        length: s.length,
        bottom_diameter: s.bottom_diameter,
        top_diameter: s.top_diameter,
        drag_coefficient: s.drag_coefficient,
        inertia_coefficient: s.inertia_coefficient,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::paper_a;

    #[test]
    fn equilibrium_balances_weight_buoyancy_and_mooring() {
        let spar = Spar::build(&paper_a()).unwrap();
        let (q, _) = spar
            .static_load(&spar.equilibrium, &mut spar.mooring.state())
            .unwrap();
        assert!(q.norm() <= 1e-9 * spar.weight, "residual {q}");
        // Weight 2.6e9 N + 4 x 1443 kN of line pull against 2.569e9 N of buoyancy: the spar sinks
        // by (W + 4 V0 - B) / (rho g A_wp) = 2.80 m to first order.
        let sink = (spar.weight + 4.0 * spar.lines[0].forces().1 - spar.hydrostatics.buoyancy)
            / spar.hydrostatics.stiffness[(2, 2)];
        assert!(
            (spar.equilibrium[2] + sink).abs() < 0.02 * sink,
            "{} vs {sink}",
            spar.equilibrium[2]
        );
    }

    #[test]
    fn a_yaw_without_restoring_still_has_an_equilibrium() {
        // Fairleads on the axis give no yaw stiffness: the step must not need K to be invertible.
        let mut spec = paper_a();
        spec.mooring.fairlead_radius = Some(0.0);
        let spar = Spar::build(&spec).unwrap();
        assert!(spar.equilibrium[5].abs() < 1e-12);
        assert!(spar.modes.periods()[5].is_infinite());
    }

    #[test]
    fn uncoupled_restoring_moves_each_dof_by_its_own_displacement() {
        // The paper's uncoupled form (Table 5): DOF i is restored by Q_s(x_eq + (x_i - x_eq,i) e_i)_i
        // with the tangent's diagonal alone, however the others move.
        let mut spec = paper_a();
        spec.stiffness.coupled = false;
        let spar = Spar::build(&spec).unwrap();
        let offset = Vector6::new(10.0, -4.0, 0.5, 0.01, -0.02, 0.03);
        let x = spar.equilibrium + offset;
        let (force, stiffness) = spar
            .restoring(&x, &Kinematics::new(&x), &mut spar.mooring_states())
            .unwrap();
        let mut state = spar.mooring.state();
        for i in 0..6 {
            let mut alone = spar.equilibrium;
            alone[i] = x[i];
            let (q, k) = spar.static_load(&alone, &mut state).unwrap();
            assert_eq!(force[i], q[i], "{}", crate::DOF_NAMES[i]);
            assert_eq!(stiffness[(i, i)], k[(i, i)], "{}", crate::DOF_NAMES[i]);
            for j in (0..6).filter(|&j| j != i) {
                assert_eq!(stiffness[(i, j)], 0.0);
            }
        }
        // A surge alone changes the lines' vertical pull on the coupled spar (the lines ahead
        // and behind do not cancel, V(s - d) + V(s + d) != 2 V(s): 70 kN up at 10 m,
        // measured); the uncoupled heave does not see it.
        let surge = spar.equilibrium + Vector6::new(10.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let (uncoupled, _) = spar
            .restoring(&surge, &Kinematics::new(&surge), &mut spar.mooring_states())
            .unwrap();
        let (coupled, _) = spar.static_load(&surge, &mut state).unwrap();
        assert!(uncoupled[2].abs() < 1e-9 * spar.weight, "{}", uncoupled[2]);
        assert!(coupled[2] > 1e4, "{}", coupled[2]);
        assert_eq!(uncoupled[0], coupled[0]);
    }

    /// Whether `spec` fails to build with an input error naming `field`, saying `says`, judged
    /// with (at least) the keys `involving`.
    fn fails_naming(spec: &CaseSpec, field: &str, says: &str, involving: &[&str]) -> bool {
        matches!(
            Spar::build(spec),
            Err(SimError::InvalidInput { field: f, reason, involves, .. })
                if f == field && reason.contains(says)
                    && involving.iter().all(|key| involves.iter().any(|k| k == key))
        )
    }

    fn given([roll, pitch, yaw]: [f64; 3]) -> InertiaSpec {
        InertiaSpec::Given { roll, pitch, yaw }
    }

    #[test]
    fn a_spar_heavier_than_its_whole_hull_afloat_is_named() {
        // It was reported as a fairlead 24 km above the seabed, from the sinking equilibrium.
        let mut spec = paper_a();
        spec.site.water_density = 1e-6;
        assert!(fails_naming(
            &spec,
            "spar.weight",
            "cannot float",
            &["site.water_density"]
        ));
    }

    #[test]
    fn a_mooring_pull_beyond_the_buoyancy_is_named_by_the_ballast() {
        // Ballast makes the weight buoyancy + pull: a pull that exceeds the buoyancy leaves none.
        let mut spec = paper_a();
        spec.spar.imbalance = Imbalance::Ballast;
        assert!(Spar::build(&spec).is_ok());
        spec.site.water_density = 1e-3;
        let pull = ["mooring.initial_horizontal_force"];
        assert!(fails_naming(
            &spec,
            "spar.imbalance",
            "exceeds the buoyancy",
            &pull
        ));
    }

    #[test]
    fn an_inertia_that_makes_the_mass_matrix_singular_is_named() {
        // A yaw inertia of 1e-6 kg m2 (no yaw added mass) was reported as a singular effective
        // stiffness at t = 0; 1e-3 of the solid cylinder's still runs.
        let spec = paper_a();
        let solid = Spar::build(&spec).unwrap().structural_mass;
        let solid = [3, 4, 5].map(|i| solid[(i, i)]);
        for (k, name) in ["roll", "pitch", "yaw"].into_iter().enumerate() {
            let mut tiny = spec.clone();
            let mut inertia = solid;
            inertia[k] = 1e-6;
            tiny.spar.inertia = given(inertia);
            if name == "yaw" {
                let field = format!("spar.inertia.{name}");
                assert!(fails_naming(
                    &tiny,
                    &field,
                    "nearly singular",
                    &[
                        "spar.weight",
                        "site.gravity",
                        "spar.sections",
                        "site.water_density",
                        "hydrodynamics.inertia_coefficient",
                    ]
                ));
            } else {
                // Roll and pitch have the added mass of the hull about the CG.
                assert!(Spar::build(&tiny).is_ok(), "{name}");
            }
            inertia[k] = 1e-3 * solid[k];
            tiny.spar.inertia = given(inertia);
            assert!(Spar::build(&tiny).is_ok(), "{name}");
        }
        // The shipped estimate (`solid_cylinder`) made from a weight of 1e-300 N: the key is the
        // estimate's, judged with the weight. Either side of the comparison may be at fault:
        // the largest entry's inertia is judged too (the roll's, 1e160 against a pitch of 1e12).
        // An estimate that overflows names the estimate, not the hydrodynamics crate's
        // `inertia[0]`.
        let (mut light, mut heavy_roll, mut long) = (spec.clone(), spec.clone(), spec.clone());
        light.spar.weight = 1e-300;
        heavy_roll.spar.inertia = given([1e160, 1e12, 3e11]);
        long.spar.sections[0].length = 1e160;
        for (case, field, says, involving) in [
            (
                &light,
                "spar.inertia",
                "the mass matrix is nearly singular",
                "spar.weight",
            ),
            (
                &heavy_roll,
                "spar.inertia.pitch",
                "largest entry, roll's 1e160",
                "spar.inertia.roll",
            ),
            (
                &long,
                "spar.inertia",
                "must be positive and finite",
                "spar.sections",
            ),
        ] {
            assert!(
                fails_naming(case, field, says, &[involving]),
                "{field}: {says}"
            );
        }
        // The threshold itself: the yaw entry (no added mass) on either side of 1e-9 of the
        // largest entry.
        let threshold = SMALLEST_RELATIVE_INERTIA * Spar::build(&spec).unwrap().mass.amax();
        for (factor, builds) in [(0.99, false), (1.01, true)] {
            let mut near = spec.clone();
            near.spar.inertia = given([solid[0], solid[1], factor * threshold]);
            assert_eq!(Spar::build(&near).is_ok(), builds, "{factor}");
        }
    }

    #[test]
    fn a_given_first_segment_length_is_an_error_not_ignored() {
        // The initial configuration derives it; a given value would silently change nothing.
        let mut spec = paper_a();
        spec.mooring.segments.as_mut().unwrap()[0].length = Some(1500.0);
        assert!(matches!(
            Spar::build(&spec),
            Err(SimError::InvalidInput { field, .. }) if field == "mooring.segments[0].length"
        ));
    }

    #[test]
    fn ballast_makes_the_design_draft_the_equilibrium() {
        let mut spec = paper_a();
        spec.spar.imbalance = Imbalance::Ballast;
        let spar = Spar::build(&spec).unwrap();
        assert!(spar.equilibrium.amax() < 1e-9, "{}", spar.equilibrium);
        assert!(
            (spar.weight - (spar.hydrostatics.buoyancy - 4.0 * spar.lines[0].forces().1)).abs()
                < 1e-6 * spar.weight
        );
    }
}
