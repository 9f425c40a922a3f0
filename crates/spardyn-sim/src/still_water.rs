//! A case's still-water state, as `spardyn info` reports it: the equilibrium, each line's
//! fairlead tension there and at the undisplaced (zero) pose, and the mooring's 6x6 stiffness
//! `K = -dQ_m/dx` (the lines only, about the CG, N/m, N, N m/rad) at both poses.
use nalgebra::{Matrix6, Vector6};
use spardyn_mooring::Equilibrium;

use crate::error::SimError;
use crate::model::Spar;

/// The lines at one pose.
#[derive(Clone, Debug, PartialEq)]
pub struct LinesAt {
    /// The pose (m, rad, from the design position).
    pub pose: Vector6<f64>,
    /// Each line's fairlead tension `sqrt(H^2 + V^2)` (N), in the order of the lines.
    pub fairlead_tensions: Vec<f64>,
    /// Each line's horizontal force `H` (N).
    pub horizontal_forces: Vec<f64>,
    /// The lines' generalized force `Q_m` on the body (N, N m).
    pub force: Vector6<f64>,
    /// The lines' stiffness `-dQ_m/dx`.
    pub stiffness: Matrix6<f64>,
}

/// [`Spar::still_water`]'s answer.
#[derive(Clone, Debug, PartialEq)]
pub struct StillWater {
    /// The undisplaced (design) position, the zero pose.
    pub undisplaced: LinesAt,
    /// The still-water equilibrium.
    pub equilibrium: LinesAt,
}

impl Spar {
    /// The lines at the zero pose and at the still-water equilibrium.
    ///
    /// # Errors
    /// A mooring error if a line cannot be solved at either pose.
    pub fn still_water(&self) -> Result<StillWater, SimError> {
        Ok(StillWater {
            undisplaced: self.lines_at(&Vector6::zeros())?,
            equilibrium: self.lines_at(&self.equilibrium)?,
        })
    }

    fn lines_at(&self, pose: &Vector6<f64>) -> Result<LinesAt, SimError> {
        let mut state = self.mooring.state();
        let load = self.mooring.evaluate(pose, &mut state)?;
        let solved = state.equilibria();
        let each = |f: fn(&Equilibrium) -> f64| {
            solved
                .iter()
                .map(|e| e.as_ref().map_or(f64::NAN, f))
                .collect()
        };
        Ok(LinesAt {
            pose: *pose,
            fairlead_tensions: each(Equilibrium::fairlead_tension),
            horizontal_forces: each(|e| e.horizontal_force),
            force: load.force,
            stiffness: load.stiffness,
        })
    }
}
