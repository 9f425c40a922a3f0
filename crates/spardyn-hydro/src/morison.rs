//! Wave loads on the moving hull: Morison strips, Froude-Krylov pressure on the keel and on
//! horizontal-facing areas, integrated up to the instantaneous free surface (docs/model.md
//! section 7, paper eqs. 29-31).
//!
//! The loads per metre are integrated along the wetted axis by the composite Simpson rule:
//! every call of [`MorisonModel::loads`] places its nodes on the displaced axis, each node the
//! strip of its quadrature weight `dl` ([`Hull::nodes`]). For a strip of length `dl`,
//! diameter `D`, area `A = pi D^2 / 4`, node `r = (0, 0, zeta - zeta_G)` in body axes, with
//! `e` the displaced axis, `(.)_n = (.) - e (e . (.))` the part normal to it, `u`, `du/dt`, `p`
//! the (ramped, stretched) fluid velocity, acceleration and dynamic pressure at the strip and
//! `v_s = J(r) v` the strip's velocity:
//!
//! ```text
//! f = Cm rho A (du/dt)_n dl                               inertia: Froude-Krylov + diffraction
//!   + 0.5 rho Cd D |(u - v_s)_n| (u - v_s)_n dl            drag on the relative velocity
//!   + p dA e                                               axial pressure on a taper
//! ```
//!
//! and the axial point loads, all along `e` on the axis:
//!
//! ```text
//! keel:   (p A_keel + m_keel e . du/dt) e          m_keel = rho D_keel^3 / 6 (keel disc)
//! step:   p (A_above - A_below) e                  (an upward-facing annulus pushes down)
//! top:    -p A_top e                               only when the surface is above the top
//! ```
//!
//! The generalized force is `Q = sum J(r)^T f` ([`spardyn_body::Kinematics`]). Every point lies
//! on the axis, `r = lambda e_z` in body axes, so `J(r)^T f = [f; lambda (dR/d angle_k e_z) . f]`
//! and `Q` needs only `sum f` and `sum lambda f`: no 3x6 Jacobian per strip. The projection
//! normal to the axis is the same for every strip, so it is applied once to the sums.
//!
//! The structure's own added-mass reaction `-(Cm - 1) rho A (d2x/dt2)_n` is not here: it is the
//! constant added-mass matrix of [`crate::added_mass`].
//!
//! # Wetted length and stretching
//! The wetted part of the axis runs from the keel to where the displaced axis crosses the
//! ramped surface `eta(x, y, t)` (a secant iteration along the axis, converged to 1e-6 m).
//! Each section's wetted part, from its lower end to its top or the crossing, carries its own
//! composite Simpson rule on the section's share of `strip_count` intervals (even, at least
//! two): the nodes are evenly spaced from the section's end to the crossing and move with it,
//! so the loads vary smoothly as the surface rises and falls, and the last node sits on the
//! surface. **Choice**: Simpson's rule (fourth order) rather than midpoint strips (second
//! order); for the paper's spar at rest the surge and pitch loads of 20 intervals are within
//! 2e-5 and 8e-5 of the closed form, against 8e-4 and 1.6e-3 for 40 midpoint strips (the
//! paper's cases use 22, the smallest count tried that keeps every paper-A statistic within
//! 0.1 % of the converged integral). With `eta_c` the elevation at that crossing and `h` the
//! water depth, a wetted point at height `z` takes the linear kinematics at `z'`:
//!
//! - [`Stretching::Wheeler`]: `z' = (z - eta_c) h / (h + eta_c)`, so `z = eta_c` maps to the
//!   still water level and the seabed to itself;
//! - [`Stretching::Extrapolation`]: `z' = min(z, 0)`, the `z = 0` values held above it;
//! - [`Stretching::None`]: `z' = z`, integrated only up to the still water level `z = 0`.
//!
//! **Choice:** the Wheeler elevation is the column's `eta_c`, not the elevation above each
//! point. For an upright hull they are the same. A tilted hull's strip at depth `d` lies
//! `d tilt` downwave, where the elevation differs by up to `a k d tilt`; for the paper's spar
//! pitched 0.04 rad the surge force differs by up to 0.3 % (a test checks the bound), well
//! within the Morison model's accuracy. In exchange the stretched nodes stay evenly spaced,
//! which the waves exploit ([`WaveField::sample_line`]: geometric sequences along the line
//! instead of an `exp` and a `sin_cos` per component and node).
//!
//! # Heave
//! **Choice** (the paper is silent, docs/model.md section 7.2): the vertical load is the dynamic
//! (Froude-Krylov) pressure on the keel face and on every horizontal-facing area (steps,
//! tapers, a submerged top), plus the keel disc's inertia term `m_keel e . du/dt` with the
//! keel-disc added mass `rho D_keel^3 / 6` (the diffraction force matching
//! [`HeaveAddedMass::KeelDisk`]; kept for [`HeaveAddedMass::Lateral`], which only changes the
//! mass matrix, and dropped for [`HeaveAddedMass::None`]). These act at the keel point along the
//! axis, through `J^T`: on a tilted hull they give a surge component. There is no axial drag,
//! and the pressure's variation across the keel face (a moment of order `rho |du/dt| I_keel`,
//! about 1e-4 of the strips' pitch moment for the paper's spar) is neglected.

use std::cell::RefCell;

use nalgebra::{Vector3, Vector6};
use spardyn_body::Kinematics;
use spardyn_isa::{LANE_OFFSETS, LANES, Lanes, MulAdd, lane_total, multiversion};

use crate::error::HydroError;
use crate::fluid::Fluid;
use crate::geometry::{Hull, Section, Simpson, circle_area, section_intervals};
use crate::mass::{HeaveAddedMass, keel_disk_added_mass};
use crate::waves::{LineKinematics, Pressure, WaveField};

/// How the linear wave kinematics are carried up to the instantaneous free surface.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Stretching {
    /// Wheeler stretching to the instantaneous surface (module docs). The default.
    #[default]
    Wheeler,
    /// Linear theory as is: integrate only up to the still water level `z = 0`.
    None,
    /// Up to the instantaneous surface, with the `z = 0` kinematics held above `z = 0`.
    Extrapolation,
}

impl Stretching {
    /// Height `z'` (m) at which the linear kinematics are evaluated for a wetted point at height
    /// `z` (m), under the surface elevation `eta` (m), in water `water_depth` (m) deep.
    #[must_use]
    pub fn evaluation_height(self, z: f64, eta: f64, water_depth: f64) -> f64 {
        StretchMap::new(self, eta, water_depth).apply(z)
    }
}

/// The stretching as the affine map `z -> scale z + offset`, optionally capped at `z = 0`.
#[derive(Clone, Copy, Debug)]
struct StretchMap {
    scale: f64,
    offset: f64,
    cap_at_still_water: bool,
}

impl StretchMap {
    fn new(stretching: Stretching, eta: f64, water_depth: f64) -> Self {
        let identity = |cap_at_still_water| Self {
            scale: 1.0,
            offset: 0.0,
            cap_at_still_water,
        };
        match stretching {
            Stretching::Wheeler => {
                // A trough at the seabed would leave no water: keep the map finite regardless.
                let scale = water_depth / (water_depth + eta).max(1e-6 * water_depth);
                Self {
                    scale,
                    offset: -eta * scale,
                    cap_at_still_water: false,
                }
            }
            Stretching::None => identity(false),
            Stretching::Extrapolation => identity(true),
        }
    }

    fn apply(&self, z: f64) -> f64 {
        let z = self.scale * z + self.offset;
        if self.cap_at_still_water {
            z.min(0.0)
        } else {
            z
        }
    }
}

/// The largest `strip_count` a [`MorisonModel`] takes (the case files' bound): 2e-3 of the
/// paper's draft per interval is far past convergence, and a runaway count would exhaust
/// memory rather than fail.
pub const MAXIMUM_STRIPS: usize = 10_000;

/// Options of the Morison model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MorisonOptions {
    /// Simpson intervals, shared among the sections in proportion to their lengths (at least
    /// one each, each share rounded up to an even number); each section spends its share on
    /// its wetted part. The name is the case file's key.
    pub strip_count: usize,
    /// How the kinematics reach the instantaneous surface.
    pub stretching: Stretching,
    /// The heave added-mass model; it sets the keel disc's inertia term (module docs).
    pub heave_added_mass: HeaveAddedMass,
}

impl Default for MorisonOptions {
    /// 22 intervals, Wheeler stretching, keel-disc heave added mass.
    fn default() -> Self {
        Self {
            strip_count: 22,
            stretching: Stretching::Wheeler,
            heave_added_mass: HeaveAddedMass::KeelDisk,
        }
    }
}

/// One hull section as the Morison model integrates it: its wetted part, from its lower end
/// `bottom` to `min(top, waterline)`, by the composite Simpson rule on `intervals` intervals.
#[derive(Clone, Debug, PartialEq)]
struct SectionNodes {
    section: Section,
    /// Heights of the section's ends above the keel (m).
    bottom: f64,
    top: f64,
    /// Even, at least 2.
    intervals: usize,
    /// The rule's weights per unit spacing, `(1, 4, 2, ..., 2, 4, 1) / 3`, then zeros up to a
    /// whole number of blocks of [`LANES`]: the padding nodes carry no load.
    unit_weights: Vec<f64>,
    /// `dD/dzeta` (zero for a cylinder).
    taper: f64,
    /// `Cm rho pi / 4` (kg/m^3): times `D^2`, the inertia per metre.
    inertia_per_square_diameter: f64,
    /// `0.5 rho Cd` (kg/m^3): times `D`, the drag constant per metre.
    drag_per_diameter: f64,
    /// `rho pi dD/dzeta / 2` (kg/m^3): times `D`, `rho dA/dzeta`, the axial pressure area per
    /// metre of a taper.
    pressure_area_per_diameter: f64,
    /// `rho (A_bottom - A_below)` of the step at the section's lower end (zero for the keel
    /// section, whose face is the keel).
    step_pressure_area: f64,
}

impl SectionNodes {
    /// Whether the diameter varies along the section: only then do its nodes carry an axial
    /// pressure.
    fn tapered(&self) -> bool {
        self.section.bottom_diameter != self.section.top_diameter
    }

    /// The rule over the section's part below `wetted` (m above the keel).
    fn rule(&self, wetted: f64) -> Simpson {
        Simpson::new(self.bottom, wetted.min(self.top), self.intervals)
    }

    /// The nodes of `rule` with their levers from the CG `cg` (m above the keel).
    fn placed(&self, rule: &Simpson, cg: f64) -> SectionRule<'_> {
        SectionRule {
            section: self,
            first_lever: rule.lower - cg,
            spacing: rule.spacing,
        }
    }
}

/// A section's nodes at one evaluation: node `j` at `lever = first_lever + j spacing` stands
/// for the strip of its quadrature weight `w = spacing w_j` (`w_j` the unit weights) and
/// diameter `D = D_bottom + taper j spacing` ([`SectionRule::strip`]).
struct SectionRule<'a> {
    section: &'a SectionNodes,
    first_lever: f64,
    spacing: f64,
}

impl SectionRule<'_> {
    /// `[lever, w Cm rho A, w 0.5 rho Cd D, w rho dA/dzeta]` of the node of index `j` and unit
    /// weight `unit_weight` (zero for the padding: no load).
    #[inline(always)]
    fn strip<M: MulAdd>(&self, j: f64, unit_weight: f64) -> [f64; 4] {
        let nodes = self.section;
        let along = self.spacing * j;
        let weight = self.spacing * unit_weight;
        let diameter = M::mul_add(nodes.taper, along, nodes.section.bottom_diameter);
        [
            self.first_lever + along,
            weight * nodes.inertia_per_square_diameter * diameter * diameter,
            weight * nodes.drag_per_diameter * diameter,
            weight * nodes.pressure_area_per_diameter * diameter,
        ]
    }
}

/// Points per sampling of the wave along a line: a section's nodes are sampled in chunks of
/// at most this many (one chunk for the paper's spar).
const CHUNK: usize = LineKinematics::POINTS;

thread_local! {
    /// The (unramped) wave kinematics at up to [`CHUNK`] nodes, kept per thread rather than
    /// zeroed per call of [`MorisonModel::loads`].
    static SAMPLES: RefCell<LineKinematics> = const { RefCell::new(LineKinematics::ZERO) };
}

/// Where the displaced hull axis meets the free surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waterline {
    /// Height of the crossing above the keel along the axis (m), clamped to the hull: 0 when
    /// the keel is out of the water, the hull height when the top is under it.
    pub height_above_keel: f64,
    /// Surface elevation at the crossing (m), ramp included.
    pub elevation: f64,
}

/// The pose seen along the hull axis: positions and velocities of axis points.
struct AxisFrame {
    /// The displaced axis.
    line: Axis,
    /// `dR/d angle_k e_z`: `J(lambda e_z)^T f` has the rotation rows `lambda lever_k . f`.
    lever_directions: [Vector3<f64>; 3],
    /// Velocity of the CG (m/s).
    velocity: Vector3<f64>,
    /// `sum_k v_{3+k} dR/d angle_k e_z` (1/s): an axis point at `lambda` moves at
    /// `velocity + lambda spin`.
    spin: Vector3<f64>,
}

impl AxisFrame {
    fn new(cg_elevation: f64, x: &Vector6<f64>, v: &Vector6<f64>, kinematics: &Kinematics) -> Self {
        let lever_directions = kinematics.dR.map(|dR| dR.column(2).into_owned());
        Self {
            line: Axis::new(cg_elevation, x, kinematics.R.column(2).into_owned()),
            lever_directions,
            velocity: Vector3::new(v[0], v[1], v[2]),
            spin: lever_directions[0] * v[3]
                + lever_directions[1] * v[4]
                + lever_directions[2] * v[5],
        }
    }
}

/// The displaced hull axis as a line: the CG's position and the direction `R e_z`.
#[derive(Clone, Copy)]
struct Axis {
    /// Displaced position of the CG (m).
    origin: Vector3<f64>,
    /// `R e_z`.
    direction: Vector3<f64>,
}

impl Axis {
    /// The axis of the pose `x` with direction `R e_z`, the CG at `z = cg_elevation` (m) at
    /// rest.
    fn new(cg_elevation: f64, x: &Vector6<f64>, direction: Vector3<f64>) -> Self {
        Self {
            origin: Vector3::new(x[0], x[1], cg_elevation + x[2]),
            direction,
        }
    }

    /// The point `lever` (m) above the CG along the axis.
    fn point(&self, lever: f64) -> Vector3<f64> {
        self.origin + self.direction * lever
    }
}

/// Running sums of the loads on axis points, `sum f` and `sum lambda f`, kept in two parts: the
/// transverse loads before their projection normal to the axis (the projection is the same for
/// every point of the straight axis, so it is applied once, in [`Resultant::generalized`]) and
/// the axial loads as scalars along it. The wave terms are multiplied by `ramp` here.
struct Resultant {
    ramp: f64,
    transverse: Vector3<f64>,
    transverse_lever: Vector3<f64>,
    axial: f64,
    axial_lever: f64,
}

impl Resultant {
    fn new(ramp: f64) -> Self {
        Self {
            ramp,
            transverse: Vector3::zeros(),
            transverse_lever: Vector3::zeros(),
            axial: 0.0,
            axial_lever: 0.0,
        }
    }

    /// An axial force `force` (N, along the axis) at `lever` (m above the CG).
    #[inline]
    fn add_axial(&mut self, lever: f64, force: f64) {
        self.axial += force;
        self.axial_lever += force * lever;
    }

    /// The Morison loads of the nodes of `rule` from index `first` (their `unit_weights`,
    /// whole blocks with the padding) in the (unramped) fluid states `samples`, and the axial
    /// pressures on their tapers if `TAPERED` (the pressures are read only then), by
    /// [`strip_sums`].
    #[inline]
    fn add_strips<const TAPERED: bool>(
        &mut self,
        frame: &AxisFrame,
        rule: &SectionRule<'_>,
        first: usize,
        unit_weights: &[f64],
        samples: &LineKinematics,
    ) {
        let motion = StripMotion {
            ramp: self.ramp,
            axis: frame.line.direction.into(),
            velocity: frame.velocity.into(),
            spin: frame.spin.into(),
        };
        let [sum, moment] = strip_sums::<TAPERED>(&motion, rule, first, unit_weights, samples);
        self.transverse += Vector3::new(sum[0], sum[1], sum[2]);
        self.transverse_lever += Vector3::new(moment[0], moment[1], moment[2]);
        self.axial += sum[3];
        self.axial_lever += moment[3];
    }

    fn generalized(&self, frame: &AxisFrame) -> Vector6<f64> {
        let axis = &frame.line.direction;
        let normal = |v: &Vector3<f64>| v - axis * v.dot(axis);
        let force = normal(&self.transverse) + axis * self.axial;
        let lever_force = normal(&self.transverse_lever) + axis * self.axial_lever;
        let [roll, pitch, yaw] = frame.lever_directions.map(|d| d.dot(&lever_force));
        Vector6::new(force.x, force.y, force.z, roll, pitch, yaw)
    }
}

/// What the strip loads need of the pose: the ramp, the axis `e`, the CG's velocity `v` and
/// the axis's spin `w` (a strip at `lambda` moves at `v + lambda w`).
struct StripMotion {
    ramp: f64,
    axis: [f64; 3],
    velocity: [f64; 3],
    spin: [f64; 3],
}

/// The loads `[f_x, f_y, f_z, axial]` of a strip `[lever, inertia, drag, pressure_area]` in
/// the fluid velocity `u`, acceleration `a` and pressure `p` ([`strip_sums`]).
#[inline(always)]
fn strip_load<M: MulAdd, const TAPERED: bool>(
    motion: &StripMotion,
    u: [f64; 3],
    a: [f64; 3],
    p: f64,
    [lever, inertia, drag, pressure_area]: [f64; 4],
) -> [f64; 4] {
    let StripMotion {
        ramp,
        axis: e,
        velocity: v,
        spin: w,
    } = *motion;
    // No closures (`multiversion!`).
    let r = [
        M::mul_add(u[0], ramp, -M::mul_add(w[0], lever, v[0])),
        M::mul_add(u[1], ramp, -M::mul_add(w[1], lever, v[1])),
        M::mul_add(u[2], ramp, -M::mul_add(w[2], lever, v[2])),
    ];
    let along = M::mul_add(r[0], e[0], M::mul_add(r[1], e[1], r[2] * e[2]));
    let square = M::mul_add(r[0], r[0], M::mul_add(r[1], r[1], r[2] * r[2]));
    let speed = M::mul_add(-along, along, square).max(0.0).sqrt();
    let (mass, drag) = (ramp * inertia, drag * speed);
    [
        M::mul_add(a[0], mass, r[0] * drag),
        M::mul_add(a[1], mass, r[1] * drag),
        M::mul_add(a[2], mass, r[2] * drag),
        if TAPERED {
            ramp * pressure_area * p
        } else {
            0.0
        },
    ]
}

/// The block of `slice` from `first`.
#[inline(always)]
fn block(slice: &[f64], first: usize) -> &Lanes {
    slice[first..first + LANES]
        .try_into()
        .expect("a block is LANES long")
}

/// Adds the loads `f` of a strip at `lever` to lane `l` of `sums` and `moments`.
#[inline(always)]
fn accumulate<M: MulAdd, const TAPERED: bool>(
    sums: &mut [Lanes; 4],
    moments: &mut [Lanes; 4],
    l: usize,
    f: [f64; 4],
    lever: f64,
) {
    for q in 0..if TAPERED { 4 } else { 3 } {
        sums[q][l] += f[q];
        moments[q][l] = M::mul_add(f[q], lever, moments[q][l]);
    }
}

multiversion! {
    /// `[sum f, sum lambda f]` of the loads `f = [f_x, f_y, f_z, axial]` of the strips
    /// `[lambda, inertia, drag, pressure_area]` of the nodes of `rule` ([`SectionRule::strip`])
    /// from index `first_node`, of unit weights `unit_weights`, in the (unramped) fluid states
    /// `samples`, the axial ones (pressure on a taper) only if `TAPERED`, zero otherwise:
    ///
    /// ```text
    /// r = ramp u - (v + lambda w)                     relative velocity
    /// |r_n| = sqrt(|r|^2 - (r . e)^2)
    /// f = ramp inertia du/dt + drag |r_n| r           before the projection normal to e
    /// axial = ramp pressure_area p
    /// ```
    ///
    /// The projection normal to the axis is the same for every strip: the caller applies it
    /// once to the sums (the cancellation for a nearly axial flow costs at most
    /// `sqrt(eps) |u|^2` of a drag that is then negligible). The nodes come in whole blocks
    /// of [`LANES`] (padded with zero weights and finite samples, which add zero); node `i`
    /// adds to lane `i mod LANES` of the sums in every build, which then add the lanes alike.
    fn strip_sums<M, const TAPERED: bool>(
        motion: &StripMotion,
        rule: &SectionRule<'_>,
        first_node: usize,
        unit_weights: &[f64],
        samples: &LineKinematics,
    ) -> [[f64; 4]; 2] {
        let count = unit_weights.len();
        debug_assert!(count.is_multiple_of(LANES), "strips in whole blocks");
        let mut sums = [[0.0; LANES]; 4];
        let mut moments = [[0.0; LANES]; 4];
        let ([ux, uy, uz], [ax, ay, az], p) = (
            &samples.velocity,
            &samples.acceleration,
            &samples.dynamic_pressure,
        );
        // Blocks from arrays of LANES, so that the lanes are computed side by side.
        for first in (0..count).step_by(LANES) {
            let [ux, uy, uz, ax, ay, az, p] = [ux, uy, uz, ax, ay, az, p].map(|c| block(c, first));
            let (block_node, w) = ((first_node + first) as f64, block(unit_weights, first));
            for l in 0..LANES {
                let strip = rule.strip::<M>(block_node + LANE_OFFSETS[l], w[l]);
                let f = strip_load::<M, TAPERED>(
                    motion,
                    [ux[l], uy[l], uz[l]],
                    [ax[l], ay[l], az[l]],
                    p[l],
                    strip,
                );
                accumulate::<M, TAPERED>(&mut sums, &mut moments, l, f, strip[0]);
            }
        }
        // Without a closure either (`multiversion!`).
        let mut total = [[0.0; 4]; 2];
        for q in 0..4 {
            total[0][q] = lane_total(&sums[q]);
            total[1][q] = lane_total(&moments[q]);
        }
        total
    }
}

/// The wave as sampled along the displaced axis in one call, stretched (not ramped).
struct Column<'a, W> {
    wave: &'a W,
    t: f64,
    frame: &'a AxisFrame,
    map: StretchMap,
}

impl<W: WaveField> Column<'_, W> {
    /// Samples the `count` axis points `first_lever + i spacing` into `out[..count]`.
    ///
    /// The stretched points lie on a line, except that [`Stretching::Extrapolation`] holds the
    /// ones above `z = 0` at `z = 0`: a second, level line, sampled after the first.
    #[inline]
    fn sample(
        &self,
        first_lever: f64,
        spacing: f64,
        count: usize,
        pressure: Pressure,
        out: &mut LineKinematics,
    ) {
        let p = self.frame.line.point(first_lever);
        let step = self.frame.line.direction * spacing;
        let map = &self.map;
        let start = Vector3::new(p.x, p.y, map.scale * p.z + map.offset);
        let step = Vector3::new(step.x, step.y, map.scale * step.z);
        let sample = |start: &Vector3<f64>, step: &Vector3<f64>, points, out: &mut _| {
            self.wave
                .sample_line(start, step, points, self.t, pressure, out);
        };
        if !map.cap_at_still_water {
            return sample(&start, &step, 0..count, out);
        }
        let held = (
            Vector3::new(start.x, start.y, 0.0),
            Vector3::new(step.x, step.y, 0.0),
        );
        // Index where the points cross z = 0 (they are in index order along the axis).
        let crossing = -start.z / step.z;
        // Clamped to [0, count] first, truncation is the floor.
        let split = |boundary: f64| boundary.clamp(0.0, count as f64) as usize;
        // (points of the first line, whether it is the held one).
        let (split, held_first) = if step.z > 0.0 {
            (split(crossing + 1.0), false)
        } else if step.z < 0.0 {
            (split(crossing.ceil()), true)
        } else {
            (count, start.z > 0.0)
        };
        let (first, second) = if held_first {
            (held, (start, step))
        } else {
            ((start, step), held)
        };
        sample(&first.0, &first.1, 0..split, out);
        sample(&second.0, &second.1, split..count, out);
    }
}

/// The hull's sections with their integration rules, the keel and step areas: built once,
/// evaluated at every pose ([`MorisonModel::loads`]).
#[derive(Clone, Debug, PartialEq)]
pub struct MorisonModel {
    sections: Vec<SectionNodes>,
    strip_count: usize,
    stretching: Stretching,
    water_depth: f64,
    cg_above_keel: f64,
    cg_elevation: f64,
    height: f64,
    /// `rho A_keel`, `rho A_top` (kg/m).
    keel_pressure_area: f64,
    top_pressure_area: f64,
    /// Keel disc inertia mass `m_keel` (kg).
    keel_added_mass: f64,
}

impl MorisonModel {
    /// The Morison model of `hull` in `fluid`, `options.strip_count` intervals shared among the
    /// sections ([`Hull::nodes`]).
    ///
    /// # Errors
    /// [`HydroError::TooFewStrips`] if there are fewer strips than sections,
    /// [`HydroError::TooManyStrips`] above [`MAXIMUM_STRIPS`];
    /// [`HydroError::KeelBelowSeabed`] if the draft is not less than the water depth.
    pub fn new(hull: &Hull, fluid: &Fluid, options: &MorisonOptions) -> Result<Self, HydroError> {
        let sections = hull.sections();
        if options.strip_count > MAXIMUM_STRIPS {
            return Err(HydroError::TooManyStrips {
                strip_count: options.strip_count,
                maximum: MAXIMUM_STRIPS,
            });
        }
        if options.strip_count < sections.len() {
            return Err(HydroError::TooFewStrips {
                strip_count: options.strip_count,
                sections: sections.len(),
            });
        }
        if hull.draft() >= fluid.water_depth() {
            return Err(HydroError::KeelBelowSeabed {
                draft: hull.draft(),
                water_depth: fluid.water_depth(),
            });
        }
        let density = fluid.density();
        let lengths: Vec<f64> = sections.iter().map(|s| s.length).collect();
        let intervals = section_intervals(&lengths, options.strip_count);
        let quarter_circle = std::f64::consts::FRAC_PI_4;
        let mut area_below = 0.0;
        let mut nodes = Vec::with_capacity(sections.len());
        for (index, ((section, &bottom), intervals)) in sections
            .iter()
            .zip(hull.section_bottoms())
            .zip(intervals)
            .enumerate()
        {
            let taper = (section.top_diameter - section.bottom_diameter) / section.length;
            // Spacing 1 gives the unit weights.
            let unit = Simpson::new(0.0, intervals as f64, intervals);
            let padded = (intervals + 1).next_multiple_of(LANES);
            nodes.push(SectionNodes {
                section: *section,
                bottom,
                top: bottom + section.length,
                intervals,
                unit_weights: (0..padded)
                    .map(|j| if j <= intervals { unit.weight(j) } else { 0.0 })
                    .collect(),
                taper,
                inertia_per_square_diameter: section.inertia_coefficient * density * quarter_circle,
                drag_per_diameter: 0.5 * density * section.drag_coefficient,
                pressure_area_per_diameter: density * 2.0 * quarter_circle * taper,
                step_pressure_area: if index == 0 {
                    0.0
                } else {
                    density * (circle_area(section.bottom_diameter) - area_below)
                },
            });
            area_below = circle_area(section.top_diameter);
        }
        Ok(Self {
            sections: nodes,
            strip_count: options.strip_count,
            stretching: options.stretching,
            water_depth: fluid.water_depth(),
            cg_above_keel: hull.cg_above_keel(),
            cg_elevation: hull.cg_elevation(),
            height: hull.height(),
            keel_pressure_area: density * circle_area(hull.keel_diameter()),
            top_pressure_area: density * area_below,
            keel_added_mass: match options.heave_added_mass {
                HeaveAddedMass::KeelDisk | HeaveAddedMass::Lateral => {
                    keel_disk_added_mass(fluid, hull.keel_diameter())
                }
                HeaveAddedMass::None => 0.0,
            },
        })
    }

    /// The strip count the model was built with ([`MorisonOptions::strip_count`]):
    /// [`Hull::nodes`] with it gives the model's nodes.
    #[must_use]
    pub fn strip_count(&self) -> usize {
        self.strip_count
    }

    /// The stretching in use.
    #[must_use]
    pub fn stretching(&self) -> Stretching {
        self.stretching
    }

    /// Generalized wave load `Q = sum J^T f` (N, N m) on the hull at the pose `x` moving at `v`,
    /// at time `t` (s), with the wave's kinematics and elevation multiplied by `ramp` (in
    /// [0, 1]; the caller's start-up ramp). `kinematics` must be `Kinematics::new(x)`.
    #[must_use]
    #[inline]
    pub fn loads<W: WaveField>(
        &self,
        wave: &W,
        ramp: f64,
        t: f64,
        x: &Vector6<f64>,
        v: &Vector6<f64>,
        kinematics: &Kinematics,
    ) -> Vector6<f64> {
        self.loads_and_waterline(wave, ramp, t, x, v, kinematics).0
    }

    /// [`MorisonModel::loads`] and, where they were integrated to the surface (Wheeler
    /// stretching, extrapolation), the waterline: where the displaced axis crosses the ramped
    /// surface ([`MorisonModel::waterline`]'s answer at this pose). `None` for
    /// [`Stretching::None`], whose loads stop at `z = 0` without finding the surface.
    #[must_use]
    pub fn loads_and_waterline<W: WaveField>(
        &self,
        wave: &W,
        ramp: f64,
        t: f64,
        x: &Vector6<f64>,
        v: &Vector6<f64>,
        kinematics: &Kinematics,
    ) -> (Vector6<f64>, Option<Waterline>) {
        let frame = AxisFrame::new(self.cg_elevation, x, v, kinematics);
        let surface = self.wetted(wave, ramp, t, &frame);
        let found = (self.stretching != Stretching::None).then_some(surface);
        let wetted = surface.height_above_keel;
        if wetted <= 0.0 {
            return (Vector6::zeros(), found);
        }
        let column = Column {
            wave,
            t,
            frame: &frame,
            map: StretchMap::new(self.stretching, surface.elevation, self.water_depth),
        };
        let mut total = Resultant::new(ramp);
        SAMPLES.with(|cell| {
            // Re-entered from a wave's line walk (no wave does): samples of its own.
            let mut own = None;
            let mut borrowed = cell.try_borrow_mut();
            let samples = match borrowed.as_deref_mut() {
                Ok(samples) => samples,
                Err(_) => own.insert(LineKinematics::ZERO),
            };
            for (index, group) in self.sections.iter().enumerate() {
                if group.bottom >= wetted {
                    break;
                }
                if group.tapered() {
                    self.add_section::<true, W>(index, group, wetted, &column, samples, &mut total);
                } else {
                    self.add_section::<false, W>(
                        index, group, wetted, &column, samples, &mut total,
                    );
                }
            }
        });
        (total.generalized(&frame), found)
    }

    /// The nodes of section `index`, `group`, below `wetted` (m above the keel), with the
    /// axial pressures on a taper if `TAPERED`, sampled along the axis
    /// ([`WaveField::sample_line`]), [`CHUNK`] at a time, through [`Resultant::add_strips`];
    /// and the axial loads at the section's ends: the keel's (or the step's) at its first
    /// node, the top's at its last when the top is under water.
    #[inline(always)]
    fn add_section<const TAPERED: bool, W: WaveField>(
        &self,
        index: usize,
        group: &SectionNodes,
        wetted: f64,
        column: &Column<'_, W>,
        samples: &mut LineKinematics,
        total: &mut Resultant,
    ) {
        let cg = self.cg_above_keel;
        let ramp = total.ramp;
        let rule = group.rule(wetted);
        let placed = group.placed(&rule, cg);
        let count = rule.intervals + 1;
        let top_submerged = index + 1 == self.sections.len() && wetted >= self.height;
        for done in (0..count).step_by(CHUNK) {
            let chunk = done..count.min(done + CHUNK);
            let last = chunk.end == count;
            let padded = chunk.len().next_multiple_of(LANES);
            // The pressure for a taper's nodes and for the ends' axial loads.
            let pressure = if TAPERED || done == 0 || (last && top_submerged) {
                Pressure::Needed
            } else {
                Pressure::Unneeded
            };
            let points = chunk.len();
            column.sample(
                rule.position(done) - cg,
                rule.spacing,
                points,
                pressure,
                samples,
            );
            // Finite kinematics for the padding's zero constants.
            samples.clear_padding(points);
            if done == 0 {
                let bottom = samples.get(0);
                let lever = group.bottom - cg;
                let force = if index == 0 {
                    self.keel_pressure_area * bottom.dynamic_pressure
                        + self.keel_added_mass
                            * bottom.acceleration.dot(&column.frame.line.direction)
                } else {
                    group.step_pressure_area * bottom.dynamic_pressure
                };
                total.add_axial(lever, ramp * force);
            }
            if last && top_submerged {
                let pressure = samples.dynamic_pressure[points - 1];
                total.add_axial(self.height - cg, -ramp * self.top_pressure_area * pressure);
            }
            let weights = &group.unit_weights[done..done + padded];
            total.add_strips::<TAPERED>(column.frame, &placed, done, weights, samples);
        }
    }

    /// Where the displaced axis crosses the ramped free surface, whatever the stretching: the
    /// wave elevation at the spar for output. `axis` is the displaced axis direction `R e_z`
    /// of the pose `x` ([`spardyn_body::axis_direction`], or the third column of
    /// [`Kinematics::R`]): the rest of the kinematics is not needed here.
    #[must_use]
    pub fn waterline<W: WaveField>(
        &self,
        wave: &W,
        ramp: f64,
        t: f64,
        x: &Vector6<f64>,
        axis: &Vector3<f64>,
    ) -> Waterline {
        let line = Axis::new(self.cg_elevation, x, *axis);
        self.axis_crossing(&line, |p| ramp * wave.elevation(p.x, p.y, t))
    }

    /// Length of the axis (m, from the keel) over which [`MorisonModel::loads`] integrates:
    /// to the instantaneous surface, or to `z = 0` for [`Stretching::None`].
    #[must_use]
    pub fn wetted_length<W: WaveField>(
        &self,
        wave: &W,
        ramp: f64,
        t: f64,
        x: &Vector6<f64>,
        kinematics: &Kinematics,
    ) -> f64 {
        let frame = AxisFrame::new(self.cg_elevation, x, &Vector6::zeros(), kinematics);
        self.wetted(wave, ramp, t, &frame).height_above_keel
    }

    fn wetted<W: WaveField>(&self, wave: &W, ramp: f64, t: f64, frame: &AxisFrame) -> Waterline {
        match self.stretching {
            Stretching::None => self.axis_crossing(&frame.line, |_| 0.0),
            Stretching::Wheeler | Stretching::Extrapolation => {
                self.axis_crossing(&frame.line, |p| ramp * wave.elevation(p.x, p.y, t))
            }
        }
    }

    /// Root of `z(zeta) - eta(x(zeta), y(zeta))` along the axis, `zeta` in [0, height], by the
    /// secant method from the crossing of `z = 0` and a point `probe` above it. The gap is
    /// linear in `zeta` up to the small slope of the surface along a tilted axis, so the first
    /// secant step is nearly exact; the two starting evaluations are independent, so the
    /// processor overlaps them.
    fn axis_crossing(&self, line: &Axis, surface: impl Fn(&Vector3<f64>) -> f64) -> Waterline {
        const TOLERANCE: f64 = 1e-6; // m
        const MAXIMUM_ITERATIONS: usize = 50;
        let cg = self.cg_above_keel;
        let height = self.height;
        let gap = |zeta: f64| {
            let p = line.point(zeta - cg);
            let eta = surface(&p);
            (p.z - eta, eta)
        };
        let secant = |a: f64, gap_a: f64, b: f64, gap_b: f64| {
            let next = if gap_a == gap_b {
                b
            } else {
                b - gap_b * (b - a) / (gap_b - gap_a)
            };
            next.clamp(0.0, height)
        };
        // A floor on the slope keeps the start inside the hull for a hull lying flat.
        let first = (cg - line.origin.z / line.direction.z.max(0.1)).clamp(0.0, height);
        let probe = (0.01 * height).min(1.0);
        let mut previous = if first + probe <= height {
            first + probe
        } else {
            first - probe
        };
        let (first_gap, _) = gap(first);
        let (mut previous_gap, mut elevation) = gap(previous);
        let mut current = secant(first, first_gap, previous, previous_gap);
        for _ in 0..MAXIMUM_ITERATIONS {
            if (current - previous).abs() <= TOLERANCE {
                break;
            }
            let (current_gap, eta) = gap(current);
            elevation = eta;
            let next = secant(previous, previous_gap, current, current_gap);
            (previous, previous_gap, current) = (current, current_gap, next);
        }
        // At an interior crossing the axis point lies on the surface; at a bound (keel dry, top
        // submerged) the last evaluated elevation is the one at that bound.
        if current > 0.0 && current < height {
            elevation = line.point(current - cg).z;
        }
        Waterline {
            height_above_keel: current,
            elevation,
        }
    }
}

#[cfg(test)]
mod tests;
