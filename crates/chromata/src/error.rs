//! The one error type of the core. Every fallible operation says what was wrong and what is
//! allowed, so that the Python layer can raise it as a `ValueError` unchanged.

/// What went wrong, in words a user can act on.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// An argument that cannot be used as given (wrong length, not increasing, out of range...).
    Invalid(String),
    /// A name that is not one of the known ones; `known` lists what is allowed.
    UnknownName {
        /// What kind of name ("observer", "illuminant", ...).
        kind: &'static str,
        /// The name as given.
        name: String,
        /// The names that are known.
        known: Vec<String>,
        /// The known names closest to the one given (a typo's likely intent), best first.
        suggestions: Vec<String>,
    },
    /// A malformed data file: which file, which line (1-based), what is wrong.
    Parse {
        /// The file.
        path: String,
        /// The line, counting from 1.
        line: usize,
        /// What is wrong with it.
        problem: String,
    },
    /// A malformed binary file (image, table): which file and what is wrong.
    File {
        /// The file.
        path: String,
        /// What is wrong with it.
        problem: String,
    },
    /// The operating system refused a read or write; `kind` says why (not found, exists,
    /// permission denied...), so that callers can tell them apart without parsing text.
    Io {
        /// The file.
        path: String,
        /// The system's reason.
        problem: String,
        /// The reason as an `std::io::ErrorKind`.
        kind: std::io::ErrorKind,
    },
    /// An output larger than the memory the system would give (its values counted), refused
    /// before any work: Python raises `MemoryError`, as numpy does.
    OutOfMemory {
        /// What was to be made ("a table of 10⁷ spectra × 471 wavelengths").
        what: String,
        /// Its size in bytes.
        bytes: u128,
    },
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Invalid(message) => f.write_str(message),
            Error::UnknownName { kind, name, known, suggestions } => {
                write!(f, "unknown {kind} {name:?}")?;
                if !suggestions.is_empty() {
                    let quoted: Vec<String> = suggestions.iter().map(|s| format!("{s:?}")).collect();
                    write!(f, "; did you mean {}?", quoted.join(" or "))?;
                }
                write!(f, "; known: {}", known.join(", "))
            }
            Error::Parse { path, line, problem } => write!(f, "{path}: line {line}: {problem}"),
            Error::File { path, problem } | Error::Io { path, problem, .. } => write!(f, "{path}: {problem}"),
            Error::OutOfMemory { what, bytes } => {
                write!(f, "out of memory for {what} ({:.1} GB)", *bytes as f64 / 1e9)
            }
        }
    }
}

impl std::error::Error for Error {}

impl Error {
    /// An operating-system error on `path`. The message is the system's, without the
    /// "(os error N)" suffix, and without repeating the path.
    pub fn io(path: &std::path::Path, e: &std::io::Error) -> Error {
        let text = e.to_string();
        let problem = match text.find(" (os error") {
            Some(i) => text[..i].to_string(),
            None => text,
        };
        Error::Io { path: path.display().to_string(), problem, kind: e.kind() }
    }

    /// `path` exists and the caller did not allow replacing it.
    pub fn exists(path: &std::path::Path, how_to_allow: &str) -> Error {
        Error::Io {
            path: path.display().to_string(),
            problem: format!("file exists; {how_to_allow} to replace it"),
            kind: std::io::ErrorKind::AlreadyExists,
        }
    }

    /// A malformed or unreadable binary file. The problem is kept on one line (codec messages
    /// sometimes carry newlines).
    pub fn file(path: &std::path::Path, problem: impl std::fmt::Display) -> Error {
        let problem = problem.to_string().split_whitespace().collect::<Vec<_>>().join(" ");
        Error::File { path: path.display().to_string(), problem }
    }
}

/// A result with chromata's error.
pub type Result<T> = std::result::Result<T, Error>;

/// Shorthand for `Error::Invalid(format!(...))`.
#[macro_export]
macro_rules! invalid {
    ($($arg:tt)*) => { $crate::error::Error::Invalid(format!($($arg)*)) };
}
