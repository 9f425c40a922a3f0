//! Running many independent members on a scoped rayon pool.
//!
//! Results come back in input order whatever the thread count, so a sweep gives the same numbers
//! on 1 or N threads. A member's failure is its own result; the others go on. Progress and
//! cancellation are shared atomics, so a front end can poll them without touching the workers.
//! Every member runs with the same instruction set, set on the worker thread that runs it.
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::error::SimError;
use crate::instruction_set::{InstructionSet, supported, within};

/// How many threads, with which instruction set, and the flags shared with whoever watches the
/// run.
#[derive(Debug, Default)]
pub struct Parallelism {
    /// Worker threads; `None` = all cores.
    pub threads: Option<usize>,
    /// The build of the hot loops every member runs (default: the best the processor has).
    pub instruction_set: InstructionSet,
    /// Members finished so far.
    pub completed: AtomicUsize,
    /// Set to stop: members not yet started return [`SimError::Cancelled`], running ones stop at
    /// their next check.
    pub cancel: AtomicBool,
}

impl Parallelism {
    #[must_use]
    pub fn with_threads(threads: Option<usize>) -> Self {
        Self {
            threads,
            ..Self::default()
        }
    }

    #[must_use]
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }

    /// This setting with the hot loops built for `instruction_set`.
    #[must_use]
    pub fn with_instruction_set(self, instruction_set: InstructionSet) -> Self {
        Self {
            instruction_set,
            ..self
        }
    }

    /// Maps `run` over `inputs` (with each member's mutable output slot) on a pool of
    /// `self.threads` threads, in input order, each call inside
    /// `self.instruction_set.run` on the worker that makes it; an input error if the processor
    /// does not have that set.
    pub fn map<I, O, R, F>(
        &self,
        inputs: &[I],
        outputs: &mut [O],
        run: F,
    ) -> Result<Vec<Result<R, SimError>>, SimError>
    where
        I: Sync,
        O: Send,
        R: Send,
        F: Fn(&I, &mut O) -> Result<R, SimError> + Sync,
    {
        if inputs.len() != outputs.len() {
            return Err(SimError::invalid_input(
                "outputs",
                outputs.len(),
                format!("must hold one slot per member ({})", inputs.len()),
                &[],
            ));
        }
        supported("instruction_set", self.instruction_set)?;
        let mut builder = rayon::ThreadPoolBuilder::new();
        if let Some(threads) = self.threads {
            if threads == 0 {
                return Err(SimError::invalid_input(
                    "threads",
                    0_usize,
                    "must be at least 1",
                    &[],
                ));
            }
            builder = builder.num_threads(threads);
        }
        let pool = builder.build().map_err(|error| {
            SimError::invalid_input(
                "threads",
                format!("{:?}", self.threads).as_str(),
                error.to_string(),
                &[],
            )
        })?;
        Ok(pool.install(|| {
            inputs
                .par_iter()
                .zip(outputs.par_iter_mut())
                .map(|(input, output)| {
                    let result = if self.cancelled() {
                        Err(SimError::Cancelled)
                    } else {
                        within(self.instruction_set, || run(input, output))
                    };
                    self.completed.fetch_add(1, Ordering::Relaxed);
                    result
                })
                .collect()
        }))
    }

    /// The number of threads a run with this setting uses.
    #[must_use]
    pub fn thread_count(&self) -> usize {
        self.threads.unwrap_or_else(rayon::current_num_threads)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_keep_input_order_and_failures_stay_local() {
        let inputs: Vec<u64> = (0..200).collect();
        let run = |&i: &u64, out: &mut f64| {
            if i == 17 {
                return Err(SimError::invalid_input(
                    "i",
                    i.to_string().as_str(),
                    "odd one",
                    &[],
                ));
            }
            *out = (i as f64).sqrt();
            Ok(i * i)
        };
        let mut one = vec![0.0; 200];
        let mut two = vec![0.0; 200];
        let serial = Parallelism::with_threads(Some(1))
            .map(&inputs, &mut one, run)
            .unwrap();
        let par = Parallelism::with_threads(Some(2));
        let parallel = par.map(&inputs, &mut two, run).unwrap();
        assert_eq!(par.completed.load(Ordering::Relaxed), 200);
        assert_eq!(one, two);
        for (i, (a, b)) in serial.iter().zip(&parallel).enumerate() {
            match (a, b) {
                (Ok(x), Ok(y)) => assert_eq!((*x, *y), ((i * i) as u64, (i * i) as u64)),
                (Err(_), Err(_)) => assert_eq!(i, 17),
                _ => panic!("member {i} differs"),
            }
        }
    }

    #[test]
    fn a_cancelled_run_starts_no_member() {
        let par = Parallelism::with_threads(Some(2));
        par.cancel.store(true, Ordering::Relaxed);
        let mut out = vec![(); 5];
        let results = par.map(&[1, 2, 3, 4, 5], &mut out, |_, ()| Ok(())).unwrap();
        assert!(
            results
                .iter()
                .all(|r| matches!(r, Err(SimError::Cancelled)))
        );
    }

    #[test]
    fn every_worker_runs_the_chosen_instruction_set() {
        let par = Parallelism::with_threads(Some(2)).with_instruction_set(InstructionSet::Baseline);
        let inputs: Vec<usize> = (0..64).collect();
        let mut out = vec![(); 64];
        let results = par
            .map(&inputs, &mut out, |_, ()| Ok(InstructionSet::current()))
            .unwrap();
        assert!(
            results
                .iter()
                .all(|r| matches!(r, Ok(InstructionSet::Baseline)))
        );
        for isa in InstructionSet::ALL
            .into_iter()
            .filter(|isa| !isa.is_supported())
        {
            let par = Parallelism::with_threads(Some(2)).with_instruction_set(isa);
            let error = par.map(&[1], &mut [()], |_, ()| Ok(())).unwrap_err();
            assert!(error.to_string().starts_with("instruction_set:"), "{error}");
        }
    }

    #[test]
    fn zero_threads_is_an_input_error() {
        let par = Parallelism::with_threads(Some(0));
        assert!(par.map(&[1], &mut [()], |_, ()| Ok(())).is_err());
    }
}
