//! The sea state of a case: regular or irregular waves (`[waves]`), plus a steady current
//! (`[current]`), as one [`WaveField`] for the Morison model.
//!
//! `waves.kind = "regular"` is the paper's Airy wave; `"jonswap"`, `"pierson_moskowitz"` and
//! `"table"` are [`Spectrum`]s discretized into the components of an [`IrregularSea`]
//! (`spardyn_hydro::spectrum` documents the discretization, the seeded phases and the cos-2s
//! spreading). The current is added to the fluid velocity, so it enters the Morison drag only.
use std::f64::consts::TAU;
use std::ops::Range;

use nalgebra::Vector3;
pub use spardyn_hydro::Component;
use spardyn_hydro::{
    AiryWave, Current, CurrentProfile, Discretization, DiscretizationOptions, FluidKinematics,
    HydroError, IrregularSea, LineKinematics, Pressure, Spectrum, Spreading, WaveField,
    WithCurrent, wavenumber,
};

use crate::error::{SimError, shown};
use crate::spec::{
    CaseSpec, CurrentProfileSpec, DiscretizationSpec, SiteSpec, WaveKind, WavesSpec,
};

/// The waves of a case.
// The regular wave carries its precomputed constants inline: boxing it would add an
// indirection to every evaluation of the paper's cases, to save bytes in one value per run.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum Waves {
    Regular(AiryWave),
    Irregular(IrregularSea),
}

/// Waves and current: what the time-domain run sees.
pub type Sea = WithCurrent<Waves>;

impl WaveField for Waves {
    #[inline]
    fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        match self {
            Self::Regular(wave) => wave.elevation(x, y, t),
            Self::Irregular(sea) => sea.elevation(x, y, t),
        }
    }

    fn kinematics(&self, x: f64, y: f64, z: f64, t: f64) -> FluidKinematics {
        match self {
            Self::Regular(wave) => wave.kinematics(x, y, z, t),
            Self::Irregular(sea) => sea.kinematics(x, y, z, t),
        }
    }

    #[inline]
    fn sample_line(
        &self,
        start: &Vector3<f64>,
        step: &Vector3<f64>,
        points: Range<usize>,
        t: f64,
        pressure: Pressure,
        out: &mut LineKinematics,
    ) {
        match self {
            Self::Regular(wave) => wave.sample_line(start, step, points, t, pressure, out),
            Self::Irregular(sea) => sea.sample_line(start, step, points, t, pressure, out),
        }
    }
}

/// The spectrum of an irregular `[waves]` table; `None` for regular waves.
///
/// # Errors
/// [`SimError::Hydro`] for invalid spectrum parameters (named by their case key).
pub fn spectrum_of(waves: &WavesSpec) -> Result<Option<Spectrum>, SimError> {
    Ok(Some(match waves.kind {
        WaveKind::Regular => return Ok(None),
        WaveKind::Jonswap => {
            Spectrum::jonswap(waves.significant_height, waves.peak_period, waves.gamma)?
        }
        WaveKind::PiersonMoskowitz => {
            Spectrum::pierson_moskowitz(waves.significant_height, waves.peak_period)?
        }
        WaveKind::Table => Spectrum::table(waves.frequencies.clone(), waves.densities.clone())?,
    }))
}

/// The discretized components of an irregular `[waves]` table (frequency order; with
/// spreading, `direction_count` per frequency); `None` for regular waves.
///
/// # Errors
/// [`SimError::Hydro`] for invalid spectrum or discretization parameters.
pub fn components_of(waves: &WavesSpec) -> Result<Option<Vec<Component>>, SimError> {
    let Some((spectrum, options)) = discretization_of(waves)? else {
        return Ok(None);
    };
    Ok(Some(spectrum.discretize(&options)?))
}

/// The rules of an irregular `[waves]` table that need no integral of its spectrum: the
/// spectrum's parameters, the frequency limits (against each other and the spectrum's
/// default), the component count and the spreading ([`Spectrum::check`]). The energy within
/// the range is checked by the discretization itself.
///
/// # Errors
/// [`SimError::Hydro`] or [`SimError::InvalidInput`] naming the key.
pub fn check_waves(waves: &WavesSpec) -> Result<(), SimError> {
    if let Some((spectrum, options)) = discretization_of(waves)? {
        spectrum.check(&options)?;
    }
    Ok(())
}

/// The spectrum of an irregular `[waves]` table and its discretization's options; `None` for
/// regular waves.
fn discretization_of(
    waves: &WavesSpec,
) -> Result<Option<(Spectrum, DiscretizationOptions)>, SimError> {
    let Some(spectrum) = spectrum_of(waves)? else {
        return Ok(None);
    };
    let (default_lo, default_hi) = spectrum.default_range();
    // One limit given against the other's default: the given one is what to change, judged
    // with what the default comes from (a NaN goes on to the discretization's own check).
    let beyond_default = |field: &str, value: f64, side: &str, default: f64| {
        SimError::invalid_input(
            field,
            value,
            format!(
                "must be {side} the spectrum's default {} Hz of the other limit: give both \
                 waves.frequency_min and waves.frequency_max",
                shown(default)
            ),
            match waves.kind {
                WaveKind::Table => &["waves.frequencies"],
                _ => &["waves.peak_period"],
            },
        )
    };
    let frequency_range = match (waves.frequency_min, waves.frequency_max) {
        (None, None) => None,
        (Some(lo), None) if lo >= default_hi => {
            return Err(beyond_default(
                "waves.frequency_min",
                lo,
                "below",
                default_hi,
            ));
        }
        (None, Some(hi)) if hi <= default_lo => {
            return Err(beyond_default(
                "waves.frequency_max",
                hi,
                "above",
                default_lo,
            ));
        }
        (lo, hi) => Some((lo.unwrap_or(default_lo), hi.unwrap_or(default_hi))),
    };
    let spreading = waves.spreading_exponent.map(|exponent| Spreading {
        exponent,
        direction_count: waves.direction_count,
    });
    let options = DiscretizationOptions {
        component_count: waves.component_count,
        discretization: match waves.discretization {
            DiscretizationSpec::EqualFrequency => Discretization::EqualFrequency,
            DiscretizationSpec::EqualEnergy => Discretization::EqualEnergy,
        },
        frequency_range,
        heading: waves.heading.to_radians(),
        spreading,
        seed: waves.seed,
    };
    Ok(Some((spectrum, options)))
}

/// The case's sea: its waves and current.
///
/// # Errors
/// [`SimError::Hydro`] for invalid waves or current; [`SimError::InvalidInput`] for an irregular
/// sea with a frequency the dispersion relation cannot take in the site's water.
pub fn sea_of(spec: &CaseSpec) -> Result<Sea, SimError> {
    let site = &spec.site;
    let waves = match components_of(&spec.waves)? {
        None => {
            let w = &spec.waves;
            Waves::Regular(AiryWave::new(
                w.height,
                w.period,
                w.heading.to_radians(),
                site.water_depth,
                site.gravity,
            )?)
        }
        Some(components) => {
            solvable_frequencies(&spec.waves, site, &components)?;
            Waves::Irregular(IrregularSea::new(
                components,
                site.water_depth,
                site.gravity,
            )?)
        }
    };
    let c = &spec.current;
    let current = Current::new(
        c.speed,
        c.heading.to_radians(),
        match c.profile {
            CurrentProfileSpec::Uniform => CurrentProfile::Uniform,
            CurrentProfileSpec::PowerLaw => CurrentProfile::PowerLaw {
                exponent: c.exponent,
            },
        },
        site.water_depth,
    )?;
    Ok(WithCurrent { waves, current })
}

/// The irregular sea's highest and lowest component frequencies against the dispersion relation
/// in the site's water: where `omega^2 h / g` or `k` is beyond a double's range there is no wave
/// number ([`wavenumber`]), and the key that set the frequency is named: the given limit, else
/// the peak period or the table. (The components [`IrregularSea::new`] keeps, those of positive
/// amplitude and frequency, so that its own per-component error is never reached from here.)
///
/// # Errors
/// [`SimError::InvalidInput`] for a frequency without a wave number.
fn solvable_frequencies(
    waves: &WavesSpec,
    site: &SiteSpec,
    components: &[Component],
) -> Result<(), SimError> {
    let frequencies = components
        .iter()
        .filter(|c| c.amplitude > 0.0 && c.frequency > 0.0)
        .map(|c| c.frequency);
    let extremes = [
        (
            frequencies.clone().fold(0.0, f64::max),
            waves.frequency_max,
            "waves.frequency_max",
        ),
        (
            frequencies.fold(f64::INFINITY, f64::min),
            waves.frequency_min,
            "waves.frequency_min",
        ),
    ];
    for (f, given, limit) in extremes
        .into_iter()
        .filter(|(f, ..)| f.is_finite() && *f > 0.0)
    {
        let Err(HydroError::DispersionOutOfRange { depth_ratio, .. }) =
            wavenumber(TAU * f, site.water_depth, site.gravity)
        else {
            continue;
        };
        let (field, value) = match (given, waves.kind) {
            (Some(value), _) => (limit, value),
            (None, WaveKind::Table) => ("waves.frequencies", f),
            (None, _) => ("waves.peak_period", waves.peak_period),
        };
        return Err(SimError::invalid_input(
            field,
            value,
            format!(
                "puts a component at {} Hz, where the dispersion relation has no wave number a \
                 double holds in h = {} m (omega^2 h / g = {})",
                shown(f),
                shown(site.water_depth),
                shown(depth_ratio)
            ),
            &["site.water_depth", "site.gravity"],
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::paper_a;

    fn named(waves: &WavesSpec) -> Option<(String, Vec<String>)> {
        match components_of(waves) {
            Err(SimError::InvalidInput {
                field, involves, ..
            }) => Some((field, involves)),
            _ => None,
        }
    }

    #[test]
    fn a_frequency_without_a_wave_number_names_the_key_that_set_it() {
        // Just above the shortest peak period the spectrum takes, (2 pi f)^2 at 4 / Tp is a
        // double but omega^2 h / g is not in 320 m of water (it was a dispersion relation "not
        // converged" with a NaN residual).
        let mut case = paper_a();
        case.waves.kind = WaveKind::Jonswap;
        case.waves.significant_height = 7.0;
        case.waves.peak_period = 1.01 * 4.0 * TAU / f64::MAX.sqrt();
        let field = |case: &CaseSpec| match sea_of(case) {
            Err(SimError::InvalidInput {
                field,
                involves,
                reason,
                ..
            }) => {
                assert!(reason.contains("no wave number"), "{reason}");
                assert_eq!(involves, ["site.water_depth", "site.gravity"]);
                field
            }
            other => panic!("{other:?}"),
        };
        assert_eq!(field(&case), "waves.peak_period");
        case.waves.frequency_max = Some(0.99 * f64::MAX.sqrt() / TAU);
        assert_eq!(field(&case), "waves.frequency_max");
        // At the lowest end omega^2 h / g underflows in shallow enough water: a table's sea
        // whose (2 pi f)^2 is normal.
        let mut case = paper_a();
        case.waves.kind = WaveKind::Table;
        (case.waves.frequencies, case.waves.densities) = (vec![3e-155, 6e-155], vec![1.0, 1.0]);
        case.site.water_depth = 1e-3;
        assert_eq!(field(&case), "waves.frequencies");
        case.site.water_depth = 320.0;
        assert!(sea_of(&case).is_ok());
    }

    #[test]
    fn one_frequency_limit_against_the_others_default_names_the_one_given() {
        // JONSWAP at Tp = 12.5 s: the default range is [0.5, 4] / Tp = [0.04, 0.32] Hz.
        let mut waves = paper_a().waves;
        waves.kind = WaveKind::Jonswap;
        (waves.significant_height, waves.peak_period) = (3.0, 12.5);
        waves.frequency_min = Some(0.31);
        assert!(components_of(&waves).is_ok());
        waves.frequency_min = Some(0.32);
        let expected = Some((
            "waves.frequency_min".into(),
            vec!["waves.peak_period".to_owned()],
        ));
        assert_eq!(named(&waves), expected);
        waves.frequency_min = None;
        waves.frequency_max = Some(0.041);
        assert!(components_of(&waves).is_ok());
        waves.frequency_max = Some(0.04);
        let expected = Some((
            "waves.frequency_max".into(),
            vec!["waves.peak_period".to_owned()],
        ));
        assert_eq!(named(&waves), expected);
    }
}
