//! Counts of the work a run must do once, for the tests that hold it to that: the
//! configuration's check ([`crate::case::Case`], [`crate::config::Config::validate_all`]) and the
//! conversion of an SI structure ([`crate::structure::dimensional::Dimensional::convert`]).
//!
//! Only with the `audit` feature, which the crate's own tests and the binary they run
//! enable (Cargo.toml's dev-dependency on itself); without it the hooks are empty and
//! nothing is kept. The counts are of the process (the CLI's test runs the binary, the
//! binding's runs in wasm's one thread).

#[cfg(feature = "audit")]
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

#[cfg(feature = "audit")]
static VALIDATIONS: AtomicUsize = AtomicUsize::new(0);
#[cfg(feature = "audit")]
static SI_CONVERSIONS: AtomicUsize = AtomicUsize::new(0);

/// A configuration was checked.
pub(crate) fn validation() {
    #[cfg(feature = "audit")]
    VALIDATIONS.fetch_add(1, Relaxed);
}

/// An SI structure was converted to the dimensionless parameters.
pub(crate) fn si_conversion() {
    #[cfg(feature = "audit")]
    SI_CONVERSIONS.fetch_add(1, Relaxed);
}

/// The counts so far in this process.
#[cfg(feature = "audit")]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Counts {
    /// Checks of a configuration.
    pub validations: usize,
    /// Conversions of an SI structure.
    pub si_conversions: usize,
}

/// The counts so far in this process.
#[cfg(feature = "audit")]
pub fn counts() -> Counts {
    Counts { validations: VALIDATIONS.load(Relaxed), si_conversions: SI_CONVERSIONS.load(Relaxed) }
}
