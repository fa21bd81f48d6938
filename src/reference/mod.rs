//! References the 3-D results are checked against: analytic values, the Theodorsen
//! function, the 2-D typical section (the strip-theory limit), and the validation table
//! of docs/validation.md that sets them beside ours.
//!
//! * [`analytic`]: closed-form and independently computed reference values;
//! * [`theodorsen`]: C(k) and the Jones two-lag approximation;
//! * [`typical_section`]: the plunge–pitch section of the same Table 1 parameters;
//! * [`swept_strip`]: modified strip theory on the swept beam (the sweep trend);
//! * [`validation`]: the rows of the validation table.

pub mod analytic;
pub(crate) mod swept_strip;
pub mod theodorsen;
pub mod typical_section;
pub mod validation;
