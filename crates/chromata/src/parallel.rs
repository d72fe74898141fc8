//! Row-wise kernels over flat arrays, run on rayon's pool when the work is large enough to pay
//! for the threads and serially otherwise (small calls stay cheap).

use rayon::prelude::*;

/// Below this many input elements a kernel runs on the calling thread.
pub const PARALLEL_THRESHOLD: usize = 1 << 15;

/// Rows per parallel task: large enough that scheduling is negligible.
pub fn rows_per_task(rows: usize) -> usize {
    let threads = rayon::current_num_threads().max(1);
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
    if input.len().max(out.len()) < PARALLEL_THRESHOLD || rayon::current_num_threads() == 1 {
        f(input, out);
        return;
    }
    let per = rows_per_task(rows);
    input
        .par_chunks(in_len.max(1) * per)
        .zip(out.par_chunks_mut(out_len.max(1) * per))
        .for_each(|(src, dst)| f(src, dst));
}

/// Applies a fixed-size pointwise function to every row: `N` inputs to `M` outputs.
pub fn map_rows<const N: usize, const M: usize, F>(input: &[f64], f: F) -> Vec<f64>
where
    F: Fn([f64; N]) -> [f64; M] + Sync,
{
    let mut out = vec![0.0; input.len() / N * M];
    for_each_row(input, N, &mut out, M, |src, dst| {
        let mut a = [0.0; N];
        a.copy_from_slice(src);
        dst.copy_from_slice(&f(a));
    });
    out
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
