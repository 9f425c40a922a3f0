//! Input that runs but is physically doubtful: warnings, not errors (a user may study such a
//! case on purpose), each naming the case key it concerns.
//!
//! - A regular wave above the breaking height of Miche (1944),
//!   `H_b = 0.142 L tanh(k h)` (m), `L = 2 pi / k` from the dispersion relation: linear (Airy)
//!   kinematics do not describe it.
//! - A parametric sea steeper than DNV-RP-C205 (2010, 3.5.5.4) allows: the significant
//!   steepness `S_p = 2 pi Hs / (g Tp^2)` above 1/15 for `Tp <= 8 s`, 1/25 for `Tp >= 15 s`,
//!   linear in between.
//! - A time step too long for the wave period `T` (a regular wave's, a parametric sea's peak
//!   period; not checked for still water or a tabulated spectrum): the average-acceleration
//!   scheme, undamped, runs a harmonic of period `T` at the period
//!   `T_num = T (omega dt / 2) / atan(omega dt / 2)` (`omega = 2 pi / T`), and a lengthening
//!   `T_num / T - 1` above 1 % is reported. A spectrum's discretized range reaches 4 / Tp by
//!   default, but its highest components carry little energy: the peak is what the
//!   response's accuracy rests on.
//! - An output window that starts inside the start-up ramp: its statistics include the growing
//!   wave.

use std::f64::consts::{PI, TAU};

use spardyn_hydro::wavenumber;

use crate::spec::{CaseSpec, StartSpec, WaveKind};

/// One doubtful input: the case key and why.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseWarning {
    /// The dotted case key, e.g. `waves.height`.
    pub field: &'static str,
    pub message: String,
}

/// Miche's breaking steepness in deep water, `H_b / L` as `k h -> infinity`.
pub const MICHE_STEEPNESS: f64 = 0.142;

/// The period lengthening of the time integration above which a time step is reported.
pub const LARGEST_PERIOD_ERROR: f64 = 0.01;

/// The warnings of `spec`, in the order of the list in the module docs. A value the model
/// cannot use at all (a negative period) gives no warning here: building the model reports it.
#[must_use]
pub fn warnings(spec: &CaseSpec) -> Vec<CaseWarning> {
    [
        breaking_wave(spec),
        steep_sea(spec),
        coarse_time_step(spec),
        window_in_ramp(spec),
    ]
    .into_iter()
    .flatten()
    .collect()
}

/// Miche's breaking height `0.142 L tanh(k h)` (m) of a wave of period `period` (s) in
/// `water_depth` (m); `None` for input the dispersion relation rejects.
#[must_use]
pub fn breaking_height(period: f64, water_depth: f64, gravity: f64) -> Option<f64> {
    let k = wavenumber(TAU / period, water_depth, gravity).ok()?;
    Some(MICHE_STEEPNESS * TAU / k * (k * water_depth).tanh())
}

/// The largest significant steepness `2 pi Hs / (g Tp^2)` of DNV-RP-C205 at the peak period
/// `peak_period` (s).
#[must_use]
pub fn steepness_limit(peak_period: f64) -> f64 {
    let (short, long) = (1.0 / 15.0, 1.0 / 25.0);
    let along = ((peak_period - 8.0) / 7.0).clamp(0.0, 1.0);
    short + along * (long - short)
}

/// `T_num / T - 1` of the average-acceleration scheme for a harmonic of period `period` at the
/// step `time_step` (both s): `(omega dt / 2) / atan(omega dt / 2) - 1`.
#[must_use]
pub fn period_lengthening(period: f64, time_step: f64) -> f64 {
    let half = PI * time_step / period;
    half / half.atan() - 1.0
}

fn breaking_wave(spec: &CaseSpec) -> Option<CaseWarning> {
    let waves = &spec.waves;
    if waves.kind != WaveKind::Regular {
        return None;
    }
    let site = &spec.site;
    let limit = breaking_height(waves.period, site.water_depth, site.gravity)?;
    (waves.height > limit).then(|| CaseWarning {
        field: "waves.height",
        message: format!(
            "{} m is above the breaking height {limit:.2} m of a {} s wave in {} m of water \
             (Miche: H = 0.142 L tanh(kh)): linear (Airy) kinematics do not describe it",
            waves.height, waves.period, site.water_depth
        ),
    })
}

fn steep_sea(spec: &CaseSpec) -> Option<CaseWarning> {
    let waves = &spec.waves;
    if !matches!(waves.kind, WaveKind::Jonswap | WaveKind::PiersonMoskowitz) {
        return None;
    }
    let (height, period) = (waves.significant_height, waves.peak_period);
    let steepness = TAU * height / (spec.site.gravity * period * period);
    let limit = steepness_limit(period);
    (steepness > limit).then(|| CaseWarning {
        field: "waves.significant_height",
        message: format!(
            "{height} m at a {period} s peak period is a significant steepness \
             2 pi Hs / (g Tp^2) = {steepness:.4}, above the {limit:.4} of DNV-RP-C205 \
             (1/15 at Tp <= 8 s to 1/25 at Tp >= 15 s): such a sea breaks"
        ),
    })
}

fn coarse_time_step(spec: &CaseSpec) -> Option<CaseWarning> {
    let waves = &spec.waves;
    let (period, what) = match waves.kind {
        // Still water: no wave period to resolve.
        WaveKind::Regular if waves.height == 0.0 => return None,
        WaveKind::Regular => (waves.period, "the wave period"),
        WaveKind::Jonswap | WaveKind::PiersonMoskowitz => (waves.peak_period, "the peak period"),
        WaveKind::Table => return None,
    };
    let step = spec.simulation.time_step;
    let lengthening = period_lengthening(period, step);
    (lengthening > LARGEST_PERIOD_ERROR).then(|| CaseWarning {
        field: "simulation.time_step",
        message: format!(
            "{step} s is {:.1} steps a period of {period} s ({what}): the Newmark \
             average-acceleration scheme lengthens that period by {:.2} % \
             ((omega dt / 2) / atan(omega dt / 2) - 1); a step of {:.3} s (T / 20) keeps it \
             below 1 %",
            period / step,
            100.0 * lengthening,
            period / 20.0
        ),
    })
}

fn window_in_ramp(spec: &CaseSpec) -> Option<CaseWarning> {
    let simulation = &spec.simulation;
    let start = simulation.output_window[0];
    (simulation.start == StartSpec::Ramp && start < simulation.ramp_duration).then(|| CaseWarning {
        field: "simulation.output_window",
        message: format!(
            "starts at {start} s, inside the {} s start-up ramp (simulation.ramp_duration): \
             its statistics include the growing wave",
            simulation.ramp_duration
        ),
    })
}

#[cfg(test)]
mod tests;
