//! Rigid-body kinematics shared by every load model of the spar.
//!
//! The spar's six degrees of freedom are taken at its centre of gravity (CG):
//! `x = [surge, sway, heave, roll, pitch, yaw]` (m, m, m, rad, rad, rad), displacements from the
//! reference position of the CG, in the global frame (X along the wave, Z up). The rotation is
//! the Tait-Bryan sequence `R = Rz(yaw) Ry(pitch) Rx(roll)`, so that a point fixed to the body at
//! `r` (body frame, relative to the CG) sits at
//!
//! ```text
//! p(x) = p_CG + t + R(roll, pitch, yaw) r,      t = (surge, sway, heave)
//! ```
//!
//! Every load (mooring, Morison strips, keel pressure) is turned into the generalized force
//! conjugate to `x` through the point Jacobian `J = dp/dx` (3x6): `Q = J^T F`. For small
//! rotations `Q` is the force and the moment about the CG; for any rotation it is the exact
//! virtual-work equivalent, so a conservative load gives a symmetric tangent stiffness.
#![allow(non_snake_case)]

use nalgebra::{Matrix3, Matrix3x6, Matrix6, Vector3, Vector6};
use spardyn_isa::{MulAdd, Separate, multiversion};

/// Rotation of the body and its first and second derivatives with respect to the three angles.
#[derive(Clone, Debug)]
pub struct Kinematics {
    /// `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    pub R: Matrix3<f64>,
    /// `dR/d angle_k`, k = roll, pitch, yaw.
    pub dR: [Matrix3<f64>; 3],
    /// The translation `t` (m).
    pub translation: Vector3<f64>,
    /// `Rz e_y` and `Rx^T e_y`, whose outer product is in `d2R/d pitch2`
    /// ([`Kinematics::second_derivatives`], made only where a tangent needs them).
    pitch_axes: (Vector3<f64>, Vector3<f64>),
}

/// The pairs `(k, l)`, `k <= l`, of the angles (0 roll, 1 pitch, 2 yaw) in the order of
/// [`Kinematics::second_derivatives`].
pub const ANGLE_PAIRS: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

/// `R e_z` of the pose `x`, the body's z axis (the hull axis) in the global frame: the third
/// column of [`Kinematics::R`], the same bits, for a caller that needs nothing else of the
/// pose (three `sin_cos` and seven products instead of the whole of [`Kinematics::new`]).
///
/// `R e_z = (Rz Ry) Rx e_z = (Rz Ry) (0, -sin roll, cos roll)`.
#[must_use]
pub fn axis_direction(x: &Vector6<f64>) -> Vector3<f64> {
    let (sx, cx) = x[3].sin_cos();
    let (sy, cy) = x[4].sin_cos();
    let (sz, cz) = x[5].sin_cos();
    // The columns of `Rz Ry` (as in `Kinematics::new`) times `Rx e_z`, summed in the order of
    // nalgebra's product there.
    Vector3::new(-sz * -sx + cz * sy * cx, cz * -sx + sz * sy * cx, cy * cx)
}

/// `M Rx(roll)` from the roll's sine and cosine, the columns `(M e_x, c M e_y + s M e_z,
/// -s M e_y + c M e_z)`: the product without its terms in `Rx`'s zeros (the same bits as the
/// full product, whose zero terms add nothing).
fn times_rx(m: &Matrix3<f64>, s: f64, c: f64) -> Matrix3<f64> {
    let (y, z) = (m.column(1), m.column(2));
    Matrix3::from_columns(&[m.column(0).into_owned(), y * c + z * s, y * -s + z * c])
}

/// `M [e_x]x`: the columns `(0, M e_z, -M e_y)`. `Rx' = Rx [e_x]x`.
fn times_skew_x(m: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::from_columns(&[Vector3::zeros(), m.column(2).into_owned(), -m.column(1)])
}

/// `[e_z]x M`: the rows `(-row_y M, row_x M, 0)`. `Rz' = [e_z]x Rz`.
fn skew_z_times(m: &Matrix3<f64>) -> Matrix3<f64> {
    Matrix3::from_rows(&[
        -m.row(1),
        m.row(0).into_owned(),
        Vector3::zeros().transpose(),
    ])
}

impl Kinematics {
    /// Kinematics of the pose `x = [surge, sway, heave, roll, pitch, yaw]`.
    ///
    /// The derivatives follow from `Rx' = Rx [e_x]x`, `Rz' = [e_z]x Rz` and
    /// `Ry'' = -(Ry - e_y e_y^T)`, so that besides `R = (Rz Ry) Rx` and
    /// `dR/d pitch = (Rz Ry') Rx` every entry is a column or row shuffle of those two or an
    /// outer product:
    /// `dR/d roll = R [e_x]x`, `dR/d yaw = [e_z]x R`,
    /// `d2R/d roll2 = R [e_x]x^2`, `d2R/d yaw2 = [e_z]x^2 R`,
    /// `d2R/d pitch2 = -(R - (Rz e_y)(e_y^T Rx))`, and the mixed ones
    /// `[e_z]x R [e_x]x`, `dR/d pitch [e_x]x`, `[e_z]x dR/d pitch`.
    #[must_use]
    pub fn new(x: &Vector6<f64>) -> Self {
        let (sx, cx) = x[3].sin_cos();
        let (sy, cy) = x[4].sin_cos();
        let (sz, cz) = x[5].sin_cos();
        // Rz Ry and Rz Ry', written out.
        let zy = Matrix3::new(cz * cy, -sz, cz * sy, sz * cy, cz, sz * sy, -sy, 0.0, cy);
        let zy_pitch = Matrix3::new(
            -cz * sy,
            0.0,
            cz * cy,
            -sz * sy,
            0.0,
            sz * cy,
            -cy,
            0.0,
            -sy,
        );
        let R = times_rx(&zy, sx, cx);
        let pitch = times_rx(&zy_pitch, sx, cx);
        let roll = times_skew_x(&R);
        let yaw = skew_z_times(&R);
        Self {
            R,
            dR: [roll, pitch, yaw],
            translation: Vector3::new(x[0], x[1], x[2]),
            // Rz's middle column and Rx's middle row.
            pitch_axes: (Vector3::new(-sz, cz, 0.0), Vector3::new(0.0, cx, -sx)),
        }
    }

    /// `d2R/(d angle_k d angle_l)` for `k <= l`, in the order of [`ANGLE_PAIRS`] (the
    /// constructor's identities: shuffles of `R` and `dR/d pitch` and one outer product).
    #[must_use]
    pub fn second_derivatives(&self) -> [Matrix3<f64>; 6] {
        let [roll, pitch, yaw] = &self.dR;
        let (z_axis, x_axis) = &self.pitch_axes;
        [
            times_skew_x(roll),
            times_skew_x(pitch),
            skew_z_times(roll),
            z_axis * x_axis.transpose() - self.R,
            skew_z_times(pitch),
            skew_z_times(yaw),
        ]
    }

    /// Displacement of the body point `r` (body frame, m, relative to the CG) from the CG's
    /// reference position: `t + R r` (m).
    #[must_use]
    pub fn point(&self, r: &Vector3<f64>) -> Vector3<f64> {
        self.translation + self.R * r
    }

    /// Point Jacobian `J = dp/dx` (3x6) of the body point `r`.
    #[must_use]
    pub fn jacobian(&self, r: &Vector3<f64>) -> Matrix3x6<f64> {
        let mut J = Matrix3x6::zeros();
        J.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        for k in 0..3 {
            J.set_column(3 + k, &(self.dR[k] * r));
        }
        J
    }

    /// Velocity of the body point `r` for generalized velocities `v` (m/s): `J v`.
    #[must_use]
    pub fn point_velocity(&self, r: &Vector3<f64>, v: &Vector6<f64>) -> Vector3<f64> {
        self.jacobian(r) * v
    }

    /// Generalized force `Q = J^T F` of the force `F` (N) acting at the body point `r`.
    #[must_use]
    pub fn generalized_force(&self, r: &Vector3<f64>, F: &Vector3<f64>) -> Vector6<f64> {
        self.jacobian(r).transpose() * F
    }

    /// The part of `dQ/dx` that comes from the point moving with the pose while the force is
    /// held fixed: `d(J^T)/dx F`, non-zero only in the rotation block
    /// (`(d2R/d angle_k d angle_l r) . F`).
    #[must_use]
    pub fn geometric_stiffness(&self, r: &Vector3<f64>, F: &Vector3<f64>) -> Matrix6<f64> {
        let mut G = Matrix6::zeros();
        for ((k, l), ddR) in ANGLE_PAIRS.into_iter().zip(&self.second_derivatives()) {
            let entry = (ddR * r).dot(F);
            G[(3 + k, 3 + l)] = entry;
            G[(3 + l, 3 + k)] = entry;
        }
        G
    }
}

/// Running sums over point forces `F_i` (N) at body points `r_i` that depend on the points'
/// positions with `A_i = dF_i/dp` (N/m), for the generalized force `Q = sum J_i^T F_i` and its
/// derivative `dQ/dx = sum (J_i^T A_i J_i + d(J_i^T)/dx F_i)`: the lines pulling their
/// fairleads.
///
/// With `J_i = [I | B_i]`, `B_i = [dR_k r_i]` (columns k = roll, pitch, yaw), the derivative
/// has the blocks `[[sum A_i, sum A_i B_i], [sum B_i^T A_i, sum B_i^T A_i B_i + G]]`, and the
/// geometric part `G_kl = sum (d2R/(d angle_k d angle_l) r_i) . F_i` as well as the rotation
/// rows of `Q`, `sum (dR_k r_i) . F_i`, are contractions of the one matrix `S = sum F_i r_i^T`
/// (`(M r) . F = <M, F r^T>`, the entrywise product summed): they are made once for all the
/// points, in [`PointForces::generalized`].
///
/// The points are taken [`POINT_LANES`] at a time, side by side in packed registers (one lane
/// a point, [`accumulate`]), and the lanes are summed in [`PointForces::generalized`]: the same
/// order in every build of [`spardyn_isa::multiversion!`]. The first block after
/// [`PointForces::clear`] is stored rather than added, so that a `PointForces` kept from one
/// evaluation to the next is never zeroed (2 kB an evaluation otherwise).
///
/// `PointForces<false>` sums `Q` alone, for an evaluation that needs no tangent: the points come
/// without `A`, and `Q` has the same bits as `PointForces<true>`'s (the same lanes and order).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointForces<const TANGENT: bool = true> {
    /// The points added since the last block was accumulated.
    pending: PointBlock,
    /// Blocks in `sums`; at 0 its contents are left over and unused.
    blocks: usize,
    /// The sums, one lane per position in a block.
    sums: Sums<PointLanes>,
}

/// Points per block of [`PointForces`]: four lanes, one AVX2 register (two SSE2 ones).
pub const POINT_LANES: usize = 4;

type PointLanes = [f64; POINT_LANES];

/// Up to [`POINT_LANES`] points, one lane each; the unused lanes are zero and add nothing.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct PointBlock {
    /// `r` (m).
    r: [PointLanes; 3],
    /// `F` (N).
    f: [PointLanes; 3],
    /// `A` (N/m), column-major (`[column][row]`); unused without the tangent.
    a: [[PointLanes; 3]; 3],
    count: usize,
}

/// The sums of [`PointForces`], 3x3 blocks as plain column-major arrays (`[column][row]`,
/// nalgebra's layout): nalgebra's generic 3x3 products cost several times the flops here.
/// Without the tangent only `force` and `force_lever` are summed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Sums<T> {
    /// `sum F_i` (N).
    force: [T; 3],
    /// `S = sum F_i r_i^T` (N m).
    force_lever: [[T; 3]; 3],
    /// `sum A_i` (N/m).
    translation: [[T; 3]; 3],
    /// `sum A_i B_i` (N).
    translation_rotation: [[T; 3]; 3],
    /// `sum B_i^T A_i` (N).
    rotation_translation: [[T; 3]; 3],
    /// `sum B_i^T A_i B_i` (N m).
    rotation: [[T; 3]; 3],
}

/// `<m, s>`: the entrywise product of two 3x3 matrices, summed.
fn contraction(m: &Matrix3<f64>, s: &[[f64; 3]; 3]) -> f64 {
    let m = &m.data.0;
    (0..3)
        .map(|column| fused_dot::<Separate>(m[column], s[column]))
        .sum()
}

/// `u . v` with the build's multiply-add.
#[inline(always)]
fn fused_dot<M: MulAdd>(u: [f64; 3], v: [f64; 3]) -> f64 {
    M::mul_add(u[0], v[0], M::mul_add(u[1], v[1], u[2] * v[2]))
}

/// `m v` for a column-major `m`, with the build's multiply-add.
#[inline(always)]
fn fused_times<M: MulAdd>(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    // No closures (`multiversion!`).
    [
        fused_dot::<M>([m[0][0], m[1][0], m[2][0]], v),
        fused_dot::<M>([m[0][1], m[1][1], m[2][1]], v),
        fused_dot::<M>([m[0][2], m[1][2], m[2][2]], v),
    ]
}

/// `*sum = term` for the first block, `*sum += term` after.
#[inline(always)]
fn gather<const FIRST: bool>(sum: &mut f64, term: f64) {
    if FIRST {
        *sum = term;
    } else {
        *sum += term;
    }
}

multiversion! {
    /// Adds the points of `block` to `sums` (stores them if `FIRST`), lane by lane: with
    /// `b_k = dR_k r` the columns of `B`, `F`, `F r^T`, and if `TANGENT` `A`, `A B`, `B^T A`
    /// and `B^T A B` (`dR = [dR_k]`, column-major).
    fn accumulate<M, const FIRST: bool, const TANGENT: bool>(
        dR: &[Matrix3<f64>; 3],
        block: &PointBlock,
        sums: &mut Sums<PointLanes>,
    ) {
        for l in 0..POINT_LANES {
            let r = [block.r[0][l], block.r[1][l], block.r[2][l]];
            let f = [block.f[0][l], block.f[1][l], block.f[2][l]];
            for column in 0..3 {
                gather::<FIRST>(&mut sums.force[column][l], f[column]);
                for (row, &force) in f.iter().enumerate() {
                    let lever = &mut sums.force_lever[column][row][l];
                    *lever = if FIRST {
                        force * r[column]
                    } else {
                        M::mul_add(force, r[column], *lever)
                    };
                }
            }
            if !TANGENT {
                continue;
            }
            let mut a = [[0.0; 3]; 3];
            for (column, lanes) in a.iter_mut().zip(&block.a) {
                for (entry, lane) in column.iter_mut().zip(lanes) {
                    *entry = lane[l];
                }
            }
            let b = [
                fused_times::<M>(&dR[0].data.0, r),
                fused_times::<M>(&dR[1].data.0, r),
                fused_times::<M>(&dR[2].data.0, r),
            ];
            let ab = [
                fused_times::<M>(&a, b[0]),
                fused_times::<M>(&a, b[1]),
                fused_times::<M>(&a, b[2]),
            ];
            for column in 0..3 {
                for row in 0..3 {
                    gather::<FIRST>(&mut sums.translation[column][row][l], a[column][row]);
                    gather::<FIRST>(&mut sums.translation_rotation[column][row][l], ab[column][row]);
                    // (B^T A)_{row, column} = b_row . (A's column); (B^T A B) likewise.
                    gather::<FIRST>(
                        &mut sums.rotation_translation[column][row][l],
                        fused_dot::<M>(b[row], a[column]),
                    );
                    gather::<FIRST>(
                        &mut sums.rotation[column][row][l],
                        fused_dot::<M>(b[row], ab[column]),
                    );
                }
            }
        }
    }
}

/// The lanes' total, `(l0 + l2) + (l1 + l3)`.
fn total(lanes: &PointLanes) -> f64 {
    (lanes[0] + lanes[2]) + (lanes[1] + lanes[3])
}

impl<const TANGENT: bool> PointForces<TANGENT> {
    /// Starts a new sum: forgets the forces added so far, without writing over the sums.
    pub fn clear(&mut self) {
        self.pending.count = 0;
        self.blocks = 0;
    }

    /// Puts the force `F` at `r` in the pending block (and `A`, with the tangent), and
    /// accumulates a full block.
    #[inline(always)]
    fn push(
        &mut self,
        kinematics: &Kinematics,
        r: &Vector3<f64>,
        F: &Vector3<f64>,
        A: Option<&Matrix3<f64>>,
    ) {
        debug_assert_eq!(
            A.is_some(),
            TANGENT,
            "A comes with the tangent, and only then"
        );
        let l = self.pending.count;
        let block = &mut self.pending;
        for c in 0..3 {
            block.r[c][l] = r[c];
            block.f[c][l] = F[c];
            if let Some(A) = A.filter(|_| TANGENT) {
                for row in 0..3 {
                    block.a[c][row][l] = A[(row, c)];
                }
            }
        }
        block.count += 1;
        if block.count == POINT_LANES {
            self.flush(kinematics);
        }
    }

    /// Accumulates the pending points (the unused lanes of a partial block zeroed first).
    fn flush(&mut self, kinematics: &Kinematics) {
        let block = &mut self.pending;
        if block.count == 0 {
            return;
        }
        for l in block.count..POINT_LANES {
            for c in 0..3 {
                (block.r[c][l], block.f[c][l]) = (0.0, 0.0);
                if TANGENT {
                    for row in 0..3 {
                        block.a[c][row][l] = 0.0;
                    }
                }
            }
        }
        if self.blocks == 0 {
            accumulate::<true, TANGENT>(&kinematics.dR, block, &mut self.sums);
        } else {
            accumulate::<false, TANGENT>(&kinematics.dR, block, &mut self.sums);
        }
        self.blocks += 1;
        block.count = 0;
    }

    /// `Q` from the summed forces and `S` (`s`, the lanes' totals of `force_lever`).
    fn force(&self, kinematics: &Kinematics, s: &[[f64; 3]; 3]) -> Vector6<f64> {
        let [roll, pitch, yaw] = kinematics.dR.each_ref().map(|dR| contraction(dR, s));
        let f = [0, 1, 2].map(|c| total(&self.sums.force[c]));
        Vector6::new(f[0], f[1], f[2], roll, pitch, yaw)
    }
}

/// The lanes' totals of a 3x3 block of sums.
fn totals(m: &[[PointLanes; 3]; 3]) -> [[f64; 3]; 3] {
    let mut total3 = [[0.0; 3]; 3];
    for column in 0..3 {
        for row in 0..3 {
            total3[column][row] = total(&m[column][row]);
        }
    }
    total3
}

impl PointForces<true> {
    /// Adds the force `F` (N) at the body point `r` (m) with `A = dF/dp` (N/m), at the pose of
    /// `kinematics`.
    #[inline]
    pub fn add(
        &mut self,
        kinematics: &Kinematics,
        r: &Vector3<f64>,
        F: &Vector3<f64>,
        A: &Matrix3<f64>,
    ) {
        self.push(kinematics, r, F, Some(A));
    }

    /// `(Q, dQ/dx)` of the forces added since the last [`PointForces::clear`] (or since
    /// creation), at the pose of `kinematics` (the one they were added at). Taken by reference,
    /// as the sums are 2 kB.
    #[must_use]
    pub fn generalized(&mut self, kinematics: &Kinematics) -> (Vector6<f64>, Matrix6<f64>) {
        self.flush(kinematics);
        if self.blocks == 0 {
            return (Vector6::zeros(), Matrix6::zeros());
        }
        let lanes = &self.sums;
        let s = totals(&lanes.force_lever);
        let blocks = [
            totals(&lanes.translation),
            totals(&lanes.translation_rotation),
            totals(&lanes.rotation_translation),
            totals(&lanes.rotation),
        ];
        let mut dQ = Matrix6::zeros();
        for column in 0..3 {
            for row in 0..3 {
                dQ[(row, column)] = blocks[0][column][row];
                dQ[(row, 3 + column)] = blocks[1][column][row];
                dQ[(3 + row, column)] = blocks[2][column][row];
                dQ[(3 + row, 3 + column)] = blocks[3][column][row];
            }
        }
        for ((k, l), ddR) in ANGLE_PAIRS
            .into_iter()
            .zip(&kinematics.second_derivatives())
        {
            let geometric = contraction(ddR, &s);
            dQ[(3 + k, 3 + l)] += geometric;
            if l != k {
                dQ[(3 + l, 3 + k)] += geometric;
            }
        }
        (self.force(kinematics, &s), dQ)
    }
}

impl PointForces<false> {
    /// Adds the force `F` (N) at the body point `r` (m), at the pose of `kinematics`.
    #[inline]
    pub fn add(&mut self, kinematics: &Kinematics, r: &Vector3<f64>, F: &Vector3<f64>) {
        self.push(kinematics, r, F, None);
    }

    /// `Q` of the forces added since the last [`PointForces::clear`] (or since creation), at
    /// the pose of `kinematics`: the bits of [`PointForces<true>`]'s.
    #[must_use]
    #[inline]
    pub fn generalized(&mut self, kinematics: &Kinematics) -> Vector6<f64> {
        self.flush(kinematics);
        if self.blocks == 0 {
            return Vector6::zeros();
        }
        self.force(kinematics, &totals(&self.sums.force_lever))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use proptest::prelude::*;
    use spardyn_isa::InstructionSet;

    fn pose(a: [f64; 6]) -> Vector6<f64> {
        Vector6::from_row_slice(&a)
    }

    #[test]
    fn zero_pose_gives_cross_product_jacobian() {
        // For zero rotation dR/d angle_k r = e_k x r, the small-rotation rigid-body rule.
        let k = Kinematics::new(&Vector6::zeros());
        let r = Vector3::new(1.0, 2.0, 3.0);
        let J = k.jacobian(&r);
        for axis in 0..3 {
            let e = Vector3::ith(axis, 1.0);
            assert_relative_eq!(
                J.column(3 + axis).into_owned(),
                e.cross(&r),
                epsilon = 1e-15
            );
        }
    }

    #[test]
    fn rotation_is_orthonormal_and_pitch_tilts_x_toward_minus_z() {
        let k = Kinematics::new(&pose([0.0, 0.0, 0.0, 0.3, -0.2, 1.1]));
        assert_relative_eq!(k.R * k.R.transpose(), Matrix3::identity(), epsilon = 1e-14);
        // A positive pitch about +Y carries a point above the CG toward +X.
        let k = Kinematics::new(&pose([0.0, 0.0, 0.0, 0.0, 0.1, 0.0]));
        let p = k.point(&Vector3::new(0.0, 0.0, 10.0));
        assert_relative_eq!(p.x, 10.0 * 0.1_f64.sin(), epsilon = 1e-12);
    }

    proptest! {
        #[test]
        fn axis_direction_is_the_rotations_third_column(a in prop::array::uniform6(-3.2f64..3.2)) {
            let x = pose(a);
            let column = Kinematics::new(&x).R.column(2).into_owned();
            // The same bits: a recorded wave elevation does not depend on which one is used.
            prop_assert_eq!(axis_direction(&x), column);
        }

        #[test]
        fn rotation_is_yaw_pitch_roll_about_fixed_axes(a in prop::array::uniform3(-1.5f64..1.5)) {
            use nalgebra::{Rotation3, Unit};
            let axis = |v: Vector3<f64>, angle| Rotation3::from_axis_angle(&Unit::new_normalize(v), angle);
            let expected = axis(Vector3::z(), a[2]) * axis(Vector3::y(), a[1]) * axis(Vector3::x(), a[0]);
            let k = Kinematics::new(&pose([0.0, 0.0, 0.0, a[0], a[1], a[2]]));
            prop_assert!((k.R - expected.matrix()).amax() < 1e-14);
        }

        #[test]
        fn point_force_derivative_is_the_chain_rule(
            a in prop::array::uniform6(-0.5f64..0.5),
            r in prop::array::uniform3(-30.0f64..30.0),
            f in prop::array::uniform3(-1e3f64..1e3),
            m in prop::array::uniform9(-1e2f64..1e2),
        ) {
            let k = Kinematics::new(&pose(a));
            let (r, F, A) = (Vector3::from_row_slice(&r), Vector3::from_row_slice(&f), Matrix3::from_row_slice(&m));
            let J = k.jacobian(&r);
            let mut one = PointForces::<true>::default();
            one.add(&k, &r, &F, &A);
            let (Q, dQ) = one.generalized(&k);
            prop_assert!((Q - J.transpose() * F).amax() < 1e-9 * (1.0 + Q.amax()));
            let expected = J.transpose() * A * J + k.geometric_stiffness(&r, &F);
            prop_assert!((dQ - expected).amax() < 1e-9 * (1.0 + expected.amax()));
            // A sum over points is the sum of their terms, across blocks of `POINT_LANES`.
            let points = [
                (r, F, A),
                (Vector3::new(r.z, -r.x, 0.5 * r.y), F.yzx(), A.transpose()),
                (-r, 2.0 * F, 0.3 * A),
                (r.yzx(), -F, -A),
                (1.5 * r.zxy(), F.zxy(), 2.0 * A.transpose()),
                (0.5 * r, F.yzx() - F, A * A.transpose() * 1e-2),
            ];
            let (mut Q, mut expected) = (Vector6::zeros(), Matrix6::zeros());
            for (r, F, A) in &points {
                let J = k.jacobian(r);
                Q += J.transpose() * F;
                expected += J.transpose() * A * J + k.geometric_stiffness(r, F);
            }
            for isa in InstructionSet::ALL {
                let Some((sum_Q, sum_dQ)) = isa.run(|| {
                    let mut sum = PointForces::<true>::default();
                    for (r, F, A) in &points {
                        sum.add(&k, r, F, A);
                    }
                    sum.generalized(&k)
                }) else {
                    continue;
                };
                prop_assert!((sum_Q - Q).amax() < 1e-9 * (1.0 + Q.amax()));
                prop_assert!((sum_dQ - expected).amax() < 1e-9 * (1.0 + expected.amax()));
                // Without the tangent, the same bits of Q (across blocks, and after a clear).
                let alone = isa.run(|| {
                    let mut sum = PointForces::<false>::default();
                    for (r, F, _) in points.iter().rev() {
                        sum.add(&k, r, &(2.0 * F));
                    }
                    let _ = sum.generalized(&k);
                    sum.clear();
                    for (r, F, _) in &points {
                        sum.add(&k, r, F);
                    }
                    sum.generalized(&k)
                });
                prop_assert_eq!(alone, Some(sum_Q));
                // Kept and cleared, after a finished sum and after one abandoned halfway, the
                // sums are a fresh one's, bit for bit.
                let reused = isa.run(|| {
                    let mut sum = PointForces::<true>::default();
                    for (r, F, A) in points.iter().rev() {
                        sum.add(&k, r, &(3.0 * F), A);
                    }
                    let _ = sum.generalized(&k);
                    sum.clear();
                    for (r, F, A) in &points[..5] {
                        sum.add(&k, r, F, &A.transpose());
                    }
                    sum.clear();
                    for (r, F, A) in &points {
                        sum.add(&k, r, F, A);
                    }
                    sum.generalized(&k)
                });
                prop_assert_eq!(reused, Some((sum_Q, sum_dQ)));
            }
            // Nothing added, nothing summed.
            prop_assert_eq!(PointForces::<true>::default().generalized(&k), (Vector6::zeros(), Matrix6::zeros()));
            prop_assert_eq!(PointForces::<false>::default().generalized(&k), Vector6::zeros());
        }

        #[test]
        fn jacobian_and_second_derivatives_match_central_differences(
            a in prop::array::uniform6(-0.5f64..0.5),
            r in prop::array::uniform3(-30.0f64..30.0),
            f in prop::array::uniform3(-1e3f64..1e3),
        ) {
            let x = pose(a);
            let r = Vector3::from_row_slice(&r);
            let F = Vector3::from_row_slice(&f);
            let k = Kinematics::new(&x);
            let h = 1e-6;
            let J = k.jacobian(&r);
            let G = k.geometric_stiffness(&r, &F);
            for j in 0..6 {
                let mut xp = x; xp[j] += h;
                let mut xm = x; xm[j] -= h;
                let kp = Kinematics::new(&xp);
                let km = Kinematics::new(&xm);
                let dp = (kp.point(&r) - km.point(&r)) / (2.0 * h);
                prop_assert!((dp - J.column(j)).norm() < 1e-6 * (1.0 + r.norm()));
                let dQ = (kp.generalized_force(&r, &F) - km.generalized_force(&r, &F)) / (2.0 * h);
                prop_assert!((dQ - G.column(j)).norm() < 1e-5 * (1.0 + r.norm() * F.norm()));
            }
        }
    }
}
