//! Files: reading only regular files, and atomic writes.
//!
//! `open_regular_file` refuses FIFOs, sockets, devices and folders before opening them (a FIFO
//! blocks an open forever). Atomic writes (feature `fs`): every write goes to a unique temporary
//! file in the target's folder
//! (created exclusively by the `tempfile` crate, so two writers never share one), is flushed and
//! fsynced, and is then renamed into place. A reader never sees a partial file, and of several
//! writers of one path exactly one file survives whole.
//!
//! Without `overwrite`, the final step is `persist_noclobber` (`renameat2(RENAME_NOREPLACE)` or
//! link-then-unlink), so a destination that appeared while we were writing is never replaced:
//! of two writers racing for one new path, one succeeds and the other gets `AlreadyExists`.
//!
//! A process killed mid-write leaves its temporary behind; its name records the writer's process
//! id (`.NAME.chromata-PID-RANDOM.tmp`), and the next write into that folder removes those whose
//! process is gone (Linux, where `/proc` tells).

use crate::error::{Error, Result};
use std::path::Path;

/// Opens `path` for reading if it is a regular file (a FIFO or device would block or never
/// end; a folder is not a data file). Errors keep the system's reason (loop of links, permission).
pub fn open_regular_file(path: &Path) -> Result<std::fs::File> {
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, &e))?;
    if !meta.is_file() {
        let what = if meta.is_dir() { "a folder" } else { "not a regular file (a pipe, socket or device)" };
        return Err(Error::Io {
            path: path.display().to_string(),
            problem: format!("{what}; give a file"),
            kind: if meta.is_dir() { std::io::ErrorKind::IsADirectory } else { std::io::ErrorKind::InvalidInput },
        });
    }
    std::fs::File::open(path).map_err(|e| Error::io(path, &e))
}

#[cfg(feature = "fs")]
/// The part of a temporary file's name before the writer's process id.
fn temp_prefix(name: &str) -> String {
    format!(".{name}.chromata-")
}

#[cfg(feature = "fs")]
/// Writes what `write` produces to `path`, atomically. `how_to_allow` completes the message when
/// the file exists and `overwrite` is false (e.g. "pass overwrite=True").
pub fn write_with<F>(path: &Path, overwrite: bool, how_to_allow: &str, write: F) -> Result<()>
where
    F: FnOnce(&mut std::io::BufWriter<&mut std::fs::File>) -> Result<()>,
{
    if !overwrite && path.symlink_metadata().is_ok() {
        return Err(Error::exists(path, how_to_allow));
    }
    let name = path.file_name().ok_or_else(|| Error::file(path, "not a file path"))?.to_string_lossy().into_owned();
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    remove_stale_temporaries(dir);
    let prefix = format!("{}{}-", temp_prefix(&name), std::process::id());
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    // tempfile creates its files private (0600); an output file gets the usual 0666 less the
    // process's umask, as any program's new file would.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder.tempfile_in(dir).map_err(|e| Error::io(path, &e))?;
    {
        use std::io::Write;
        let mut w = std::io::BufWriter::with_capacity(1 << 20, tmp.as_file_mut());
        write(&mut w)?;
        w.flush().map_err(|e| Error::io(path, &e))?;
    }
    tmp.as_file().sync_all().map_err(|e| Error::io(path, &e))?;
    // On failure the temporary is removed when `tmp` (or the error's file) is dropped.
    let persisted = if overwrite { tmp.persist(path) } else { tmp.persist_noclobber(path) };
    if let Err(e) = persisted {
        return Err(if e.error.kind() == std::io::ErrorKind::AlreadyExists {
            Error::exists(path, how_to_allow)
        } else {
            Error::io(path, &e.error)
        });
    }
    // The rename is durable once the folder's entry is.
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(())
}

#[cfg(feature = "fs")]
/// `write_with` for bytes already in memory.
pub fn write_bytes(path: &Path, bytes: &[u8], overwrite: bool, how_to_allow: &str) -> Result<()> {
    use std::io::Write;
    write_with(path, overwrite, how_to_allow, |w| w.write_all(bytes).map_err(|e| Error::io(path, &e)))
}

#[cfg(feature = "fs")]
/// Turns an I/O error raised while encoding into the file's error, keeping its kind (a full
/// disk stays an OS error naming the path).
pub fn encode_error(path: &Path, what: &str, e: std::io::Error) -> Error {
    let mut err = Error::io(path, &e);
    if let Error::Io { problem, .. } = &mut err {
        *problem = format!("cannot write {what} ({problem})");
    }
    err
}

#[cfg(feature = "fs")]
/// Removes the temporaries in `dir` that chromata wrote (`.NAME.chromata-PID-RANDOM.tmp`) for
/// processes that no longer exist. Each folder is scanned once per process, so a batch writing
/// many files into one folder does not rescan it per file.
fn remove_stale_temporaries(dir: &Path) {
    use std::sync::Mutex;
    static SCANNED: Mutex<Vec<(u32, std::path::PathBuf)>> = Mutex::new(Vec::new());
    if !cfg!(target_os = "linux") {
        return;
    }
    let pid = std::process::id();
    let key = (pid, dir.to_path_buf());
    {
        let mut seen = SCANNED.lock().unwrap_or_else(|e| e.into_inner());
        if seen.contains(&key) {
            return;
        }
        if seen.len() > 4096 {
            seen.clear();
        }
        seen.push(key);
    }
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let file_name = entry.file_name();
        let Some(name) = file_name.to_str().filter(|f| f.starts_with('.') && f.ends_with(".tmp")) else { continue };
        let Some((_, rest)) = name.rsplit_once(".chromata-") else { continue };
        let Some(owner) = rest.split('-').next().and_then(|p| p.parse::<u32>().ok()) else { continue };
        if owner != pid && !Path::new(&format!("/proc/{owner}")).exists() {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

#[cfg(all(test, feature = "fs"))]
mod tests {
    use super::*;

    #[test]
    fn writes_refuses_and_cleans_up() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.bin");
        write_bytes(&path, b"one", false, "pass overwrite=True").unwrap();
        let err = write_bytes(&path, b"two", false, "pass overwrite=True").unwrap_err();
        assert!(matches!(err, Error::Io { kind: std::io::ErrorKind::AlreadyExists, .. }), "{err}");
        write_bytes(&path, b"two", true, "").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"two");
        #[cfg(unix)]
        {
            // The same mode as any program's new file (0666 less the umask), not tempfile's 0600.
            use std::os::unix::fs::PermissionsExt;
            let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
            let plain = dir.path().join("plain");
            std::fs::File::create(&plain).unwrap();
            assert_eq!(mode(&path), mode(&plain));
            std::fs::remove_file(&plain).unwrap();
        }
        // A failing writer leaves nothing behind.
        let failed = write_with(&dir.path().join("b.bin"), false, "", |_| Err(crate::invalid!("no")));
        assert!(failed.is_err());
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, vec![std::ffi::OsString::from("a.bin")]);
    }

    #[test]
    fn stale_temporaries_of_dead_processes_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        // Process ids above the kernel's pid_max (at most 2^22) never exist.
        let stale = dir.path().join(".c.bin.chromata-4294967-abc.tmp");
        std::fs::write(&stale, b"partial").unwrap();
        let other = dir.path().join(".c.bin.unrelated.tmp");
        std::fs::write(&other, b"x").unwrap();
        write_bytes(&dir.path().join("c.bin"), b"ok", false, "").unwrap();
        assert_eq!(stale.exists(), !cfg!(target_os = "linux"));
        assert!(other.exists(), "files chromata did not write are left alone");
    }
}
