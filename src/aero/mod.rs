//! The aerodynamics: the boundary element (panel) method for the steady flow and its
//! unsteady, discrete-time form, the aerodynamic eigenmodes and the reduced-order model
//! (docs/method.md §3.2–§3.6). In data-flow order:
//!
//! * [`influence`]: source and doublet panel kernels and the dense influence matrices;
//! * [`kutta`]: the Kutta condition's jump operator;
//! * [`reflected_lu`]: C's LU, split into its even and odd halves under the z-reflection;
//! * [`steady`]: the steady panel problem (Eq. 10);
//! * [`surface_gradient`]: ∇_s φ on the panel grid;
//! * [`pressure`]: surface velocity, C_p, forces and lift slopes;
//! * [`discrete`]: the full-order discrete-time model (Eqs. 3–7);
//! * [`wake_pencil`]: the block-companion wake matrix;
//! * `contour`: its outer eigenvalues by a contour integral (the fast path of the modes);
//! * [`modes`]: its eigenvalues nearest steady flow, the aerodynamic modes (Eq. 8);
//! * [`rom`]: the reduced-order model in continuous time (Eqs. 9–15);
//! * [`motion`]: the downwash of a structural motion (Eqs. 16–22);
//! * [`unsteady_loads`]: the linearised unsteady pressure and its loads (Eqs. 24–29);
//! * [`model`]: all of it built for a configuration, [`AeroModel`].

pub(crate) mod contour;
pub(crate) mod discrete;
pub mod influence;
pub(crate) mod kutta;
pub mod model;
pub mod modes;
pub mod motion;
pub(crate) mod pressure;
pub(crate) mod reflected_lu;
pub mod rom;
pub mod steady;
pub(crate) mod surface_gradient;
pub mod unsteady_loads;
pub mod wake_pencil;

pub use model::{AeroModel, AeroOptions, AeroSolver};
