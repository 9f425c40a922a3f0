//! Response statistics accumulated while the simulation runs, so a sweep need not keep the
//! time histories.
//!
//! Per DOF, over the output window `[t0, t1]`: max, min, mean and the steady-state amplitude
//! (half the peak-to-peak); over the whole record: max, min and the peak (the signed value of
//! largest magnitude, the paper's "maximum response"). Per line: fairlead tension extremes.
use nalgebra::Vector6;

/// Statistics of one degree of freedom (m or rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DofSummary {
    pub max: f64,
    pub min: f64,
    pub mean: f64,
    pub amplitude: f64,
    pub record_max: f64,
    pub record_min: f64,
    /// Signed value of largest magnitude over the record.
    pub record_peak: f64,
}

impl DofSummary {
    /// Every statistic NaN: the summary of a failed run.
    pub const NAN: Self = Self {
        max: f64::NAN,
        min: f64::NAN,
        mean: f64::NAN,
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
    /// Maximum fairlead tension of each line over the record (N).
    pub tension_max: Vec<f64>,
    /// Minimum fairlead tension of each line over the record (N).
    pub tension_min: Vec<f64>,
    /// Mean Newmark iterations per step.
    pub mean_iterations: f64,
}

/// Accumulates [`Summary`] sample by sample.
#[derive(Clone, Debug)]
pub struct SummaryAccumulator {
    window: [f64; 2],
    window_max: Vector6<f64>,
    window_min: Vector6<f64>,
    window_sum: Vector6<f64>,
    window_samples: usize,
    record_max: Vector6<f64>,
    record_min: Vector6<f64>,
    tension_max: Vec<f64>,
    tension_min: Vec<f64>,
    iterations: usize,
    steps: usize,
}

impl SummaryAccumulator {
    #[must_use]
    pub fn new(window: [f64; 2], lines: usize) -> Self {
        let inf = Vector6::repeat(f64::INFINITY);
        Self {
            window,
            window_max: -inf,
            window_min: inf,
            window_sum: Vector6::zeros(),
            window_samples: 0,
            record_max: -inf,
            record_min: inf,
            tension_max: vec![f64::NEG_INFINITY; lines],
            tension_min: vec![f64::INFINITY; lines],
            iterations: 0,
            steps: 0,
        }
    }

    /// Adds the sample at time `t` (s): the response `x` relative to the still-water equilibrium
    /// and the fairlead tensions (N).
    pub fn add(&mut self, t: f64, x: &Vector6<f64>, tensions: &[f64]) {
        self.record_max = self.record_max.sup(x);
        self.record_min = self.record_min.inf(x);
        // Small slack so a window edge that falls on a step is included despite round-off.
        let slack = 1e-9 * self.window[1].abs().max(1.0);
        if t >= self.window[0] - slack && t <= self.window[1] + slack {
            self.window_max = self.window_max.sup(x);
            self.window_min = self.window_min.inf(x);
            self.window_sum += x;
            self.window_samples += 1;
        }
        for ((max, min), &tension) in self
            .tension_max
            .iter_mut()
            .zip(&mut self.tension_min)
            .zip(tensions)
        {
            *max = max.max(tension);
            *min = min.min(tension);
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
        let dofs = std::array::from_fn(|i| {
            let (max, min, mean) = if self.window_samples > 0 {
                (
                    self.window_max[i],
                    self.window_min[i],
                    self.window_sum[i] / self.window_samples as f64,
                )
            } else {
                (f64::NAN, f64::NAN, f64::NAN)
            };
            let (record_max, record_min) = (self.record_max[i], self.record_min[i]);
            DofSummary {
                max,
                min,
                mean,
                amplitude: 0.5 * (max - min),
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
        let mut acc = SummaryAccumulator::new([10.0, 20.0], 1);
        let n = 2000;
        for k in 0..=n {
            let t = 20.0 * k as f64 / n as f64;
            // Offset 0.5, amplitude 2, period 5 s; a spike of -7 before the window.
            let mut value = 0.5 + 2.0 * (std::f64::consts::TAU * t / 5.0).sin();
            if k == 10 {
                value = -7.0;
            }
            acc.add(t, &Vector6::repeat(value), &[value * 10.0]);
        }
        let s = acc.finish();
        let d = s.dofs[0];
        assert_relative_eq!(d.amplitude, 2.0, epsilon = 1e-4);
        assert_relative_eq!(d.mean, 0.5, epsilon = 2e-3);
        assert_relative_eq!(d.record_min, -7.0);
        assert_relative_eq!(d.record_peak, -7.0);
        assert_relative_eq!(d.record_max, 2.5, epsilon = 1e-4);
        assert_relative_eq!(s.tension_min[0], -70.0);
    }

    #[test]
    fn an_empty_window_gives_nan_not_infinity() {
        let mut acc = SummaryAccumulator::new([100.0, 200.0], 0);
        acc.add(1.0, &Vector6::zeros(), &[]);
        assert!(acc.finish().dofs[3].max.is_nan());
    }
}
