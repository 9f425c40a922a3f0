//! Closed forms of the multi-segment catenary: the fairlead-to-anchor projections `x(H, V)`,
//! `z(H, V)`, their analytic Jacobian and the complementary energy whose gradient they are.
//!
//! Each segment hangs from a top vertical force `Vt` to a bottom one `Vb = Vt - w L`, with
//! `a = Vt / H`, `b = Vb / H`, `s = sqrt(1 + a^2)`. Differences such as `asinh a - asinh b`
//! are evaluated in the cancellation-free forms
//!
//! ```text
//! asinh a - asinh b = asinh(p / q),  sqrt(1+a^2) - sqrt(1+b^2) = p / (s_a + s_b),
//! a/s_a - b/s_b = (p / q) / (s_a s_b),    p = (a - b)(a + b),  q = a s_b + b s_a,
//! ```
//!
//! with `a - b = w L / H` computed directly, so a short or light segment keeps full precision.

use nalgebra::Matrix2;

use crate::line::Regime;
use crate::segment::Segment;

/// How a segment lies for a given fairlead vertical force.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Contact {
    /// Hanging over its whole length.
    Suspended,
    /// Its upper part hangs, the rest lies on the seabed.
    Touchdown,
    /// Entirely on the seabed.
    Grounded,
    /// Hanging over its whole length down to a clump (point mass) at its bottom that rests on
    /// the seabed, carrying part of the clump's weight.
    OnClump,
}

/// Vertical forces at the ends of a segment and its hanging (unstretched) length.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SegmentLoad {
    pub contact: Contact,
    /// Vertical force at the segment's top (N).
    pub top: f64,
    /// Vertical force at the segment's bottom or touchdown point (N).
    pub bottom: f64,
    /// Unstretched hanging length (m).
    pub suspended: f64,
}

/// Walks the segments from the fairlead down: the vertical force drops by each segment's
/// weight and by each point load `point_loads[i]` at the bottom of segment `i` (N, negative for
/// a buoy); the segment in which it reaches zero touches down and everything below lies on
/// the seabed. A clump reached with a vertical force below its weight rests on the seabed
/// ([`Contact::OnClump`]). `V <= 0` puts the touchdown at the fairlead.
pub(crate) fn segment_loads<'a>(
    segments: &'a [Segment],
    point_loads: &'a [f64],
    V: f64,
) -> impl Iterator<Item = SegmentLoad> + 'a {
    let mut remaining = V;
    let mut touched = false;
    segments
        .iter()
        .zip(point_loads)
        .map(move |(segment, &point)| {
            let weight = segment.weight();
            if touched {
                SegmentLoad {
                    contact: Contact::Grounded,
                    top: 0.0,
                    bottom: 0.0,
                    suspended: 0.0,
                }
            } else if remaining <= weight {
                touched = true;
                let top = remaining.max(0.0);
                remaining = 0.0;
                SegmentLoad {
                    contact: Contact::Touchdown,
                    top,
                    bottom: 0.0,
                    suspended: top / segment.weight_per_length,
                }
            } else {
                let top = remaining;
                remaining -= weight;
                let bottom = remaining;
                let contact = if point > 0.0 && remaining <= point {
                    // The clump rests on the seabed; the seabed carries `point - bottom`.
                    touched = true;
                    Contact::OnClump
                } else {
                    remaining -= point;
                    Contact::Suspended
                };
                SegmentLoad {
                    contact,
                    top,
                    bottom,
                    suspended: segment.length,
                }
            }
        })
}

/// The stretch model the closure is evaluated with.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Elasticity<'a> {
    /// Exact elastic catenary (MoorPy / MAP++): strain `T / EA` integrated along the line.
    Exact,
    /// The paper's eqs. (8)-(9): each segment uniformly stretched by
    /// `lambda = 1 + (T_mean - T0) / EA` against its reference mean tension `T0`.
    Paper(&'a [f64]),
    /// Inextensible (the paper's reference state, where the lengths already include stretch).
    Rigid,
}

/// Fairlead position relative to the anchor for given end forces, and its derivatives.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Closure {
    /// Horizontal projection anchor to fairlead (m).
    pub x: f64,
    /// Vertical projection anchor to fairlead (m).
    pub z: f64,
    /// `[[dx/dH, dx/dV], [dz/dH, dz/dV]]` (m/N).
    pub jacobian: Matrix2<f64>,
    /// Complementary energy `sum of integral (T + T^2 / (2 EA)) ds` (J) with gradient
    /// `(x, z)`; only for [`Elasticity::Exact`] (zero otherwise).
    pub potential: f64,
    /// Where the line meets the seabed.
    pub regime: Regime,
}

/// Inextensible catenary of one segment: projections, Jacobian entries, `s` at both ends.
struct Piece {
    x: f64,
    z: f64,
    dx_dH: f64,
    /// `dx/dV = dz/dH`.
    dx_dV: f64,
    dz_dV: f64,
    /// `sqrt(1 + a^2)`, `sqrt(1 + b^2)`.
    s_top: f64,
    s_bottom: f64,
    /// `a = Vt / H`, `b = Vb / H`.
    a: f64,
    b: f64,
    /// Integral of `T ds` (J).
    potential: f64,
}

fn piece(segment: &Segment, load: &SegmentLoad, H: f64, s_top: f64) -> Piece {
    let w = segment.weight_per_length;
    let a = load.top / H;
    match load.contact {
        Contact::Grounded => Piece {
            x: segment.length,
            z: 0.0,
            dx_dH: 0.0,
            dx_dV: 0.0,
            dz_dV: 0.0,
            s_top: 1.0,
            s_bottom: 1.0,
            a: 0.0,
            b: 0.0,
            potential: H * segment.length,
        },
        Contact::Touchdown => {
            // b = 0: the hanging part starts horizontally; the grounded rest adds its length.
            let grounded = segment.length - load.suspended;
            let ds = a * a / (s_top + 1.0);
            // asinh a = ln(a + s_a) = ln_1p(a + a^2 / (s_a + 1)) for a >= 0.
            let asinh = (a + ds).ln_1p();
            let ratio = a / s_top;
            Piece {
                x: H / w * asinh + grounded,
                z: H / w * ds,
                dx_dH: (asinh - ratio) / w,
                dx_dV: -ds / s_top / w,
                dz_dV: ratio / w,
                s_top,
                s_bottom: 1.0,
                a,
                b: 0.0,
                potential: H * H / (2.0 * w) * (a * s_top + asinh) + H * grounded,
            }
        }
        Contact::Suspended | Contact::OnClump => {
            let b = load.bottom / H;
            let s_bottom = b.mul_add(b, 1.0).sqrt();
            let delta = w * segment.length / H;
            let p = delta * (a + b);
            let pq = p / (a * s_bottom + b * s_top);
            let asinh = asinh(pq);
            let ds = p / (s_top + s_bottom);
            let ratio = pq / (s_top * s_bottom);
            Piece {
                x: H / w * asinh,
                z: H / w * ds,
                dx_dH: (asinh - ratio) / w,
                dx_dV: -ds / (s_top * s_bottom) / w,
                dz_dV: ratio / w,
                s_top,
                s_bottom,
                a,
                b,
                // a s_a - b s_b = p (1 + a^2 + b^2) / (a s_a + b s_b), without cancellation.
                potential: H * H / (2.0 * w)
                    * (p * (1.0 + a * a + b * b) / (a * s_top + b * s_bottom) + asinh),
            }
        }
    }
}

/// `asinh x = sign(x) ln_1p(|x| + x^2 / (1 + sqrt(1 + x^2)))`, accurate to a few ulp like
/// the standard library's, without its `hypot` (correctly rounded, hence slow in glibc): the
/// catenary's hot path. Beyond `|x| = 1e150`, where `x^2` would overflow, `ln 2|x|`.
fn asinh(x: f64) -> f64 {
    let ax = x.abs();
    let value = if ax < 1e150 {
        (ax + ax * ax / (1.0 + ax.mul_add(ax, 1.0).sqrt())).ln_1p()
    } else {
        (2.0 * ax).ln()
    };
    value.copysign(x)
}

/// Evaluates the closure of the whole line for the fairlead forces `H > 0`, `V`, with the net
/// point loads `point_loads` (N, one per segment, at its bottom).
pub(crate) fn closure(
    segments: &[Segment],
    point_loads: &[f64],
    elasticity: Elasticity<'_>,
    H: f64,
    V: f64,
) -> Closure {
    let mut x = 0.0;
    let mut z = 0.0;
    let mut J = Matrix2::zeros();
    let mut potential = 0.0;
    let mut regime = Regime::FullySuspended;
    let a0 = V.max(0.0) / H;
    // sqrt(1 + a^2) at the top of the next segment, shared with the bottom of the one above
    // where no point load sits between them (a point changes the vertical force there).
    let mut s_top = a0.mul_add(a0, 1.0).sqrt();
    let loads = segment_loads(segments, point_loads, V);
    for (index, (segment, load)) in segments.iter().zip(loads).enumerate() {
        match load.contact {
            Contact::Touchdown => regime = Regime::Touchdown { segment: index },
            Contact::OnClump => regime = Regime::ClumpOnSeabed { segment: index },
            Contact::Suspended | Contact::Grounded => {}
        }
        if index > 0 && point_loads[index - 1] != 0.0 {
            let a = load.top / H;
            s_top = a.mul_add(a, 1.0).sqrt();
        }
        let c = piece(segment, &load, H, s_top);
        s_top = c.s_bottom;
        let EA = segment.axial_stiffness;
        match elasticity {
            Elasticity::Rigid => {
                x += c.x;
                z += c.z;
                J += Matrix2::new(c.dx_dH, c.dx_dV, c.dx_dV, c.dz_dV);
            }
            Elasticity::Exact => {
                let L = segment.length;
                let hanging = load.suspended;
                x += c.x + H * L / EA;
                z += c.z + hanging * (load.top + load.bottom) / (2.0 * EA);
                J += Matrix2::new(c.dx_dH + L / EA, c.dx_dV, c.dx_dV, c.dz_dV + hanging / EA);
                let (t, b) = (load.top, load.bottom);
                potential += c.potential
                    + hanging / (2.0 * EA) * (H * H + (t * t + t * b + b * b) / 3.0)
                    + H * H * (L - hanging) / (2.0 * EA);
            }
            Elasticity::Paper(reference) => {
                let T0 = reference.get(index).copied().unwrap_or(0.0);
                let mean_tension = 0.5 * H * (c.s_top + c.s_bottom);
                let lambda = 1.0 + (mean_tension - T0) / EA;
                let dlambda_dH = 0.5 * (1.0 / c.s_top + 1.0 / c.s_bottom) / EA;
                let dlambda_dV = 0.5 * (c.a / c.s_top + c.b / c.s_bottom) / EA;
                x += lambda * c.x;
                z += lambda * c.z;
                J += Matrix2::new(
                    lambda * c.dx_dH + c.x * dlambda_dH,
                    lambda * c.dx_dV + c.x * dlambda_dV,
                    lambda * c.dx_dV + c.z * dlambda_dH,
                    lambda * c.dz_dV + c.z * dlambda_dV,
                );
            }
        }
    }
    Closure {
        x,
        z,
        jacobian: J,
        potential,
        regime,
    }
}

#[cfg(test)]
mod tests;
