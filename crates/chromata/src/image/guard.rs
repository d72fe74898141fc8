//! The last line of defence against decoder bugs: a codec crate that panics on a hostile file
//! (the tiff crate did, on a tiled file with a patched width) must not take the process down.
//! `guarded` turns such a panic into an error naming the file, and keeps the panic's report off
//! stderr while it runs (other threads' panics are reported as usual).

use crate::error::{Error, Result};
use std::cell::Cell;
use std::path::Path;

thread_local! {
    static QUIET: Cell<bool> = const { Cell::new(false) };
}

fn install_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !QUIET.with(|q| q.get()) {
                previous(info);
            }
        }));
    });
}

/// Runs `f`, turning a panic inside it into `Error::File` for `path`.
pub fn guarded<T>(path: &Path, what: &str, f: impl FnOnce() -> Result<T>) -> Result<T> {
    install_hook();
    let was = QUIET.with(|q| q.replace(true));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    QUIET.with(|q| q.set(was));
    match result {
        Ok(r) => r,
        Err(payload) => {
            let msg = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".into());
            Err(Error::file(
                path,
                format!("the {what} decoder failed on this file (internal error: {msg}); the file is corrupt"),
            ))
        }
    }
}
