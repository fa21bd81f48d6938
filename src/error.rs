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
    /// The analysis would need more memory or time than the limits of
    /// [`crate::resources`]: the estimate, and the counts with which it would fit.
    TooCostly {
        /// The field whose reduction alone fits with the smallest change (`mesh` for the
        /// panel counts).
        parameter: &'static str,
        /// Its value, as text.
        value: String,
        /// The estimate against the limits, as text.
        cost: String,
        /// What would fit, as text.
        advice: String,
    },
    /// A key the configuration does not have, at its top level (inside a nested object
    /// the error is the object's [`Error::InvalidParameter`]).
    UnknownKey {
        /// The key as given.
        key: String,
        /// The keys there are, with the nearest suggested.
        hint: String,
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
    /// The first of a list of errors that is never empty ([`crate::case::Case::new`]'s), for a
    /// caller that reports one.
    pub fn first(mut errors: Vec<Error>) -> Error {
        if errors.is_empty() {
            Error::Numerical { what: "an error without a message".into() }
        } else {
            errors.swap_remove(0)
        }
    }

    /// Shorthand for [`Error::InvalidParameter`].
    pub fn invalid(name: &'static str, value: impl fmt::Display, expected: impl Into<String>) -> Self {
        Error::InvalidParameter { name, value: value.to_string(), expected: expected.into() }
    }

    /// The configuration field this error is about, if any (the page marks that field).
    ///
    /// For a key the configuration does not have it is that key: what the user is to
    /// rename or remove.
    pub fn parameter(&self) -> Option<&str> {
        match self {
            Error::InvalidParameter { name, .. } => Some(name),
            Error::TooCostly { parameter, .. } => Some(parameter),
            Error::UnknownKey { key, .. } => Some(key),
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
            Error::TooCostly { parameter, value, cost, advice } => {
                write!(f, "invalid `{parameter}`: got {value}; the analysis would need {cost}; it fits with {advice}")
            }
            Error::UnknownKey { key, hint } => {
                write!(f, "could not parse the configuration: {}", unknown_key_text(key, hint))
            }
            Error::Unsupported { feature } => write!(f, "not supported: {feature}"),
            Error::Numerical { what } => write!(f, "numerical failure: {what}"),
            Error::Parse { message } => write!(f, "could not parse the configuration: {message}"),
            Error::Io { message } => write!(f, "i/o error: {message}"),
        }
    }
}

impl std::error::Error for Error {}

/// `v` to `digits` significant digits in its shortest form (5.559592800808898 → 5.55959
/// with 6, 2 → 2, the least subnormal in 13 characters, not 324), for a header or a caption: the value as a person
/// reads it, not every bit.
pub fn rounded(v: f64, digits: usize) -> String {
    if !v.is_finite() || v == 0.0 {
        return short(v);
    }
    let r: f64 = format!("{:.*e}", digits.saturating_sub(1), v).parse().unwrap_or(v);
    short(r)
}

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

/// What [`Error::UnknownKey`] says after its kind: the key and the keys there are (the
/// CLI puts the file's name before it).
pub fn unknown_key_text(key: &str, hint: &str) -> String {
    format!("unknown key {}: the configuration's keys are {hint}", quoted(key))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounded_keeps_the_digits_a_person_reads() {
        assert_eq!(rounded(5.559592800808898, 6), "5.55959");
        assert_eq!(rounded(2.0, 6), "2");
        assert_eq!(rounded(0.1 + 0.2, 6), "0.3");
        assert_eq!(rounded(5e-324, 6), "4.940656e-324");
        assert_eq!(rounded(-1234567.0, 3), "-1230000");
    }
}
