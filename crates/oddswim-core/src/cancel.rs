//! Cooperative cancellation of long work (Ctrl-C).
//!
//! The caller installs a flag for the current thread with [`with_flag`]; long loops poll
//! [`check`] between chunks and stop with [`Error::Interrupted`]. Parallel loops read the flag
//! once with [`current`] and poll it from their workers. Nothing is ever set here: the binding
//! and the CLI set the flag from their signal handling. Without a flag, `check` never fails.

use crate::error::{Error, Result};
use std::cell::RefCell;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

thread_local! {
    static FLAG: RefCell<Option<Arc<AtomicBool>>> = const { RefCell::new(None) };
}

/// Run `f` with `flag` as this thread's cancellation flag (the previous one is restored).
pub fn with_flag<T>(flag: Arc<AtomicBool>, f: impl FnOnce() -> T) -> T {
    let previous = FLAG.with(|c| c.replace(Some(flag)));
    let out = f();
    FLAG.with(|c| *c.borrow_mut() = previous);
    out
}

/// Run `f` on this (worker) thread under `flag`, so that the loops inside it poll it too.
pub fn with_flag_of<T>(flag: &Flag, f: impl FnOnce() -> T) -> T {
    match &flag.0 {
        Some(a) => with_flag(a.clone(), f),
        None => f(),
    }
}

/// This thread's flag, for workers of a parallel loop to poll.
pub fn current() -> Flag {
    Flag(FLAG.with(|c| c.borrow().clone()))
}

/// Err(Interrupted) once this thread's flag is set.
#[inline]
pub fn check() -> Result<()> {
    current().check()
}

/// A cancellation flag that may be absent (then it is never set).
#[derive(Clone, Debug, Default)]
pub struct Flag(Option<Arc<AtomicBool>>);

impl Flag {
    #[inline]
    pub fn is_set(&self) -> bool {
        self.0.as_ref().is_some_and(|f| f.load(Ordering::Relaxed))
    }
    #[inline]
    pub fn check(&self) -> Result<()> {
        if self.is_set() {
            Err(Error::Interrupted)
        } else {
            Ok(())
        }
    }
}

/// The stack of each worker of rayon's global pool: room for the certificate's Taylor models
/// (see `certify::enclosure::on_large_stack`). On rayon's default 2 MB stacks every box maps
/// a fresh 64 MB stack and faults its pages in: measured, a fifth of a slab's search time.
pub const WORKER_STACK: usize = 64 << 20;

/// Build rayon's global pool with [`WORKER_STACK`]-sized stacks (its thread count as rayon's
/// default: `RAYON_NUM_THREADS`, or one per core). For the binding and the CLI to call before
/// any parallel work; once the pool exists this does nothing, which is harmless: the work then
/// grows its stack itself, only slower.
pub fn configure_pool() {
    let _ = rayon::ThreadPoolBuilder::new()
        .stack_size(WORKER_STACK)
        .build_global();
}

/// `f(0..n)` in parallel on rayon's pool, each task under the caller's cancellation flag; the
/// results keep their order, so they do not depend on the thread count.
pub fn par_map<R: Send>(n: usize, f: impl Fn(usize) -> Result<R> + Sync) -> Result<Vec<R>> {
    use rayon::prelude::*;
    let flag = current();
    (0..n)
        .into_par_iter()
        .map(|k| with_flag_of(&flag, || f(k)))
        .collect()
}
