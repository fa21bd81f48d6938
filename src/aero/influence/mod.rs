//! Boundary-element influence coefficients (docs/method.md §3.2, Eqs. 4–5).
//!
//! [`kernels`] has the potential of one constant-strength source or doublet panel at a
//! point (and at many points, in SIMD lanes: `lanes` has the lane arithmetic, with
//! branch-free ln and atan2); [`assembly`] fills the dense influence matrices of a mesh,
//! adding the mirror image of every panel for a half model.

pub(crate) mod assembly;
pub(crate) mod kernels;
mod lanes;

pub use assembly::{assemble, assemble_with, z_partners, InfluenceMatrices};
pub use kernels::{
    far_field, near_field, panel_doublet, panel_doublets, panel_influence, panel_influences, pieces_far_field,
    Influence, Targets, FAR_FIELD_FACTOR, PIECE_FACTOR,
};

#[cfg(test)]
mod tests;
