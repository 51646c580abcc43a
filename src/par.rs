//! Ordered parallel maps, the one way the crate spreads independent runs over the cores:
//! natively over all cores (rayon, `RAYON_NUM_THREADS` caps the threads), in wasm in turn (the
//! page spreads work over Web Workers instead). The results come back in index order and an
//! error is the first in index order, so any number of threads gives exactly what the
//! sequential loop gives, bit for bit.

/// `f` applied to every item, in parallel natively; the results in the items' order, or the
/// error of the first item (in order) that failed.
pub fn map<T, U, E, F>(items: &[T], f: F) -> Result<Vec<U>, E>
where
    T: Sync,
    U: Send,
    E: Send,
    F: Fn(&T) -> Result<U, E> + Sync + Send,
{
    #[cfg(not(target_arch = "wasm32"))]
    {
        map_all(items, f).into_iter().collect()
    }
    #[cfg(target_arch = "wasm32")]
    {
        items.iter().map(f).collect()
    }
}

/// `f` applied to every item, in parallel natively; every result, in the items' order.
pub fn map_all<T, U, F>(items: &[T], f: F) -> Vec<U>
where
    T: Sync,
    U: Send,
    F: Fn(&T) -> U + Sync + Send,
{
    #[cfg(not(target_arch = "wasm32"))]
    {
        use rayon::prelude::*;
        items.par_iter().map(f).collect()
    }
    #[cfg(target_arch = "wasm32")]
    {
        items.iter().map(f).collect()
    }
}

/// How a [`map_progress`] ended without every result.
#[derive(Debug, Clone, PartialEq)]
pub enum Stopped<E> {
    /// An item failed: the error of the first failing item in index order.
    Failed(E),
    /// `progress` returned false.
    Cancelled,
}

/// `f` applied to every item, in parallel natively, with `progress(done)` called on the calling
/// thread after every finished item (false cancels: items not yet started are skipped, and the
/// result is [`Stopped::Cancelled`]). There is no barrier between items: a slow item holds up
/// no other, so the cores stay busy to the end. Without a cancel the outcome is the sequential
/// loop's: every result in the items' order, or the error of the first failing item in index
/// order (an error skips only the items after it, so any earlier one still runs and can win).
/// An error wins over a cancel. In wasm the items run in turn, `progress` after each.
pub fn map_progress<T, U, E, F>(
    items: &[T],
    f: F,
    progress: &mut dyn FnMut(usize) -> bool,
) -> Result<Vec<U>, Stopped<E>>
where
    T: Sync,
    U: Send,
    E: Send,
    F: Fn(&T) -> Result<U, E> + Sync + Send,
{
    #[cfg(not(target_arch = "wasm32"))]
    {
        if rayon::current_thread_index().is_some() {
            // Called from a job already on the pool (a seed's run evaluating a gearbox): this
            // thread must keep working for the pool rather than wait for messages, or every
            // pool thread could end up waiting. Progress comes once, at the end.
            let out = map(items, f).map_err(Stopped::Failed)?;
            return if progress(items.len()) {
                Ok(out)
            } else {
                Err(Stopped::Cancelled)
            };
        }
        map_progress_native(items, f, progress)
    }
    #[cfg(target_arch = "wasm32")]
    {
        let mut out = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            out.push(f(item).map_err(Stopped::Failed)?);
            if !progress(i + 1) {
                return Err(Stopped::Cancelled);
            }
        }
        Ok(out)
    }
}

/// [`map_progress`] on rayon: the items run on the pool from a scoped thread, each sending one
/// message when it ends; the calling thread counts them and calls `progress`.
#[cfg(not(target_arch = "wasm32"))]
fn map_progress_native<T, U, E, F>(
    items: &[T],
    f: F,
    progress: &mut dyn FnMut(usize) -> bool,
) -> Result<Vec<U>, Stopped<E>>
where
    T: Sync,
    U: Send,
    E: Send,
    F: Fn(&T) -> Result<U, E> + Sync + Send,
{
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    let cancel = AtomicBool::new(false);
    // The lowest index that failed so far: items after it need not run.
    let first_error = AtomicUsize::new(usize::MAX);
    let (tx, rx) = std::sync::mpsc::channel::<()>();
    let results = std::thread::scope(|scope| {
        let (cancel, first_error) = (&cancel, &first_error);
        let f = &f;
        let worker = scope.spawn(move || {
            let out: Vec<Option<Result<U, E>>> = items
                .par_iter()
                .enumerate()
                .map(|(i, item)| {
                    if cancel.load(Ordering::Relaxed) || i > first_error.load(Ordering::Relaxed) {
                        return None;
                    }
                    let r = f(item);
                    if r.is_err() {
                        first_error.fetch_min(i, Ordering::Relaxed);
                    }
                    // A closed channel only means the caller stopped listening.
                    let _ = tx.send(());
                    Some(r)
                })
                .collect();
            drop(tx);
            out
        });
        let mut done = 0;
        for () in rx {
            done += 1;
            if !cancel.load(Ordering::Relaxed) && !progress(done) {
                cancel.store(true, Ordering::Relaxed);
            }
        }
        worker.join()
    });
    let results = match results {
        Ok(r) => r,
        Err(panic) => std::panic::resume_unwind(panic),
    };
    let mut out = Vec::with_capacity(results.len());
    let mut skipped = false;
    for r in results {
        match r {
            Some(Ok(v)) if !skipped => out.push(v),
            Some(Ok(_)) => {}
            Some(Err(e)) => return Err(Stopped::Failed(e)),
            None => skipped = true,
        }
    }
    if skipped || cancel.load(Ordering::Relaxed) {
        return Err(Stopped::Cancelled);
    }
    Ok(out)
}

/// A [`map_progress`] over fallible runs as the crate reports it: a cancel is
/// [`crate::error::SolverError::Interrupted`] naming the `work`.
pub fn interrupted<U>(
    r: Result<Vec<U>, Stopped<crate::error::Error>>,
    work: &'static str,
) -> Result<Vec<U>, crate::error::Error> {
    r.map_err(|s| match s {
        Stopped::Failed(e) => e,
        Stopped::Cancelled => crate::error::SolverError::Interrupted { work }.into(),
    })
}

/// Items per chunk of a job that reports progress between chunks: a few per thread, so that
/// every core stays busy while progress still flows (1 in wasm, where the items run in turn).
pub fn chunk_len() -> usize {
    #[cfg(not(target_arch = "wasm32"))]
    {
        4 * rayon::current_num_threads().max(1)
    }
    #[cfg(target_arch = "wasm32")]
    {
        1
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn results_keep_their_order_and_the_first_error_wins_on_any_pool() {
        let items: Vec<u64> = (0..200).collect();
        // Items 37 and 150 fail; the reported error must be item 37's whatever the threads do.
        let f = |&i: &u64| {
            if i == 37 || i == 150 {
                Err(i)
            } else {
                Ok(i * i)
            }
        };
        for threads in [1, 2, 5] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("pool");
            let ok = pool
                .install(|| map(&items[..37], f))
                .expect("no error before 37");
            assert_eq!(ok, (0..37).map(|i| i * i).collect::<Vec<_>>());
            assert_eq!(pool.install(|| map(&items, f)), Err(37));
        }
    }

    #[test]
    fn map_progress_counts_every_item_and_the_first_error_wins_on_any_pool() {
        let items: Vec<u64> = (0..300).collect();
        let f = |&i: &u64| {
            if i == 61 || i == 250 {
                Err(i)
            } else {
                Ok(i * 3)
            }
        };
        for threads in [1, 2, 5] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("pool");
            // From outside the pool (a std thread), as the CLI calls it.
            let run = |items: &[u64]| {
                let mut seen = Vec::new();
                let r = std::thread::scope(|s| {
                    s.spawn(|| {
                        pool.install(|| ()); // the pool exists; the call below is outside it
                        map_progress(items, f, &mut |d| {
                            seen.push(d);
                            true
                        })
                    })
                    .join()
                    .expect("no panic")
                });
                (r, seen)
            };
            let (ok, seen) = run(&items[..61]);
            assert_eq!(ok, Ok((0..61).map(|i| i * 3).collect::<Vec<_>>()));
            // Progress is called once per item, counting up, on the calling thread.
            assert_eq!(seen, (1..=61).collect::<Vec<_>>());
            assert_eq!(run(&items).0, Err(Stopped::Failed(61)));
            // Nested inside a pool job, the same results.
            let nested = pool.install(|| map_progress(&items[..61], f, &mut |_| true));
            assert_eq!(nested, ok);
            assert_eq!(
                pool.install(|| map_progress(&items, f, &mut |_| true)),
                Err(Stopped::Failed(61))
            );
        }
    }

    #[test]
    fn map_progress_cancels_when_progress_says_so() {
        let items: Vec<u64> = (0..2_000).collect();
        let mut calls = Vec::new();
        let r = map_progress(&items, |&i| Ok::<u64, ()>(i), &mut |done| {
            calls.push(done);
            done < 5
        });
        assert_eq!(r, Err(Stopped::Cancelled));
        // Progress is not called again once it has said stop.
        assert_eq!(calls, vec![1, 2, 3, 4, 5]);
    }
}
