//! The instruction set of a call's hot loops: `simulate` and `ensemble` take it as their
//! `instruction_set=` argument; without it, and for the other functions, it is the process's
//! default: the one the environment variable `SPARDYN_ISA` names (`baseline`, `avx2` or
//! `avx512`, read when the module is loaded), else the best the processor has. The core reads
//! no environment: the choice is passed to it.
use std::sync::OnceLock;

use spardyn_sim::SimError;
use spardyn_sim::instruction_set::{InstructionSet, named, within};

/// The environment variable a front end reads the default from.
const VARIABLE: &str = "SPARDYN_ISA";

/// The process's default: `SPARDYN_ISA`'s set (an input error naming the variable if it names
/// none, or one the processor does not have), else the best.
pub fn process_default() -> Result<InstructionSet, SimError> {
    static SETTING: OnceLock<Option<String>> = OnceLock::new();
    let setting = SETTING.get_or_init(|| std::env::var(VARIABLE).ok());
    match setting {
        Some(name) => named(VARIABLE, name),
        None => Ok(InstructionSet::best()),
    }
}

/// The set called `argument` (an input error naming `instruction_set` if there is none, or the
/// processor lacks it), else the process's default.
pub fn chosen(argument: Option<&str>) -> Result<InstructionSet, SimError> {
    match argument {
        Some(name) => named("instruction_set", name),
        None => process_default(),
    }
}

/// `work()` with the process's default set.
pub fn by_default<R>(work: impl FnOnce() -> Result<R, SimError>) -> Result<R, SimError> {
    within(process_default()?, work)
}
