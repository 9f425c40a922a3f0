//! Running core work with the GIL released while the calling thread watches it: progress goes
//! to a Python callable and Ctrl-C cancels the work, both polled a few times a second, never per
//! time step.
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

use pyo3::prelude::*;

const POLL: Duration = Duration::from_millis(100);

/// Runs `work` on a scoped thread with the GIL released. Every 100 ms the caller re-attaches,
/// checks for signals (a KeyboardInterrupt sets `cancel`, waits for the work to stop and is
/// re-raised) and calls `progress(done)`.
pub fn run_detached<T: Send>(
    py: Python<'_>,
    done: &AtomicUsize,
    cancel: &AtomicBool,
    progress: Option<&Py<PyAny>>,
    work: impl FnOnce() -> T + Send,
) -> PyResult<T> {
    py.detach(|| {
        std::thread::scope(|scope| {
            // The worker says when it is done, so a short call returns at once rather than at
            // the next poll.
            let (finished, done_signal) = mpsc::channel::<()>();
            let handle = scope.spawn(move || {
                let value = work();
                let _ = finished.send(());
                value
            });
            let mut interrupted: Option<PyErr> = None;
            let report = |py: Python<'_>| match progress {
                Some(callback) => callback
                    .call1(py, (done.load(Ordering::Relaxed),))
                    .map(drop),
                None => Ok(()),
            };
            while let Err(RecvTimeoutError::Timeout) = done_signal.recv_timeout(POLL) {
                if interrupted.is_some() {
                    continue;
                }
                Python::attach(|py| {
                    if let Err(error) = py.check_signals().and_then(|()| report(py)) {
                        cancel.store(true, Ordering::Relaxed);
                        interrupted = Some(error);
                    }
                });
            }
            let value = handle.join().map_err(|_| {
                pyo3::exceptions::PyRuntimeError::new_err("the spardyn worker thread panicked")
            })?;
            if let Some(error) = interrupted {
                return Err(error);
            }
            // A last report, so a progress bar ends at the final count.
            Python::attach(report)?;
            Ok(value)
        })
    })
}
