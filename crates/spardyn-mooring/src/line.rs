//! A multi-segment mooring line from the fairlead to an anchor on the seabed, solved for its
//! end forces by Newton's method on the closure equations.

use nalgebra::{Matrix2, Vector2};

use crate::STRAIN_LIMIT;
use crate::catenary::{Contact, Elasticity, SegmentLoad, closure, segment_loads};
use crate::error::MooringError;
use crate::point::{Point, point_loads};
use crate::root::bracketed_root;
use crate::segment::Segment;

/// Newton stops when both closure residuals are below this fraction of
/// `span + height + line length` (m): 1e-12 of a 3 km line is 3 nm.
const RESIDUAL_TOLERANCE: f64 = 1e-12;
/// If rounding stops the residual from decreasing further, a residual below this fraction is
/// accepted as converged.
const RESIDUAL_FLOOR_TOLERANCE: f64 = 1e-9;
/// Newton iterations before giving up. A step may change H or V by at most a factor 10, so
/// a cold start far from the answer can need a few tens.
const MAXIMUM_ITERATIONS: usize = 100;
/// Step halvings of the line search before giving up.
const MAXIMUM_HALVINGS: usize = 40;
/// A horizontal force below this fraction of the line's weight counts as a slack line.
const SLACK_FORCE_FRACTION: f64 = 1e-9;

/// How a segment stretches under tension.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum StretchModel {
    /// Exact elastic catenary: the strain `T / EA` integrated along every segment (as MoorPy
    /// and MAP++). Lengths are unstretched.
    #[default]
    Exact,
    /// The paper's approximation, eqs. (8)-(9): each segment of length `S0` (its length in the
    /// reference state) stretches uniformly to `S = S0 [1 + (T - T0) / EA]`, `T` the mean of its
    /// end tensions and `T0` that mean in the reference state, with weight per length
    /// `S0 w0 / S`; the inextensible catenary is then taken on `S`. [`Line::new`] sets
    /// `T0 = 0` (so `S0` is the unstretched length); [`Line::with_paper_stretch`] and
    /// [`crate::initial_configuration`] set it from a reference state.
    Paper,
}

/// Where the line meets the seabed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Regime {
    /// The line touches down (with zero slope) in segment `segment` (0 = the fairlead
    /// segment); everything below lies on the seabed.
    Touchdown {
        /// Index of the touchdown segment, from the fairlead.
        segment: usize,
    },
    /// `V >=` total weight: the whole line hangs and the anchor carries an uplift
    /// `V - W_total`.
    FullySuspended,
    /// Segment `segment` hangs over its whole length down to a clump (a point mass at its
    /// bottom) that rests on the seabed, the seabed carrying part of the clump's weight; the
    /// segments below lie on the seabed. Between the touchdown at the end of `segment`
    /// (the clump's whole weight on the seabed) and the touchdown at the top of the next (the
    /// clump just lifted), as the anchor's uplift lies between touchdown and full suspension.
    ClumpOnSeabed {
        /// Index of the segment above the resting clump, from the fairlead.
        segment: usize,
    },
}

impl Regime {
    /// Stable short name: `"touchdown"`, `"fully suspended"` or `"clump on the seabed"` (see
    /// [`Line::regime_name`] for the name including the segment or the clump).
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Touchdown { .. } => "touchdown",
            Self::FullySuspended => "fully suspended",
            Self::ClumpOnSeabed { .. } => "clump on the seabed",
        }
    }

    /// The touchdown segment, if the line touches down within a segment (not at a resting
    /// clump).
    #[must_use]
    pub fn touchdown_segment(&self) -> Option<usize> {
        match *self {
            Self::Touchdown { segment } => Some(segment),
            Self::FullySuspended | Self::ClumpOnSeabed { .. } => None,
        }
    }
}

/// Starting point of the Newton iteration: fairlead forces of a nearby solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineGuess {
    /// Horizontal force H (N).
    pub horizontal_force: f64,
    /// Vertical force V at the fairlead (N).
    pub vertical_force: f64,
}

/// The allocation-free result of a line solve (the per-step hot path).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Equilibrium {
    /// Horizontal fairlead-anchor distance solved for (m).
    pub span: f64,
    /// Fairlead height above the seabed solved for (m).
    pub height: f64,
    /// Horizontal force H, constant along the line (N).
    pub horizontal_force: f64,
    /// Vertical force V at the fairlead (N).
    pub vertical_force: f64,
    /// `d(H, V) / d(span, height)` (N/m): the inverse of the closure Jacobian.
    pub stiffness: Matrix2<f64>,
    /// Where the line meets the seabed.
    pub regime: Regime,
    /// Newton iterations taken.
    pub iterations: usize,
    /// Largest closure residual at the solution (m); for an answer interpolated by a
    /// [`LineTable`](crate::LineTable), the table's tolerance, which its cell was checked to.
    pub residual: f64,
}

impl Equilibrium {
    /// Fairlead tension `sqrt(H^2 + V^2)` (N; without `hypot`, slow in glibc, since line
    /// forces are far from overflowing their square).
    #[must_use]
    pub fn fairlead_tension(&self) -> f64 {
        let (H, V) = (self.horizontal_force, self.vertical_force);
        (H * H + V * V).sqrt()
    }

    /// This solution as a starting guess.
    #[must_use]
    pub fn guess(&self) -> LineGuess {
        LineGuess {
            horizontal_force: self.horizontal_force,
            vertical_force: self.vertical_force,
        }
    }

    /// First-order prediction of the forces at a nearby `(span, height)` from the stiffness;
    /// keeps this solution's force wherever the prediction falls below half of it (a step too
    /// large for a linear prediction).
    #[must_use]
    pub fn predict(&self, span: f64, height: f64) -> LineGuess {
        let change = self.stiffness * Vector2::new(span - self.span, height - self.height);
        let predicted = Vector2::new(self.horizontal_force, self.vertical_force) + change;
        let keep = |value: f64, fallback: f64| {
            if value.is_finite() && value > 0.5 * fallback {
                value
            } else {
                fallback
            }
        };
        LineGuess {
            horizontal_force: keep(predicted.x, self.horizontal_force),
            vertical_force: keep(predicted.y, self.vertical_force),
        }
    }
}

/// Everything about a solved line (built on an [`Equilibrium`]; allocates).
#[derive(Clone, Debug, PartialEq)]
pub struct LineSolution {
    /// Horizontal fairlead-anchor distance (m).
    pub span: f64,
    /// Fairlead height above the seabed (m).
    pub height: f64,
    /// Horizontal force H at the fairlead (N).
    pub horizontal_force: f64,
    /// Vertical force V at the fairlead (N).
    pub vertical_force: f64,
    /// Horizontal force on the anchor (N), equal to H.
    pub anchor_horizontal_force: f64,
    /// Vertical (uplift) force on the anchor, `V - W_total` when fully suspended, else 0 (N;
    /// `W_total` includes the point loads).
    pub anchor_vertical_force: f64,
    /// Tension at the fairlead (N).
    pub fairlead_tension: f64,
    /// Tension at the anchor (N).
    pub anchor_tension: f64,
    /// Where the line meets the seabed.
    pub regime: Regime,
    /// [`Line::regime_name`] of `regime`, e.g. `"touchdown in clump"`.
    pub regime_name: String,
    /// Index of the touchdown segment, if any.
    pub touchdown_segment: Option<usize>,
    /// Unstretched length lying on the seabed (m).
    pub grounded_length: f64,
    /// Part of each point's net weight the seabed carries (N, in the order of
    /// [`Line::points`]): a resting clump's `P - V`, the whole `P` for a clump on the grounded
    /// part, 0 for a lifted one (and for buoys, which are always lifted).
    pub seabed_point_loads: Vec<f64>,
    /// Unstretched hanging length of each segment (m).
    pub suspended_lengths: Vec<f64>,
    /// Tension at the top and at the bottom (or touchdown-side end) of each segment (N).
    pub segment_tensions: Vec<[f64; 2]>,
    /// `d(H, V) / d(span, height)` (N/m).
    pub stiffness: Matrix2<f64>,
    /// Newton iterations taken.
    pub iterations: usize,
    /// Largest closure residual (m).
    pub residual: f64,
}

impl LineSolution {
    /// The fairlead forces as a starting guess.
    #[must_use]
    pub fn guess(&self) -> LineGuess {
        LineGuess {
            horizontal_force: self.horizontal_force,
            vertical_force: self.vertical_force,
        }
    }
}

/// A mooring line: segments ordered from the fairlead to the anchor, with point loads (clumps
/// and buoys) at their connections, on a flat, rigid, frictionless seabed.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    segments: Vec<Segment>,
    points: Vec<Point>,
    /// The points' net weight at the bottom of each segment (N), see [`point_loads`].
    point_loads: Vec<f64>,
    /// The lowest fairlead vertical force (N) that keeps every buoy in the suspended part:
    /// the weight above the deepest-reaching buoy (0 without buoys); below it the vertical
    /// force would reach zero above a buoy, which would then rest on the seabed or lift the
    /// line into an arch the monotone catenary does not describe.
    buoy_floor: f64,
    /// The buoy that sets `buoy_floor` (index into `points`).
    floor_buoy: Option<usize>,
    stretch: StretchModel,
    /// `T0` of each segment for [`StretchModel::Paper`] (N).
    reference_tensions: Vec<f64>,
    /// Largest strain `T / EA` accepted in a solution.
    strain_limit: f64,
    /// The smallest of the segments' tension limits (N, [`tension_bound`]).
    tension_bound: f64,
    total_length: f64,
    total_weight: f64,
}

/// The smallest tension limit (N) of `segments`: their elastic limits `strain_limit EA` and
/// maximum tensions.
fn tension_bound(segments: &[Segment], strain_limit: f64) -> f64 {
    segments
        .iter()
        .map(|s| (strain_limit * s.axial_stiffness).min(s.maximum_tension.unwrap_or(f64::INFINITY)))
        .fold(f64::INFINITY, f64::min)
}

impl Line {
    /// A line of `segments` (fairlead first). Every length, weight, axial stiffness and
    /// diameter must be finite and positive, and so must any maximum tension.
    pub fn new(segments: Vec<Segment>, stretch: StretchModel) -> Result<Self, MooringError> {
        Self::with_points(segments, Vec::new(), stretch)
    }

    /// A line of `segments` (fairlead first) with point loads at their connections: clumps
    /// and buoys (see [`Point`]). The line's net weight (segments and points) must be
    /// positive: buoys that outweigh it would float it to the surface.
    pub fn with_points(
        segments: Vec<Segment>,
        points: Vec<Point>,
        stretch: StretchModel,
    ) -> Result<Self, MooringError> {
        if segments.is_empty() {
            return Err(MooringError::InvalidInput {
                field: "segments",
                value: 0.0,
                reason: "a line needs at least one segment",
            });
        }
        for segment in &segments {
            segment.validate(true)?;
        }
        for point in &points {
            point.validate(&segments)?;
        }
        let total_length = segments.iter().map(|s| s.length).sum();
        let segments_weight: f64 = segments.iter().map(Segment::weight).sum();
        let total_weight = segments_weight + points.iter().map(|p| p.weight).sum::<f64>();
        if !(total_weight > 0.0) {
            return Err(MooringError::InvalidInput {
                field: "points",
                value: total_weight,
                reason: "is the line's net submerged weight (N, segments and points): not \
                         positive, the buoys would float the line to the surface",
            });
        }
        let point_loads = point_loads(&segments, &points);
        // The weight above each buoy, just above its connection.
        let (mut buoy_floor, mut floor_buoy) = (0.0, None);
        for (index, point) in points.iter().enumerate().filter(|(_, p)| p.is_buoy()) {
            let above: f64 = segments[..=point.after]
                .iter()
                .map(Segment::weight)
                .sum::<f64>()
                + point_loads[..point.after].iter().sum::<f64>();
            if above > buoy_floor {
                (buoy_floor, floor_buoy) = (above, Some(index));
            }
        }
        let reference_tensions = vec![0.0; segments.len()];
        Ok(Self {
            tension_bound: tension_bound(&segments, STRAIN_LIMIT),
            segments,
            points,
            point_loads,
            buoy_floor,
            floor_buoy,
            stretch,
            reference_tensions,
            strain_limit: STRAIN_LIMIT,
            total_length,
            total_weight,
        })
    }

    /// This line accepting strains `T / EA` up to `limit` instead of [`STRAIN_LIMIT`] (for
    /// studies that follow a curve past the elastic range, such as the paper's Fig. 7).
    pub fn with_strain_limit(mut self, limit: f64) -> Result<Self, MooringError> {
        if !(limit.is_finite() && limit > 0.0) {
            return Err(MooringError::InvalidInput {
                field: "strain_limit",
                value: limit,
                reason: "must be finite and positive",
            });
        }
        self.strain_limit = limit;
        self.tension_bound = tension_bound(&self.segments, limit);
        Ok(self)
    }

    /// Largest strain `T / EA` accepted in a solution.
    #[must_use]
    pub fn strain_limit(&self) -> f64 {
        self.strain_limit
    }

    /// This line with [`StretchModel::Paper`], taking each segment's reference mean tension
    /// `T0` from `reference` (the paper's initial state). The segment lengths are then read as
    /// the lengths in that state; at `(reference.span, reference.height)` the line reproduces
    /// the reference forces if `reference` was solved as an inextensible line of these
    /// lengths, which is what [`crate::initial_configuration`] does.
    pub fn with_paper_stretch(&self, reference: &LineSolution) -> Result<Self, MooringError> {
        if reference.segment_tensions.len() != self.segments.len() {
            return Err(MooringError::InvalidInput {
                field: "reference.segment_tensions",
                value: reference.segment_tensions.len() as f64,
                reason: "the reference solution has a different number of segments",
            });
        }
        let means = reference
            .segment_tensions
            .iter()
            .map(|[top, bottom]| 0.5 * (top + bottom));
        self.with_reference_tensions(means)
    }

    /// This line with [`StretchModel::Paper`] and the reference mean tensions `T0` (N).
    pub(crate) fn with_reference_tensions(
        &self,
        tensions: impl Iterator<Item = f64>,
    ) -> Result<Self, MooringError> {
        let mut reference_tensions = Vec::with_capacity(self.segments.len());
        for (segment, mean) in self.segments.iter().zip(tensions) {
            if !(mean.is_finite()
                && mean >= 0.0
                && mean <= self.strain_limit * segment.axial_stiffness)
            {
                return Err(MooringError::InvalidSegment {
                    segment: segment.name.clone(),
                    field: "reference mean tension",
                    value: mean,
                    reason: "must be finite, non-negative and within the strain limit",
                });
            }
            reference_tensions.push(mean);
        }
        Ok(Self {
            stretch: StretchModel::Paper,
            reference_tensions,
            ..self.clone()
        })
    }

    /// The segments, fairlead first.
    #[must_use]
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The stretch model.
    #[must_use]
    pub fn stretch(&self) -> StretchModel {
        self.stretch
    }

    /// Reference mean tension `T0` of each segment (N), used by [`StretchModel::Paper`].
    #[must_use]
    pub fn reference_tensions(&self) -> &[f64] {
        &self.reference_tensions
    }

    /// Total (unstretched) length (m).
    #[must_use]
    pub fn total_length(&self) -> f64 {
        self.total_length
    }

    /// Total submerged weight `W_total` (N), the point loads included.
    #[must_use]
    pub fn total_weight(&self) -> f64 {
        self.total_weight
    }

    /// The anchor's uplift for `equilibrium` (N): `max(V - W_total, 0)`, zero where the line
    /// touches down.
    fn anchor_vertical_force(&self, equilibrium: &Equilibrium) -> f64 {
        (equilibrium.vertical_force - self.total_weight).max(0.0)
    }

    /// The anchor's tension for `equilibrium` (N): `sqrt(H^2 + Va^2)`, `Va` the anchor's uplift;
    /// `H` where the line touches down (the frictionless seabed passes the grounded part's
    /// tension on to the anchor).
    #[must_use]
    pub fn anchor_tension(&self, equilibrium: &Equilibrium) -> f64 {
        equilibrium
            .horizontal_force
            .hypot(self.anchor_vertical_force(equilibrium))
    }

    /// The point loads (clumps and buoys) at the connections.
    #[must_use]
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// The points' net weight at the bottom of each segment (N; 0 where there is none).
    pub(crate) fn point_loads(&self) -> &[f64] {
        &self.point_loads
    }

    /// Name of a regime with the segment it touches down in, e.g. `"touchdown in clump"`,
    /// `"fully suspended"`.
    #[must_use]
    pub fn regime_name(&self, regime: Regime) -> String {
        match regime {
            Regime::Touchdown { segment } => match self.segments.get(segment) {
                Some(s) => format!("touchdown in {}", s.name),
                None => format!("touchdown in segment {segment}"),
            },
            Regime::FullySuspended => regime.name().to_owned(),
            Regime::ClumpOnSeabed { segment } => {
                match self
                    .points
                    .iter()
                    .find(|p| p.after == segment && !p.is_buoy())
                {
                    Some(p) => format!("{} on the seabed", p.name),
                    None => format!("clump below segment {segment} on the seabed"),
                }
            }
        }
    }

    pub(crate) fn elasticity(&self) -> Elasticity<'_> {
        match self.stretch {
            StretchModel::Exact => Elasticity::Exact,
            StretchModel::Paper => Elasticity::Paper(&self.reference_tensions),
        }
    }

    /// Solves for the fairlead forces when the fairlead is `span` (m) from the anchor
    /// horizontally and `height` (m) above the seabed; allocation-free.
    ///
    /// `guess` (a neighbouring solution) speeds the solve up; without one, or if the warm
    /// start fails, a cold guess from an equivalent uniform inextensible line is used. A
    /// non-finite or non-positive guess is ignored.
    pub fn equilibrium(
        &self,
        span: f64,
        height: f64,
        guess: Option<LineGuess>,
    ) -> Result<Equilibrium, MooringError> {
        check_geometry(span, height)?;
        let warm = guess.filter(|g| {
            g.horizontal_force.is_finite()
                && g.vertical_force.is_finite()
                && g.horizontal_force > 0.0
                && g.vertical_force > self.buoy_floor
        });
        let cold = || {
            let (H, V) = self.cold_guess(span, height);
            self.newton(span, height, H, V)
        };
        let equilibrium = match warm {
            Some(g) => match self.newton(span, height, g.horizontal_force, g.vertical_force) {
                Err(MooringError::NotConverged { .. }) => cold(),
                other => other,
            },
            None => cold(),
        }?;
        let e = &equilibrium;
        self.check_tensions(e.span, e.height, e.horizontal_force, e.vertical_force)?;
        Ok(equilibrium)
    }

    /// [`Line::equilibrium`] plus the line's full description.
    pub fn solve(
        &self,
        span: f64,
        height: f64,
        guess: Option<LineGuess>,
    ) -> Result<LineSolution, MooringError> {
        let equilibrium = self.equilibrium(span, height, guess)?;
        Ok(self.solution(&equilibrium))
    }

    /// The full description of a solved state.
    #[must_use]
    pub fn solution(&self, equilibrium: &Equilibrium) -> LineSolution {
        let H = equilibrium.horizontal_force;
        let V = equilibrium.vertical_force;
        let mut grounded_length = 0.0;
        let mut suspended_lengths = Vec::with_capacity(self.segments.len());
        let mut segment_tensions = Vec::with_capacity(self.segments.len());
        let mut seabed_point_loads = vec![0.0; self.points.len()];
        let loads = segment_loads(&self.segments, &self.point_loads, V);
        for (index, (segment, load)) in self.segments.iter().zip(loads).enumerate() {
            grounded_length += segment.length - load.suspended;
            suspended_lengths.push(load.suspended);
            segment_tensions.push([H.hypot(load.top), H.hypot(load.bottom)]);
            // What the seabed carries of the clumps at this segment's bottom.
            let carried = match load.contact {
                Contact::OnClump => Some(load.bottom),
                Contact::Touchdown | Contact::Grounded => Some(0.0),
                Contact::Suspended => None,
            };
            if let Some(lifted) = carried {
                let mut lifted = lifted;
                for (point, share) in self.points.iter().zip(&mut seabed_point_loads) {
                    if point.after == index && !point.is_buoy() {
                        let held = lifted.min(point.weight);
                        *share = point.weight - held;
                        lifted -= held;
                    }
                }
            }
        }
        let anchor_vertical_force = self.anchor_vertical_force(equilibrium);
        LineSolution {
            span: equilibrium.span,
            height: equilibrium.height,
            horizontal_force: H,
            vertical_force: V,
            anchor_horizontal_force: H,
            anchor_vertical_force,
            fairlead_tension: H.hypot(V),
            anchor_tension: self.anchor_tension(equilibrium),
            regime: equilibrium.regime,
            regime_name: self.regime_name(equilibrium.regime),
            touchdown_segment: equilibrium.regime.touchdown_segment(),
            grounded_length,
            seabed_point_loads,
            suspended_lengths,
            segment_tensions,
            stiffness: equilibrium.stiffness,
            iterations: equilibrium.iterations,
            residual: equilibrium.residual,
        }
    }

    /// Points `(horizontal distance from the anchor, height above the seabed)` (m) along the
    /// solved line from the anchor to the fairlead, `points_per_segment` (at least 2) per
    /// segment plus the touchdown point, the grounded part included.
    #[must_use]
    pub fn profile(&self, solution: &LineSolution, points_per_segment: usize) -> Vec<(f64, f64)> {
        let n = points_per_segment.max(2);
        let H = solution.horizontal_force;
        let loads: Vec<_> =
            segment_loads(&self.segments, &self.point_loads, solution.vertical_force).collect();
        let mut points = vec![(0.0, 0.0)];
        let (mut x0, mut z0) = (0.0, 0.0);
        for (index, (segment, load)) in self.segments.iter().zip(&loads).enumerate().rev() {
            let shape = SegmentShape::new(self, index, load, H);
            let grounded = segment.length - load.suspended;
            let mut coordinates: Vec<f64> = (1..n)
                .map(|k| segment.length * k as f64 / (n - 1) as f64)
                .collect();
            if grounded > 0.0 && grounded < segment.length {
                coordinates.push(grounded);
                coordinates.sort_by(f64::total_cmp);
            }
            for m in coordinates {
                let (dx, dz) = shape.point(m, grounded);
                points.push((x0 + dx, z0 + dz));
            }
            let (dx, dz) = shape.point(segment.length, grounded);
            x0 += dx;
            z0 += dz;
        }
        points
    }

    /// `Overstretched` or `TensionLimit` for the first segment whose top tension exceeds its
    /// strain limit or its maximum tension under the fairlead forces `H`, `V` (N) of a
    /// solution at `(span, height)` (m, named in the error).
    // Inlined for the common case, where every tension is within the smallest limit.
    #[inline]
    pub(crate) fn check_tensions(
        &self,
        span: f64,
        height: f64,
        H: f64,
        V: f64,
    ) -> Result<(), MooringError> {
        // Without buoys every segment's top tension is at most the fairlead's,
        // sqrt(H^2 + max(V, 0)^2) (the vertical force only falls down the line): within the
        // smallest limit, all pass.
        let top = V.max(0.0);
        if self.floor_buoy.is_none() && H * H + top * top <= self.tension_bound * self.tension_bound
        {
            return Ok(());
        }
        self.check_segment_tensions(span, height, H, V)
    }

    /// [`Line::check_tensions`] segment by segment.
    #[cold]
    #[inline(never)]
    fn check_segment_tensions(
        &self,
        span: f64,
        height: f64,
        H: f64,
        V: f64,
    ) -> Result<(), MooringError> {
        let loads = segment_loads(&self.segments, &self.point_loads, V);
        for (segment, load) in self.segments.iter().zip(loads) {
            // A segment's largest tension is at its top; compare squares to skip the sqrt.
            let squared = H * H + load.top * load.top;
            let elastic = self.strain_limit * segment.axial_stiffness;
            if squared > elastic * elastic {
                return Err(MooringError::Overstretched {
                    segment: segment.name.clone(),
                    tension: squared.sqrt(),
                    limit: elastic,
                    span,
                    height,
                });
            }
            if let Some(limit) = segment.maximum_tension
                && squared > limit * limit
            {
                return Err(MooringError::TensionLimit {
                    segment: segment.name.clone(),
                    tension: squared.sqrt(),
                    limit,
                    span,
                    height,
                });
            }
        }
        Ok(())
    }

    /// Damped Newton on `r(H, V) = (x - span, z - height) = 0` with the analytic Jacobian.
    ///
    /// For the exact elastic line `r` is the gradient of the convex function
    /// `Phi(H, V) = Pi*(H, V) - H span - V height` (`Pi*` the complementary energy), so the
    /// Newton step is a descent direction of `Phi` and a backtracking line search on it
    /// converges from any positive start; for the paper's stretch, which has no such
    /// potential, the merit is `|r|^2 / 2`. Each step keeps H within a factor 10 of its current
    /// value and V's distance to its floor (0, or the weight above the deepest-reaching buoy)
    /// within a factor 10 of the current one, so both stay in the closure's domain; H driven to
    /// its floor means a slack line, V driven to the buoys' floor a buoy that cannot hang.
    fn newton(
        &self,
        span: f64,
        height: f64,
        mut H: f64,
        mut V: f64,
    ) -> Result<Equilibrium, MooringError> {
        let elasticity = self.elasticity();
        let exact = matches!(elasticity, Elasticity::Exact);
        let scale = span + height + self.total_length;
        let tolerance = RESIDUAL_TOLERANCE * scale;
        let floor = SLACK_FORCE_FRACTION * self.total_weight;
        H = H.max(floor);
        let buoy_floor = self.buoy_floor;
        if V <= buoy_floor {
            // Half the weight below the buoy off the floor: inside the closure's domain.
            V = buoy_floor + 0.5 * (self.total_weight - buoy_floor).abs().max(floor);
        }
        let evaluate = |H: f64, V: f64| {
            let c = closure(&self.segments, &self.point_loads, elasticity, H, V);
            let r = Vector2::new(c.x - span, c.z - height);
            let merit = if exact {
                c.potential - H * span - V * height
            } else {
                0.5 * r.norm_squared()
            };
            (c, r, merit)
        };
        let (mut c, mut r, mut merit) = evaluate(H, V);
        let mut iterations = 0;
        let mut stalled = false;
        let not_converged = |iterations, residual| MooringError::NotConverged {
            iterations,
            residual,
            span,
            height,
        };
        loop {
            let residual = r.amax();
            if !(residual.is_finite() && merit.is_finite()) {
                return Err(not_converged(iterations, residual));
            }
            if residual <= tolerance || (stalled && residual <= RESIDUAL_FLOOR_TOLERANCE * scale) {
                let stiffness = c
                    .jacobian
                    .try_inverse()
                    .filter(|k| k.iter().all(|v| v.is_finite()))
                    .ok_or_else(|| not_converged(iterations, residual))?;
                return Ok(Equilibrium {
                    span,
                    height,
                    horizontal_force: H,
                    vertical_force: V,
                    stiffness,
                    regime: c.regime,
                    iterations,
                    residual,
                });
            }
            if iterations == MAXIMUM_ITERATIONS {
                return Err(not_converged(iterations, residual));
            }
            iterations += 1;
            let step = match c.jacobian.try_inverse() {
                Some(inverse) => -(inverse * r),
                None => return Err(not_converged(iterations, residual)),
            };
            if step.x < 0.0 && H <= floor * (1.0 + 1e-12) {
                return Err(MooringError::Slack {
                    span,
                    height,
                    horizontal_force: H,
                });
            }
            if let Some(buoy) = self.floor_buoy
                && step.y < 0.0
                && V - buoy_floor <= 1e-9 * buoy_floor
            {
                let point = &self.points[buoy];
                return Err(MooringError::BuoyNotSuspended {
                    point: point.name.clone(),
                    net_buoyancy: -point.weight,
                    weight_above: buoy_floor,
                    span,
                    height,
                });
            }
            let mut t = 1.0_f64;
            // H within a factor 10 of itself and of its floor; V's distance to its floor
            // (above which the closure is defined) within a factor 10 of the current one.
            let lower = [(0.1 * H).max(floor), buoy_floor + 0.1 * (V - buoy_floor)];
            for ((value, change), lower) in [(H, step.x), (V, step.y)].into_iter().zip(lower) {
                if value + change < lower {
                    t = t.min((value - lower) / -change);
                }
                if value + change > 10.0 * value {
                    t = t.min(9.0 * value / change);
                }
            }
            let slope = if exact {
                r.dot(&step)
            } else {
                -r.norm_squared()
            };
            // Near the solution Phi changes by less than its rounding error; there a decrease
            // of the residual decides.
            let noise = if exact {
                1e-12 * (c.potential.abs() + (H * span).abs() + (V * height).abs())
            } else {
                0.0
            };
            let mut accepted = false;
            for _ in 0..MAXIMUM_HALVINGS {
                let (Hn, Vn) = (H + t * step.x, V + t * step.y);
                let (cn, rn, mn) = evaluate(Hn, Vn);
                let finite = mn.is_finite() && rn.amax().is_finite();
                if finite
                    && (mn <= merit + 1e-4 * t * slope
                        || (mn - merit <= noise && rn.norm() < r.norm()))
                {
                    (H, V, c, r, merit) = (Hn, Vn, cn, rn, mn);
                    accepted = true;
                    break;
                }
                t *= 0.5;
            }
            if !accepted {
                if r.amax() <= RESIDUAL_FLOOR_TOLERANCE * scale {
                    stalled = true;
                    continue;
                }
                return Err(not_converged(iterations, r.amax()));
            }
        }
    }

    /// A cold-start guess from a uniform inextensible line of the same length `L` and weight
    /// `W` (w = W / L): the touchdown catenary if it can span the distance, else the classic
    /// suspended-catenary estimate (Peyrot & Goulois, as in FAST / MoorPy), else a taut
    /// straight elastic line.
    fn cold_guess(&self, span: f64, height: f64) -> (f64, f64) {
        let L = self.total_length;
        let W = self.total_weight;
        let w = W / L;
        let z = height;
        let chord = span.hypot(z);
        if L <= chord {
            let compliance: f64 = self
                .segments
                .iter()
                .map(|s| s.length / s.axial_stiffness)
                .sum();
            let tension = (chord / L - 1.0).max(1e-4) / compliance * L + 0.5 * W;
            return (tension * span / chord, tension * z / chord + 0.5 * W);
        }
        if L > z {
            // Uniform line touching down: hanging length s = sqrt(z^2 + 2 z a) with a = H / w,
            // reach(a) = (L - s) + a asinh(s / a), increasing from L - z (a -> 0).
            let a_max = (L * L - z * z) / (2.0 * z);
            let reach = |a: f64| {
                let s = z.mul_add(z, 2.0 * z * a).sqrt();
                L - s + a * (s / a).asinh()
            };
            let f_max = reach(a_max) - span;
            if f_max >= 0.0 {
                let a_min = 1e-9 * a_max;
                let f_min = reach(a_min) - span;
                if f_min >= 0.0 {
                    // The line is (nearly) slack: start almost vertical.
                    return (w * a_min, w * z);
                }
                let reach = |a: f64| reach(a) - span;
                let a = bracketed_root(reach, (a_min, f_min), (a_max, f_max), 0.0, 1e-6 * L, 60);
                return (w * a, w * z.mul_add(z, 2.0 * z * a).sqrt());
            }
        }
        let lambda = if span > 1e-6 * L {
            (3.0 * ((L * L - z * z) / (span * span) - 1.0))
                .max(0.0)
                .sqrt()
                .max(0.2)
        } else {
            1e6
        };
        (
            (0.5 * w * span / lambda).max(1e-6 * W),
            0.5 * w * (z / lambda.tanh() + L),
        )
    }
}

/// Shape of one solved segment, for [`Line::profile`].
struct SegmentShape {
    H: f64,
    w: f64,
    EA: f64,
    /// Vertical force at the bottom of the hanging part (N).
    bottom: f64,
    /// Uniform stretch factor (paper model), 1 for the exact model.
    lambda: f64,
    exact: bool,
}

impl SegmentShape {
    fn new(line: &Line, index: usize, load: &SegmentLoad, H: f64) -> Self {
        let segment = &line.segments[index];
        let EA = segment.axial_stiffness;
        let (exact, lambda) = match line.elasticity() {
            Elasticity::Exact => (true, 1.0),
            Elasticity::Rigid => (false, 1.0),
            Elasticity::Paper(reference) => {
                let mean = 0.5 * (H.hypot(load.top) + H.hypot(load.bottom));
                (false, 1.0 + (mean - reference[index]) / EA)
            }
        };
        let bottom = if matches!(load.contact, Contact::Suspended | Contact::OnClump) {
            load.bottom
        } else {
            0.0
        };
        Self {
            H,
            w: segment.weight_per_length,
            EA,
            bottom,
            lambda,
            exact,
        }
    }

    /// Position of the material point at unstretched distance `m` from the segment's bottom
    /// end, relative to that end (m); the first `grounded` metres lie on the seabed.
    fn point(&self, m: f64, grounded: f64) -> (f64, f64) {
        let (H, w, EA) = (self.H, self.w, self.EA);
        let on_seabed = m.min(grounded);
        let sigma = (m - grounded).max(0.0);
        if self.exact {
            let (ab, v) = (self.bottom / H, self.bottom + w * sigma);
            let av = v / H;
            let x = on_seabed * (1.0 + H / EA) + H / w * (av.asinh() - ab.asinh()) + H * sigma / EA;
            let z = H / w * (av.hypot(1.0) - ab.hypot(1.0))
                + (self.bottom * sigma + 0.5 * w * sigma * sigma) / EA;
            (x, z)
        } else {
            let (ab, av) = (self.bottom / H, (self.bottom + w * sigma) / H);
            let x = on_seabed + H / w * (av.asinh() - ab.asinh());
            let z = H / w * (av.hypot(1.0) - ab.hypot(1.0));
            (self.lambda * x, self.lambda * z)
        }
    }
}

fn check_geometry(span: f64, height: f64) -> Result<(), MooringError> {
    if !span.is_finite() || span < 0.0 {
        return Err(MooringError::InvalidInput {
            field: "span",
            value: span,
            reason: "must be finite and non-negative",
        });
    }
    if !height.is_finite() {
        return Err(MooringError::InvalidInput {
            field: "height",
            value: height,
            reason: "must be finite",
        });
    }
    if height <= 0.0 {
        return Err(MooringError::FairleadBelowSeabed { height });
    }
    Ok(())
}

#[cfg(test)]
mod tests;
