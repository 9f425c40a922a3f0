//! Natural periods and mode shapes: the generalized eigenproblem `K phi = omega^2 M phi`.
//!
//! `M` (6x6, symmetric positive definite) is factored `M = L L^T` (faer Cholesky); the symmetric
//! part of `K` is transformed to `A = L^-1 K L^-T`, whose self-adjoint eigendecomposition
//! `A y = lambda y` gives `omega = sqrt(lambda)` and the M-orthonormal shapes `phi = L^-T y`
//! (`phi_i^T M phi_j = delta_ij`). Each mode is assigned to the degree of freedom that holds the
//! largest share of its kinetic energy, `e_i = phi_i (M phi)_i` (the shares sum to one).
#![allow(non_snake_case)]

use faer::{Mat, Side};
use nalgebra::{Matrix6, Vector6};

use crate::error::SimError;

/// Natural frequencies and M-orthonormal mode shapes, ordered by degree of freedom.
#[derive(Clone, Debug)]
pub struct Modes {
    /// omega of the mode assigned to each DOF (rad/s); zero for a DOF without restoring (an
    /// eigenvalue within `6 eps` of the largest).
    pub omega: Vector6<f64>,
    /// Column i is the mode assigned to DOF i, normalised to `phi^T M phi = 1`.
    pub shapes: Matrix6<f64>,
}

impl Modes {
    /// The shapes scaled for output: column i, the mode assigned to DOF i, divided by its own
    /// DOF's component, so that component is 1 (1 m of surge in the surge mode, 1 rad of pitch
    /// in the pitch mode) and the others are in m or rad per unit of it. A mode whose own
    /// component is zero (not met: a mode is assigned to the DOF with the largest share of its
    /// energy) is scaled by its largest component instead.
    #[must_use]
    pub fn normalised_shapes(&self) -> Matrix6<f64> {
        let mut shapes = self.shapes;
        for (dof, mut column) in shapes.column_iter_mut().enumerate() {
            let own = column[dof];
            let scale = if own == 0.0 {
                column
                    .iter()
                    .copied()
                    .fold(0.0, |a: f64, b| if b.abs() > a.abs() { b } else { a })
            } else {
                own
            };
            column /= scale;
        }
        shapes
    }

    /// Natural periods `2 pi / omega` (s); infinite where a DOF has no restoring.
    #[must_use]
    pub fn periods(&self) -> Vector6<f64> {
        self.omega.map(|w| {
            if w > 0.0 {
                std::f64::consts::TAU / w
            } else {
                f64::INFINITY
            }
        })
    }
}

fn to_faer(A: &Matrix6<f64>) -> Mat<f64> {
    Mat::from_fn(6, 6, |i, j| A[(i, j)])
}

/// Solves the generalized eigenproblem of the mass `M` and the stiffness `K` (its symmetric part).
pub fn modes(M: &Matrix6<f64>, K: &Matrix6<f64>) -> Result<Modes, SimError> {
    let llt = to_faer(M)
        .llt(Side::Lower)
        .map_err(|_| SimError::MassNotPositiveDefinite)?;
    let L = llt.L();
    // L^-1 by forward substitution (6x6).
    let mut Linv = Matrix6::<f64>::zeros();
    for col in 0..6 {
        for row in col..6 {
            let mut sum = if row == col { 1.0 } else { 0.0 };
            for k in col..row {
                sum -= L[(row, k)] * Linv[(k, col)];
            }
            Linv[(row, col)] = sum / L[(row, row)];
        }
    }
    let K_sym = 0.5 * (K + K.transpose());
    let A = Linv * K_sym * Linv.transpose();
    let evd = to_faer(&A)
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| SimError::EigenNotConverged)?;
    let eigenvalues = evd.S().column_vector();
    let U = evd.U();
    let Y = Matrix6::from_fn(|i, j| U[(i, j)]);
    let Phi = Linv.transpose() * Y;

    // Energy share of each DOF (row) in each mode (column).
    let MPhi = M * Phi;
    let share = Matrix6::from_fn(|i, j| (Phi[(i, j)] * MPhi[(i, j)]).abs());
    let mut pairs: Vec<(usize, usize)> = (0..6).flat_map(|i| (0..6).map(move |j| (i, j))).collect();
    pairs.sort_by(|a, b| share[*b].total_cmp(&share[*a]));
    let mut dof_of_mode = [usize::MAX; 6];
    let mut mode_of_dof = [usize::MAX; 6];
    for (dof, mode) in pairs {
        if dof_of_mode[mode] == usize::MAX && mode_of_dof[dof] == usize::MAX {
            dof_of_mode[mode] = dof;
            mode_of_dof[dof] = mode;
        }
    }
    // An eigenvalue within the rounding of the largest is a mode without restoring: a yaw with
    // every fairlead on the axis comes out at 1e-22 of the largest (the rounding of the
    // stiffness's cross terms), of either sign.
    let largest = (0..6).fold(0.0_f64, |m, i| m.max(eigenvalues[i].abs()));
    let floor = 6.0 * f64::EPSILON * largest;
    let mut omega = Vector6::zeros();
    let mut shapes = Matrix6::zeros();
    for dof in 0..6 {
        let mode = mode_of_dof[dof];
        let eigenvalue = eigenvalues[mode];
        omega[dof] = if eigenvalue > floor {
            eigenvalue.sqrt()
        } else {
            0.0
        };
        shapes.set_column(dof, &Phi.column(mode));
    }
    Ok(Modes { omega, shapes })
}

/// The paper's natural periods: each DOF alone, `T_i = 2 pi sqrt(M_ii / K_ii)` (s), infinite where
/// `K_ii <= 0`.
#[must_use]
pub fn diagonal_periods(M: &Matrix6<f64>, K: &Matrix6<f64>) -> Vector6<f64> {
    Vector6::from_fn(|i, _| {
        if K[(i, i)] > 0.0 {
            std::f64::consts::TAU * (M[(i, i)] / K[(i, i)]).sqrt()
        } else {
            f64::INFINITY
        }
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// A diagonal mass and a stiffness with a surge-pitch coupling, shared with the damping tests.
    pub(crate) fn coupled_pair() -> (Matrix6<f64>, Matrix6<f64>) {
        let M = Matrix6::from_diagonal(&Vector6::new(2.0, 3.0, 1.0, 5.0, 5.0, 4.0));
        let mut K = Matrix6::from_diagonal(&Vector6::new(8.0, 3.0, 9.0, 20.0, 45.0, 4.0));
        K[(0, 4)] = 2.0;
        K[(4, 0)] = 2.0;
        (M, K)
    }

    #[test]
    fn uncoupled_system_gives_the_single_dof_frequencies() {
        let M = Matrix6::from_diagonal(&Vector6::new(2.0, 3.0, 1.0, 5.0, 7.0, 4.0));
        let K = Matrix6::from_diagonal(&Vector6::new(8.0, 27.0, 9.0, 20.0, 7.0, 100.0));
        let m = modes(&M, &K).unwrap();
        for i in 0..6 {
            assert_relative_eq!(m.omega[i], (K[(i, i)] / M[(i, i)]).sqrt(), epsilon = 1e-12);
        }
        assert_relative_eq!(
            diagonal_periods(&M, &K)[0],
            std::f64::consts::PI,
            epsilon = 1e-12
        );
    }

    #[test]
    fn shapes_are_m_orthonormal_eigenvectors() {
        let (M, K) = coupled_pair();
        let m = modes(&M, &K).unwrap();
        let Phi = m.shapes;
        assert_relative_eq!(
            Phi.transpose() * M * Phi,
            Matrix6::identity(),
            epsilon = 1e-12
        );
        for i in 0..6 {
            let phi = Phi.column(i);
            let residual = K * phi - m.omega[i].powi(2) * (M * phi);
            assert!(residual.norm() < 1e-10, "mode {i}: {residual}");
        }
        // The surge-pitch pair: 2x2 closed form det(K - w2 M) = 0.
        let (a, b, c) = (2.0 * 5.0, -(8.0 * 5.0 + 45.0 * 2.0), 8.0 * 45.0 - 4.0);
        let disc: f64 = b * b - 4.0 * a * c;
        let w2_low = (-b - disc.sqrt()) / (2.0 * a);
        let w2_high = (-b + disc.sqrt()) / (2.0 * a);
        assert_relative_eq!(m.omega[0].powi(2), w2_low, epsilon = 1e-12);
        assert_relative_eq!(m.omega[4].powi(2), w2_high, epsilon = 1e-12);
    }

    #[test]
    fn normalised_shapes_are_eigenvectors_with_a_unit_own_component() {
        let (M, K) = coupled_pair();
        let m = modes(&M, &K).unwrap();
        let shapes = m.normalised_shapes();
        for dof in 0..6 {
            let phi = shapes.column(dof);
            assert_eq!(phi[dof], 1.0, "mode {dof}");
            let residual = K * phi - m.omega[dof].powi(2) * (M * phi);
            assert!(
                residual.norm() < 1e-12 * (K * phi).norm(),
                "mode {dof}: {residual}"
            );
        }
        // The surge-pitch pair's low mode, by hand: (K - w2 M) phi = 0 on its surge row,
        // (8 - 2 w2) + 2 phi_pitch = 0.
        let w2 = m.omega[0].powi(2);
        assert_relative_eq!(shapes[(4, 0)], -(8.0 - 2.0 * w2) / 2.0, epsilon = 1e-12);
    }

    #[test]
    fn paper_a_modes_solve_k_phi_equal_omega2_m_phi_with_k_by_differences() {
        // K by central differences of the still-water restoring force about the equilibrium
        // (its symmetric part, as the eigenproblem takes it), apart from the analytic tangent
        // the modes were found with: each normalised mode leaves a residual
        // |K phi - omega^2 M phi| within 1e-6 of |K phi| (measured below 1e-8: the differences'
        // truncation and the line table's interpolation).
        use spardyn_body::Kinematics;
        let spar = crate::model::Spar::build(&crate::reference::paper_a()).unwrap();
        let eq = spar.equilibrium;
        let periods = spar.periods(&eq).unwrap();
        let mut states = spar.mooring_states();
        let mut force = |x: &Vector6<f64>| {
            spar.restoring_force(x, &Kinematics::new(x), &mut states)
                .unwrap()
        };
        let steps = [1e-3, 1e-3, 1e-3, 1e-5, 1e-5, 1e-5];
        let mut K = Matrix6::zeros();
        for j in 0..6 {
            let mut up = eq;
            let mut down = eq;
            up[j] += steps[j];
            down[j] -= steps[j];
            K.set_column(j, &(-(force(&up) - force(&down)) / (2.0 * steps[j])));
        }
        let K = 0.5 * (K + K.transpose());
        for dof in 0..6 {
            let phi = periods.modes.column(dof);
            assert_eq!(phi[dof], 1.0);
            let omega = std::f64::consts::TAU / periods.eigen[dof];
            let residual = K * phi - omega.powi(2) * (spar.mass * phi);
            let relative = residual.norm() / (K * phi).norm();
            assert!(
                relative < 1e-6,
                "mode {dof}: relative residual {relative:e}"
            );
        }
    }

    #[test]
    fn a_dof_without_restoring_has_an_infinite_period() {
        let M = Matrix6::identity();
        let mut K = Matrix6::identity();
        K[(5, 5)] = 0.0;
        let m = modes(&M, &K).unwrap();
        assert!(m.periods()[5].is_infinite());
        assert!(diagonal_periods(&M, &K)[5].is_infinite());
    }

    #[test]
    fn indefinite_mass_is_an_error() {
        let M = -Matrix6::<f64>::identity();
        assert!(matches!(
            modes(&M, &Matrix6::identity()),
            Err(SimError::MassNotPositiveDefinite)
        ));
    }
}
