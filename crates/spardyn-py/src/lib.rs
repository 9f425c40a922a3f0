//! The `spardyn._native` extension module: a table of the exposed functions, nothing else.
//! Each function converts its arguments, calls one core function with the GIL released, and
//! converts the result back (numpy arrays are moved out of Rust vectors without a copy).
use pyo3::prelude::*;

mod case;
mod detached;
mod ensemble;
mod errors;
mod frequency;
mod instruction_set;
mod mooring;
mod mooring_at;
mod sea;
mod simulation;
mod structure;

#[pymodule(gil_used = false)]
mod _native {
    #[pymodule_export]
    use super::case::{case_ranges, case_warnings, check_case};
    #[pymodule_export]
    use super::ensemble::ensemble;
    #[pymodule_export]
    use super::frequency::rao;
    #[pymodule_export]
    use super::mooring::{line_profile, mooring_curve};
    #[pymodule_export]
    use super::mooring_at::{mooring_at, mooring_line_profile};
    #[pymodule_export]
    use super::sea::{wave_components, wave_spectrum};
    #[pymodule_export]
    use super::simulation::{periods, simulate};
    #[pymodule_export]
    use super::structure::{mass_properties, still_water};

    use super::*;

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        m.add("__version__", env!("CARGO_PKG_VERSION"))?;
        // The default's name; a `SPARDYN_ISA` naming no set the processor has is an error of
        // each call, and leaves the best here.
        let default = instruction_set::process_default()
            .unwrap_or_else(|_| spardyn_sim::instruction_set::InstructionSet::best());
        m.add("instruction_set", default.name())?;
        // Every build's name, from the least to the best, as a tuple.
        let [baseline, avx2, avx512] =
            spardyn_sim::instruction_set::InstructionSet::ALL.map(|isa| isa.name());
        m.add("instruction_sets", (baseline, avx2, avx512))
    }
}
