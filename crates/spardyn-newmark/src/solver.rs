//! The integrator: one iterated Newmark step at a time.

use nalgebra::{SMatrix, SVector};

use crate::config::{Constants, IterationScheme, NewmarkConfig};
use crate::error::NewmarkError;
use crate::state::{NewmarkState, StepInfo};
use crate::system::{Load, StructuralSystem};

/// The iterative Newmark-beta integrator of a [`StructuralSystem`] with `N` degrees of freedom.
///
/// Built at an initial state with [`new`](Self::new), advanced by [`step`](Self::step), one
/// time step `dt` at a time. A failed step returns the error and leaves the state unchanged.
#[derive(Clone, Debug)]
pub struct Newmark<S, const N: usize> {
    system: S,
    config: NewmarkConfig<N>,
    constants: Constants,
    mass: SMatrix<f64, N, N>,
    damping: SMatrix<f64, N, N>,
    /// `a0 M + a1 C`, the part of the effective stiffness that never changes.
    inertia_damping: SMatrix<f64, N, N>,
    /// Its largest entry, the scale of the singularity test.
    inertia_damping_scale: f64,
    /// The inverse of the effective stiffness last made from a tangent, for the iterations
    /// that take none: `(K_0 + a0 M + a1 C)^-1` for [`IterationScheme::Paper`], made at the
    /// start; for [`IterationScheme::Newton`] the last completed step's that evaluated a
    /// tangent (made only if [`NewmarkConfig::tangent_interval`] is above 1: at 1 none is
    /// reused). An inverse rather than the factors: a product is cheaper than two
    /// substitutions, and the fixed point of the iteration is `r(x) = 0` whatever matrix
    /// multiplies the residual, so its rounding, like an older tangent, only affects the rate.
    kept: Option<SMatrix<f64, N, N>>,
    state: NewmarkState<N>,
    /// The acceleration of the step before the last (the initial one before the first step),
    /// which the predictor extrapolates from.
    previous_acceleration: SVector<f64, N>,
    /// The row order partial pivoting gave the last effective stiffness ([`factor_in_order`]).
    pivot_order: [usize; N],
    initial_time: f64,
    /// Completed steps; the time is `initial_time + steps dt`, which does not drift as a running
    /// sum would.
    steps: u64,
}

impl<S, const N: usize> Newmark<S, N>
where
    S: StructuralSystem<N>,
{
    /// Starts at time `time` (s) from `displacement` and `velocity`.
    ///
    /// Validates the configuration, reads `M` and `C`, and evaluates the load once for the
    /// initial acceleration `a_0 = M^-1 (L(t_0, x_0, v_0) - C v_0)` (and, for
    /// [`IterationScheme::Paper`], the frozen tangent `K_0`).
    ///
    /// # Errors
    /// [`NewmarkError::InvalidConfig`] for a bad configuration or a non-finite `time`,
    /// [`NewmarkError::NonFinite`] for a non-finite initial state, `M`, `C`, initial load or
    /// initial acceleration,
    /// [`NewmarkError::SingularMass`], [`NewmarkError::SingularEffectiveStiffness`] (frozen
    /// matrix), [`NewmarkError::System`].
    pub fn new(
        mut system: S,
        config: NewmarkConfig<N>,
        time: f64,
        displacement: SVector<f64, N>,
        velocity: SVector<f64, N>,
    ) -> Result<Self, NewmarkError<S::Error>> {
        if let Some((field, value)) = config.first_invalid() {
            return Err(NewmarkError::InvalidConfig { field, value });
        }
        if !time.is_finite() {
            return Err(NewmarkError::InvalidConfig {
                field: "time",
                value: time,
            });
        }
        let mass = *system.mass();
        let damping = *system.damping();
        for values in [
            displacement.as_slice(),
            velocity.as_slice(),
            mass.as_slice(),
            damping.as_slice(),
        ] {
            ensure_finite::<S::Error, N>(values, time)?;
        }
        let load = system
            .load(time, &displacement, &velocity)
            .map_err(NewmarkError::System)?;
        ensure_finite_load(&load, time)?;
        let acceleration = solve(mass, load.force - damping * velocity, mass.amax())
            .ok_or(NewmarkError::SingularMass { time })?;
        ensure_finite::<S::Error, N>(acceleration.as_slice(), time)?;

        let constants = Constants::new(config.beta, config.gamma, config.time_step);
        let inertia_damping = constants.a0 * mass + constants.a1 * damping;
        let inertia_damping_scale = largest_magnitude(inertia_damping.as_slice());
        let kept = match config.iteration {
            // The first step evaluates its own.
            IterationScheme::Newton => None,
            IterationScheme::Paper => Some(
                factor(
                    load.stiffness + inertia_damping,
                    largest_magnitude(load.stiffness.as_slice()) + inertia_damping_scale,
                )
                .ok_or(NewmarkError::SingularEffectiveStiffness { time })?
                .inverse(),
            ),
        };
        Ok(Self {
            system,
            config,
            constants,
            mass,
            damping,
            inertia_damping,
            inertia_damping_scale,
            kept,
            state: NewmarkState {
                time,
                displacement,
                velocity,
                acceleration,
            },
            previous_acceleration: acceleration,
            pivot_order: std::array::from_fn(|i| i),
            initial_time: time,
            steps: 0,
        })
    }

    /// Advances the state by one time step `dt`.
    ///
    /// Solves `r(x) = L(t + dt, x, v(x)) - M a(x) - C v(x) = 0` for the displacement `x` at
    /// `t + dt`, from the predictor `x = x_n + dt v_n + dt^2/4 (3 a_n - a_{n-1})` (the
    /// acceleration extrapolated linearly; `a_{n-1} = a_n` at the first step),
    /// until the relative change of `x` in one iteration is below the tolerance. Which
    /// iterations evaluate the tangent is [`NewmarkConfig::tangent_interval`]'s.
    ///
    /// # Errors
    /// [`NewmarkError::NotConverged`], [`NewmarkError::SingularEffectiveStiffness`],
    /// [`NewmarkError::NonFinite`] (load, tangent or correction; the tangent where it is
    /// evaluated), [`NewmarkError::System`].
    /// The state is unchanged after an error.
    pub fn step(&mut self) -> Result<StepInfo, NewmarkError<S::Error>> {
        let dt = self.config.time_step;
        let time = self.initial_time + (self.steps + 1) as f64 * dt;
        let Constants {
            a0,
            a1,
            a2,
            a3,
            a6,
            a7,
            ..
        } = self.constants;
        let NewmarkState {
            displacement: start,
            velocity: start_velocity,
            acceleration: start_acceleration,
            ..
        } = self.state;
        // The Newmark relations are affine in the increment u = x - x_n:
        // a = a0 u + acceleration_offset, v = a1 u + velocity_offset (a7 a0 = a1), which
        // avoids the cancellation of `(a0 M + a1 C) x - R^` when dt is small.
        let acceleration_offset = -a2 * start_velocity - a3 * start_acceleration;
        let velocity_offset = start_velocity + a6 * start_acceleration + a7 * acceleration_offset;
        // The acceleration at `t + dt` extrapolated linearly, `2 a_n - a_{n-1}`, in
        // `u = dt v_n + dt^2/4 (a_n + a_{n+1})`.
        let mut increment = dt * start_velocity
            + (0.25 * dt * dt) * (3.0 * start_acceleration - self.previous_acceleration);
        // A step whose first iteration takes a tangent (Newton's, every `tangent_interval`).
        let tangent_due = self
            .steps
            .is_multiple_of(self.config.tangent_interval as u64);
        let mut fresh = None;
        let mut tangents = 0;
        let mut worst = (0, f64::INFINITY);
        for iteration in 1..=self.config.maximum_iterations {
            let acceleration = a0 * increment + acceleration_offset;
            let velocity = a1 * increment + velocity_offset;
            let displacement = start + increment;
            let residual =
                |force: SVector<f64, N>| force - self.mass * acceleration - self.damping * velocity;
            let kept = self.kept.as_ref();
            let reuse = match self.config.iteration {
                IterationScheme::Paper => kept,
                IterationScheme::Newton if iteration == 1 && !tangent_due => kept,
                IterationScheme::Newton => None,
            };
            let correction = match reuse {
                Some(kept) => {
                    let force = self
                        .system
                        .force(time, &displacement, &velocity)
                        .map_err(NewmarkError::System)?;
                    let correction = kept * residual(force);
                    // A non-finite force leaves a non-finite correction.
                    if !all_finite(correction.as_slice()) {
                        ensure_finite::<S::Error, N>(force.as_slice(), time)?;
                        ensure_finite::<S::Error, N>(correction.as_slice(), time)?;
                    }
                    correction
                }
                None => {
                    tangents += 1;
                    let load = self
                        .system
                        .load(time, &displacement, &velocity)
                        .map_err(NewmarkError::System)?;
                    let mut effective = load.stiffness + self.inertia_damping;
                    let mut scale =
                        largest_magnitude(load.stiffness.as_slice()) + self.inertia_damping_scale;
                    if let Some(tangent_damping) = load.damping {
                        effective += a1 * tangent_damping;
                        scale += a1 * largest_magnitude(tangent_damping.as_slice());
                    }
                    fresh = factor_in_order(effective, scale, &mut self.pivot_order);
                    let correction = fresh.as_ref().map(|lu| lu.solve(&residual(load.force)));
                    // A non-finite entry of the load the correction was made from leaves it
                    // singular or non-finite (every entry takes part in the elimination, and NaN
                    // and infinity propagate), so the load is searched only then, for the error
                    // to name it.
                    match correction {
                        Some(correction) if all_finite(correction.as_slice()) => correction,
                        _ => {
                            ensure_finite_load(&load, time)?;
                            let correction = correction
                                .ok_or(NewmarkError::SingularEffectiveStiffness { time })?;
                            ensure_finite::<S::Error, N>(correction.as_slice(), time)?;
                            correction
                        }
                    }
                }
            };
            increment += correction;
            let displacement = start + increment;
            worst = largest_relative_change(
                &correction,
                &displacement,
                &self.config.displacement_scale,
            );
            if worst.1 <= self.config.tolerance {
                let state = NewmarkState {
                    time,
                    displacement,
                    velocity: a1 * increment + velocity_offset,
                    acceleration: a0 * increment + acceleration_offset,
                };
                // A finite correction can still overflow the state.
                for values in [
                    state.displacement.as_slice(),
                    state.velocity.as_slice(),
                    state.acceleration.as_slice(),
                ] {
                    ensure_finite::<S::Error, N>(values, time)?;
                }
                if let Some(lu) = fresh.filter(|_| self.config.tangent_interval > 1) {
                    self.kept = Some(lu.inverse());
                }
                self.previous_acceleration = start_acceleration;
                self.state = state;
                self.steps += 1;
                return Ok(StepInfo {
                    iterations: iteration,
                    tangents,
                    increment_norm: worst.1,
                });
            }
        }
        Err(NewmarkError::NotConverged {
            time,
            dof: worst.0,
            residual: worst.1,
            iterations: self.config.maximum_iterations,
        })
    }
}

impl<S, const N: usize> Newmark<S, N> {
    /// The state at the last completed step.
    pub fn state(&self) -> &NewmarkState<N> {
        &self.state
    }

    /// The configuration the integrator runs with.
    pub fn config(&self) -> &NewmarkConfig<N> {
        &self.config
    }

    /// The structural system.
    pub fn system(&self) -> &S {
        &self.system
    }

    /// The structural system, mutably (to read or reset its caches). `M` and `C` were read at
    /// construction: changing them here has no effect on the integration.
    pub fn system_mut(&mut self) -> &mut S {
        &mut self.system
    }

    /// Gives the structural system back.
    pub fn into_system(self) -> S {
        self.system
    }
}

/// Independent partial results of the reductions below, so that their loops vectorize and
/// their chains of dependent operations are a quarter as long.
const LANES: usize = 4;

/// Whether every entry is finite: `0 v` is 0 for every finite `v` and NaN otherwise, summed in
/// lanes.
#[inline]
fn all_finite(values: &[f64]) -> bool {
    let (blocks, rest) = values.as_chunks::<LANES>();
    let mut lanes = [0.0; LANES];
    for block in blocks {
        for l in 0..LANES {
            lanes[l] += 0.0 * block[l];
        }
    }
    for (l, value) in rest.iter().enumerate() {
        lanes[l] += 0.0 * value;
    }
    lanes.iter().sum::<f64>() == 0.0
}

/// `NonFinite` for the first non-finite entry of a column-major `N`-row array, reported by row.
fn ensure_finite<E, const N: usize>(values: &[f64], time: f64) -> Result<(), NewmarkError<E>> {
    // The sums for the common case, the search only when something is wrong.
    if all_finite(values) {
        return Ok(());
    }
    match values.iter().position(|value| !value.is_finite()) {
        Some(index) => Err(NewmarkError::NonFinite {
            time,
            dof: index % N,
        }),
        None => Ok(()),
    }
}

/// `NonFinite` for the load's force and tangent.
fn ensure_finite_load<E, const N: usize>(load: &Load<N>, time: f64) -> Result<(), NewmarkError<E>> {
    ensure_finite::<E, N>(load.force.as_slice(), time)?;
    ensure_finite::<E, N>(load.stiffness.as_slice(), time)?;
    match &load.damping {
        Some(damping) => ensure_finite::<E, N>(damping.as_slice(), time),
        None => Ok(()),
    }
}

/// `max |v|`, NaN entries skipped (a plain loop in lanes: nalgebra's `amax` goes through
/// generic SIMD traits and is several times slower on a 6x6 matrix).
fn largest_magnitude(values: &[f64]) -> f64 {
    let (blocks, rest) = values.as_chunks::<LANES>();
    let mut lanes = [0.0_f64; LANES];
    let mut take = |l: usize, value: f64| {
        if value.abs() > lanes[l] {
            lanes[l] = value.abs();
        }
    };
    for block in blocks {
        for (l, value) in block.iter().enumerate() {
            take(l, *value);
        }
    }
    for (l, value) in rest.iter().enumerate() {
        take(l, *value);
    }
    lanes.into_iter().fold(0.0, f64::max)
}

/// `(dof, max_i |dx_i| / (|x_i| + scale_i))`.
fn largest_relative_change<const N: usize>(
    correction: &SVector<f64, N>,
    displacement: &SVector<f64, N>,
    scale: &SVector<f64, N>,
) -> (usize, f64) {
    let mut worst = (0, 0.0);
    for dof in 0..N {
        let change = correction[dof].abs() / (displacement[dof].abs() + scale[dof]);
        if change > worst.1 {
            worst = (dof, change);
        }
    }
    worst
}

/// An LU factorization with partial pivoting, `P A = L U`: the multipliers of the unit lower
/// triangle `L` below the diagonal of `lu`, `U` on and above it, the reciprocals of `U`'s
/// diagonal, and `P` as the original row of each row.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Lu<const N: usize> {
    lu: SMatrix<f64, N, N>,
    reciprocals: [f64; N],
    order: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// `A^-1 rhs`: the rows permuted, then forward and back substitution. The operations on
    /// every entry are those of an elimination that carries the right-hand side along.
    #[inline(always)]
    fn solve(&self, rhs: &SVector<f64, N>) -> SVector<f64, N> {
        let a = &self.lu;
        let mut x = SVector::<f64, N>::from_fn(|i, _| rhs[self.order[i]]);
        for k in 0..N {
            for i in k + 1..N {
                x[i] -= a[(i, k)] * x[k];
            }
        }
        for k in (0..N).rev() {
            let mut sum = x[k];
            for j in k + 1..N {
                sum -= a[(k, j)] * x[j];
            }
            x[k] = sum * self.reciprocals[k];
        }
        x
    }

    /// `A^-1`, column by column with [`Lu::solve`].
    fn inverse(&self) -> SMatrix<f64, N, N> {
        let mut inverse = SMatrix::<f64, N, N>::zeros();
        for j in 0..N {
            let unit = SVector::<f64, N>::from_fn(|i, _| if i == j { 1.0 } else { 0.0 });
            inverse.set_column(j, &self.solve(&unit));
        }
        inverse
    }
}

/// The LU factorization of `matrix` with partial pivoting. `None` when a pivot is below
/// `N eps scale`: singular to working precision. `scale` is the size of the terms the matrix
/// was summed from, so that a cancellation such as `K_t = -a0 M` is caught even when it leaves
/// only rounding.
fn factor<const N: usize>(matrix: SMatrix<f64, N, N>, scale: f64) -> Option<Lu<N>> {
    eliminate::<N, true>(matrix, scale, std::array::from_fn(|i| i)).ok()
}

/// `matrix^-1 rhs` by Gaussian elimination with partial pivoting ([`factor`]).
fn solve<const N: usize>(
    matrix: SMatrix<f64, N, N>,
    rhs: SVector<f64, N>,
    scale: f64,
) -> Option<SVector<f64, N>> {
    factor(matrix, scale).map(|lu| lu.solve(&rhs))
}

/// [`factor`], with the rows taken in `order` first. Partial pivoting's row order hardly ever
/// changes between the matrices of one run (they are dominated by `a0 M + a1 C`), and with the
/// rows in that order from the start the elimination needs no swap, whose data-dependent row
/// indices keep the matrix in memory rather than in registers. Where a pivot is not the
/// strictly largest entry left in its column (a tie, or another order), the elimination is
/// redone with the swaps and `order` becomes theirs. Either way the pivot rows, and so every
/// operation, are partial pivoting's: the factors have the same bits.
fn factor_in_order<const N: usize>(
    matrix: SMatrix<f64, N, N>,
    scale: f64,
    order: &mut [usize; N],
) -> Option<Lu<N>> {
    let ordered = SMatrix::<f64, N, N>::from_fn(|i, j| matrix[(order[i], j)]);
    match eliminate::<N, false>(ordered, scale, *order) {
        Ok(lu) => Some(lu),
        Err(Stop::Singular) => None,
        Err(Stop::NeedsSwap) => {
            let lu = factor(matrix, scale)?;
            *order = lu.order;
            Some(lu)
        }
    }
}

/// Why [`eliminate`] stopped.
#[derive(Debug, PartialEq)]
enum Stop {
    Singular,
    /// Without `SWAP`: a pivot is not the strictly largest entry left in its column.
    NeedsSwap,
}

/// Columns of [`eliminate`] written out with constant indices: up to this many the compiler
/// unrolls every loop and keeps the matrix in registers.
const UNROLLED: usize = 8;

/// [`factor`]'s elimination of `matrix`, whose rows are the original rows `order`: with the
/// row swaps of partial pivoting if `SWAP` (the factors' `order` then the rows' final order),
/// else stopping at the first column whose diagonal entry is not strictly the largest left in
/// it.
fn eliminate<const N: usize, const SWAP: bool>(
    matrix: SMatrix<f64, N, N>,
    scale: f64,
    order: [usize; N],
) -> Result<Lu<N>, Stop> {
    let mut lu = Lu {
        lu: matrix,
        reciprocals: [0.0; N],
        order,
    };
    let threshold = N as f64 * f64::EPSILON * scale;
    // The first columns one call each with a literal index, so that the loops inside are
    // unrolled; a larger system's further columns in a loop.
    let mut column = |k: usize| column::<N, SWAP>(k, &mut lu, threshold);
    macro_rules! unrolled {
        ($($k:literal)*) => {
            $(if $k < N {
                column($k)?;
            })*
        };
    }
    unrolled!(0 1 2 3 4 5 6 7);
    for k in UNROLLED..N {
        column(k)?;
    }
    Ok(lu)
}

/// Column `k` of [`eliminate`]: the pivot, then the rows below it, whose multipliers are kept
/// in the column (and move with their rows).
#[inline(always)]
fn column<const N: usize, const SWAP: bool>(
    k: usize,
    lu: &mut Lu<N>,
    threshold: f64,
) -> Result<(), Stop> {
    let a = &mut lu.lu;
    let diagonal = a[(k, k)].abs();
    // The loops run over 0..N with the triangle selected by a condition, which a constant `k`
    // decides.
    if SWAP {
        let (mut pivot_row, mut pivot_magnitude) = (k, diagonal);
        for i in 0..N {
            if i > k {
                let magnitude = a[(i, k)].abs();
                if magnitude > pivot_magnitude {
                    (pivot_row, pivot_magnitude) = (i, magnitude);
                }
            }
        }
        if pivot_magnitude.is_nan() || pivot_magnitude <= threshold {
            return Err(Stop::Singular);
        }
        a.swap_rows(k, pivot_row);
        lu.order.swap(k, pivot_row);
    } else {
        // The diagonal entry strictly the largest left (false past a NaN) is partial
        // pivoting's pivot; otherwise the swaps decide, singular or not.
        let mut strict = true;
        for i in 0..N {
            if i > k {
                strict &= a[(i, k)].abs() < diagonal;
            }
        }
        if !strict {
            return Err(Stop::NeedsSwap);
        }
        if diagonal.is_nan() || diagonal <= threshold {
            return Err(Stop::Singular);
        }
    }
    // One division per pivot, kept for the back substitution: multiplications by it shorten
    // the chain of dependent divisions (rounding changes by an ulp).
    let reciprocal = 1.0 / a[(k, k)];
    lu.reciprocals[k] = reciprocal;
    for i in 0..N {
        if i > k {
            let factor = a[(i, k)] * reciprocal;
            a[(i, k)] = factor;
            for j in 0..N {
                if j > k {
                    a[(i, j)] -= factor * a[(k, j)];
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix1, Matrix2, Vector1, Vector2};

    #[test]
    fn near_singular_matrices_are_rejected() {
        // Rank one up to rounding: the last pivot is 1e-16 of the entries.
        let singular = Matrix2::new(3.0, 1.0, 1.0, 1.0 / 3.0 + 1e-16);
        assert!(solve(singular, Vector2::new(1.0, 1.0), 3.0).is_none());
        assert!(solve(Matrix2::new(f64::NAN, 0.0, 0.0, 1.0), Vector2::zeros(), 1.0).is_none());
        // A sum that cancels to rounding: 400 - 400 (1 + eps) on terms of size 400.
        let cancelled = Matrix1::new(-400.0 + 400.0 * (1.0 + f64::EPSILON));
        assert!(solve(cancelled, Vector1::new(1.0), 800.0).is_none());
        // Badly scaled but regular (units of m and rad on one spar) is fine.
        let scaled = Matrix2::new(1e4, 0.0, 0.0, 1e14);
        let x = solve(scaled, Vector2::new(1e4, 1e14), 1e14).expect("regular");
        assert_eq!(x, Vector2::new(1.0, 1.0));
    }

    #[test]
    fn solves_and_inverts_a_system_that_needs_pivoting() {
        // A zero leading entry forces a row swap; the answer is known.
        let matrix = nalgebra::Matrix3::new(0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 4.0, 0.0, 3.0);
        let expected = nalgebra::Vector3::new(1.0, -2.0, 0.5);
        let x = solve(matrix, matrix * expected, 4.0).expect("regular");
        assert!((x - expected).amax() < 1e-15);
        // The factors: P A = L U.
        let lu = factor(matrix, 4.0).expect("regular");
        let lower = nalgebra::Matrix3::from_fn(|i, j| match i.cmp(&j) {
            std::cmp::Ordering::Greater => lu.lu[(i, j)],
            std::cmp::Ordering::Equal => 1.0,
            std::cmp::Ordering::Less => 0.0,
        });
        let upper = lu.lu.upper_triangle();
        let permuted = nalgebra::Matrix3::from_fn(|i, j| matrix[(lu.order[i], j)]);
        assert!((lower * upper - permuted).amax() < 1e-15);
        for k in 0..3 {
            assert_eq!(lu.reciprocals[k], 1.0 / upper[(k, k)]);
        }
        assert!((lu.inverse() * matrix - nalgebra::Matrix3::identity()).amax() < 1e-15);
    }

    #[test]
    fn the_remembered_row_order_gives_the_pivoted_answer_bit_for_bit() {
        // Every column's largest entry off the diagonal (as a surge-pitch coupling larger than
        // the surge mass), entries of both signs and very different sizes.
        let matrix = SMatrix::<f64, 6, 6>::from_fn(|i, j| {
            let size = 10f64.powi(((i + j) % 5) as i32);
            let entry = size * ((i * 7 + j * 3) % 11 + 1) as f64 / 11.0;
            let dominant = if j == (i + 2) % 6 {
                1e6 * (i + 1) as f64
            } else {
                0.0
            };
            if (i + 2 * j) % 3 == 0 {
                dominant - entry
            } else {
                dominant + entry
            }
        });
        let rhs = SVector::<f64, 6>::from_fn(|i, _| (i as f64 - 2.5) * 1e3);
        let scale = largest_magnitude(matrix.as_slice());
        let pivoting = factor(matrix, scale).expect("regular");
        let swapped = pivoting.order;
        let pivoted = pivoting.solve(&rhs);
        assert_ne!(swapped, [0, 1, 2, 3, 4, 5], "the test needs swaps");
        assert!((matrix * pivoted - rhs).amax() < 1e-12 * rhs.amax());
        // The bits of an elimination that carries the right-hand side along.
        assert_eq!(pivoted, eliminated(matrix, rhs));
        // From the natural order: redone with the swaps, whose order is kept; in that order no
        // swap is needed. Both give partial pivoting's bits.
        let mut order = std::array::from_fn(|i| i);
        assert_eq!(factor_in_order(matrix, scale, &mut order), Some(pivoting));
        assert_eq!(order, swapped);
        let ordered = SMatrix::<f64, 6, 6>::from_fn(|i, j| matrix[(order[i], j)]);
        assert_eq!(eliminate::<6, false>(ordered, scale, order), Ok(pivoting));
        assert_eq!(factor_in_order(matrix, scale, &mut order), Some(pivoting));
        // Another matrix's order is noticed and replaced.
        let mut stale = [5, 4, 3, 2, 1, 0];
        assert_eq!(factor_in_order(matrix, scale, &mut stale), Some(pivoting));
        assert_eq!(stale, swapped);
        // A tie is left to the swaps.
        let tie = nalgebra::Matrix2::new(1.0, 2.0, -1.0, 3.0);
        assert_eq!(
            eliminate::<2, false>(tie, 3.0, [0, 1]),
            Err(Stop::NeedsSwap)
        );
        // Beyond the unrolled columns, the loop's: a 10x10 system that needs swaps.
        let large = SMatrix::<f64, 10, 10>::from_fn(|i, j| {
            let dominant = if j == (i + 3) % 10 {
                50.0 + i as f64
            } else {
                0.0
            };
            dominant + ((i * 5 + j * 7) % 13) as f64 / 13.0
        });
        let expected = SVector::<f64, 10>::from_fn(|i, _| 1.0 + i as f64);
        let x = solve(large, large * expected, 60.0).expect("regular");
        assert!((x - expected).amax() < 1e-13 * expected.amax());
    }

    #[test]
    fn the_kept_inverse_is_replaced_by_each_completed_steps_tangent_and_kept_after_a_failure() {
        use crate::test_models::forced_nonlinear_six_dof;
        let config = NewmarkConfig {
            time_step: 0.1,
            tolerance: 1e-8,
            tangent_interval: 5,
            ..NewmarkConfig::default()
        };
        let mut solver = forced_nonlinear_six_dof().integrator(config).unwrap();
        let mut refreshed_late = 0;
        for step in 0..200 {
            let before = solver.kept;
            let info = solver.step().unwrap();
            if info.tangents == 0 {
                assert_eq!(solver.kept, before, "step {step}");
            } else {
                assert_ne!(solver.kept, before, "step {step}");
                refreshed_late += usize::from(step % 5 != 0);
            }
        }
        assert!(
            refreshed_late > 0,
            "no step took a tangent at its second iteration"
        );
        // A step that fails (one iteration cannot settle a step that moves at 1e-8) leaves the
        // inverse, with the state: a step due for a tangent (200) and one that is not (201).
        for _ in 0..2 {
            solver.config.maximum_iterations = 1;
            let (kept, state) = (solver.kept, solver.state);
            assert!(matches!(
                solver.step(),
                Err(NewmarkError::NotConverged { .. })
            ));
            assert_eq!((solver.kept, solver.state), (kept, state));
            solver.config.maximum_iterations = 30;
            solver.step().unwrap();
        }
    }

    /// Textbook Gaussian elimination with partial pivoting, the right-hand side carried along
    /// and swapped with the rows, and the pivots' reciprocals multiplied.
    fn eliminated(mut a: SMatrix<f64, 6, 6>, mut x: SVector<f64, 6>) -> SVector<f64, 6> {
        let mut reciprocals = [0.0; 6];
        for k in 0..6 {
            let pivot = (k..6)
                .max_by(|&i, &j| a[(i, k)].abs().total_cmp(&a[(j, k)].abs()).then(j.cmp(&i)))
                .expect("rows left");
            a.swap_rows(k, pivot);
            x.swap_rows(k, pivot);
            reciprocals[k] = 1.0 / a[(k, k)];
            for i in k + 1..6 {
                let factor = a[(i, k)] * reciprocals[k];
                for j in k + 1..6 {
                    a[(i, j)] -= factor * a[(k, j)];
                }
                x[i] -= factor * x[k];
            }
        }
        for k in (0..6).rev() {
            let mut sum = x[k];
            for j in k + 1..6 {
                sum -= a[(k, j)] * x[j];
            }
            x[k] = sum * reciprocals[k];
        }
        x
    }

    #[test]
    fn worst_relative_change_uses_the_scale() {
        let change = largest_relative_change(
            &Vector2::new(1e-3, 1e-9),
            &Vector2::new(10.0, 0.0),
            &Vector2::new(1e-6, 1e-6),
        );
        assert_eq!(change.0, 1);
        assert!((change.1 - 1e-3).abs() < 1e-15);
    }
}
