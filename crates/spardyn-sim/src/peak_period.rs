//! The spectral peak period of a record, estimated as Welch's method estimates its spectrum,
//! in bounded memory (one segment).
//!
//! The record is cut into segments of `N` samples overlapping by `N/2`; each segment has its
//! mean removed and is multiplied by the periodic Hann window `w_n = 1/2 - 1/2 cos(2 pi n / N)`;
//! the periodograms `|X_k|^2` of the segments are averaged. The peak period is `Tp = N dt / k*`,
//! `k*` the bin of largest density among `k = 1..N/2` (resolution `1 / (N dt)` Hz). These are the
//! defaults of `scipy.signal.welch` (Hann, half overlap, constant detrend), so a record given to
//! both peaks in the same bin. A record shorter than a segment is one segment of its own length.
use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

/// Welch's averaged periodogram of a record, fed sample by sample.
pub struct WelchPeak {
    segment: usize,
    time_step: f64,
    buffer: Vec<f64>,
    /// Sum of the segments' periodograms, bins `0..=segment/2`.
    power: Vec<f64>,
    segments: usize,
    /// The FFT of a segment, planned at the first full segment.
    fft: Option<Arc<dyn Fft<f64>>>,
}

impl std::fmt::Debug for WelchPeak {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WelchPeak")
            .field("segment", &self.segment)
            .field("segments", &self.segments)
            .finish_non_exhaustive()
    }
}

impl Clone for WelchPeak {
    fn clone(&self) -> Self {
        Self {
            segment: self.segment,
            time_step: self.time_step,
            buffer: self.buffer.clone(),
            power: self.power.clone(),
            segments: self.segments,
            fft: self.fft.clone(),
        }
    }
}

impl WelchPeak {
    /// Segments of `segment` samples (at least 2) taken `time_step` (s) apart.
    #[must_use]
    pub fn new(segment: usize, time_step: f64) -> Self {
        let segment = segment.max(2);
        Self {
            segment,
            time_step,
            buffer: Vec::with_capacity(segment),
            power: vec![0.0; segment / 2 + 1],
            segments: 0,
            fft: None,
        }
    }

    /// Adds the next sample.
    pub fn add(&mut self, x: f64) {
        self.buffer.push(x);
        if self.buffer.len() == self.segment {
            let segment = self.segment;
            let fft = self
                .fft
                .get_or_insert_with(|| FftPlanner::new().plan_fft_forward(segment));
            accumulate(fft, &self.buffer, &mut self.power);
            self.segments += 1;
            self.buffer.drain(..self.segment - self.segment / 2);
        }
    }

    /// The peak period (s); NaN for a record of fewer than two samples or without energy.
    #[must_use]
    pub fn peak_period(&self) -> f64 {
        let (power, length) = if self.segments > 0 {
            (self.power.clone(), self.segment)
        } else {
            let length = self.buffer.len();
            if length < 2 {
                return f64::NAN;
            }
            let mut power = vec![0.0; length / 2 + 1];
            let fft = FftPlanner::new().plan_fft_forward(length);
            accumulate(&fft, &self.buffer, &mut power);
            (power, length)
        };
        let peak = (1..power.len())
            .filter(|&k| power[k] > 0.0)
            .max_by(|&a, &b| power[a].total_cmp(&power[b]));
        peak.map_or(f64::NAN, |k| length as f64 * self.time_step / k as f64)
    }
}

/// Adds the Hann-windowed, mean-removed periodogram of `samples` to `power`.
fn accumulate(fft: &Arc<dyn Fft<f64>>, samples: &[f64], power: &mut [f64]) {
    let n = samples.len();
    let mean = samples.iter().sum::<f64>() / n as f64;
    let mut spectrum: Vec<Complex<f64>> = samples
        .iter()
        .enumerate()
        .map(|(index, &x)| {
            let window = 0.5 - 0.5 * (std::f64::consts::TAU * index as f64 / n as f64).cos();
            Complex::new((x - mean) * window, 0.0)
        })
        .collect();
    fft.process(&mut spectrum);
    for (bin, value) in power.iter_mut().zip(&spectrum) {
        *bin += value.norm_sqr();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn peak_of(period: f64, samples: usize, segment: usize, dt: f64) -> f64 {
        let mut welch = WelchPeak::new(segment, dt);
        for k in 0..samples {
            let t = k as f64 * dt;
            // A weaker second component and an offset do not move the peak.
            welch.add(
                3.0 + (std::f64::consts::TAU * t / period).cos()
                    + 0.3 * (std::f64::consts::TAU * t / 4.0).sin(),
            );
        }
        welch.peak_period()
    }

    #[test]
    fn a_sine_on_a_bin_peaks_at_its_period() {
        // 12.5 s in 1200 s segments: bin 96 exactly; several overlapping segments.
        assert_relative_eq!(
            peak_of(12.5, 80_000, 24_000, 0.05),
            12.5,
            max_relative = 1e-12
        );
        // A record shorter than the segment is one segment of its own length.
        assert_relative_eq!(
            peak_of(12.5, 20_000, 24_000, 0.05),
            12.5,
            max_relative = 1e-12
        );
    }

    #[test]
    fn a_sine_between_bins_peaks_at_the_nearest_bin() {
        // 11 s in 1000 s segments: bins at 1000/91 = 10.99 s and 1000/90 = 11.11 s.
        assert_relative_eq!(
            peak_of(11.0, 40_000, 10_000, 0.1),
            1000.0 / 91.0,
            max_relative = 1e-12
        );
    }

    #[test]
    fn no_energy_has_no_peak() {
        let mut welch = WelchPeak::new(100, 0.1);
        for _ in 0..300 {
            welch.add(2.0);
        }
        assert!(welch.peak_period().is_nan());
        assert!(WelchPeak::new(100, 0.1).peak_period().is_nan());
    }
}
