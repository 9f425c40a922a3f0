//! The case's mooring lines on their own at a pose of the platform, as a mooring designer
//! queries them: the lines' generalized force and 6x6 tangent stiffness, each line's
//! fairlead and anchor tension and shape.
//!
//! Positions are in the global frame whose origin is the still water level on the platform's
//! design axis, `z` up (the seabed at `z = -water_depth`); a pose is
//! `x = [surge, sway, heave, roll, pitch, yaw]` (m, rad) of the CG from its design position,
//! as the run's displacement is. Every line is solved exactly at each query (no table), for
//! whichever lines the case has.
use nalgebra::{Matrix6, Vector3, Vector6};
use spardyn_body::Kinematics;
use spardyn_mooring::{LineEvaluation, LineSolution, MooredLine, MooringSystem};

use crate::error::SimError;
use crate::model::Spar;
use crate::spec::CaseSpec;

/// The case's mooring system with what places it in the global frame.
#[derive(Clone, Debug)]
pub struct CaseMooring {
    system: MooringSystem,
    /// The CG's design elevation above the still water level (m, negative below it).
    cg_elevation: f64,
    /// The still-water equilibrium (m, rad).
    pub equilibrium: Vector6<f64>,
}

/// One line at a pose.
#[derive(Clone, Debug)]
pub struct LineAtPose {
    /// Fairlead position (m, global frame).
    pub fairlead: Vector3<f64>,
    /// Anchor position (m, global frame).
    pub anchor: Vector3<f64>,
    /// The line's solution: `H`, `V`, the fairlead tension `sqrt(H^2 + V^2)` and the anchor
    /// tension `sqrt(H^2 + max(V - w L, 0)^2)` (N), the grounded length.
    pub solution: LineSolution,
}

/// The lines at a pose.
#[derive(Clone, Debug)]
pub struct MooringAtPose {
    pub pose: Vector6<f64>,
    /// `Q = sum J^T F` of the lines on the body (N, N m).
    pub force: Vector6<f64>,
    /// `K = -dQ/dx` of the lines alone (N/m, N, N m/rad; columns of rotations per rad).
    pub stiffness: Matrix6<f64>,
    pub lines: Vec<LineAtPose>,
}

impl CaseMooring {
    /// The mooring of `spec` as its run builds it, with its still-water equilibrium.
    pub fn build(spec: &CaseSpec) -> Result<Self, SimError> {
        let spar = Spar::build(spec)?;
        Ok(Self {
            system: spar.mooring.with_evaluation(LineEvaluation::Solve)?,
            cg_elevation: spar.hull.cg_elevation(),
            equilibrium: spar.equilibrium,
        })
    }

    /// The number of lines.
    #[must_use]
    pub fn line_count(&self) -> usize {
        self.system.lines().len()
    }

    /// `pose` (six finite numbers, m and rad), or the still-water equilibrium for `None`.
    ///
    /// # Errors
    /// [`SimError::InvalidInput`] naming `pose`.
    pub fn pose(&self, pose: Option<&[f64]>) -> Result<Vector6<f64>, SimError> {
        match pose {
            None => Ok(self.equilibrium),
            Some(values) if values.len() == 6 && values.iter().all(|v| v.is_finite()) => {
                Ok(Vector6::from_column_slice(values))
            }
            Some(values) => Err(SimError::invalid_input(
                "pose",
                format!("{values:?}").as_str(),
                "must be six finite numbers [surge, sway, heave, roll, pitch, yaw] (m, rad)",
                &[],
            )),
        }
    }

    /// Line `index`.
    ///
    /// # Errors
    /// [`SimError::InvalidInput`] naming `line` when the case has no such line.
    pub fn line(&self, index: usize) -> Result<&MooredLine, SimError> {
        self.system
            .lines()
            .get(index)
            .ok_or_else(|| crate::curve::no_such_line(index, self.line_count()))
    }

    /// Every line, its force and stiffness on the body, at `pose`.
    ///
    /// # Errors
    /// The mooring's own for a fairlead below the seabed or a line that cannot be solved.
    pub fn at(&self, pose: &Vector6<f64>) -> Result<MooringAtPose, SimError> {
        let mut state = self.system.state();
        let load = self.system.evaluate(pose, &mut state)?;
        let kinematics = Kinematics::new(pose);
        let lift = Vector3::z() * self.cg_elevation;
        let lines = self
            .system
            .lines()
            .iter()
            .zip(self.system.line_geometry(&kinematics))
            .zip(state.equilibria())
            .map(|((moored, geometry), equilibrium)| {
                // Set by the evaluation above for every line, or it would have failed.
                let equilibrium = equilibrium.as_ref().expect("evaluated line");
                // The anchor back along the line's way by its span: the fairlead as the line
                // is solved for (the displaced one in the exact form).
                let anchor = moored.anchor + lift;
                let mut fairlead = anchor - geometry.direction * geometry.span;
                fairlead.z = anchor.z + geometry.height;
                LineAtPose {
                    fairlead,
                    anchor,
                    solution: moored.line.solution(equilibrium),
                }
            })
            .collect();
        Ok(MooringAtPose {
            pose: *pose,
            force: load.force,
            stiffness: load.stiffness,
            lines,
        })
    }

    /// Points (m, global frame) along line `index` at `pose` from its anchor to its fairlead,
    /// `points_per_segment` per segment plus the touchdown ([`spardyn_mooring::Line::profile`]).
    ///
    /// # Errors
    /// As [`CaseMooring::line`] and [`CaseMooring::at`]; more than
    /// [`crate::curve::MAXIMUM_PROFILE_POINTS`] points per segment.
    pub fn profile(
        &self,
        pose: &Vector6<f64>,
        index: usize,
        points_per_segment: usize,
    ) -> Result<Vec<Vector3<f64>>, SimError> {
        let moored = self.line(index)?;
        if points_per_segment > crate::curve::MAXIMUM_PROFILE_POINTS {
            return Err(SimError::invalid_input(
                "points_per_segment",
                points_per_segment,
                format!("must be at most {}", crate::curve::MAXIMUM_PROFILE_POINTS),
                &[],
            ));
        }
        let at = self.at(pose)?;
        let LineAtPose {
            fairlead,
            anchor,
            solution,
        } = &at.lines[index];
        let mut toward_fairlead = fairlead - anchor;
        toward_fairlead.z = 0.0;
        toward_fairlead /= solution.span;
        Ok(moored
            .line
            .profile(solution, points_per_segment)
            .into_iter()
            .map(|(along, up)| anchor + toward_fairlead * along + Vector3::z() * up)
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use approx::assert_relative_eq;

    use super::*;
    use crate::reference::paper_a;

    #[test]
    fn the_undisplaced_paper_line_is_its_initial_configuration() {
        // The paper's design (section 6): each line leaves its fairlead with H0 at the given
        // angle, so at the zero pose its fairlead tension is H0 / cos(angle) and the anchor
        // lies on the seabed at the design's anchor radius.
        let spec = paper_a();
        let mooring = CaseMooring::build(&spec).unwrap();
        let at = mooring.at(&Vector6::zeros()).unwrap();
        let (setups, _) = crate::model::build_mooring_of(&spec).unwrap();
        let h0 = spec
            .mooring
            .initial_horizontal_force
            .expect("paper-A gives H0");
        assert_eq!(at.lines.len(), setups.len());
        for (line, setup) in at.lines.iter().zip(&setups) {
            assert_relative_eq!(line.solution.horizontal_force, h0, max_relative = 1e-9);
            assert_relative_eq!(line.anchor.z, -spec.site.water_depth, max_relative = 1e-12);
            let radius = (line.anchor.x.powi(2) + line.anchor.y.powi(2)).sqrt();
            assert_relative_eq!(radius, setup.anchor_radius, max_relative = 1e-12);
            let fairlead_radius = spec.mooring.fairlead_radius.expect("paper-A gives it");
            assert_relative_eq!(radius, fairlead_radius + setup.span, max_relative = 1e-12);
        }
    }

    #[test]
    fn a_pose_must_be_six_finite_numbers_and_a_line_must_exist() {
        let mooring = CaseMooring::build(&paper_a()).unwrap();
        for bad in [&[0.0; 5][..], &[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0]] {
            assert!(matches!(
                mooring.pose(Some(bad)),
                Err(SimError::InvalidInput { field, .. }) if field == "pose"
            ));
        }
        let lines = mooring.line_count();
        let error = mooring.profile(&Vector6::zeros(), lines, 10).unwrap_err();
        assert!(
            error
                .to_string()
                .contains(&format!("must be a line of the case, 0 to {}", lines - 1)),
            "{error}"
        );
    }
}
