//! # bemrom
//!
//! A reduced-order aeroelastic model of thick wings and wing-body combinations in
//! incompressible flow: a boundary element (panel) method, its aerodynamic eigenmodes,
//! a beam finite-element structure and a continuous-time state space whose eigenvalues,
//! swept over the flight speed, give the flutter speed. The method as implemented, with
//! the paper's equations, the corrected misprints and our departures, is in
//! `docs/method.md`; the code cites its sections (§1–§7).
//!
//! The modules follow the data flow, each stage a folder:
//!
//! * [`config`]: the one configuration and its parameter table ([`config::schema`]),
//!   at the bottom of the module graph;
//! * [`case`]: the [`Case`], a configuration checked once and resolved (panel counts,
//!   wing and fuselage, beam, SI reference): what the stages, the model, the report, the
//!   study and the error estimate take;
//! * [`geometry`]: NACA 00xx wings, bodies of revolution, the fuselage, the wake;
//! * [`aero`]: the panel method, the discrete-time model, its modes and the ROM;
//! * [`structure`]: the beam and its modes, SI structures;
//! * [`aeroelastic`]: coupling, state space, the sweep and the flutter crossing;
//! * `linalg`: the small eigenproblems (the sweep's state matrices, the Ritz problem
//!   of the wake's eigenanalysis) with only the eigenvector entries their callers use;
//! * [`model`]: the model handle, built once and asked many questions (the sweep, the
//!   motion of any root, the time response), rebuilding only what a change needs;
//! * [`analysis`]: the pipelines the CLI and the page run, stage by stage;
//! * [`mesh_error`]: the estimate of U_F's discretisation error from a refined mesh;
//! * [`report`]: the one serialisable result of a flutter analysis;
//! * [`study`]: parameter studies, U_F, ω_F and U_D against a field, on threads;
//! * [`resources`]: the estimate of a run's peak memory and time, and its limits;
//! * `parallel`: a stage's work on the cores natively, in turn in wasm;
//! * `seeded`: the fixed-seed start vectors of the iterative solvers;
//! * `simd`: the crate's own lane loops compiled for AVX2 when the CPU has it;
//! * [`render`]: the graphs and the mesh view as one figure, in SVG and on the canvas;
//! * [`reference`]: analytic values, Theodorsen, the typical section, the validation table;
//! * [`audit`]: counts of the checks a run makes, for the tests that a run validates
//!   once (compiled in under the `audit` feature only);
//! * `wasm` (wasm32 only): the JS binding, a thin layer over the rest.
//!
//! The modules inside a stage that only its neighbours use (the kernels' assembly, the
//! Kutta condition, the discrete-time march, the planform's trapezoids, the small
//! eigenproblems) are `pub(crate)`, tested beside their code.
//!
//! The curated surface below is what most callers need: build a [`Config`] (or read one
//! with [`Config::from_json`]), resolve it into a [`Case`] (every error at once, each
//! naming its field), build a [`Model`] or run [`analysis::flutter`], and turn the result
//! into a [`Report`]; [`study::run`] varies one field.
//!
//! ```
//! use bemrom::{schema, Config};
//! let mut cfg = Config::default();
//! schema::set(&mut cfg, "fuselage.length", "8").unwrap();
//! schema::set(&mut cfg, "sigma", "-1").unwrap();
//! let errors = cfg.validate_all();
//! assert_eq!(errors[0].parameter(), Some("sigma"));
//! assert_eq!(cfg.fuselage.length, 8.0);
//! ```

pub mod aero;
pub mod aeroelastic;
pub mod analysis;
pub mod audit;
pub mod case;
pub mod config;
pub mod error;
pub mod geometry;
pub(crate) mod linalg;
pub mod mesh_error;
pub mod model;
pub(crate) mod parallel;
pub mod reference;
pub mod render;
pub mod report;
pub mod resources;
pub(crate) mod seeded;
pub(crate) mod simd;
pub mod structure;
pub mod study;
#[cfg(test)]
mod testing;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use aero::AeroModel;
pub use aeroelastic::{Branch, FlutterPoint};
pub use analysis::{flutter, FlutterResult};
pub use case::{Case, Purpose, Sources};
pub use config::{schema, Config, MeshPreset, MeshSpec};
pub use error::{Error, Result};
pub use model::Model;
pub use reference::typical_section::SectionResult;
pub use report::Report;
