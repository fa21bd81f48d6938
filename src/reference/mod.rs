//! References the 3-D results are checked against: analytic values, the Theodorsen
//! function, the 2-D typical section (the strip-theory limit), and the validation table
//! of docs/validation.md that sets them beside ours.
//!
//! * [`analytic`]: closed-form and independently computed reference values;
//! * [`theodorsen`]: C(k) and the Jones two-lag approximation;
//! * [`flap_theory`]: Theodorsen's flap functions T₁ … T₁₄ and the loads of a section
//!   with a trailing-edge flap;
//! * [`typical_section`]: the plunge–pitch (and, with a free flap, flap) section of the
//!   same Table 1 parameters;
//! * [`swept_strip`]: modified strip theory on the swept beam (the sweep trend);
//! * [`validation`]: the rows of the validation table.

pub mod analytic;
pub mod flap_theory;
pub(crate) mod swept_strip;
pub mod theodorsen;
pub mod typical_section;
pub mod validation;
