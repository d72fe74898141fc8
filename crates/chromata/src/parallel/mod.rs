//! Row-wise kernels over flat arrays, run on chromata's thread pool when the work is large
//! enough to pay for the threads and on the calling thread otherwise (small calls stay cheap,
//! whatever the thread count).
//!
//! The pool is chromata's own rayon pool, never rayon's global one, and it is fork-safe: a
//! forked child inherits the parent's pool object but none of its threads, so the pool records
//! the process id that built it and a child builds a fresh one on its first parallel call (the
//! parent's is leaked in the child, as its threads and locks do not exist there).
//!
//! A parallel call runs on the calling thread and on helpers of the pool that join it if they
//! start in time (`helpers`): the call never waits for a helper that has not started, nor sleeps
//! on a lock for one that has.
//!
//! Without the `parallel` feature everything runs on the calling thread, with the same results.

#[cfg(feature = "parallel")]
use std::sync::atomic::{AtomicUsize, Ordering};
#[cfg(feature = "parallel")]
use std::sync::{Arc, Mutex};

/// Below this many input elements a kernel runs on the calling thread.
pub const PARALLEL_THRESHOLD: usize = 1 << 15;

#[cfg(feature = "parallel")]
/// Threads asked for by `set_num_threads` (0: one per core).
static REQUESTED: AtomicUsize = AtomicUsize::new(0);
#[cfg(feature = "parallel")]
/// The pool and the process that built it.
static POOL: Mutex<Option<(u32, Arc<rayon::ThreadPool>)>> = Mutex::new(None);

#[cfg(feature = "parallel")]
fn build(threads: usize) -> std::result::Result<rayon::ThreadPool, rayon::ThreadPoolBuildError> {
    rayon::ThreadPoolBuilder::new().num_threads(threads).thread_name(|i| format!("chromata-{i}")).build()
}

#[cfg(feature = "parallel")]
/// chromata's thread pool for this process, built on first use (and again in a forked child).
pub fn pool() -> Arc<rayon::ThreadPool> {
    let pid = std::process::id();
    let mut guard = POOL.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((owner, pool)) = guard.as_ref() {
        if *owner == pid {
            return pool.clone();
        }
    }
    if let Some(stale) = guard.take() {
        // Built by the parent of this forked process: its threads are not here to stop.
        std::mem::forget(stale);
    }
    let pool = Arc::new(
        build(REQUESTED.load(Ordering::Relaxed))
            .or_else(|_| build(1))
            .expect("a pool of one thread can always be described"),
    );
    *guard = Some((pid, pool.clone()));
    pool
}

#[cfg(feature = "parallel")]
/// Sets how many threads chromata's kernels use (0: one per core). The new pool replaces the
/// old one at once; calls already running finish on the old one.
pub fn set_num_threads(threads: usize) -> crate::Result<()> {
    let pool = build(threads).map_err(|e| crate::invalid!("cannot start {threads} threads: {e}"))?;
    REQUESTED.store(threads, Ordering::Relaxed);
    *POOL.lock().unwrap_or_else(|e| e.into_inner()) = Some((std::process::id(), Arc::new(pool)));
    Ok(())
}

#[cfg(feature = "parallel")]
/// How many threads chromata's kernels use.
pub fn num_threads() -> usize {
    pool().current_num_threads()
}

#[cfg(feature = "parallel")]
/// Runs `f` (which uses rayon's parallel iterators) on chromata's pool.
pub fn install<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    pool().install(f)
}

/// Sets how many threads chromata's kernels use: built without the `parallel` feature, only 1
/// (or 0, "one per core") is possible.
#[cfg(not(feature = "parallel"))]
pub fn set_num_threads(threads: usize) -> crate::Result<()> {
    if threads > 1 {
        return Err(crate::invalid!("chromata was built without its \"parallel\" feature: one thread only"));
    }
    Ok(())
}

/// How many threads chromata's kernels use: 1 without the `parallel` feature.
#[cfg(not(feature = "parallel"))]
pub fn num_threads() -> usize {
    1
}

/// Calls `f` on every item and collects the results in order: with the `parallel` feature on
/// this thread and chromata's pool (`map_with_helpers`), else on this thread.
pub fn map_owned<T: Send, R: Send, F: Fn(T) -> R + Sync + Send>(items: Vec<T>, f: F) -> Vec<R> {
    #[cfg(feature = "parallel")]
    if items.len() > 1 {
        let pool = pool();
        let helpers = pool.current_num_threads().min(items.len()) - 1;
        if helpers > 0 {
            return map_with_helpers(&pool, helpers, items, f);
        }
    }
    items.into_iter().map(f).collect()
}

/// `map_owned` on this thread and up to `helpers` threads of the pool, each taking the next item
/// until none is left (`helpers::run_with_helpers`). This thread starts at once, rather than
/// handing the whole call to the pool and waiting for its workers to wake and split it
/// (`CCT_to_mired` of 10⁵ values on two threads, best of many: 35 µs that way, 38 on one thread,
/// 22.7 µs with this thread working).
#[cfg(feature = "parallel")]
fn map_with_helpers<T: Send, R: Send, F: Fn(T) -> R + Sync>(
    pool: &rayon::ThreadPool,
    helpers: usize,
    items: Vec<T>,
    f: F,
) -> Vec<R> {
    let n = items.len();
    let queue = Mutex::new(items.into_iter().enumerate());
    let done = Mutex::new(Vec::with_capacity(n));
    let work = || loop {
        let next = queue.lock().unwrap_or_else(|e| e.into_inner()).next();
        let Some((k, item)) = next else { break };
        let result = f(item);
        done.lock().unwrap_or_else(|e| e.into_inner()).push((k, result));
    };
    helpers::run_with_helpers(pool, helpers, &work);
    let mut done = done.into_inner().unwrap_or_else(|e| e.into_inner());
    done.sort_unstable_by_key(|&(k, _)| k);
    done.into_iter().map(|(_, r)| r).collect()
}

#[cfg(feature = "parallel")]
mod helpers;

/// Rows per parallel task: large enough that scheduling is negligible.
pub fn rows_per_task(rows: usize) -> usize {
    let threads = num_threads().max(1);
    (rows / (threads * 8)).max(256)
}

/// Calls `f(in_row, out_row)` for each row of `input` (rows of `in_len`) and `out` (rows of
/// `out_len`).
pub fn for_each_row<T, U, F>(input: &[T], in_len: usize, out: &mut [U], out_len: usize, f: F)
where
    T: Sync,
    U: Send,
    F: Fn(&[T], &mut [U]) + Sync,
{
    for_each_chunk(input, in_len, out, out_len, |src, dst| {
        for (s, d) in src.chunks(in_len.max(1)).zip(dst.chunks_mut(out_len.max(1))) {
            f(s, d);
        }
    });
}

/// Calls `f(in_rows, out_rows)` on consecutive runs of whole rows, for kernels that work on
/// many rows at a time (SIMD): the whole array when it is small, else a few runs per thread.
pub fn for_each_chunk<T, U, F>(input: &[T], in_len: usize, out: &mut [U], out_len: usize, f: F)
where
    T: Sync,
    U: Send,
    F: Fn(&[T], &mut [U]) + Sync,
{
    let rows = if in_len == 0 { out.len() / out_len.max(1) } else { input.len() / in_len };
    if rows == 0 {
        return;
    }
    if input.len().max(out.len()) < PARALLEL_THRESHOLD || num_threads() == 1 {
        f(input, out);
        return;
    }
    let per = rows_per_task(rows);
    let parts: Vec<_> = input.chunks(in_len.max(1) * per).zip(out.chunks_mut(out_len.max(1) * per)).collect();
    map_owned(parts, |(src, dst)| f(src, dst));
}

/// Applies a fixed-size pointwise function to every row: `N` inputs to `M` outputs.
pub fn map_rows<const N: usize, const M: usize, F>(input: &[f64], f: F) -> Vec<f64>
where
    F: Fn([f64; N]) -> [f64; M] + Sync,
{
    let n = input.len() / N * M;
    let mut out = fresh_output(n);
    // Whole runs of rows, compiled for AVX2 where the CPU has it (the same bits), written
    // straight into the new memory: no zeroing first (for one-operation rows such as mired the
    // zeroing was a sixth of the call).
    for_each_chunk(input, N, &mut out, M, |src, dst| crate::fastmath::map_rows_into(src, dst, &f));
    // SAFETY: for_each_chunk hands out all of `out`, each run zipped with an input run of at
    // least as many whole rows, and map_rows_into writes every row of its run.
    unsafe { assume_init(out) }
}

/// `madvise(MADV_HUGEPAGE)` on the whole pages inside `[ptr, ptr + len)` of a new allocation,
/// for buffers of 4 MiB or more, before they are first touched (as numpy does for its arrays):
/// filling them then takes 2 MiB page faults instead of 4 KiB ones. Only advice: a failure is
/// ignored, and without libc (other systems, or neither the `parallel` nor the `image` feature)
/// it does nothing.
pub(crate) fn advise_huge_pages(ptr: *mut u8, len: usize) {
    #[cfg(all(target_os = "linux", any(feature = "parallel", feature = "image")))]
    {
        const PAGE: usize = 4096;
        if len < 4 << 20 {
            return;
        }
        let start = (ptr as usize).div_ceil(PAGE) * PAGE;
        let end = (ptr as usize + len) / PAGE * PAGE;
        if end > start {
            // SAFETY: the range lies inside an allocation this process owns; madvise only
            // changes how the kernel backs it, not its contents or validity.
            unsafe {
                libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
            }
        }
    }
    #[cfg(not(all(target_os = "linux", any(feature = "parallel", feature = "image"))))]
    let _ = (ptr, len);
}

/// A new output of `n` values not yet written (its caller writes every element, on the threads
/// that do the work), advised onto huge pages when large.
fn fresh_output(n: usize) -> Vec<std::mem::MaybeUninit<f64>> {
    let mut out = Vec::with_capacity(n);
    advise_huge_pages(out.as_mut_ptr() as *mut u8, n * std::mem::size_of::<f64>());
    // SAFETY: MaybeUninit needs no initialisation.
    unsafe { out.set_len(n) };
    out
}

/// The vector of f64 that `v` holds.
///
/// # Safety
/// Every element of `v` is initialised.
unsafe fn assume_init(v: Vec<std::mem::MaybeUninit<f64>>) -> Vec<f64> {
    let mut v = std::mem::ManuallyDrop::new(v);
    // SAFETY: the caller's promise; the allocation is the vector's own, with the same element
    // layout, length and capacity.
    unsafe { Vec::from_raw_parts(v.as_mut_ptr() as *mut f64, v.len(), v.capacity()) }
}

/// `for_each_chunk` into a new vector of `rows × out_len` values (rows of `in_len` in `input`).
/// Each run of the output is zeroed by the thread that then fills it, so the zeroing runs in
/// parallel with the work rather than before it on the calling thread.
pub fn map_chunks<F>(input: &[f64], in_len: usize, out_len: usize, f: F) -> Vec<f64>
where
    F: Fn(&[f64], &mut [f64]) + Sync,
{
    let n = input.len() / in_len.max(1) * out_len;
    fill_chunks(input, in_len, out_len, fresh_output(n), f)
}

/// `map_chunks` for an output that its caller's arguments can make far larger than its input
/// (a table of every wavelength at every temperature): its size checked and its memory
/// reserved fallibly, so that a table past what the system gives is an `OutOfMemory` error
/// naming `what`, not an abort.
pub fn try_map_chunks<F>(
    input: &[f64],
    in_len: usize,
    out_len: usize,
    what: impl Fn() -> String,
    f: F,
) -> crate::Result<Vec<f64>>
where
    F: Fn(&[f64], &mut [f64]) + Sync,
{
    let rows = input.len() / in_len.max(1);
    let too_much = || crate::Error::OutOfMemory { what: what(), bytes: rows as u128 * out_len as u128 * 8 };
    let n = rows.checked_mul(out_len).filter(|&n| n <= isize::MAX as usize / 8).ok_or_else(too_much)?;
    let mut out = Vec::new();
    out.try_reserve_exact(n).map_err(|_| too_much())?;
    advise_huge_pages(out.as_mut_ptr() as *mut u8, n * std::mem::size_of::<f64>());
    // SAFETY: MaybeUninit needs no initialisation; the capacity is n.
    unsafe { out.set_len(n) };
    Ok(fill_chunks(input, in_len, out_len, out, f))
}

/// `rows × columns` zeros, reserved fallibly as `try_map_chunks`'s output (for outputs the
/// arguments can make far larger than the input).
pub fn try_zeros(rows: usize, columns: usize, what: impl Fn() -> String) -> crate::Result<Vec<f64>> {
    let too_much = || crate::Error::OutOfMemory { what: what(), bytes: rows as u128 * columns as u128 * 8 };
    let n = rows.checked_mul(columns).filter(|&n| n <= isize::MAX as usize / 8).ok_or_else(too_much)?;
    let mut out = Vec::new();
    out.try_reserve_exact(n).map_err(|_| too_much())?;
    out.resize(n, 0.0);
    Ok(out)
}

/// The work of `map_chunks` into `out` (not yet written, `rows × out_len` long).
fn fill_chunks<F>(
    input: &[f64],
    in_len: usize,
    out_len: usize,
    mut out: Vec<std::mem::MaybeUninit<f64>>,
    f: F,
) -> Vec<f64>
where
    F: Fn(&[f64], &mut [f64]) + Sync,
{
    use std::mem::MaybeUninit;
    // for_each_chunk hands out all of `out` (its runs are zipped with at least as many input
    // runs), and each run is zeroed before `f` sees it.
    for_each_chunk(input, in_len, &mut out, out_len, |src, dst| {
        for v in dst.iter_mut() {
            v.write(0.0);
        }
        // SAFETY: every element of `dst` was just initialised; MaybeUninit<f64> has f64's layout.
        let dst = unsafe { &mut *(dst as *mut [MaybeUninit<f64>] as *mut [f64]) };
        f(src, dst)
    });
    // SAFETY: all n elements are initialised (above).
    unsafe { assume_init(out) }
}

/// Like `map_rows` for two inputs row by row (e.g. the two colours of a colour difference).
pub fn map_row_pairs<const N: usize, const M: usize, F>(a: &[f64], b: &[f64], f: F) -> Vec<f64>
where
    F: Fn([f64; N], [f64; N]) -> [f64; M] + Sync,
{
    let rows = a.len() / N;
    let mut out = vec![0.0; rows * M];
    let joined: Vec<f64> = a.chunks(N).zip(b.chunks(N)).flat_map(|(x, y)| x.iter().chain(y).copied()).collect();
    for_each_row(&joined, 2 * N, &mut out, M, |src, dst| {
        let mut x = [0.0; N];
        let mut y = [0.0; N];
        x.copy_from_slice(&src[..N]);
        y.copy_from_slice(&src[N..]);
        dst.copy_from_slice(&f(x, y));
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn map_owned_keeps_the_order_and_runs_each_item_once_also_nested() {
        let calls = AtomicUsize::new(0);
        for n in [0, 1, 2, 3, 17, 1000] {
            calls.store(0, Ordering::Relaxed);
            let out = map_owned((0..n).collect(), |i: usize| {
                calls.fetch_add(1, Ordering::Relaxed);
                // A nested call from whichever thread runs this item (this one or the pool's).
                let inner = map_owned((0..3).collect(), |j: usize| 10 * i + j);
                inner.iter().sum::<usize>()
            });
            assert_eq!(out, (0..n).map(|i| 30 * i + 3).collect::<Vec<_>>());
            assert_eq!(calls.load(Ordering::Relaxed), n);
        }
    }

    #[test]
    fn for_each_chunk_covers_every_row_of_a_large_input() {
        let input: Vec<f64> = (0..3 * 50_001).map(|v| v as f64).collect();
        let mut out = vec![0.0; 50_001];
        for_each_chunk(&input, 3, &mut out, 1, |src, dst| {
            for (s, d) in src.chunks_exact(3).zip(dst.iter_mut()) {
                *d = s[0] + s[1] + s[2];
            }
        });
        assert!(out.iter().enumerate().all(|(i, &v)| v == (9 * i + 3) as f64));
    }
}
