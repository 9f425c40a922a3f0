//! The spar's mooring system: N lines between fairleads on the body and fixed anchors,
//! giving the generalized restoring force on the 6 DOF and its tangent stiffness.

use nalgebra::{Matrix2, Matrix3, Matrix6, Vector3, Vector6};
use spardyn_body::{Kinematics, PointForces};

use crate::error::MooringError;
use crate::line::{Equilibrium, Line};
use crate::table::{LineTable, TableSettings};

/// One line of a mooring system.
#[derive(Clone, Debug, PartialEq)]
pub struct MooredLine {
    /// The line, fairlead first.
    pub line: Line,
    /// Fairlead position in the body frame, relative to the CG (m).
    pub fairlead: Vector3<f64>,
    /// Anchor position in the global frame relative to the CG's reference position (m);
    /// `anchor.z` is the seabed's `z`.
    pub anchor: Vector3<f64>,
}

/// How the line forces depend on the pose.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SystemForm {
    /// Geometrically exact: each fairlead's position from the 6-DOF pose gives the line's span,
    /// height and heading to its anchor; the force follows the line. Conservative, so the
    /// stiffness is symmetric at any pose.
    #[default]
    Exact,
    /// The paper's eqs. (15)-(17): each line is a nonlinear horizontal spring along its
    /// initial heading. The fairlead's horizontal displacement projected on that heading is the
    /// excursion; H and V come from the line at its initial fairlead height (heave does not
    /// change them) and act at the displaced fairlead.
    PaperSprings,
}

/// How each line's forces are found at a pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LineEvaluation {
    /// [`Line::equilibrium`] at every evaluation, warm-started from the last solution.
    Solve,
    /// A lazily filled table of exact solutions, interpolated where that is accurate to the
    /// settings' tolerance and solved where it is not (see [`LineTable`]).
    Table(TableSettings),
}

/// Generalized mooring load at a pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MooringLoad {
    /// `Q = sum of J^T F` over the lines (N, N m), F the line's force on its fairlead.
    pub force: Vector6<f64>,
    /// `K = -dQ/dx` (N/m, N, N m/rad).
    pub stiffness: Matrix6<f64>,
}

/// Per-line warm starts and last solutions, preallocated by [`MooringSystem::state`].
#[derive(Clone, Debug)]
pub struct MooringState {
    equilibria: Vec<Option<Equilibrium>>,
    /// One table per line for [`LineEvaluation::Table`], none for [`LineEvaluation::Solve`].
    tables: Vec<LineTable>,
    /// The sums of the lines' pulls, kept to be reused: with the tangent, and without.
    forces: PointForces,
    pulls: PointForces<false>,
    /// Each line's way to its anchor at the pose being evaluated.
    ways: Vec<Way>,
}

impl MooringState {
    /// Each line's solution at the last evaluated pose (`None` before the first evaluation).
    /// After a failed evaluation the lines before the failing one hold the new pose's
    /// solutions.
    #[must_use]
    pub fn equilibria(&self) -> &[Option<Equilibrium>] {
        &self.equilibria
    }
}

/// Geometry of a line at the zero pose.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Reference {
    span: f64,
    height: f64,
    /// Horizontal unit vector from the fairlead to the anchor.
    direction: Vector3<f64>,
}

/// The mooring system of the spar.
#[derive(Clone, Debug, PartialEq)]
pub struct MooringSystem {
    lines: Vec<MooredLine>,
    references: Vec<Reference>,
    seabed_z: f64,
    water_depth: f64,
    form: SystemForm,
    evaluation: LineEvaluation,
}

fn invalid(field: &'static str, value: f64, reason: &'static str) -> MooringError {
    MooringError::InvalidInput {
        field,
        value,
        reason,
    }
}

impl MooringSystem {
    /// A system of `lines` over the seabed at `seabed_z` (m, relative to the CG's reference
    /// position, negative) in water `water_depth` (m) deep. Every anchor must lie on the
    /// seabed and every fairlead between the seabed and the still water level at the zero
    /// pose, at a positive horizontal distance from its anchor.
    pub fn new(
        lines: Vec<MooredLine>,
        seabed_z: f64,
        water_depth: f64,
        form: SystemForm,
    ) -> Result<Self, MooringError> {
        if !(seabed_z.is_finite() && seabed_z < 0.0) {
            return Err(invalid("seabed_z", seabed_z, "must be finite and negative"));
        }
        if !(water_depth.is_finite() && water_depth > 0.0) {
            return Err(invalid(
                "water_depth",
                water_depth,
                "must be finite and positive",
            ));
        }
        let mut references = Vec::with_capacity(lines.len());
        for (index, moored) in lines.iter().enumerate() {
            let in_line = |source| MooringError::InLine {
                line: index,
                source: Box::new(source),
            };
            let (f, a) = (moored.fairlead, moored.anchor);
            if let Some(&bad) = f.iter().chain(a.iter()).find(|v| !v.is_finite()) {
                return Err(in_line(invalid("fairlead/anchor", bad, "must be finite")));
            }
            if (a.z - seabed_z).abs() > 1e-9 * seabed_z.abs() {
                return Err(in_line(invalid("anchor.z", a.z, "must equal seabed_z")));
            }
            let offset = Vector3::new(a.x - f.x, a.y - f.y, 0.0);
            let span = offset.norm();
            if span <= 0.0 {
                return Err(in_line(invalid(
                    "anchor",
                    span,
                    "must be horizontally away from the fairlead",
                )));
            }
            let height = f.z - seabed_z;
            check_height(height, water_depth).map_err(in_line)?;
            references.push(Reference {
                span,
                height,
                direction: offset / span,
            });
        }
        Ok(Self {
            lines,
            references,
            seabed_z,
            water_depth,
            form,
            evaluation: LineEvaluation::Solve,
        })
    }

    /// This system with its lines evaluated by `evaluation` (the default is
    /// [`LineEvaluation::Solve`]).
    pub fn with_evaluation(mut self, evaluation: LineEvaluation) -> Result<Self, MooringError> {
        if let LineEvaluation::Table(settings) = &evaluation {
            settings.validate()?;
        }
        self.evaluation = evaluation;
        Ok(self)
    }

    /// Copies of `line` at `headings` (rad, direction from the spar to each anchor, from +X
    /// toward +Y), fairleads at `fairlead_radius` (m) from the spar axis and
    /// `fairlead_above_cg` (m) above the CG, anchors `initial_span` (m) beyond the fairleads on
    /// the seabed at `seabed_z`.
    #[allow(clippy::too_many_arguments)]
    pub fn from_headings(
        line: &Line,
        headings: &[f64],
        fairlead_radius: f64,
        fairlead_above_cg: f64,
        initial_span: f64,
        seabed_z: f64,
        water_depth: f64,
        form: SystemForm,
    ) -> Result<Self, MooringError> {
        if !(fairlead_radius.is_finite() && fairlead_radius >= 0.0) {
            return Err(invalid(
                "fairlead_radius",
                fairlead_radius,
                "must be finite and non-negative",
            ));
        }
        if !(initial_span.is_finite() && initial_span > 0.0) {
            return Err(invalid(
                "initial_span",
                initial_span,
                "must be finite and positive",
            ));
        }
        if let Some(&bad) = headings.iter().find(|h| !h.is_finite()) {
            return Err(invalid("headings", bad, "must be finite"));
        }
        let lines = headings
            .iter()
            .map(|heading| {
                let (sin, cos) = heading.sin_cos();
                let radial = Vector3::new(cos, sin, 0.0);
                MooredLine {
                    line: line.clone(),
                    fairlead: radial * fairlead_radius + Vector3::z() * fairlead_above_cg,
                    anchor: radial * (fairlead_radius + initial_span) + Vector3::z() * seabed_z,
                }
            })
            .collect();
        Self::new(lines, seabed_z, water_depth, form)
    }

    /// The lines.
    #[must_use]
    pub fn lines(&self) -> &[MooredLine] {
        &self.lines
    }

    /// The force model.
    #[must_use]
    pub fn form(&self) -> SystemForm {
        self.form
    }

    /// Seabed `z` relative to the CG's reference position (m).
    #[must_use]
    pub fn seabed_z(&self) -> f64 {
        self.seabed_z
    }

    /// Water depth (m).
    #[must_use]
    pub fn water_depth(&self) -> f64 {
        self.water_depth
    }

    /// A state for [`MooringSystem::evaluate`], allocated once.
    #[must_use]
    pub fn state(&self) -> MooringState {
        MooringState {
            equilibria: vec![None; self.lines.len()],
            tables: match self.evaluation {
                LineEvaluation::Solve => Vec::new(),
                LineEvaluation::Table(settings) => {
                    vec![LineTable::new(settings); self.lines.len()]
                }
            },
            forces: PointForces::default(),
            pulls: PointForces::default(),
            ways: Vec::with_capacity(self.lines.len()),
        }
    }

    /// Restoring force and tangent stiffness at the pose `x = [surge, sway, heave, roll,
    /// pitch, yaw]` (m, rad). `state` supplies each line's warm start and receives its new
    /// solution; no allocation unless an error is returned. In the exact form a fairlead
    /// below the seabed or above the water is an error; the spring form keeps the initial
    /// heights.
    ///
    /// Each line pulls its fairlead with `F = H e_h - V e_z`, `e_h` the horizontal unit vector
    /// toward the anchor (the initial heading for [`SystemForm::PaperSprings`]). With
    /// `A = dF/dp` from the line's `d(H, V)/d(span, height)` and the heading's turn
    /// `d e_h/dp = -(I_h - e_h e_h^T) / span`, `K = -sum (J^T A J + d(J^T)/dx F)`.
    pub fn evaluate(
        &self,
        x: &Vector6<f64>,
        state: &mut MooringState,
    ) -> Result<MooringLoad, MooringError> {
        if let Some(&bad) = x.iter().find(|v| !v.is_finite()) {
            return Err(invalid("pose", bad, "must be finite"));
        }
        self.evaluate_at(&Kinematics::new(x), state)
    }

    /// [`MooringSystem::evaluate`] at a pose whose kinematics the caller already has (the
    /// time-step loop shares one [`Kinematics`] between all loads).
    // Inlined, the returned load is built in the caller's frame rather than copied out.
    #[inline]
    pub fn evaluate_at(
        &self,
        kinematics: &Kinematics,
        state: &mut MooringState,
    ) -> Result<MooringLoad, MooringError> {
        self.check_state(state)?;
        let MooringState {
            equilibria,
            tables,
            forces,
            ways,
            ..
        } = state;
        forces.clear();
        self.each_pull(kinematics, equilibria, tables, ways, |r, pull| {
            forces.add(kinematics, r, &pull.force(), &pull.derivative());
        })?;
        let (force, mut stiffness) = forces.generalized(kinematics);
        // K = -dQ/dx, negated on the slice (nalgebra's `Neg` goes through generic iterators).
        for entry in stiffness.as_mut_slice() {
            *entry = -*entry;
        }
        Ok(MooringLoad { force, stiffness })
    }

    /// The restoring force alone of [`MooringSystem::evaluate_at`] (its bits), without the
    /// tangent stiffness: for an iteration that reuses an earlier tangent.
    #[inline]
    pub fn force_at(
        &self,
        kinematics: &Kinematics,
        state: &mut MooringState,
    ) -> Result<Vector6<f64>, MooringError> {
        self.check_state(state)?;
        let MooringState {
            equilibria,
            tables,
            pulls,
            ways,
            ..
        } = state;
        pulls.clear();
        self.each_pull(kinematics, equilibria, tables, ways, |r, pull| {
            pulls.add(kinematics, r, &pull.force());
        })?;
        Ok(pulls.generalized(kinematics))
    }

    fn check_state(&self, state: &MooringState) -> Result<(), MooringError> {
        let tables = match self.evaluation {
            LineEvaluation::Solve => 0,
            LineEvaluation::Table(_) => self.lines.len(),
        };
        if state.equilibria.len() != self.lines.len() || state.tables.len() != tables {
            return Err(invalid(
                "state",
                state.equilibria.len() as f64,
                "was made for a system with other lines or another line evaluation",
            ));
        }
        Ok(())
    }

    /// Each line's pull at the pose of `kinematics`, given to `take` with its fairlead (body
    /// frame); each line's solution is kept in its slot of `equilibria`. Every line's way to
    /// its anchor is found first (`ways`, one per line), so that a line's square root and
    /// division do not wait behind the previous line's solution.
    #[inline(always)]
    fn each_pull(
        &self,
        kinematics: &Kinematics,
        equilibria: &mut [Option<Equilibrium>],
        tables: &mut [LineTable],
        ways: &mut Vec<Way>,
        mut take: impl FnMut(&Vector3<f64>, Pull),
    ) -> Result<(), MooringError> {
        ways.clear();
        ways.extend(
            self.lines
                .iter()
                .zip(&self.references)
                .map(|(moored, reference)| self.way(kinematics, moored, reference)),
        );
        for (index, ((moored, way), slot)) in self
            .lines
            .iter()
            .zip(ways.iter())
            .zip(equilibria.iter_mut())
            .enumerate()
        {
            let in_line = |source| MooringError::InLine {
                line: index,
                source: Box::new(source),
            };
            let (span, height) = (way.span, way.height);
            if self.form == SystemForm::Exact {
                check_height(height, self.water_depth).map_err(in_line)?;
            }
            let pull = |e: &Equilibrium| Pull {
                way: *way,
                horizontal: e.horizontal_force,
                vertical: e.vertical_force,
                stiffness: e.stiffness,
            };
            let r = &moored.fairlead;
            // Each way to the solution hands it on by itself, rather than through one merged
            // result in memory that the pull would wait on.
            match tables.get_mut(index) {
                Some(table) => {
                    let e = table
                        .equilibrium(&moored.line, span, height, slot)
                        .map_err(in_line)?;
                    take(r, pull(e));
                }
                None => {
                    // The warm start from the last solution.
                    let guess = slot.as_ref().map(|e| e.predict(span, height));
                    let e = moored
                        .line
                        .equilibrium(span, height, guess)
                        .map_err(in_line)?;
                    take(r, pull(&e));
                    *slot = Some(e);
                }
            }
        }
        Ok(())
    }

    /// The way from a line's fairlead to its anchor at the pose of `kinematics`.
    #[inline(always)]
    fn way(&self, kinematics: &Kinematics, moored: &MooredLine, reference: &Reference) -> Way {
        let r = &moored.fairlead;
        let p = kinematics.point(r);
        match self.form {
            SystemForm::Exact => {
                // The horizontal way to the anchor.
                let (dx, dy) = (moored.anchor.x - p.x, moored.anchor.y - p.y);
                // Not `hypot` (slow in glibc) nor `mul_add` (a libm call without FMA).
                let span = (dx * dx + dy * dy).sqrt();
                // One division for the three quotients by the span.
                let inverse_span = 1.0 / span;
                Way {
                    span,
                    height: p.z - self.seabed_z,
                    direction: Vector3::new(dx * inverse_span, dy * inverse_span, 0.0),
                    turn: Some(inverse_span),
                }
            }
            SystemForm::PaperSprings => Way {
                span: reference.span - (p - r).dot(&reference.direction),
                height: reference.height,
                direction: reference.direction,
                turn: None,
            },
        }
    }
}

impl MooringSystem {
    /// Each line's span and height (m) and the horizontal unit vector from its fairlead toward
    /// its anchor at the pose of `kinematics`: what [`MooringSystem::evaluate_at`] solves the
    /// line for (for [`SystemForm::PaperSprings`] the initial height and heading).
    #[must_use]
    pub fn line_geometry(&self, kinematics: &Kinematics) -> Vec<LineGeometry> {
        self.lines
            .iter()
            .zip(&self.references)
            .map(|(moored, reference)| {
                let way = self.way(kinematics, moored, reference);
                LineGeometry {
                    span: way.span,
                    height: way.height,
                    direction: way.direction,
                }
            })
            .collect()
    }
}

/// A line's geometry at a pose ([`MooringSystem::line_geometry`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineGeometry {
    /// Horizontal fairlead-anchor distance (m).
    pub span: f64,
    /// Fairlead height above the seabed (m).
    pub height: f64,
    /// The horizontal unit vector from the fairlead toward the anchor.
    pub direction: Vector3<f64>,
}

/// A line's way to its anchor at a pose: the span and height its solution is for, and the
/// direction of its pull.
#[derive(Clone, Copy, Debug)]
struct Way {
    /// Horizontal fairlead-anchor distance (m).
    span: f64,
    /// Fairlead height above the seabed (m).
    height: f64,
    /// `e_h`, the horizontal unit vector toward the anchor.
    direction: Vector3<f64>,
    /// `1 / span` (1/m) where the direction turns with the fairlead (the exact form); `None`
    /// for the paper's springs, whose heading and height are fixed.
    turn: Option<f64>,
}

/// A line's pull on its fairlead at a pose.
struct Pull {
    /// The way to the anchor the pull is along.
    way: Way,
    /// `H`, `V` (N) and their derivatives `d(H, V)/d(span, height)` (N/m).
    horizontal: f64,
    vertical: f64,
    stiffness: Matrix2<f64>,
}

impl Pull {
    /// `F = H e_h - V e_z` (N).
    #[inline(always)]
    fn force(&self) -> Vector3<f64> {
        self.way.direction * self.horizontal - Vector3::z() * self.vertical
    }

    /// `A = dF/dp` (N/m).
    #[inline(always)]
    fn derivative(&self) -> Matrix3<f64> {
        let (H, K) = (self.horizontal, self.stiffness);
        let u = self.way.direction;
        match self.way.turn {
            Some(inverse_span) => {
                // d span/dp = -u, d height/dp = e_z, so dH/dp = (-u K00 + e_z K01) and
                // the same for V; A = u dH^T + turn - e_z dV^T with the heading's turn
                // (I_h - u u^T)(-H / span), written out (u_z = 0).
                let (ux, uy, c) = (u.x, u.y, -H * inverse_span);
                let dH = [-ux * K[(0, 0)], -uy * K[(0, 0)], K[(0, 1)]];
                let dV = [-ux * K[(1, 0)], -uy * K[(1, 0)], K[(1, 1)]];
                #[rustfmt::skip]
                let A = Matrix3::new(
                    ux * dH[0] + c * (1.0 - ux * ux), ux * dH[1] - c * ux * uy, ux * dH[2],
                    uy * dH[0] - c * ux * uy, uy * dH[1] + c * (1.0 - uy * uy), uy * dH[2],
                    -dV[0], -dV[1], -dV[2],
                );
                A
            }
            // d span/dp = -u; the height and the direction are fixed.
            None => (Vector3::z() * K[(1, 0)] - u * K[(0, 0)]) * u.transpose(),
        }
    }
}

fn check_height(height: f64, water_depth: f64) -> Result<(), MooringError> {
    if height <= 0.0 {
        Err(MooringError::FairleadBelowSeabed { height })
    } else if height > water_depth {
        Err(MooringError::FairleadAboveWater {
            height,
            water_depth,
        })
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests;
