use super::*;
use approx::assert_relative_eq;
use proptest::prelude::*;

fn accumulate(times: impl Iterator<Item = f64>, signal: impl Fn(f64) -> f64) -> Statistics {
    let mut acc = WindowStatistics::new(1);
    for t in times {
        acc.add(t, [signal(t)]);
    }
    acc.finish()[0]
}

#[test]
fn a_sine_over_whole_periods() {
    // 0.5 - 2 cos(2 pi t / 5) over 20 periods of 5 s, 200 samples a period, from a trough and
    // without the closing sample: each period holds one rising run through the mean, none
    // starts or ends on it, and the samples' mean is the offset (a cosine sums to zero over
    // whole periods).
    let (offset, amplitude, period, periods) = (0.5, 2.0, 5.0, 20);
    let n = 200 * periods;
    let time = |k: usize| period * periods as f64 * k as f64 / n as f64;
    let s = accumulate((0..n).map(time), |t| {
        offset - amplitude * (std::f64::consts::TAU * t / period).cos()
    });
    assert_relative_eq!(s.mean, offset, epsilon = 1e-12);
    assert_relative_eq!(s.std, amplitude / 2.0_f64.sqrt(), max_relative = 1e-12);
    assert_relative_eq!(s.significant, 4.0 * s.std);
    assert_eq!(s.upcrossings, periods);
    // T = t_n - t_1, one sample short of the 20 periods.
    assert_relative_eq!(s.tz, time(n - 1) / periods as f64, max_relative = 1e-12);
    // mean + std sqrt(2 ln N) = 0.5 + sqrt(2) sqrt(2 ln 20) = 0.5 + 2 sqrt(ln 20).
    assert_relative_eq!(
        s.mpm,
        offset + amplitude * (periods as f64).ln().sqrt(),
        max_relative = 1e-12
    );
    assert_relative_eq!(s.max, offset + amplitude, max_relative = 1e-12);
    assert_relative_eq!(s.min, offset - amplitude, max_relative = 1e-12);
}

#[test]
fn a_constant_has_no_upcrossing_and_no_period() {
    let s = accumulate((0..100).map(f64::from), |_| 3.0);
    assert_eq!((s.mean, s.std, s.upcrossings), (3.0, 0.0, 0));
    assert!(s.tz.is_nan() && s.mpm.is_nan());
}

#[test]
fn an_empty_window_is_nan() {
    let s = WindowStatistics::new(1).finish()[0];
    assert!(s.mean.is_nan() && s.std.is_nan() && s.max.is_nan());
    assert_eq!(s.upcrossings, 0);
}

proptest! {
    /// The turning points count the up-crossings of the final mean exactly as a pass over every
    /// sample does, plateaus included; Welford's mean and variance are the two-pass ones.
    #[test]
    fn turning_points_count_every_upcrossing(
        values in proptest::collection::vec(prop_oneof![-3i32..4, Just(0)], 1..400)
    ) {
        let xs: Vec<f64> = values.iter().map(|&v| f64::from(v) * 0.25).collect();
        // Channel 1 is channel 0 negated: each channel keeps its own turning points.
        let mut acc = WindowStatistics::new(2);
        for (k, &x) in xs.iter().enumerate() {
            acc.add(k as f64, [x, -x]);
        }
        let [s, negated] = acc.finish()[..] else { unreachable!() };
        prop_assert_eq!(negated.max, -s.min);
        let n = xs.len() as f64;
        let mean = xs.iter().sum::<f64>() / n;
        let variance = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
        prop_assert!((s.mean - mean).abs() <= 1e-12 * (1.0 + mean.abs()));
        prop_assert!((s.std - variance.sqrt()).abs() <= 1e-9);
        let brute = xs.windows(2).filter(|w| w[0] < s.mean && s.mean <= w[1]).count();
        prop_assert_eq!(s.upcrossings, brute);
        let level = negated.mean;
        let brute = xs.windows(2).filter(|w| -w[0] < level && level <= -w[1]).count();
        prop_assert_eq!(negated.upcrossings, brute);
    }
}
