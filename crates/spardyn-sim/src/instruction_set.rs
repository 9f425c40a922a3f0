//! The instruction set of a run's hot loops ([`InstructionSet`]): chosen by the caller, as the
//! thread count is ([`crate::parallel::Parallelism`]), and applied on every thread the run
//! computes on, the pool's workers included (a choice is scoped to one thread:
//! [`InstructionSet::run`]).
pub use spardyn_isa::InstructionSet;

use crate::error::SimError;

/// The build called `name` (`"baseline"`, `"avx2"` or `"avx512"`), if the processor has it; an
/// input error about `field` (where the name came from: an argument, an environment variable)
/// otherwise.
pub fn named(field: &str, name: &str) -> Result<InstructionSet, SimError> {
    let isa = InstructionSet::from_name(name).ok_or_else(|| {
        let names = InstructionSet::ALL.map(InstructionSet::name).join(", ");
        SimError::invalid_input(field, name, format!("must be one of {names}"), &[])
    })?;
    supported(field, isa)
}

/// `isa`, if the processor has its instructions; an input error about `field` otherwise.
pub fn supported(field: &str, isa: InstructionSet) -> Result<InstructionSet, SimError> {
    if isa.is_supported() {
        Ok(isa)
    } else {
        Err(unsupported(field, isa))
    }
}

fn unsupported(field: &str, isa: InstructionSet) -> SimError {
    let reason = format!(
        "this processor does not have it (its best is {})",
        InstructionSet::best()
    );
    SimError::invalid_input(field, isa.name(), reason, &[])
}

/// `work()` on this thread with the hot loops built for `isa`, or the input error of a build the
/// processor does not have.
pub fn within<R>(
    isa: InstructionSet,
    work: impl FnOnce() -> Result<R, SimError>,
) -> Result<R, SimError> {
    isa.run(work)
        .unwrap_or_else(|| Err(unsupported("instruction_set", isa)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_missing_builds_are_input_errors_naming_them() {
        assert_eq!(named("isa", "baseline").unwrap(), InstructionSet::Baseline);
        let error = named("SPARDYN_ISA", "fastest-please").unwrap_err();
        assert_eq!(
            error.to_string(),
            "SPARDYN_ISA: must be one of baseline, avx2, avx512 (got fastest-please)"
        );
        for isa in InstructionSet::ALL {
            match within(isa, || Ok(InstructionSet::current())) {
                Ok(ran) => assert_eq!(ran, isa),
                Err(error) => {
                    assert!(!isa.is_supported());
                    let message = error.to_string();
                    assert!(message.starts_with("instruction_set: this processor does not"));
                    assert!(message.ends_with(&format!("(got {isa})")), "{message}");
                }
            }
        }
    }
}
