//! Short-term statistics of one response over a window, accumulated sample by sample in
//! bounded memory (the summary-only mode of a sweep keeps no time history).
//!
//! For samples `x_k`, k = 1..n, over a window of length `T = t_n - t_1` (s):
//!
//! ```text
//! mean  = (1/n) sum x_k                       std = sqrt((1/n) sum (x_k - mean)^2)
//! significant = 4 std                         (the significant value, Hs = 4 sqrt(m0) for the
//!                                              wave elevation)
//! upcrossings N = #{k : x_{k-1} < mean <= x_k} (zero-up-crossings of the mean level)
//! tz = T / N                                  (mean zero-up-crossing period)
//! mpm = mean + std sqrt(2 ln N)               (the most probable maximum of N Rayleigh
//!                                              distributed peaks, DNV-RP-C205 3.5.8: N = T / tz)
//! ```
//!
//! The mean is the plain sum over `n`; the variance is accumulated by Welford's update, which
//! does not lose the small variance of a large mean (a tension's) to cancellation. The up-crossings of a level
//! known only at the end are counted from the signal's turning points: between two turning
//! points the samples are monotone, so a rising run from `a` to `b` crosses `mean` upwards
//! exactly once if `a < mean <= b` and a falling run never does. The turning points are a few
//! per response period, not a sample each.
//!
//! `tz` and `mpm` are NaN when the window holds no up-crossing (a response that does not
//! oscillate, a window shorter than its period); every statistic is NaN for a window without a
//! sample.

/// Statistics of one response over the window (its unit: m, rad, N).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Statistics {
    pub mean: f64,
    /// Standard deviation (population, `1/n`).
    pub std: f64,
    pub min: f64,
    pub max: f64,
    /// `4 std`.
    pub significant: f64,
    /// Mean zero-up-crossing period (s), the window's length over `upcrossings`.
    pub tz: f64,
    /// Up-crossings of the mean level in the window.
    pub upcrossings: usize,
    /// Most probable maximum over the window, `mean + std sqrt(2 ln upcrossings)`.
    pub mpm: f64,
}

impl Statistics {
    /// Every statistic NaN (no up-crossing counted): a window without a sample, a failed run.
    pub const NAN: Self = Self {
        mean: f64::NAN,
        std: f64::NAN,
        min: f64::NAN,
        max: f64::NAN,
        significant: f64::NAN,
        tz: f64::NAN,
        upcrossings: 0,
        mpm: f64::NAN,
    };
}

/// Direction of the last strict change of a signal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Trend {
    Unknown,
    Rising,
    Falling,
}

/// One response's running state.
#[derive(Clone, Debug)]
struct Channel {
    sum: f64,
    /// Welford's running mean.
    mean: f64,
    /// Sum of squared deviations from the running mean (Welford's `M2`).
    squares: f64,
    min: f64,
    max: f64,
    last: f64,
    trend: Trend,
    /// The first sample and every turning point (the last sample is `last`).
    turning_points: Vec<f64>,
}

/// Accumulates [`Statistics`] of several responses sampled at the same instants.
#[derive(Clone, Debug)]
pub struct WindowStatistics {
    count: usize,
    first_time: f64,
    last_time: f64,
    channels: Vec<Channel>,
}

impl WindowStatistics {
    /// An accumulator of `channels` responses.
    #[must_use]
    pub fn new(channels: usize) -> Self {
        let channel = Channel {
            sum: 0.0,
            mean: 0.0,
            squares: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
            last: f64::NAN,
            trend: Trend::Unknown,
            turning_points: Vec::new(),
        };
        Self {
            count: 0,
            first_time: f64::NAN,
            last_time: f64::NAN,
            channels: vec![channel; channels],
        }
    }

    /// Adds the samples `values` (one a channel) at time `t` (s); instants come in time order.
    pub fn add(&mut self, t: f64, values: impl IntoIterator<Item = f64>) {
        self.count += 1;
        let first = self.count == 1;
        if first {
            self.first_time = t;
        }
        self.last_time = t;
        let weight = 1.0 / self.count as f64;
        for (channel, x) in self.channels.iter_mut().zip(values) {
            channel.sum += x;
            let delta = x - channel.mean;
            channel.mean += delta * weight;
            channel.squares += delta * (x - channel.mean);
            channel.min = channel.min.min(x);
            channel.max = channel.max.max(x);
            if first {
                channel.turning_points.push(x);
            } else {
                let trend = if x > channel.last {
                    Trend::Rising
                } else if x < channel.last {
                    Trend::Falling
                } else {
                    channel.trend
                };
                if channel.trend != Trend::Unknown && trend != channel.trend {
                    channel.turning_points.push(channel.last);
                }
                channel.trend = trend;
            }
            channel.last = x;
        }
    }

    /// The statistics of each channel over the instants added so far.
    #[must_use]
    pub fn finish(&self) -> Vec<Statistics> {
        self.channels.iter().map(|c| self.of(c)).collect()
    }

    fn of(&self, channel: &Channel) -> Statistics {
        if self.count == 0 {
            return Statistics::NAN;
        }
        let mean = channel.sum / self.count as f64;
        let std = (channel.squares / self.count as f64).max(0.0).sqrt();
        let points = &channel.turning_points;
        let ends = points.iter().skip(1).chain(std::iter::once(&channel.last));
        let upcrossings = points
            .iter()
            .zip(ends)
            .filter(|&(&from, &to)| from < mean && mean <= to)
            .count();
        let (tz, mpm) = if upcrossings > 0 {
            let n = upcrossings as f64;
            (
                (self.last_time - self.first_time) / n,
                mean + std * (2.0 * n.ln()).sqrt(),
            )
        } else {
            (f64::NAN, f64::NAN)
        };
        Statistics {
            mean,
            std,
            min: channel.min,
            max: channel.max,
            significant: 4.0 * std,
            tz,
            upcrossings,
            mpm,
        }
    }
}

#[cfg(test)]
mod tests;
