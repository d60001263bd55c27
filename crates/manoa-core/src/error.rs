//! Typed errors of manoa-core. Bad input is an `Err`; search outcomes (no path, collision)
//! are values, never errors.

/// Every error manoa-core reports. Each variant's message names the file, line, key or value
/// at fault, and each maps to its own Python exception in the bindings.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A map or scenario file could not be read or parsed (`file:line: message`).
    #[error("{path}{}: {message}", line.map(|l| format!(":{l}")).unwrap_or_default())]
    Parse {
        /// The file (or a description of the input) at fault.
        path: String,
        /// 1-based line number, when known.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// An input/output failure (missing file, permission, …).
    #[error("{path}: {message}")]
    Io {
        /// The file at fault.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// A parameter or option out of range (`name = value: reason`).
    #[error("{name} = {value}: {reason}")]
    InvalidParameter {
        /// The option or key.
        name: String,
        /// The offending value, as given.
        value: String,
        /// Why it is rejected.
        reason: String,
    },
    /// A start, goal or other point that cannot be used (outside the map, inside an obstacle, …).
    #[error("{name} ({x}, {y}): {reason}")]
    InvalidPoint {
        /// Which point (`start`, `goal`, …).
        name: String,
        /// x in metres.
        x: f64,
        /// y in metres.
        y: f64,
        /// Why it is rejected.
        reason: String,
    },
}

/// `Result` with manoa-core's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// A parse error at `path:line`.
    pub fn parse(path: impl Into<String>, line: Option<usize>, message: impl Into<String>) -> Self {
        Error::Parse {
            path: path.into(),
            line,
            message: message.into(),
        }
    }

    /// An invalid parameter `name = value` with a reason.
    pub fn param(name: impl Into<String>, value: impl ToString, reason: impl Into<String>) -> Self {
        Error::InvalidParameter {
            name: name.into(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}
