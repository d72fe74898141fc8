//! What a file may make the reader allocate. Every decoder checks the size its header claims
//! against two bounds before allocating anything:
//!
//! - the **decoded-size limit** (`max_decoded_bytes`, default 2 GiB, settable), one number for
//!   every format;
//! - what the file's bytes can possibly hold: no codec these formats use expands its data by
//!   more than the format's `max ratio` below (PNG's deflate by at most 1032:1 on the raw rows;
//!   TIFF's LZW by at most ~2730:1; JPEG needs at least one bit per 8×8 block and component;
//!   OpenEXR's PIZ/ZIP/RLE stay under a few thousand), so a claim above
//!   `file length × ratio + 1 MiB` is a truncated or lying file, refused without allocating.
//!
//! Buffers are then reserved with `try_reserve`, so a failed allocation is an error too.

use crate::error::{Error, Result};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// The default decoded-size limit: 2 GiB.
pub const DEFAULT_MAX_DECODED_BYTES: u64 = 2 << 30;

static MAX_DECODED_BYTES: AtomicU64 = AtomicU64::new(DEFAULT_MAX_DECODED_BYTES);

/// The largest image, in decoded bytes, that the readers accept.
pub fn max_decoded_bytes() -> u64 {
    MAX_DECODED_BYTES.load(Ordering::Relaxed)
}

/// Sets the decoded-size limit for every reader in this process.
pub fn set_max_decoded_bytes(bytes: u64) {
    MAX_DECODED_BYTES.store(bytes, Ordering::Relaxed);
}

/// The most a format's compressed data expands, per byte of file (see the module comment).
#[derive(Clone, Copy, Debug)]
pub enum Expansion {
    /// PNG: raw (filtered, unexpanded) rows per byte of deflate stream.
    Png = 1100,
    /// TIFF: raw samples per byte of strip data (LZW's longest code string, 4096 bytes per
    /// 12-bit code, ~2730:1).
    Tiff = 4096,
    /// JPEG: output samples per byte of entropy-coded data.
    Jpeg = 8192,
    /// OpenEXR: sample bytes per byte of file.
    Exr = 65536,
}

/// Checks a header's claim before anything is allocated. `decoded` is what the decoder will
/// allocate; `raw` is the size the file's compressed data must expand to (often the same).
pub fn check_claim(path: &Path, what: &str, decoded: u128, raw: u128, file_len: u64, ratio: Expansion) -> Result<()> {
    let can_hold = file_len as u128 * ratio as u128 + (1 << 20);
    if raw > can_hold {
        return Err(Error::file(
            path,
            format!(
                "the header claims {what}, which a file of {file_len} bytes cannot hold: \
                 the file is truncated or corrupt"
            ),
        ));
    }
    let limit = max_decoded_bytes() as u128;
    if decoded > limit {
        return Err(Error::file(
            path,
            format!(
                "{what} needs {decoded} bytes decoded, more than the limit of {limit} \
                 (chromata.set_max_decoded_bytes raises it)"
            ),
        ));
    }
    Ok(())
}

/// A zeroed buffer of `n` values, or an error (never an abort) when memory runs out. On Linux a
/// large buffer is advised to use transparent huge pages before it is first touched, as numpy
/// does for its arrays: filling it then takes 2 MiB page faults instead of 4 KiB ones (a
/// 24-megapixel 16-bit image: ~70 faults instead of ~35,000).
pub fn zeroed<T: Clone + Default>(path: &Path, n: usize) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| Error::file(path, format!("out of memory for {n} samples")))?;
    crate::parallel::advise_huge_pages(v.as_mut_ptr() as *mut u8, n * std::mem::size_of::<T>());
    v.resize(n, T::default());
    Ok(v)
}
