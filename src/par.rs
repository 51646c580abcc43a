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
}
