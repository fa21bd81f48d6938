//! # bemrom
//!
//! A reduced-order aeroelastic model of thick wings and wing-body combinations in
//! incompressible flow: a boundary element (panel) method, its aerodynamic eigenmodes,
//! a beam finite-element structure and a continuous-time state space whose eigenvalues,
//! swept over the flight speed, give the flutter speed. The method as implemented, with
//! the paper's equations, the corrected misprints and our departures, is in
//! `docs/method.md`; the code cites its sections (§1–§7).
//!
//! The modules follow the data flow:
//!
//! * [`config`]: the one configuration, validated with typed [`Error`]s;
//! * [`geometry`]: NACA 00xx wings, bodies of revolution, the wake;
//! * [`influence`]: source and doublet panel kernels and the dense influence matrices;
//! * [`kutta`]: the Kutta condition's jump operator;
//! * [`steady`]: the steady panel problem (Eq. 10);
//! * [`surface_gradient`]: ∇_s φ on the panel grid;
//! * [`pressure`]: surface velocity, C_p, forces and lift slopes;
//! * [`analysis`]: the pipelines the CLI and the page run, stage by stage;
//! * [`render`]: the graphs and the mesh view as one figure, in SVG and on the page's canvas;
//! * [`reference`]: analytic and independently computed reference values;
//! * [`validation`]: the validation table of the README;
//! * [`serve`]: the static file server of `bemrom serve` for the web page (std::net; it
//!   compiles for wasm32, where binding a socket fails at run time, so that the CLI
//!   builds there for `wasm-pack test`).

pub mod analysis;
pub mod beam;
pub mod config;
pub mod error;
pub mod flutter;
pub mod geometry;
pub mod influence;
pub mod kutta;
pub mod pressure;
pub mod reference;
pub mod render;
pub mod report;
pub mod steady;
pub mod surface_gradient;
pub mod theodorsen;
pub mod typical_section;
pub mod validated;
pub mod validation;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use config::{Config, MeshPreset, MeshSpec, ValidConfig};
pub use error::{Error, Result};

pub mod aero_model;
pub mod aero_modes;
pub mod aeroelastic;
pub mod coupling;
pub mod dimensional;
pub mod discrete;
pub mod motion;
pub mod rom;
pub mod unsteady_loads;
pub mod wake_pencil;
// The page's server (kept at the end, apart from the core's list).
pub mod serve;
