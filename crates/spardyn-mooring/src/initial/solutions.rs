//! Every first-segment length of the initial configuration: the fairlead height `z(L1)` of a
//! line leaving the fairlead with `(H0, V0)` need not be monotone in the first segment's
//! length `L1`, so it may reach the wanted height several times, or (identical segments) at
//! every length of a range.
//!
//! With the junction force `Vj = V0 - w1 L1`, the slope is
//!
//! ```text
//! dz/dL1 = sin(theta_j) + Vj / EA1 - w1 dz_rest/dV (Vj)
//! ```
//!
//! (`sin(theta_j) = Vj / sqrt(H0^2 + Vj^2)` the slope of the junction, `Vj / EA1` the first
//! segment's stretch, absent in the paper's inextensible state, and `dz_rest/dV` the closure
//! Jacobian of the segments below): analytic, continuous, smooth between the lengths where the
//! touchdown moves from one segment to the next. On each such range the height and its slope
//! are sampled at [`REGIME_SAMPLES`] intervals; each sign change of the slope is refined to the
//! extremum it brackets, so that between consecutive points (samples and extrema) the height is
//! monotone and holds at most one root, found by a bracketed secant. A range on which the
//! height does not change (within `1e-9` of it) while equal to the wanted one is degenerate.

use super::REGIME_SAMPLES;
use crate::catenary::{Elasticity, closure};
use crate::error::{InitialSolution, MooringError};
use crate::line::{Line, StretchModel};
use crate::root::bracketed_root;
use crate::segment::Segment;

/// The fairlead height of a line leaving the fairlead with `(H0, V0)`, against the first
/// segment's length.
pub(super) struct HeightCurve<'a> {
    pub segments: &'a [Segment],
    pub elasticity: Elasticity<'a>,
    pub H0: f64,
    pub V0: f64,
    /// The wanted fairlead height (m).
    pub height: f64,
}

/// A first-segment length that gives the wanted height.
#[derive(Clone, Copy, Debug)]
pub(super) struct Root {
    /// The first segment's length (m).
    pub length: f64,
}

/// What [`HeightCurve::solutions`] found.
pub(super) struct Solutions {
    /// The first-segment lengths, shortest first.
    pub roots: Vec<Root>,
    /// The lowest and highest fairlead heights reached (m).
    pub lowest: f64,
    pub highest: f64,
}

/// A point of the curve: the first segment's length and `z - height` there.
#[derive(Clone, Copy, Debug)]
struct Sample {
    length: f64,
    residual: f64,
    extremum: bool,
}

impl HeightCurve<'_> {
    /// `z(L1) - height` (m).
    fn residual(&self, trial: &mut [Segment], length: f64) -> f64 {
        trial[0].length = length;
        let loads = vec![0.0; trial.len()];
        closure(trial, &loads, self.elasticity, self.H0, self.V0).z - self.height
    }

    /// `dz/dL1` (see the module docs).
    fn slope(&self, length: f64) -> f64 {
        let first = &self.segments[0];
        let Vj = self.V0 - first.weight_per_length * length;
        let rest = &self.segments[1..];
        let loads = vec![0.0; rest.len()];
        let below = closure(rest, &loads, self.elasticity, self.H0, Vj).jacobian[(1, 1)];
        let stretch = match self.elasticity {
            Elasticity::Exact => Vj / first.axial_stiffness,
            Elasticity::Rigid | Elasticity::Paper(_) => 0.0,
        };
        Vj / self.H0.hypot(Vj) + stretch - first.weight_per_length * below
    }

    /// Every first-segment length in `[shortest, longest]` that gives the wanted height, or
    /// the error of a degenerate range.
    pub(super) fn solutions(&self, shortest: f64, longest: f64) -> Result<Solutions, MooringError> {
        let mut trial = self.segments.to_vec();
        let tolerance = 1e-9 * self.height;
        let x_tolerance = 1e-13 * longest;
        // The lengths where the touchdown moves on: Vj equal to the weight of the segments
        // below the first down to one of them.
        let w1 = self.segments[0].weight_per_length;
        let mut nodes = vec![shortest];
        let mut above = 0.0;
        for segment in &self.segments[1..self.segments.len() - 1] {
            above += segment.weight();
            let length = (self.V0 - above) / w1;
            if length > shortest && length < longest {
                nodes.push(length);
            }
        }
        nodes.push(longest);
        nodes.sort_by(f64::total_cmp);
        let mut points: Vec<Sample> = Vec::new();
        for range in nodes.windows(2) {
            let (a, b) = (range[0], range[1]);
            let at = |k: usize| a + (b - a) * k as f64 / REGIME_SAMPLES as f64;
            let samples: Vec<(f64, f64, f64)> = (0..=REGIME_SAMPLES)
                .map(|k| {
                    let length = at(k);
                    (
                        length,
                        self.residual(&mut trial, length),
                        self.slope(length),
                    )
                })
                .collect();
            let steepest = samples.iter().map(|s| s.2.abs()).fold(0.0, f64::max);
            let farthest = samples.iter().map(|s| s.1.abs()).fold(0.0, f64::max);
            if steepest * (b - a) <= tolerance && farthest <= tolerance {
                return Err(self.degenerate(a, b));
            }
            for (k, pair) in samples.windows(2).enumerate() {
                let ((x0, f0, d0), (x1, _, d1)) = (pair[0], pair[1]);
                if k > 0 || points.is_empty() {
                    points.push(Sample {
                        length: x0,
                        residual: f0,
                        extremum: false,
                    });
                }
                if (d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0) {
                    let length = bracketed_root(
                        |length| self.slope(length),
                        (x0, d0),
                        (x1, d1),
                        x_tolerance,
                        0.0,
                        200,
                    );
                    points.push(Sample {
                        length,
                        residual: self.residual(&mut trial, length),
                        extremum: true,
                    });
                }
            }
            let (x, f, _) = samples[REGIME_SAMPLES];
            points.push(Sample {
                length: x,
                residual: f,
                extremum: false,
            });
        }
        let lowest = points
            .iter()
            .map(|p| p.residual)
            .fold(f64::INFINITY, f64::min);
        let highest = points
            .iter()
            .map(|p| p.residual)
            .fold(f64::NEG_INFINITY, f64::max);
        let mut roots: Vec<Root> = Vec::new();
        let mut push = |length: f64| {
            if roots
                .last()
                .is_none_or(|r| (length - r.length).abs() > 1e-9 * longest)
            {
                roots.push(Root { length });
            }
        };
        for (index, p) in points.iter().enumerate() {
            // A touching extremum: the height reaches the wanted one without crossing it.
            if p.residual == 0.0 || (p.extremum && p.residual.abs() <= tolerance) {
                push(p.length);
            }
            if let Some(q) = points.get(index + 1)
                && p.residual != 0.0
                && q.residual != 0.0
                && (p.residual < 0.0) != (q.residual < 0.0)
            {
                push(bracketed_root(
                    |length| self.residual(&mut trial, length),
                    (p.length, p.residual),
                    (q.length, q.residual),
                    x_tolerance,
                    1e-11 * self.height,
                    200,
                ));
            }
        }
        Ok(Solutions {
            roots,
            lowest: lowest + self.height,
            highest: highest + self.height,
        })
    }

    /// The error of a range `[a, b]` of first-segment lengths that all give the wanted height.
    fn degenerate(&self, a: f64, b: f64) -> MooringError {
        let (first, next) = (&self.segments[0], &self.segments[1]);
        let same_stiffness = match self.elasticity {
            Elasticity::Exact => first.axial_stiffness == next.axial_stiffness,
            Elasticity::Rigid | Elasticity::Paper(_) => true,
        };
        MooringError::DegenerateInitialConfiguration {
            segment: first.name.clone(),
            next: (first.weight_per_length == next.weight_per_length && same_stiffness)
                .then(|| next.name.clone()),
            shortest: a,
            longest: b,
            fairlead_height: self.height,
        }
    }
}

/// The first-segment length of the one root, as the paper's cases were solved: from the first
/// bracket of a [`super::SCAN_INTERVALS`]-step scan (their bits), else from the root found.
pub(super) fn legacy_root(
    height_for: &mut impl FnMut(f64) -> f64,
    shortest: f64,
    longest: f64,
    fairlead_height: f64,
    root: &Root,
) -> f64 {
    let intervals = super::SCAN_INTERVALS;
    let mut previous = (shortest, height_for(shortest) - fairlead_height);
    for k in 1..=intervals {
        let length = shortest + (longest - shortest) * k as f64 / intervals as f64;
        let current = (length, height_for(length) - fairlead_height);
        if previous.1 == 0.0 || (previous.1 < 0.0) != (current.1 < 0.0) {
            let (lo, hi) = (previous, current);
            if lo.1 == 0.0 {
                return lo.0;
            }
            let residual = |length: f64| height_for(length) - fairlead_height;
            let found = bracketed_root(
                residual,
                lo,
                hi,
                1e-13 * longest,
                1e-11 * fairlead_height,
                200,
            );
            return if (found - root.length).abs() <= 1e-6 * longest {
                found
            } else {
                root.length
            };
        }
        previous = current;
    }
    root.length
}

/// The line of `segments` with the first segment `length` long, for the listed solutions.
pub(super) fn trial_line(
    segments: &[Segment],
    length: f64,
    stretch: StretchModel,
) -> Result<Line, MooringError> {
    let mut segments = segments.to_vec();
    segments[0].length = length;
    Line::new(segments, stretch)
}

/// One of several first-segment lengths, for the error that lists them.
pub(super) fn listed(line: &Line, H0: f64, V0: f64, elasticity: Elasticity<'_>) -> InitialSolution {
    let loads = vec![0.0; line.segments().len()];
    let c = closure(line.segments(), &loads, elasticity, H0, V0);
    InitialSolution {
        first_length: line.segments()[0].length,
        span: c.x,
        regime: line.regime_name(c.regime),
    }
}
