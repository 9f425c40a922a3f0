//! The structural system the integrator advances.

use nalgebra::{SMatrix, SVector};

/// A structural system `M x'' + C x' = L(t, x, x')` with `N` degrees of freedom.
///
/// `M` and `C` are constant; everything else (external load minus the restoring force, linear
/// or not) is the load `L`. The integrator reads [`mass`](Self::mass) and
/// [`damping`](Self::damping) once, when it is built, and calls [`load`](Self::load) (or
/// [`force`](Self::force), where it keeps an earlier tangent) once per iteration.
pub trait StructuralSystem<const N: usize> {
    /// The system's own failure (for the spar: a mooring line that cannot be solved, ...).
    type Error: std::error::Error + 'static;

    /// The constant mass matrix `M` (kg, kg m, kg m^2 for the spar), with added mass.
    fn mass(&self) -> &SMatrix<f64, N, N>;

    /// The constant damping matrix `C` (N s/m, ...).
    fn damping(&self) -> &SMatrix<f64, N, N>;

    /// The load `L(t, x, v)` and its tangent at `(t, x, v)`.
    ///
    /// `&mut self` lets a system cache work between calls (warm starts of inner solvers);
    /// the integrator may call it several times per step at trial states that are not kept.
    ///
    /// # Errors
    /// The system's own; the integrator returns it as [`NewmarkError::System`] and leaves its
    /// state at the last completed step.
    ///
    /// [`NewmarkError::System`]: crate::NewmarkError::System
    fn load(
        &mut self,
        time: f64,
        displacement: &SVector<f64, N>,
        velocity: &SVector<f64, N>,
    ) -> Result<Load<N>, Self::Error>;

    /// The force `L(t, x, v)` of [`load`](Self::load) alone (its bits), for an iteration that
    /// reuses an earlier tangent ([`NewmarkConfig::tangent_interval`]). The default calls
    /// `load`; a system whose tangent is costly skips it here.
    ///
    /// # Errors
    /// As [`load`](Self::load).
    ///
    /// [`NewmarkConfig::tangent_interval`]: crate::NewmarkConfig::tangent_interval
    fn force(
        &mut self,
        time: f64,
        displacement: &SVector<f64, N>,
        velocity: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, Self::Error> {
        self.load(time, displacement, velocity)
            .map(|load| load.force)
    }
}

/// The load at one state, with its tangent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Load<const N: usize> {
    /// `L(t, x, v)` (N, N m for the spar).
    pub force: SVector<f64, N>,
    /// Tangent stiffness `K_t = -dL/dx` (N/m, N m/rad, ...). [`IterationScheme::Paper`] uses
    /// only the one returned at the initial state, Newton those of the iterations that take a
    /// tangent ([`NewmarkConfig::tangent_interval`](crate::NewmarkConfig::tangent_interval)).
    ///
    /// [`IterationScheme::Paper`]: crate::IterationScheme::Paper
    pub stiffness: SMatrix<f64, N, N>,
    /// Tangent damping `C_t = -dL/dv` (N s/m, ...), if the load depends on the velocity
    /// (Morison drag); `None` means zero. Only Newton uses it, at the iterations that take a
    /// tangent.
    pub damping: Option<SMatrix<f64, N, N>>,
}
