//! Input that runs but is physically doubtful: warnings, not errors (a user may study such a
//! case on purpose), each naming the case key it concerns and the keys it was judged with.
//!
//! - A regular wave above the breaking height of Miche (1944),
//!   `H_b = 0.142 L tanh(k h)` (m), `L = 2 pi / k` from the dispersion relation: linear (Airy)
//!   kinematics do not describe it.
//! - An irregular sea steeper than DNV-RP-C205 (2010, 3.5.5.4) allows: the significant
//!   steepness `S_p = 2 pi Hs / (g Tp^2)` above 1/15 for `Tp <= 8 s`, 1/25 for `Tp >= 15 s`,
//!   linear in between (`Hs = 4 sqrt(m0)` and `Tp` at the largest density for a table).
//! - A time step too long for the wave period `T` (a regular wave's, an irregular sea's peak
//!   period; not checked for still water): the average-acceleration scheme, undamped, runs a
//!   harmonic of period `T` at the period `T_num = T (omega dt / 2) / atan(omega dt / 2)`
//!   (`omega = 2 pi / T`), and a lengthening `T_num / T - 1` above 1 % is reported. A
//!   spectrum's discretized range reaches 4 / Tp by default, but its highest components carry
//!   little energy: the peak is what the response's accuracy rests on.
//! - An output window that starts inside the start-up ramp: its statistics include the growing
//!   wave.

use std::f64::consts::{PI, TAU};

use spardyn_hydro::wavenumber;

use crate::error::shown;
use crate::sea::spectrum_of;
use crate::spec::{CaseSpec, StartSpec, WaveKind};

/// One doubtful input: the case key, the other keys it was judged with, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseWarning {
    /// The dotted case key, e.g. `waves.height`.
    pub field: &'static str,
    /// The keys whose values made `field`'s doubtful (`waves.period` for a breaking height).
    pub involves: Vec<&'static str>,
    pub reason: String,
}

/// Miche's breaking steepness in deep water, `H_b / L` as `k h -> infinity`.
pub const MICHE_STEEPNESS: f64 = 0.142;

/// The period lengthening of the time integration above which a time step is reported.
pub const LARGEST_PERIOD_ERROR: f64 = 0.01;

/// The warnings of `spec`, in the order of the list in the module docs. A value the model
/// cannot use at all (a negative period) gives no warning here: building the model reports it.
#[must_use]
pub fn warnings(spec: &CaseSpec) -> Vec<CaseWarning> {
    let sea = sea_state(spec);
    [
        breaking_wave(spec),
        sea.as_ref().and_then(|sea| steep_sea(spec, sea)),
        sea.as_ref().and_then(|sea| coarse_time_step(spec, sea)),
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

/// The height and period the checks judge a sea by, and the keys they come from.
struct SeaState {
    /// Wave height (regular) or significant height (m); zero for still water.
    height: f64,
    /// Wave period (regular) or peak period (s).
    period: f64,
    /// `"the wave period"` or `"the peak period"`.
    period_name: &'static str,
    height_key: &'static str,
    /// The keys the period comes from (a table's peak: its frequencies and its densities).
    period_keys: &'static [&'static str],
}

fn sea_state(spec: &CaseSpec) -> Option<SeaState> {
    let waves = &spec.waves;
    if waves.kind == WaveKind::Regular {
        return Some(SeaState {
            height: waves.height,
            period: waves.period,
            period_name: "the wave period",
            height_key: "waves.height",
            period_keys: &["waves.period"],
        });
    }
    let spectrum = spectrum_of(waves).ok()??;
    let (height_key, period_keys): (_, &[_]) = match waves.kind {
        WaveKind::Table => ("waves.densities", &["waves.frequencies", "waves.densities"]),
        _ => ("waves.significant_height", &["waves.peak_period"]),
    };
    Some(SeaState {
        height: 4.0 * spectrum.variance().sqrt(),
        period: spectrum.peak_period(),
        period_name: "the peak period",
        height_key,
        period_keys,
    })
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
        involves: vec!["waves.period", "site.water_depth", "site.gravity"],
        reason: format!(
            "{} m is above the breaking height {} m of a {} s wave in {} m of water \
             (Miche: H = 0.142 L tanh(kh)): linear (Airy) kinematics do not describe it",
            shown(waves.height),
            shown(limit),
            shown(waves.period),
            shown(site.water_depth)
        ),
    })
}

fn steep_sea(spec: &CaseSpec, sea: &SeaState) -> Option<CaseWarning> {
    if spec.waves.kind == WaveKind::Regular {
        return None;
    }
    let steepness = TAU * sea.height / (spec.site.gravity * sea.period * sea.period);
    let limit = steepness_limit(sea.period);
    (steepness > limit).then(|| CaseWarning {
        field: sea.height_key,
        involves: [sea.period_keys, &["site.gravity"]].concat(),
        reason: format!(
            "Hs = {} m at a {} s peak period is a significant steepness \
             2 pi Hs / (g Tp^2) = {}, above the {} of DNV-RP-C205 \
             (1/15 at Tp <= 8 s to 1/25 at Tp >= 15 s): such a sea breaks",
            shown(sea.height),
            shown(sea.period),
            shown(steepness),
            shown(limit)
        ),
    })
}

fn coarse_time_step(spec: &CaseSpec, sea: &SeaState) -> Option<CaseWarning> {
    if sea.height == 0.0 {
        // Still water: no wave period to resolve.
        return None;
    }
    let step = spec.simulation.time_step;
    let lengthening = period_lengthening(sea.period, step);
    (lengthening > LARGEST_PERIOD_ERROR).then(|| CaseWarning {
        field: "simulation.time_step",
        involves: sea.period_keys.to_vec(),
        reason: format!(
            "{} s leaves {} steps a period of {} s ({}): the Newmark average-acceleration \
             scheme lengthens that period by {} % ((omega dt / 2) / atan(omega dt / 2) - 1); \
             a step of {} s (T / 20) keeps it below 1 %",
            shown(step),
            shown((sea.period / step * 10.0).round() / 10.0),
            shown(sea.period),
            sea.period_name,
            shown((1e4 * lengthening).round() / 100.0),
            shown(sea.period / 20.0)
        ),
    })
}

fn window_in_ramp(spec: &CaseSpec) -> Option<CaseWarning> {
    let simulation = &spec.simulation;
    let start = simulation.output_window[0];
    (simulation.start == StartSpec::Ramp && start < simulation.ramp_duration).then(|| CaseWarning {
        field: "simulation.output_window",
        involves: vec!["simulation.ramp_duration"],
        reason: format!(
            "starts at {} s, inside the {} s start-up ramp (simulation.ramp_duration): its \
             statistics include the growing wave",
            shown(start),
            shown(simulation.ramp_duration)
        ),
    })
}

#[cfg(test)]
mod tests;
