//! Structural damping from the initial mass and stiffness (paper eq. 19).
//!
//! Modal: `Phi^T C Phi = diag(2 xi omega_i m_i)`; with M-orthonormal shapes (`m_i = 1`) and
//! `Phi^-1 = Phi^T M` this is `C = M Phi diag(2 xi omega_i) Phi^T M`.
//! Rayleigh: `C = a M + b K` with `a = 2 xi w1 w2 / (w1 + w2)`, `b = 2 xi / (w1 + w2)`, which
//! gives the ratio xi exactly at w1 and w2.
#![allow(non_snake_case)]

use nalgebra::Matrix6;

use crate::error::{SimError, shown};
use crate::modal::Modes;
use crate::spec::DampingSpec;

/// `[damping]`'s rules: `ratio` in `[0, 1)`, and `rayleigh_periods`, where given (whatever the
/// form), `[T1, T2]` with `0 < T1 < T2` finite (s); returns those periods.
///
/// # Errors
/// [`SimError::InvalidInput`] naming `damping.ratio` or `damping.rayleigh_periods`.
pub fn rules(damping: &DampingSpec) -> Result<Option<[f64; 2]>, SimError> {
    crate::ranges::judge("damping.ratio", "damping.ratio", damping.ratio)?;
    match damping.rayleigh_periods {
        Some([t1, t2]) if !(t1 > 0.0 && t2 > t1 && t2.is_finite()) => Err(SimError::invalid_input(
            "damping.rayleigh_periods",
            format!("[{}, {}]", shown(t1), shown(t2)).as_str(),
            "must be [T1, T2] with 0 < T1 < T2",
            &[],
        )),
        periods => Ok(periods),
    }
}

/// `C = M Phi diag(2 xi omega_i) Phi^T M` (N s/m, N m s/rad).
#[must_use]
pub fn modal_damping(M: &Matrix6<f64>, modes: &Modes, ratio: f64) -> Matrix6<f64> {
    let diagonal = Matrix6::from_diagonal(&(modes.omega * (2.0 * ratio)));
    let MPhi = M * modes.shapes;
    MPhi * diagonal * MPhi.transpose()
}

/// `C = a M + b K` with the ratio `ratio` at the circular frequencies `omega1`, `omega2` (rad/s).
#[must_use]
pub fn rayleigh_damping(
    M: &Matrix6<f64>,
    K: &Matrix6<f64>,
    ratio: f64,
    omega1: f64,
    omega2: f64,
) -> Matrix6<f64> {
    let a = 2.0 * ratio * omega1 * omega2 / (omega1 + omega2);
    let b = 2.0 * ratio / (omega1 + omega2);
    M * a + K * b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::modal::modes;
    use crate::modal::tests::coupled_pair as system;
    use approx::assert_relative_eq;

    #[test]
    fn modal_damping_is_diagonal_in_modal_coordinates() {
        let (M, K) = system();
        let m = modes(&M, &K).unwrap();
        let C = modal_damping(&M, &m, 0.05);
        let modal = m.shapes.transpose() * C * m.shapes;
        for i in 0..6 {
            for j in 0..6 {
                let expected = if i == j { 2.0 * 0.05 * m.omega[i] } else { 0.0 };
                assert_relative_eq!(modal[(i, j)], expected, epsilon = 1e-12);
            }
        }
        assert_relative_eq!(C, C.transpose(), epsilon = 1e-12);
    }

    #[test]
    fn rayleigh_damping_has_the_ratio_at_both_frequencies() {
        let (M, K) = system();
        let m = modes(&M, &K).unwrap();
        let (w1, w2) = (m.omega[1], m.omega[4]);
        let C = rayleigh_damping(&M, &K, 0.03, w1, w2);
        let modal = m.shapes.transpose() * C * m.shapes;
        assert_relative_eq!(modal[(1, 1)] / (2.0 * w1), 0.03, epsilon = 1e-12);
        assert_relative_eq!(modal[(4, 4)] / (2.0 * w2), 0.03, epsilon = 1e-12);
    }
}
