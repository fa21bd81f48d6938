//! The aeroelastic system: the beam's modes coupled to the aerodynamic ROM, the
//! continuous-time state space, and the stability sweep that finds the flutter crossing
//! (docs/method.md §3.5, §3.7, §3.8).
//!
//! * [`coupling`]: the structural modes' displacements at the panels (E, F, S);
//! * [`control`]: a flap's steady lift and hinge-moment derivatives;
//! * [`state_space`]: the state matrix A(U) = −P⁻¹R and the divergence speed;
//! * [`flutter`]: the P-method sweep, branch tracking and the flutter crossing;
//! * [`harmonic`]: the flutter point of the full-order aerodynamics, from the sweep's;
//! * [`mode_shape`]: the motion of the wing and the pressure of any one root;
//! * [`time_response`]: the free response e^{At} q̄(0), exact for the linear system;
//! * [`response`]: frequency responses to a gust and to the flap's command, full order;
//! * [`gust`]: a discrete gust's (1-cos, step) time histories from them, and the
//!   tuned gust's sweep over the gust's length;
//! * [`gust_input`]: the gust as an input of the exported state space (a Padé delay chain);
//! * [`design_gust`]: the certification rules' design gust velocities (CS-25, CS-23);
//! * [`turbulence`]: continuous turbulence (von Kármán, Dryden): the outputs' RMS and N₀;
//! * [`export`]: the system at one speed with named inputs and outputs, and its
//!   speed-dependent form, for control work (JSON, MATLAB, Python).

pub mod control;
pub mod coupling;
pub mod design_gust;
pub mod export;
pub mod flutter;
pub mod gust;
pub mod gust_input;
pub mod harmonic;
pub mod mode_shape;
pub mod response;
pub mod state_space;
pub mod time_response;
pub mod turbulence;

pub use flutter::{Branch, FlutterPoint, Sweep};
pub use state_space::{AeroelasticMatrices, AeroelasticModel};
