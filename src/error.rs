//! Typed errors of the whole pipeline.
//!
//! Every invalid input names the parameter, the value it got and the valid range, so
//! that the CLI, the web page and the JS API can show it next to the field. Nothing in
//! the numerical core panics on bad input: it returns one of these.

use std::fmt;

/// Every way a bemrom computation can fail.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A configuration field is out of its valid range (or not finite).
    InvalidParameter {
        /// The field's name as it appears in the JSON configuration, e.g. `aspect_ratio`.
        name: &'static str,
        /// The offending value, as text.
        value: String,
        /// What would have been accepted, e.g. `a finite number in [0.1, 200]`.
        expected: String,
    },
    /// The mesh would need more memory than the limit (the dense influence matrices).
    MeshTooLarge {
        /// Body panels (unknown potentials) of the mesh asked for.
        body_panels: usize,
        /// Wake panels of the mesh asked for.
        wake_panels: usize,
        /// Bytes the dense influence matrices would take.
        bytes: u64,
        /// The limit in bytes.
        limit: u64,
    },
    /// A feature that the configuration asks for is not available in this version.
    Unsupported {
        /// What was asked for.
        feature: String,
    },
    /// A linear system turned out singular or its solution not finite.
    Numerical {
        /// Which stage failed and why.
        what: String,
    },
    /// A configuration file or string could not be parsed.
    Parse {
        /// The parser's message.
        message: String,
    },
    /// Reading or writing a file failed.
    Io {
        /// The path and the system's message.
        message: String,
    },
}

impl Error {
    /// Shorthand for [`Error::InvalidParameter`].
    pub fn invalid(name: &'static str, value: impl fmt::Display, expected: impl Into<String>) -> Self {
        Error::InvalidParameter { name, value: value.to_string(), expected: expected.into() }
    }

    /// The configuration field this error is about, if any (the page marks that field).
    pub fn parameter(&self) -> Option<&'static str> {
        match self {
            Error::InvalidParameter { name, .. } => Some(name),
            Error::MeshTooLarge { .. } => Some("mesh"),
            _ => None,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter { name, value, expected } => {
                write!(f, "invalid `{name}`: got {value}, expected {expected}")
            }
            Error::MeshTooLarge { body_panels, wake_panels, bytes, limit } => write!(
                f,
                "invalid `mesh`: {body_panels} body panels and {wake_panels} wake panels need \
                 {:.0} MiB of influence matrices, more than the limit of {:.0} MiB; \
                 use fewer chordwise/spanwise panels or wake rows",
                *bytes as f64 / 1048576.0,
                *limit as f64 / 1048576.0
            ),
            Error::Unsupported { feature } => write!(f, "not supported: {feature}"),
            Error::Numerical { what } => write!(f, "numerical failure: {what}"),
            Error::Parse { message } => write!(f, "could not parse the configuration: {message}"),
            Error::Io { message } => write!(f, "i/o error: {message}"),
        }
    }
}

impl std::error::Error for Error {}

/// A number as a message shows it: Rust's shortest round-trip form while that is short
/// (`0.1`, `2000`, `-1`, `NaN`), else seven significant digits in exponent form
/// (`1e-308`, `1.797693e308`), so that a message never echoes a 309-digit input.
pub fn short(v: f64) -> String {
    let plain = format!("{v}");
    if plain.len() <= 20 {
        return plain;
    }
    let exp = format!("{v:.6e}");
    match exp.split_once('e') {
        Some((mantissa, power)) if mantissa.contains('.') => {
            format!("{}e{power}", mantissa.trim_end_matches('0').trim_end_matches('.'))
        }
        _ => exp,
    }
}

/// A text a user gave, quoted as a message shows it: cut after 40 characters.
pub fn quoted(text: &str) -> String {
    if text.chars().count() > 40 {
        format!("{:?}…", text.chars().take(40).collect::<String>())
    } else {
        format!("{text:?}")
    }
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, Error>;
