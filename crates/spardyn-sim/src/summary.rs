//! Response statistics accumulated while the simulation runs, so a sweep need not keep the
//! time histories.
//!
//! Over the output window `[t0, t1]`, for each DOF, each line's fairlead and anchor tension and
//! the wave elevation: the [`Statistics`] of [`crate::statistics`] (mean, standard deviation,
//! extremes, significant value, zero-up-crossing period and count, most probable maximum); for
//! the DOFs also the steady-state amplitude (half the peak-to-peak), for the elevation its
//! spectral peak period ([`crate::peak_period`]). Over the whole record: each DOF's max, min
//! and peak (the signed value of largest magnitude, the paper's "maximum response"), each
//! line's fairlead tension extremes.
use nalgebra::Vector6;

use crate::peak_period::WelchPeak;
pub use crate::statistics::Statistics;
use crate::statistics::WindowStatistics;

/// Welch's segment for the elevation's peak period (s): `spardyn.spectra`'s default, a
/// resolution of 1/1200 Hz.
pub const PEAK_PERIOD_SEGMENT: f64 = 1200.0;

/// Statistics of one degree of freedom (m or rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DofSummary {
    /// Over the output window.
    pub window: Statistics,
    /// Half the window's peak-to-peak.
    pub amplitude: f64,
    pub record_max: f64,
    pub record_min: f64,
    /// Signed value of largest magnitude over the record.
    pub record_peak: f64,
}

impl DofSummary {
    /// Every statistic NaN: the summary of a failed run.
    pub const NAN: Self = Self {
        window: Statistics::NAN,
        amplitude: f64::NAN,
        record_max: f64::NAN,
        record_min: f64::NAN,
        record_peak: f64::NAN,
    };
}

/// Statistics of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    pub dofs: [DofSummary; 6],
    /// Each line's fairlead tension over the window (N).
    pub fairlead_tension: Vec<Statistics>,
    /// Each line's anchor tension over the window (N).
    pub anchor_tension: Vec<Statistics>,
    /// The wave elevation where the displaced axis meets the surface, over the window (m); its
    /// `significant` is the record's Hs.
    pub wave_elevation: Statistics,
    /// The elevation's spectral peak period over the window (s), NaN without waves.
    pub peak_period: f64,
    /// Maximum fairlead tension of each line over the record (N).
    pub tension_max: Vec<f64>,
    /// Minimum fairlead tension of each line over the record (N).
    pub tension_min: Vec<f64>,
    /// Mean Newmark iterations per step.
    pub mean_iterations: f64,
}

impl Summary {
    /// The summary of a failed run: every statistic NaN, no line.
    #[must_use]
    pub fn failed() -> Self {
        Self {
            dofs: [DofSummary::NAN; 6],
            fairlead_tension: Vec::new(),
            anchor_tension: Vec::new(),
            wave_elevation: Statistics::NAN,
            peak_period: f64::NAN,
            tension_max: Vec::new(),
            tension_min: Vec::new(),
            mean_iterations: f64::NAN,
        }
    }
}

/// One instant of the responses the summary takes.
#[derive(Clone, Copy, Debug)]
pub struct Responses<'a> {
    /// From the still-water equilibrium (m, rad).
    pub displacement: &'a Vector6<f64>,
    /// Each line's fairlead tension (N).
    pub fairlead_tension: &'a [f64],
    /// Each line's anchor tension (N).
    pub anchor_tension: &'a [f64],
}

/// Accumulates [`Summary`] sample by sample.
#[derive(Clone, Debug)]
pub struct SummaryAccumulator {
    window: [f64; 2],
    lines: usize,
    /// The six DOFs, the fairlead tensions, the anchor tensions, the elevation.
    statistics: WindowStatistics,
    peak: WelchPeak,
    record_max: Vector6<f64>,
    record_min: Vector6<f64>,
    tension_max: Vec<f64>,
    tension_min: Vec<f64>,
    iterations: usize,
    steps: usize,
}

impl SummaryAccumulator {
    /// For a run of `lines` mooring lines sampled every `time_step` (s).
    #[must_use]
    pub fn new(window: [f64; 2], lines: usize, time_step: f64) -> Self {
        let inf = Vector6::repeat(f64::INFINITY);
        let window_samples = ((window[1] - window[0]) / time_step + 1e-9).floor() + 1.0;
        let segment = (PEAK_PERIOD_SEGMENT / time_step)
            .round()
            .min(window_samples);
        Self {
            window,
            lines,
            statistics: WindowStatistics::new(6 + 2 * lines + 1),
            // A segment count that is not a finite positive number (a step the run refuses
            // anyway) falls back to the shortest segment.
            peak: WelchPeak::new(if segment >= 2.0 { segment as usize } else { 2 }, time_step),
            record_max: -inf,
            record_min: inf,
            tension_max: vec![f64::NEG_INFINITY; lines],
            tension_min: vec![f64::INFINITY; lines],
            iterations: 0,
            steps: 0,
        }
    }

    /// Whether the sample at `t` (s) falls in the output window (within a rounding slack, so
    /// that a window edge on a step is included).
    #[must_use]
    pub fn in_window(&self, t: f64) -> bool {
        let slack = 1e-9 * self.window[1].abs().max(1.0);
        t >= self.window[0] - slack && t <= self.window[1] + slack
    }

    /// Adds the sample at time `t` (s); `elevation` (m) is asked for only inside the window.
    pub fn add(&mut self, t: f64, responses: &Responses<'_>, elevation: impl FnOnce() -> f64) {
        let x = responses.displacement;
        self.record_max = self.record_max.sup(x);
        self.record_min = self.record_min.inf(x);
        for ((max, min), &tension) in self
            .tension_max
            .iter_mut()
            .zip(&mut self.tension_min)
            .zip(responses.fairlead_tension)
        {
            *max = max.max(tension);
            *min = min.min(tension);
        }
        if self.in_window(t) {
            let elevation = elevation();
            let values = x
                .iter()
                .chain(responses.fairlead_tension)
                .chain(responses.anchor_tension)
                .copied()
                .chain(std::iter::once(elevation));
            self.statistics.add(t, values);
            self.peak.add(elevation);
        }
    }

    /// Counts the Newmark iterations of one step.
    pub fn add_iterations(&mut self, iterations: usize) {
        self.iterations += iterations;
        self.steps += 1;
    }

    /// The statistics; NaN for a window that held no sample.
    #[must_use]
    pub fn finish(&self) -> Summary {
        let statistics = self.statistics.finish();
        let lines = self.lines;
        let dofs = std::array::from_fn(|i| {
            let window = statistics[i];
            let (record_max, record_min) = (self.record_max[i], self.record_min[i]);
            DofSummary {
                window,
                amplitude: 0.5 * (window.max - window.min),
                record_max,
                record_min,
                record_peak: if record_max.abs() >= record_min.abs() {
                    record_max
                } else {
                    record_min
                },
            }
        });
        Summary {
            dofs,
            fairlead_tension: statistics[6..6 + lines].to_vec(),
            anchor_tension: statistics[6 + lines..6 + 2 * lines].to_vec(),
            wave_elevation: statistics[6 + 2 * lines],
            peak_period: self.peak.peak_period(),
            tension_max: self.tension_max.clone(),
            tension_min: self.tension_min.clone(),
            mean_iterations: if self.steps > 0 {
                self.iterations as f64 / self.steps as f64
            } else {
                0.0
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn statistics_of_a_sine_over_whole_periods() {
        let mut acc = SummaryAccumulator::new([10.0, 20.0], 1, 0.01);
        let n = 2000;
        for k in 0..=n {
            let t = 20.0 * k as f64 / n as f64;
            // Offset 0.5, amplitude 2, period 5 s; a spike of -7 before the window.
            let mut value = 0.5 + 2.0 * (std::f64::consts::TAU * t / 5.0).sin();
            if k == 10 {
                value = -7.0;
            }
            let responses = Responses {
                displacement: &Vector6::repeat(value),
                fairlead_tension: &[value * 10.0],
                anchor_tension: &[value * 5.0],
            };
            acc.add(t, &responses, || value * 0.1);
        }
        let s = acc.finish();
        let d = s.dofs[0];
        assert_relative_eq!(d.amplitude, 2.0, epsilon = 1e-4);
        assert_relative_eq!(d.window.mean, 0.5, epsilon = 2e-3);
        assert_relative_eq!(d.record_min, -7.0);
        assert_relative_eq!(d.record_peak, -7.0);
        assert_relative_eq!(d.record_max, 2.5, epsilon = 1e-4);
        assert_relative_eq!(s.tension_min[0], -70.0);
        // Two periods in the window: each channel its own scale of the same signal.
        assert_eq!(d.window.upcrossings, 2);
        assert_relative_eq!(
            s.fairlead_tension[0].std,
            10.0 * d.window.std,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            s.anchor_tension[0].max,
            5.0 * d.window.max,
            max_relative = 1e-12
        );
        assert_relative_eq!(s.wave_elevation.tz, 5.0, max_relative = 1e-9);
        // The window's 1001 samples are one segment of their own: the periodogram's bins are
        // k / (N dt) and the sine's falls in k* = 2, so Tp = N dt / k* = 10.01 s / 2.
        assert_relative_eq!(s.peak_period, 1001.0 * 0.01 / 2.0, max_relative = 1e-12);
    }

    #[test]
    fn an_empty_window_gives_nan_not_infinity() {
        let mut acc = SummaryAccumulator::new([100.0, 200.0], 0, 1.0);
        let responses = Responses {
            displacement: &Vector6::zeros(),
            fairlead_tension: &[],
            anchor_tension: &[],
        };
        acc.add(1.0, &responses, || unreachable!("outside the window"));
        let s = acc.finish();
        assert!(s.dofs[3].window.max.is_nan() && s.peak_period.is_nan());
    }
}
