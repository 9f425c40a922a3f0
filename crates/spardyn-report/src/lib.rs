//! How the core's messages show a value: a number to six significant digits, in exponent form
//! far from 1 ([`shown`]), so that a message reads `V0 = 1.43239e9 N` rather than
//! `V0 = 1432393033.3857582 N`, and a rejected `1e-300` is not written out in 300 zeros.
//! Every crate that words a message (hydrodynamics, mooring, the simulation) shows its numbers
//! through it.

/// A value as an error message shows it: a number to six significant digits ([`shown`]),
/// anything else as it displays.
pub trait Shown {
    fn shown(&self) -> String;
}

impl Shown for f64 {
    fn shown(&self) -> String {
        shown(*self)
    }
}

impl Shown for usize {
    fn shown(&self) -> String {
        self.to_string()
    }
}

impl Shown for str {
    fn shown(&self) -> String {
        self.to_owned()
    }
}

impl<T: Shown + ?Sized> Shown for &T {
    fn shown(&self) -> String {
        (**self).shown()
    }
}

/// `x` to six significant digits for a message, in exponent form outside `[1e-4, 1e6)` (Rust
/// writes `1e300` out in full and `1/3` to seventeen digits).
#[must_use]
pub fn shown(x: f64) -> String {
    let rounded: f64 = format!("{x:.5e}").parse().unwrap_or(x);
    if rounded == 0.0 || (1e-4..1e6).contains(&rounded.abs()) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

/// A time `t` (s) for a message, to the nanosecond: the steps of any run told apart, without the
/// binary tail of `n dt` (`0.15`, not `0.15000000000000002`); [`shown`] beyond a billion seconds.
#[must_use]
pub fn shown_time(t: f64) -> String {
    if t.abs() < 1e9 {
        format!("{}", (t * 1e9).round() / 1e9)
    } else {
        shown(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_shown_to_six_digits() {
        assert_eq!(shown(66.666_666_666_666_67), "66.6667");
        assert_eq!(shown(400.0), "400");
        assert_eq!(shown(1e300), "1e300");
        assert_eq!(shown(1.234_567_89e-300), "1.23457e-300");
        assert_eq!(shown(1_432_393_033.385_758_2), "1.43239e9");
        assert_eq!(shown(-0.5), "-0.5");
        assert_eq!(shown(0.0), "0");
        // Not numbers: as they display.
        assert_eq!(shown(f64::NAN), "NaN");
        assert_eq!(shown(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn times_are_shown_to_the_nanosecond() {
        assert_eq!(shown_time(3.0 * 0.05), "0.15");
        assert_eq!(shown_time(71_999.0 * 0.05), "3599.95");
        assert_eq!(shown_time(10_800.000_000_000_2), "10800");
        assert_eq!(shown_time(0.0), "0");
        assert_eq!(shown_time(2.5e-10), "0");
        assert_eq!(shown_time(1.5e-9), "0.000000002");
        assert_eq!(shown_time(3e12), "3e12");
        assert_eq!(shown_time(f64::NAN), "NaN");
    }
}
