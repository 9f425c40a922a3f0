//! The ranges single values of a case keep, stated once in [`RANGES`]: [`check`] judges a case
//! against them (the first of [`crate::rules::check`]'s rules, and the first thing building a
//! case does), and a front end reads them to describe the keys (`spardyn._native.case_ranges`,
//! the case file's JSON Schema).
//!
//! The ranges of `damping.ratio` and of the run's length and record (`simulation.time_step`,
//! `duration`, `ramp_duration`, `output_window`, `record_interval`) are judged, by [`judge`],
//! with the rules across those keys ([`crate::damping::rules`], [`crate::simulate`]), which a
//! run checks before anything is built. The models built from a case (a hull, a spectrum, a
//! mooring line) check their own inputs again, as the libraries they are.
use spardyn_hydro::morison::MAXIMUM_STRIPS;

use crate::error::{SimError, shown};
use crate::simulate::MAXIMUM_STEPS;
use crate::spec::{CaseSpec, InertiaSpec, PointSpec, SegmentSpec, WaveKind};

/// The values a key may take: a lower and an upper bound, each inclusive or not (JSON
/// Schema's `minimum`/`exclusiveMinimum`, `maximum`/`exclusiveMaximum`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// The lower bound and whether it is allowed.
    pub lower: Option<(f64, bool)>,
    /// The upper bound and whether it is allowed.
    pub upper: Option<(f64, bool)>,
}

/// `> 0`.
const POSITIVE: Range = Range {
    lower: Some((0.0, false)),
    upper: None,
};
/// `>= 0`.
const NON_NEGATIVE: Range = at_least(0.0);

const fn at_least(lower: f64) -> Range {
    Range {
        lower: Some((lower, true)),
        upper: None,
    }
}

/// `(lower, upper]`, or `(lower, upper)` where `upper` is not allowed.
const fn above_up_to(lower: f64, upper: f64, upper_allowed: bool) -> Range {
    Range {
        lower: Some((lower, false)),
        upper: Some((upper, upper_allowed)),
    }
}

/// `[lower, upper]` (whole numbers).
const fn from_to(lower: f64, upper: f64) -> Range {
    Range {
        lower: Some((lower, true)),
        upper: Some((upper, true)),
    }
}

/// Every ranged key, in file order; `[]` stands for an entry of an array of tables
/// (`spar.sections[].length`) and a key of `[[mooring.lines]]` for the same key of every line.
pub const RANGES: &[(&str, Range)] = &[
    ("site.water_depth", POSITIVE),
    ("site.water_density", POSITIVE),
    ("site.gravity", POSITIVE),
    ("spar.weight", POSITIVE),
    ("spar.draft", POSITIVE),
    ("spar.cg_above_keel", POSITIVE),
    ("spar.inertia.roll", POSITIVE),
    ("spar.inertia.pitch", POSITIVE),
    ("spar.inertia.yaw", POSITIVE),
    ("spar.sections[].length", POSITIVE),
    ("spar.sections[].diameter", POSITIVE),
    ("spar.sections[].bottom_diameter", POSITIVE),
    ("spar.sections[].top_diameter", POSITIVE),
    ("spar.sections[].drag_coefficient", NON_NEGATIVE),
    // Cm < 1 would be a negative added mass: an indefinite mass matrix.
    ("spar.sections[].inertia_coefficient", at_least(1.0)),
    ("spar.masses[].mass", POSITIVE),
    ("spar.masses[].inertia.roll", NON_NEGATIVE),
    ("spar.masses[].inertia.pitch", NON_NEGATIVE),
    ("spar.masses[].inertia.yaw", NON_NEGATIVE),
    ("mooring.initial_horizontal_force", POSITIVE),
    ("mooring.fairlead_angle", above_up_to(0.0, 90.0, false)),
    ("mooring.fairlead_radius", NON_NEGATIVE),
    ("mooring.anchor_radius", POSITIVE),
    ("mooring.youngs_modulus", POSITIVE),
    ("mooring.maximum_strain", above_up_to(0.0, 0.2, true)),
    ("mooring.table_spacing", above_up_to(0.0, 100.0, true)),
    ("mooring.table_tolerance", above_up_to(0.0, 1.0, true)),
    ("mooring.segments[].length", POSITIVE),
    ("mooring.segments[].weight_per_length", POSITIVE),
    ("mooring.segments[].diameter", POSITIVE),
    ("mooring.segments[].effective_area", POSITIVE),
    ("mooring.segments[].axial_stiffness", POSITIVE),
    ("mooring.segments[].maximum_tension", POSITIVE),
    ("mooring.points[].mass", NON_NEGATIVE),
    ("mooring.points[].volume", NON_NEGATIVE),
    ("hydrodynamics.drag_coefficient", NON_NEGATIVE),
    ("hydrodynamics.inertia_coefficient", at_least(1.0)),
    (
        "hydrodynamics.strip_count",
        from_to(1.0, MAXIMUM_STRIPS as f64),
    ),
    ("waves.height", NON_NEGATIVE),
    ("waves.period", POSITIVE),
    ("waves.significant_height", POSITIVE),
    ("waves.peak_period", POSITIVE),
    ("waves.gamma", from_to(1.0, 100.0)),
    ("waves.component_count", from_to(1.0, 100_000.0)),
    ("waves.frequency_min", NON_NEGATIVE),
    ("waves.frequency_max", POSITIVE),
    ("waves.spreading_exponent", POSITIVE),
    ("waves.direction_count", from_to(1.0, 360.0)),
    ("current.speed", NON_NEGATIVE),
    ("current.exponent", POSITIVE),
    (
        "damping.ratio",
        Range {
            lower: Some((0.0, true)),
            upper: Some((1.0, false)),
        },
    ),
    ("simulation.time_step", POSITIVE),
    ("simulation.duration", POSITIVE),
    ("simulation.ramp_duration", NON_NEGATIVE),
    ("simulation.tolerance", above_up_to(0.0, 0.1, true)),
    ("simulation.maximum_iterations", from_to(1.0, 10_000.0)),
    ("simulation.tangent_interval", from_to(1.0, 1e7)),
    ("simulation.output_window[]", NON_NEGATIVE),
    (
        "simulation.record_interval",
        from_to(1.0, MAXIMUM_STEPS as f64),
    ),
];

impl Range {
    /// Whether `value` is in the range (a NaN never is).
    #[must_use]
    pub fn contains(&self, value: f64) -> bool {
        let above = self.lower.is_none_or(|(bound, allowed)| {
            if allowed {
                value >= bound
            } else {
                value > bound
            }
        });
        let below = self.upper.is_none_or(|(bound, allowed)| {
            if allowed {
                value <= bound
            } else {
                value < bound
            }
        });
        above && below && !value.is_nan()
    }

    /// The bounds in JSON Schema's words: `minimum` or `exclusiveMinimum`, then `maximum` or
    /// `exclusiveMaximum`, each where the range has it.
    #[must_use]
    pub fn bounds(&self) -> Vec<(&'static str, f64)> {
        let lower = self.lower.map(|(bound, allowed)| {
            let word = if allowed {
                "minimum"
            } else {
                "exclusiveMinimum"
            };
            (word, bound)
        });
        let upper = self.upper.map(|(bound, allowed)| {
            let word = if allowed {
                "maximum"
            } else {
                "exclusiveMaximum"
            };
            (word, bound)
        });
        lower.into_iter().chain(upper).collect()
    }

    /// The range in words: `> 0`, `>= 1`, `in (0, 0.2]`.
    fn words(&self) -> String {
        match (self.lower, self.upper) {
            (Some((lower, lower_allowed)), Some((upper, upper_allowed))) => format!(
                "in {}{}, {}{}",
                if lower_allowed { "[" } else { "(" },
                shown(lower),
                shown(upper),
                if upper_allowed { "]" } else { ")" }
            ),
            (Some((lower, allowed)), None) => {
                format!("{} {}", if allowed { ">=" } else { ">" }, shown(lower))
            }
            (None, Some((upper, allowed))) => {
                format!("{} {}", if allowed { "<=" } else { "<" }, shown(upper))
            }
            (None, None) => "finite".to_owned(),
        }
    }
}

/// The range of `pattern`, a key of [`RANGES`].
fn range_of(pattern: &str) -> Range {
    RANGES
        .iter()
        .find(|(key, _)| *key == pattern)
        .map(|(_, range)| *range)
        .unwrap_or_else(|| unreachable!("{pattern} is not a key of RANGES"))
}

/// `value` of `key` against `pattern`'s range ([`RANGES`]; `key` is `pattern` with its `[]`
/// filled in).
///
/// # Errors
/// [`SimError::InvalidInput`] naming `key`, the range and the value.
pub(crate) fn judge(pattern: &str, key: &str, value: f64) -> Result<(), SimError> {
    let range = range_of(pattern);
    if range.contains(value) {
        return Ok(());
    }
    Err(SimError::invalid_input(
        key,
        value,
        format!("must be {}", range.words()),
        &[],
    ))
}

/// `value` of `key`, a key of [`RANGES`] without `[]`, against its range.
fn judge_key(key: &str, value: f64) -> Result<(), SimError> {
    judge(key, key, value)
}

/// A segment's values, `here` its key (`mooring.lines[1].segments[0]`).
fn segment_values(here: &str, segment: &SegmentSpec) -> Result<(), SimError> {
    let given = [
        ("length", segment.length),
        ("weight_per_length", Some(segment.weight_per_length)),
        ("diameter", Some(segment.diameter)),
        ("effective_area", segment.effective_area),
        ("axial_stiffness", segment.axial_stiffness),
        ("maximum_tension", segment.maximum_tension),
    ];
    for (name, value) in given {
        if let Some(value) = value {
            judge(
                &format!("mooring.segments[].{name}"),
                &format!("{here}.{name}"),
                value,
            )?;
        }
    }
    Ok(())
}

/// A point's values, `here` its key.
fn point_values(here: &str, point: &PointSpec) -> Result<(), SimError> {
    for (name, value) in [("mass", point.mass), ("volume", point.volume)] {
        judge(
            &format!("mooring.points[].{name}"),
            &format!("{here}.{name}"),
            value,
        )?;
    }
    Ok(())
}

/// The keys a line may have of its own or take from `[mooring]` (`here`: `mooring` or
/// `mooring.lines[i]`), named under `here`.
fn line_values(here: &str, line: LineKeys<'_>) -> Result<(), SimError> {
    for (name, value) in [
        ("initial_horizontal_force", line.initial_horizontal_force),
        ("fairlead_angle", line.fairlead_angle),
        ("fairlead_radius", line.fairlead_radius),
        ("anchor_radius", line.anchor_radius),
    ] {
        if let Some(value) = value {
            judge(&format!("mooring.{name}"), &format!("{here}.{name}"), value)?;
        }
    }
    for (index, segment) in line.segments.iter().flatten().enumerate() {
        segment_values(&format!("{here}.segments[{index}]"), segment)?;
    }
    for (index, point) in line.points.iter().flatten().enumerate() {
        point_values(&format!("{here}.points[{index}]"), point)?;
    }
    Ok(())
}

/// The ranged keys of `[mooring]` or of one `[[mooring.lines]]` table.
struct LineKeys<'a> {
    initial_horizontal_force: Option<f64>,
    fairlead_angle: Option<f64>,
    fairlead_radius: Option<f64>,
    anchor_radius: Option<f64>,
    segments: &'a Option<Vec<SegmentSpec>>,
    points: &'a Option<Vec<PointSpec>>,
}

/// The first value of `spec` outside its key's range ([`RANGES`]), in file order (but for
/// `[hydrodynamics]`' coefficients, judged before the sections' that default to them), of
/// the keys not judged with their tables' rules (module docs).
///
/// # Errors
/// [`SimError::InvalidInput`] naming the key, the range and the value.
pub fn check(spec: &CaseSpec) -> Result<(), SimError> {
    let site = &spec.site;
    let spar = &spec.spar;
    for (key, value) in [
        ("site.water_depth", site.water_depth),
        ("site.water_density", site.water_density),
        ("site.gravity", site.gravity),
        ("spar.weight", spar.weight),
        ("spar.draft", spar.draft),
        ("spar.cg_above_keel", spar.cg_above_keel),
    ] {
        judge_key(key, value)?;
    }
    if let InertiaSpec::Given { roll, pitch, yaw } = spar.inertia {
        judge_key("spar.inertia.roll", roll)?;
        judge_key("spar.inertia.pitch", pitch)?;
        judge_key("spar.inertia.yaw", yaw)?;
    }
    // A section's coefficients default to these (a front end fills them in): a value out of
    // range is named where it was given.
    for (key, value) in [
        (
            "hydrodynamics.drag_coefficient",
            spec.hydrodynamics.drag_coefficient,
        ),
        (
            "hydrodynamics.inertia_coefficient",
            spec.hydrodynamics.inertia_coefficient,
        ),
    ] {
        judge_key(key, value)?;
    }
    for (index, section) in spec.spar.sections.iter().enumerate() {
        for (name, value) in [
            ("length", Some(section.length)),
            ("diameter", section.diameter),
            ("bottom_diameter", Some(section.bottom_diameter)),
            ("top_diameter", Some(section.top_diameter)),
            ("drag_coefficient", Some(section.drag_coefficient)),
            ("inertia_coefficient", Some(section.inertia_coefficient)),
        ] {
            if let Some(value) = value {
                judge(
                    &format!("spar.sections[].{name}"),
                    &format!("spar.sections[{index}].{name}"),
                    value,
                )?;
            }
        }
    }
    for (index, lumped) in spar.masses.iter().enumerate() {
        let here = format!("spar.masses[{index}]");
        judge("spar.masses[].mass", &format!("{here}.mass"), lumped.mass)?;
        if let Some(inertia) = lumped.inertia {
            for (name, value) in [
                ("roll", inertia.roll),
                ("pitch", inertia.pitch),
                ("yaw", inertia.yaw),
            ] {
                judge(
                    &format!("spar.masses[].inertia.{name}"),
                    &format!("{here}.inertia.{name}"),
                    value,
                )?;
            }
        }
    }
    let m = &spec.mooring;
    line_values(
        "mooring",
        LineKeys {
            initial_horizontal_force: m.initial_horizontal_force,
            fairlead_angle: m.fairlead_angle,
            fairlead_radius: m.fairlead_radius,
            anchor_radius: m.anchor_radius,
            segments: &m.segments,
            points: &m.points,
        },
    )?;
    for (key, value) in [
        ("mooring.youngs_modulus", m.youngs_modulus),
        ("mooring.maximum_strain", m.maximum_strain),
        ("mooring.table_spacing", m.table_spacing),
        ("mooring.table_tolerance", m.table_tolerance),
    ] {
        judge_key(key, value)?;
    }
    for (index, own) in m.lines.iter().enumerate() {
        line_values(
            &format!("mooring.lines[{index}]"),
            LineKeys {
                initial_horizontal_force: own.initial_horizontal_force,
                fairlead_angle: own.fairlead_angle,
                fairlead_radius: own.fairlead_radius,
                anchor_radius: own.anchor_radius,
                segments: &own.segments,
                points: &own.points,
            },
        )?;
    }
    let h = &spec.hydrodynamics;
    judge(
        "hydrodynamics.strip_count",
        "hydrodynamics.strip_count",
        h.strip_count as f64,
    )?;
    // A kind's keys alone: the others keep their defaults (0 for a regular wave's period in
    // an irregular sea).
    let w = &spec.waves;
    let mut waves = match w.kind {
        WaveKind::Regular => vec![("waves.height", w.height), ("waves.period", w.period)],
        WaveKind::Jonswap => vec![
            ("waves.significant_height", w.significant_height),
            ("waves.peak_period", w.peak_period),
            ("waves.gamma", w.gamma),
        ],
        WaveKind::PiersonMoskowitz => vec![
            ("waves.significant_height", w.significant_height),
            ("waves.peak_period", w.peak_period),
        ],
        WaveKind::Table => Vec::new(),
    };
    if w.kind != WaveKind::Regular {
        waves.push(("waves.component_count", w.component_count as f64));
        waves.push(("waves.direction_count", w.direction_count as f64));
        for (key, value) in [
            ("waves.frequency_min", w.frequency_min),
            ("waves.frequency_max", w.frequency_max),
            ("waves.spreading_exponent", w.spreading_exponent),
        ] {
            waves.extend(value.map(|value| (key, value)));
        }
    }
    for (key, value) in waves {
        judge_key(key, value)?;
    }
    judge_key("current.speed", spec.current.speed)?;
    judge(
        "current.exponent",
        "current.exponent",
        spec.current.exponent,
    )?;
    let s = &spec.simulation;
    for (key, value) in [
        ("simulation.tolerance", s.tolerance),
        ("simulation.maximum_iterations", s.maximum_iterations as f64),
        ("simulation.tangent_interval", s.tangent_interval as f64),
    ] {
        judge_key(key, value)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::{paper_a, paper_jonswap};

    fn refused(spec: &CaseSpec) -> (String, String) {
        let error = check(spec).expect_err("a value out of range");
        let named = error.field_error().expect("an input error naming its key");
        (named.field, named.reason)
    }

    #[test]
    fn the_paper_cases_are_within_every_range() {
        check(&paper_a()).unwrap();
        check(&paper_jonswap()).unwrap();
    }

    #[test]
    fn a_value_out_of_range_is_named_with_the_range_in_words() {
        let mut spec = paper_a();
        spec.site.water_depth = -1.0;
        assert_eq!(
            refused(&spec),
            ("site.water_depth".into(), "must be > 0 (got -1)".into())
        );
        let mut spec = paper_a();
        spec.mooring.maximum_strain = 0.3;
        assert_eq!(refused(&spec).1, "must be in (0, 0.2] (got 0.3)");
        let mut spec = paper_a();
        spec.mooring.fairlead_angle = Some(90.0);
        assert_eq!(refused(&spec).1, "must be in (0, 90) (got 90)");
        let mut spec = paper_a();
        spec.spar.sections[0].inertia_coefficient = 0.5;
        assert_eq!(
            refused(&spec),
            (
                "spar.sections[0].inertia_coefficient".into(),
                "must be >= 1 (got 0.5)".into()
            )
        );
        let mut spec = paper_a();
        spec.mooring.segments.as_mut().unwrap()[1].diameter = f64::NAN;
        assert_eq!(refused(&spec).0, "mooring.segments[1].diameter");
        let mut spec = paper_a();
        spec.hydrodynamics.strip_count = MAXIMUM_STRIPS + 1;
        assert_eq!(refused(&spec).1, "must be in [1, 10000] (got 10001)");
    }

    #[test]
    fn a_lines_own_keys_are_named_under_the_line() {
        let mut spec = paper_a();
        let segments = spec.mooring.segments.clone();
        let mut line = crate::spec::LineSpec {
            heading: Some(0.0),
            segments: segments.clone(),
            ..Default::default()
        };
        spec.mooring.headings = None;
        spec.mooring.lines = vec![crate::spec::LineSpec::default(), line.clone()];
        check(&spec).unwrap();
        line.segments.as_mut().unwrap()[2].maximum_tension = Some(0.0);
        spec.mooring.lines[1] = line.clone();
        assert_eq!(
            refused(&spec).0,
            "mooring.lines[1].segments[2].maximum_tension"
        );
        line.segments = segments;
        line.fairlead_angle = Some(-5.0);
        spec.mooring.lines[1] = line;
        assert_eq!(refused(&spec).0, "mooring.lines[1].fairlead_angle");
    }

    #[test]
    fn a_regular_waves_keys_are_judged_only_for_regular_waves() {
        // An irregular sea leaves them at 0, which a regular wave's period may not be.
        let spec = paper_jonswap();
        assert_eq!(spec.waves.period, 0.0);
        check(&spec).unwrap();
        let mut spec = paper_a();
        spec.waves.period = 0.0;
        assert_eq!(refused(&spec).0, "waves.period");
    }

    #[test]
    fn the_bounds_are_json_schemas_words() {
        assert_eq!(
            range_of("mooring.maximum_strain").bounds(),
            [("exclusiveMinimum", 0.0), ("maximum", 0.2)]
        );
        assert_eq!(range_of("waves.height").bounds(), [("minimum", 0.0)]);
    }

    /// Every key [`check`] judges is a key of [`RANGES`]: a case with each optional table and
    /// key given, and one of each wave kind, passes (a pattern missing from the table would
    /// panic instead).
    #[test]
    fn every_key_judged_has_its_range() {
        use crate::spec::{InertiaSpec, PointMassSpec, PrincipalInertiaSpec};
        let mut spec = paper_a();
        spec.spar.inertia = InertiaSpec::Given {
            roll: 1e10,
            pitch: 1e10,
            yaw: 1e9,
        };
        spec.spar.masses = vec![PointMassSpec {
            name: "tower".into(),
            mass: 1e5,
            position: [0.0, 0.0, 10.0],
            inertia: Some(PrincipalInertiaSpec {
                roll: 1.0,
                pitch: 1.0,
                yaw: 1.0,
            }),
        }];
        let point = PointSpec {
            name: "clump".into(),
            after: "clump".into(),
            mass: 1e3,
            volume: 0.1,
        };
        spec.mooring.points = Some(vec![point.clone()]);
        spec.mooring.anchor_radius = Some(1000.0);
        let segments = spec.mooring.segments.clone();
        spec.mooring.headings = None;
        spec.mooring.lines = vec![crate::spec::LineSpec {
            heading: Some(0.0),
            anchor_radius: Some(1000.0),
            fairlead_radius: Some(20.0),
            initial_horizontal_force: Some(1e6),
            fairlead_angle: Some(30.0),
            segments,
            points: Some(vec![point]),
            ..Default::default()
        }];
        spec.mooring.segments.as_mut().unwrap()[0].maximum_tension = Some(1e7);
        check(&spec).unwrap();
        let mut spec = paper_jonswap();
        (spec.waves.frequency_min, spec.waves.frequency_max) = (Some(0.02), Some(0.4));
        spec.waves.spreading_exponent = Some(2.0);
        check(&spec).unwrap();
        for kind in [WaveKind::PiersonMoskowitz, WaveKind::Table] {
            spec.waves.kind = kind;
            check(&spec).unwrap();
        }
    }

    #[test]
    fn every_range_is_well_formed() {
        for (key, range) in RANGES {
            if let (Some((lower, _)), Some((upper, _))) = (range.lower, range.upper) {
                assert!(lower < upper, "{key}");
            }
            assert!(range.lower.is_some() || range.upper.is_some(), "{key}");
        }
    }
}
