//! The structure: the beam finite elements in modal form (docs/method.md §3.1) and the
//! conversion of a structure in SI units to the dimensionless Table 1 parameters.
//!
//! * [`beam`]: Hermite-cubic bending and linear torsion elements, the in-vacuo modes;
//! * [`subspace`]: the lowest modes of the banded beam matrices by subspace iteration;
//! * [`dimensional`]: a structure in physical units and its reference scales;
//! * [`atmosphere`]: the 1976 U.S. Standard Atmosphere, 0–20 km;
//! * [`air`]: the air (an altitude or a density) and the SI reference of the results;
//! * [`si_form`]: the page's SI form of a wing (its field table) and its conversions.

pub mod air;
pub mod atmosphere;
pub mod beam;
pub mod dimensional;
pub mod si_form;
pub(crate) mod subspace;

pub use beam::{Beam, StructuralModes};
pub use dimensional::{Dimensional, Scales};
