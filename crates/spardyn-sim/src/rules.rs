//! The rules a case's values keep, alone and across fields, that can be judged before it is
//! built (the hull and its masses are placed, no sea is made and no mooring line solved),
//! gathered: each is written once, beside the model it keeps sound (the hull's, the
//! mooring lines', the axial models', the spectrum's, the damping's, the run's). A front end checks
//! a case file against them when it loads it (`spardyn._native.check_case`, whose input error
//! `spardyn.cases` blames on the file or override that set the key); building and running a
//! case checks them again, for a specification that never was a case file.
use crate::damping;
use crate::error::{SimError, shown};
use crate::model::{axial_models, strip_count_rule};
use crate::mooring::check_lines;
use crate::ranges;
use crate::sea::check_waves;
use crate::simulate::{validate_length, validate_record};
use crate::spec::{CaseSpec, SimulationSpec};
use crate::structure::structure_of;

/// The first rule `spec` breaks, as an input error naming the key, the reason with the value,
/// and the other keys it was judged with: the single values' [`ranges`], then in file order
/// `[spar]` (the hull's fields, the
/// lumped masses and the system's CG), `[mooring]` (each line's keys, checked without solving
/// it), `[hydrodynamics]` (the strip count against the hull, the axial models), `[waves]`,
/// `[damping]`, then `[simulation]` (the run's length before its ramp, the ramp before the
/// record).
///
/// # Errors
/// [`SimError::InvalidInput`] (or an input error of the hull) for the first broken rule.
pub fn check(spec: &CaseSpec) -> Result<(), SimError> {
    ranges::check(spec)?;
    let (hull, _) = structure_of(spec)?;
    check_lines(spec, &hull)?;
    strip_count_rule(spec)?;
    axial_models(spec)?;
    check_waves(&spec.waves)?;
    damping::rules(&spec.damping)?;
    validate_length(&spec.simulation)?;
    ramp_within_the_run(&spec.simulation)?;
    validate_record(&spec.simulation)
}

/// `simulation.ramp_duration <= simulation.duration`: a case whose wave never reaches its full
/// height is a mistake in the file (its default, 400 s or a third of a shorter run, keeps
/// it). The run itself takes any ramp: a study of the start-up may stop inside it.
fn ramp_within_the_run(simulation: &SimulationSpec) -> Result<(), SimError> {
    if simulation.ramp_duration <= simulation.duration {
        return Ok(());
    }
    Err(SimError::invalid_input(
        "simulation.ramp_duration",
        simulation.ramp_duration,
        format!(
            "must be at most simulation.duration = {} s",
            shown(simulation.duration)
        ),
        &["simulation.duration"],
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::{paper_a, paper_jonswap};
    use crate::spec::WaveKind;

    /// The field, the message and the other keys of the first rule `spec` breaks.
    fn broken(spec: &CaseSpec) -> (String, String, Vec<String>) {
        let error = check(spec).expect_err("a broken rule");
        let message = error.to_string();
        let named = error.field_error().expect("an input error naming its key");
        (named.field, message, named.involves)
    }

    #[test]
    fn the_paper_case_keeps_every_rule() {
        check(&paper_a()).unwrap();
    }

    #[test]
    fn the_hulls_rules_name_the_key_the_bound_and_the_keys_judged_with() {
        let mut spec = paper_a();
        spec.spar.draft = 216.4;
        let (field, message, involves) = broken(&spec);
        assert_eq!(field, "spar.draft");
        assert!(
            message.contains("less than the spar's length 216.4 m"),
            "{message}"
        );
        assert_eq!(involves, ["spar.sections"]);
        let mut spec = paper_a();
        spec.site.water_depth = 150.0;
        let (field, message, involves) = broken(&spec);
        assert_eq!(field, "spar.draft");
        assert!(message.contains("site.water_depth = 150 m"), "{message}");
        assert_eq!(involves, ["site.water_depth"]);
        let mut spec = paper_a();
        spec.spar.cg_above_keel = 300.0;
        assert_eq!(broken(&spec).0, "spar.cg_above_keel");
        let mut spec = paper_a();
        let mut halves = vec![spec.spar.sections[0].clone(); 2];
        halves.iter_mut().for_each(|half| half.length /= 2.0);
        spec.spar.sections = halves;
        spec.hydrodynamics.strip_count = 1;
        let (field, message, involves) = broken(&spec);
        assert_eq!(field, "hydrodynamics.strip_count");
        assert!(message.contains("number of hull sections (2: one interval each) (got 1)"));
        assert_eq!(involves, ["spar.sections"]);
    }

    #[test]
    fn the_lines_rules_are_judged_without_solving_and_name_the_key() {
        // The fairlead 0.2 m above the CG, raised above the water: the message says how the
        // depth came about, from the keys that set it.
        let mut spec = paper_a();
        spec.mooring.fairlead_above_cg = Some(110.0);
        let (field, message, involves) = broken(&spec);
        assert_eq!(field, "mooring.fairlead_above_cg");
        assert!(
            message.contains(
                "at or above the water: its depth below the still water at the zero pose, \
                 spar.draft - spar.cg_above_keel - mooring.fairlead_above_cg = 198.14 - 92.4 - \
                 110 = -4.26 m"
            ),
            "{message}"
        );
        assert_eq!(
            involves,
            ["spar.draft", "spar.cg_above_keel", "site.water_depth"]
        );
        // The paper's way needs a segment to touch down in after the first.
        let mut spec = paper_a();
        spec.mooring.segments.as_mut().unwrap().truncate(1);
        let (field, message, _) = broken(&spec);
        assert_eq!(field, "mooring.segments");
        assert!(
            message.contains("needs at least 2 segments, got 1"),
            "{message}"
        );
        let mut spec = paper_a();
        spec.mooring.segments.as_mut().unwrap()[2].name = "clump".into();
        let (field, message, _) = broken(&spec);
        assert_eq!(field, "mooring.segments[2].name");
        assert!(message.ends_with("duplicate name \"clump\": mooring.segments[1] has it too"));
        // An H0 no line of these segments reaches the fairlead with is the solve's to find:
        // the rules pass it, building the case refuses it.
        let mut spec = paper_a();
        spec.mooring.initial_horizontal_force = Some(1.0);
        check(&spec).unwrap();
        assert!(crate::model::build_mooring_of(&spec).is_err());
    }

    #[test]
    fn each_rule_across_fields_names_the_key_the_bound_and_the_other_key() {
        let mut spec = paper_a();
        spec.simulation.time_step = 3600.0;
        assert_eq!(
            broken(&spec),
            (
                "simulation.time_step".into(),
                "simulation.time_step: must be less than simulation.duration = 3600 s (got 3600)"
                    .into(),
                vec!["simulation.duration".to_owned()]
            )
        );
        let mut spec = paper_a();
        spec.simulation.ramp_duration = 4000.0;
        assert_eq!(
            broken(&spec),
            (
                "simulation.ramp_duration".into(),
                "simulation.ramp_duration: must be at most simulation.duration = 3600 s (got 4000)"
                    .into(),
                vec!["simulation.duration".to_owned()]
            )
        );
        let mut spec = paper_a();
        spec.simulation.output_window = [2400.0, 3700.0];
        assert_eq!(
            broken(&spec),
            (
                "simulation.output_window".into(),
                "simulation.output_window: must end by simulation.duration = 3600 s \
                 (got [2400, 3700])"
                    .into(),
                vec!["simulation.duration".to_owned()]
            )
        );
        let mut spec = paper_a();
        spec.simulation.output_window = [3599.99, 3600.0];
        let (field, message, involves) = broken(&spec);
        assert_eq!(field, "simulation.output_window");
        assert!(message.contains("at least one time step (simulation.time_step = 0.05 s)"));
        assert_eq!(involves, ["simulation.time_step"]);
    }

    #[test]
    fn the_seas_rules_name_the_keys_they_were_judged_with() {
        let mut spec = paper_jonswap();
        spec.waves.spreading_exponent = Some(2.0);
        let (field, _, involves) = broken(&spec);
        assert_eq!(field, "waves.direction_count");
        assert_eq!(involves, ["waves.spreading_exponent"]);
        let mut spec = paper_jonswap();
        (spec.waves.frequency_min, spec.waves.frequency_max) = (Some(0.2), Some(0.1));
        let (field, message, involves) = broken(&spec);
        assert_eq!(field, "waves.frequency_max");
        assert!(
            message.contains("waves.frequency_min = 0.2 Hz"),
            "{message}"
        );
        assert_eq!(involves, ["waves.frequency_min"]);
        let mut spec = paper_jonswap();
        spec.waves.kind = WaveKind::Table;
        (spec.waves.frequencies, spec.waves.densities) = (vec![0.1, 0.2, 0.3], vec![1.0, 1.0]);
        let (field, _, involves) = broken(&spec);
        assert_eq!(field, "waves.densities");
        assert_eq!(involves, ["waves.frequencies"]);
    }

    #[test]
    fn each_range_rule_names_the_entry() {
        let mut spec = paper_a();
        spec.simulation.output_window = [-1.0, 2400.0];
        assert_eq!(broken(&spec).0, "simulation.output_window[0]");
        let mut spec = paper_a();
        spec.simulation.output_window = [3000.0, 2400.0];
        let (field, message, _) = broken(&spec);
        assert_eq!(field, "simulation.output_window");
        assert!(message.ends_with("t0 < t1 (got [3000, 2400])"), "{message}");
        let mut spec = paper_a();
        spec.simulation.duration = -1.0;
        assert_eq!(broken(&spec).0, "simulation.duration");
        let mut spec = paper_a();
        spec.simulation.initial_displacement[3] = 90.0;
        assert_eq!(broken(&spec).0, "simulation.initial_displacement[3]");
        let mut spec = paper_a();
        spec.hydrodynamics.axial_added_mass_coefficient = Some(0.6);
        let (field, message, involves) = broken(&spec);
        assert_eq!(field, "hydrodynamics.axial_added_mass_coefficient");
        assert!(message.contains("not \"keel_disk\""), "{message}");
        assert_eq!(involves, ["hydrodynamics.heave_added_mass"]);
        let mut spec = paper_a();
        spec.damping.rayleigh_periods = Some([100.0, 10.0]);
        let (field, message, _) = broken(&spec);
        assert_eq!(field, "damping.rayleigh_periods");
        assert!(
            message.ends_with("0 < T1 < T2 (got [100, 10])"),
            "{message}"
        );
    }
}
