//! Many cases at once: every member built and run on its own thread of a rayon pool, results in
//! input order and identical whatever the thread count (each member is computed by the same
//! sequential code; nothing is reduced across members).
//!
//! Two output modes: summary only (a few hundred bytes per member), or the full displacement
//! histories written into one preallocated `members x samples x 6` block (NaN-padded where a
//! member has fewer samples or failed).
use crate::error::{FieldError, SimError};
use crate::instruction_set::InstructionSet;
use crate::model::Spar;
use crate::parallel::Parallelism;
use crate::simulate::{Monitor, recorded_count, run};
use crate::spec::CaseSpec;
use crate::summary::Summary;

/// The largest block of histories an ensemble allocates (4 GiB).
pub const MAXIMUM_HISTORY_BYTES: usize = 4 << 30;

/// How a member ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MemberStatus {
    Ok,
    Failed,
    Cancelled,
}

impl MemberStatus {
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::Failed => "failed",
            Self::Cancelled => "cancelled",
        }
    }
}

/// The result of one member: its status, and its statistics (NaN when it did not finish).
#[derive(Clone, Debug)]
pub struct MemberOutcome {
    pub status: MemberStatus,
    /// The error's kind name (`InputError`, `CatenaryError`, `ConvergenceError`), if it failed.
    pub error_kind: Option<&'static str>,
    pub message: String,
    /// The case key a failure is about ([`SimError::field_error`]), for the front end to name
    /// the file or override that set it.
    pub field_error: Option<FieldError>,
    pub summary: Summary,
}

/// Displacement histories of every member: `time[m * samples + k]`,
/// `displacement[(m * samples + k) * 6 + dof]`.
#[derive(Clone, Debug, Default)]
pub struct EnsembleHistories {
    pub samples: usize,
    pub time: Vec<f64>,
    pub displacement: Vec<f64>,
}

/// Every member's outcome, in input order, and the histories if asked for.
#[derive(Clone, Debug)]
pub struct EnsembleOutput {
    pub members: Vec<MemberOutcome>,
    pub histories: Option<EnsembleHistories>,
    pub threads: usize,
    /// The build of the hot loops every member ran.
    pub instruction_set: InstructionSet,
}

fn failed(error: &SimError) -> MemberOutcome {
    let kind = error.kind();
    MemberOutcome {
        status: if kind == crate::ErrorKind::Cancelled {
            MemberStatus::Cancelled
        } else {
            MemberStatus::Failed
        },
        error_kind: Some(kind.name()),
        message: error.to_string(),
        field_error: error.field_error(),
        summary: Summary::failed(),
    }
}

/// Runs every member of `specs` (members whose case could not even be read are given as
/// `Err(error)` and reported failed) with `parallelism`: its threads and its instruction set (an
/// input error if the processor does not have it).
pub fn run_ensemble(
    specs: &[Result<CaseSpec, SimError>],
    parallelism: &Parallelism,
    keep_histories: bool,
) -> Result<EnsembleOutput, SimError> {
    let samples = if keep_histories {
        specs
            .iter()
            .filter_map(|s| s.as_ref().ok())
            .map(|s| recorded_count(&s.simulation))
            .max()
            .unwrap_or(0)
    } else {
        0
    };
    let members = specs.len();
    let bytes = members
        .saturating_mul(samples)
        .saturating_mul(7 * std::mem::size_of::<f64>());
    if bytes > MAXIMUM_HISTORY_BYTES {
        return Err(SimError::invalid_input(
            "histories",
            format!("{members} members x {samples} samples").as_str(),
            format!(
                "would need {:.1} GiB (at most {} GiB): use the summary mode or fewer, shorter members",
                bytes as f64 / f64::from(1u32 << 30),
                MAXIMUM_HISTORY_BYTES >> 30
            ),
            &[],
        ));
    }
    let mut time = vec![f64::NAN; members * samples];
    let mut displacement = vec![f64::NAN; members * samples * 6];
    let mut slots: Vec<(&mut [f64], &mut [f64])> = if samples > 0 {
        time.chunks_mut(samples)
            .zip(displacement.chunks_mut(samples * 6))
            .collect()
    } else {
        (0..members).map(|_| (&mut [][..], &mut [][..])).collect()
    };
    let results = parallelism.map(specs, &mut slots, |spec, (time, displacement)| {
        let spec = spec
            .as_ref()
            .map_err(|error| SimError::invalid_input("case", "", error.to_string(), &[]))?;
        let spar = Spar::build(spec)?;
        let monitor = Monitor {
            steps: None,
            cancel: Some(&parallelism.cancel),
        };
        run(&spar, &spec.simulation, monitor, |sample| {
            let interval = spec.simulation.record_interval;
            if keep_histories && sample.index % interval == 0 {
                let row = sample.index / interval;
                time[row] = sample.time;
                displacement[row * 6..row * 6 + 6].copy_from_slice(sample.displacement.as_slice());
            }
        })
    })?;
    drop(slots);
    let members = results
        .into_iter()
        .zip(specs)
        .map(|(result, spec)| match (result, spec) {
            (Ok(summary), _) => MemberOutcome {
                status: MemberStatus::Ok,
                error_kind: None,
                message: String::new(),
                field_error: None,
                summary,
            },
            (Err(_), Err(original)) => failed(original),
            (Err(error), Ok(_)) => failed(&error),
        })
        .collect::<Vec<_>>();
    // A failed member's partial history is not a result.
    if samples > 0 {
        for (index, member) in members.iter().enumerate() {
            if member.status != MemberStatus::Ok {
                time[index * samples..(index + 1) * samples].fill(f64::NAN);
                displacement[index * samples * 6..(index + 1) * samples * 6].fill(f64::NAN);
            }
        }
    }
    Ok(EnsembleOutput {
        members,
        histories: keep_histories.then_some(EnsembleHistories {
            samples,
            time,
            displacement,
        }),
        threads: parallelism.thread_count(),
        instruction_set: parallelism.instruction_set,
    })
}
