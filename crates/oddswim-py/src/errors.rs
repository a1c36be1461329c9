//! Errors across the boundary: core errors become ValueError, Ctrl-C a KeyboardInterrupt,
//! and no panic crosses into Python.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Core errors become ValueError, with the core's message (which names the value); an
/// interrupted computation re-raises the KeyboardInterrupt that stopped it.
pub(crate) enum CoreError {
    Core(oddswim_core::Error),
    Python(PyErr),
}

impl From<CoreError> for PyErr {
    fn from(e: CoreError) -> PyErr {
        match e {
            CoreError::Core(e) => PyValueError::new_err(e.to_string()),
            CoreError::Python(e) => e,
        }
    }
}

impl From<oddswim_core::Error> for CoreError {
    fn from(e: oddswim_core::Error) -> Self {
        CoreError::Core(e)
    }
}

pub(crate) type CoreResult<T> = Result<T, CoreError>;

/// Run long work with the GIL released, on a worker thread, while this thread watches for
/// signals: on Ctrl-C the worker's cancellation flag is set, it stops at its next check (the
/// loops poll between chunks), and the KeyboardInterrupt is raised. Nothing partial is returned.
pub(crate) fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce() -> oddswim_core::Result<T> + Send,
) -> CoreResult<T> {
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::{mpsc, Arc};
    let flag = Arc::new(AtomicBool::new(false));
    let worker_flag = flag.clone();
    let (done_tx, done_rx) = mpsc::channel::<()>();
    let (result, signal) = py.detach(move || {
        std::thread::scope(|scope| {
            let handle = std::thread::Builder::new()
                .stack_size(64 << 20) // order-3 jets keep large states on the stack
                .spawn_scoped(scope, move || {
                    let r = oddswim_core::cancel::with_flag(worker_flag, work);
                    let _ = done_tx.send(());
                    r
                });
            let handle = match handle {
                Ok(h) => h,
                Err(e) => {
                    return (
                        Err(oddswim_core::Error::Numerical(format!(
                            "cannot start a worker thread: {e}"
                        ))),
                        None,
                    )
                }
            };
            let mut signal = None;
            loop {
                match done_rx.recv_timeout(std::time::Duration::from_millis(20)) {
                    Err(mpsc::RecvTimeoutError::Timeout) if signal.is_none() => {
                        if let Err(e) = Python::attach(|py| py.check_signals()) {
                            flag.store(true, Ordering::Relaxed);
                            signal = Some(e);
                        }
                    }
                    Err(mpsc::RecvTimeoutError::Timeout) => {}
                    _ => break,
                }
            }
            let result = handle.join().unwrap_or_else(|_| {
                Err(oddswim_core::Error::Numerical(
                    "the worker thread panicked".into(),
                ))
            });
            (result, signal)
        })
    });
    match (result, signal) {
        (_, Some(e)) => Err(CoreError::Python(e)),
        (r, None) => Ok(r?),
    }
}

/// Work too short to need Ctrl-C (a few ms at most): with the GIL released but on this thread,
/// since starting `interruptible`'s worker and its watch costs about 50 us, more than the work.
pub(crate) fn short<T: Send>(
    py: Python<'_>,
    work: impl FnOnce() -> oddswim_core::Result<T> + Send,
) -> CoreResult<T> {
    py.detach(move || {
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(work)).unwrap_or_else(|_| {
            Err(oddswim_core::Error::Numerical(
                "the computation panicked".into(),
            ))
        })
    })
    .map_err(CoreError::from)
}

/// A failure inside PyO3 itself (building a dict), reported as a ValueError like the rest.
pub(crate) fn py_failure(e: PyErr) -> CoreError {
    CoreError::Core(oddswim_core::Error::Numerical(e.to_string()))
}
