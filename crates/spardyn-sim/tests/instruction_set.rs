//! The instruction set chosen for an ensemble reaches every member on every worker thread: an
//! ensemble on two threads with the baseline build gives the bits of its members run one by one
//! with it, and (where the processor has a vector build, whose fused multiply-adds round once
//! instead of twice) not those of the default build.
use spardyn_sim::ensemble::run_ensemble;
use spardyn_sim::instruction_set::InstructionSet;
use spardyn_sim::parallel::Parallelism;
use spardyn_sim::reference::paper_jonswap;
use spardyn_sim::simulate::{Monitor, simulate};
use spardyn_sim::spec::CaseSpec;

/// Four short members of paper-jonswap (the irregular sum over 200 components is the hot loop
/// the builds differ in), one seed each.
fn members() -> Vec<CaseSpec> {
    (1..=4)
        .map(|seed| {
            let mut spec = paper_jonswap();
            spec.waves.seed = seed;
            spec.simulation.duration = 60.0;
            spec.simulation.ramp_duration = 20.0;
            spec.simulation.output_window = [0.0, 60.0];
            spec
        })
        .collect()
}

/// Every member's displacement history (`members x samples x 6`) of an ensemble with `isa`.
fn ensemble(specs: &[CaseSpec], isa: InstructionSet) -> Vec<f64> {
    let specs: Vec<_> = specs.iter().cloned().map(Ok).collect();
    let parallelism = Parallelism::with_threads(Some(2)).with_instruction_set(isa);
    let output = run_ensemble(&specs, &parallelism, true).expect("the ensemble runs");
    assert_eq!(output.instruction_set, isa);
    assert!(output.members.iter().all(|m| m.message.is_empty()));
    output.histories.expect("kept").displacement
}

#[test]
fn an_ensemble_runs_every_member_with_the_chosen_instruction_set() {
    let specs = members();
    let baseline = ensemble(&specs, InstructionSet::Baseline);
    let one_by_one: Vec<f64> = specs
        .iter()
        .flat_map(|spec| {
            let run = simulate(spec, InstructionSet::Baseline, Monitor::default()).expect("runs");
            assert_eq!(run.instruction_set, InstructionSet::Baseline);
            run.histories.displacement
        })
        .collect();
    let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&baseline), bits(&one_by_one));
    if InstructionSet::best() == InstructionSet::Baseline {
        eprintln!("skipped the comparison with a vector build: this processor has none");
        return;
    }
    let best = ensemble(&specs, InstructionSet::default());
    assert_ne!(bits(&baseline), bits(&best));
    // The same response within the rounding of 600 steps.
    let scale = best.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let worst = baseline
        .iter()
        .zip(&best)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(worst <= 1e-10 * scale, "{worst:e} of {scale:e}");
}
