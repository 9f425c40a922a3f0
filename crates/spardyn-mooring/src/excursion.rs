//! Force-excursion curve of a single line (paper section 7, Fig. 7): the fairlead moves
//! horizontally at a fixed height, the anchor stays put.

use crate::error::MooringError;
use crate::line::{Equilibrium, Line, Regime};

/// One point of a force-excursion curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExcursionPoint {
    /// Horizontal fairlead displacement, positive away from the anchor (m).
    pub excursion: f64,
    /// `initial_span + excursion` (m).
    pub span: f64,
    /// H (N).
    pub horizontal_force: f64,
    /// V at the fairlead (N).
    pub vertical_force: f64,
    /// `dH/dx` at fixed height (N/m).
    pub horizontal_stiffness: f64,
    /// `dV/dx` at fixed height (N/m).
    pub vertical_stiffness: f64,
    /// Fairlead tension (N).
    pub fairlead_tension: f64,
    /// Where the line meets the seabed.
    pub regime: Regime,
    /// Index of the touchdown segment, if any.
    pub touchdown_segment: Option<usize>,
    /// Newton iterations the point took.
    pub iterations: usize,
}

impl ExcursionPoint {
    fn new(excursion: f64, e: &Equilibrium) -> Self {
        Self {
            excursion,
            span: e.span,
            horizontal_force: e.horizontal_force,
            vertical_force: e.vertical_force,
            horizontal_stiffness: e.stiffness[(0, 0)],
            vertical_stiffness: e.stiffness[(1, 0)],
            fairlead_tension: e.fairlead_tension(),
            regime: e.regime,
            touchdown_segment: e.regime.touchdown_segment(),
            iterations: e.iterations,
        }
    }
}

/// H, V and their slopes for the fairlead at `initial_span + excursion` (m) from the anchor
/// and `height` (m) above the seabed, for each of `excursions` (m, any order; the result keeps
/// it). The solves continue from excursion zero outward in both directions, each warm-started
/// with the stiffness prediction from its neighbour. The first point that cannot be solved
/// (overstretched, slack, ...) ends the curve with its error.
pub fn force_excursion(
    line: &Line,
    initial_span: f64,
    height: f64,
    excursions: &[f64],
) -> Result<Vec<ExcursionPoint>, MooringError> {
    if let Some(&bad) = excursions.iter().find(|e| !e.is_finite()) {
        return Err(MooringError::InvalidInput {
            field: "excursions",
            value: bad,
            reason: "must be finite",
        });
    }
    let seed = line.equilibrium(initial_span, height, None)?;
    let mut order: Vec<usize> = (0..excursions.len()).collect();
    order.sort_by(|&i, &j| excursions[i].total_cmp(&excursions[j]));
    let split = order.partition_point(|&i| excursions[i] < 0.0);
    let (negative, positive) = order.split_at(split);
    let mut points: Vec<Option<ExcursionPoint>> = vec![None; excursions.len()];
    let outward = [positive.to_vec(), negative.iter().rev().copied().collect()];
    for branch in outward {
        let mut previous = seed;
        for index in branch {
            let excursion = excursions[index];
            let span = initial_span + excursion;
            let guess = previous.predict(span, height);
            previous = line.equilibrium(span, height, Some(guess))?;
            points[index] = Some(ExcursionPoint::new(excursion, &previous));
        }
    }
    Ok(points.into_iter().flatten().collect())
}

#[cfg(test)]
mod tests;
