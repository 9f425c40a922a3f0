//! A bracketed scalar root finder (Illinois variant of regula falsi), used where a
//! one-dimensional monotone problem needs a guaranteed answer: the cold-start guess of a line
//! and the unknown first-segment length of the initial configuration.

/// A root of `f` in `[lo, hi]`, given `f(lo)` and `f(hi)` of opposite signs: stops when
/// `|f| <= f_tolerance`, when the bracket is narrower than `x_tolerance`, or after
/// `maximum_iterations` (returning the best point so far).
pub(crate) fn bracketed_root(
    mut f: impl FnMut(f64) -> f64,
    (mut lo, mut f_lo): (f64, f64),
    (mut hi, mut f_hi): (f64, f64),
    x_tolerance: f64,
    f_tolerance: f64,
    maximum_iterations: usize,
) -> f64 {
    // +1: the last update moved `lo`, -1: it moved `hi`. Halving the stale end's value when
    // the same end moves twice (Illinois) keeps regula falsi from stalling on one side.
    let mut side = 0;
    let mut best = if f_lo.abs() < f_hi.abs() { lo } else { hi };
    for _ in 0..maximum_iterations {
        if (hi - lo).abs() <= x_tolerance {
            break;
        }
        let mut x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        if !(x > lo.min(hi) && x < lo.max(hi)) {
            x = 0.5 * (lo + hi);
        }
        let fx = f(x);
        best = x;
        if !fx.is_finite() || fx.abs() <= f_tolerance {
            break;
        }
        if (fx > 0.0) == (f_hi > 0.0) {
            hi = x;
            f_hi = fx;
            if side == -1 {
                f_lo *= 0.5;
            }
            side = -1;
        } else {
            lo = x;
            f_lo = fx;
            if side == 1 {
                f_hi *= 0.5;
            }
            side = 1;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_cube_root_of_two_to_tolerance() {
        let f = |x: f64| x * x * x - 2.0;
        let root = bracketed_root(f, (0.0, f(0.0)), (3.0, f(3.0)), 1e-14, 1e-14, 200);
        assert!((root - 2f64.cbrt()).abs() < 1e-12, "{root}");
    }

    #[test]
    fn works_with_a_decreasing_function_and_a_flat_tail() {
        // exp(-x) - 0.01 is nearly flat on the far side: plain regula falsi stalls there.
        let f = |x: f64| (-x).exp() - 0.01;
        let root = bracketed_root(f, (0.0, f(0.0)), (50.0, f(50.0)), 1e-13, 1e-15, 200);
        assert!((root - 100f64.ln()).abs() < 1e-10, "{root}");
    }
}
