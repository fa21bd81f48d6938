//! The auto mesh: panel counts from the wing's thickness, aspect ratio and body.
//!
//! Contract: for t/c in [0.04, 0.2] and AR in [0.5, 20], wing alone or on a body, the
//! flutter speed on the auto mesh lies within 1.5 % of its mesh-converged value (the
//! default wake otherwise), at the least cost we found. The rule is calibrated on the
//! convergence study of `scripts/convergence.py`, whose results are stored in
//! `src/reference/converged.json` and checked by `tests/accuracy.rs`
//! (docs/validation.md, "Mesh accuracy").
//!
//! Why chordwise before spanwise: chordwise panels cost little (the panel system is
//! small), while every spanwise strip adds a row of wake unknowns to the wake
//! eigenanalysis, the dearest stage (O((n_s R)³) dense). The chordwise error falls
//! about as n_c^-1 and is largest for thin sections, whose nose needs the panels; the
//! spanwise error at 10 strips is about +0.5 % of U_F.
//!
//! Taper and sweep (docs/method.md §2.1) keep the counts: the study's grid is of
//! rectangular wings. One tapered, swept wing-body was checked (λ 0.5, Λ 30°, D/c 0.4,
//! AR 2, t/c 0.12; docs/validation.md, "Planform"): its auto mesh lies 0.5 % above the
//! extrapolated U_F, inside the contract; for other strongly tapered or swept wings the
//! error estimate (`--error-estimate`) says how far.

/// Chordwise panels per surface of the auto mesh for sections thinner than
/// [`THIN_SECTION`] and for the others.
pub const AUTO_CHORDWISE: (usize, usize) = (40, 32);

/// Below this thickness ratio the auto mesh takes the thin sections' chordwise count.
pub const THIN_SECTION: f64 = 0.1;

/// Spanwise strips of the auto mesh: for aspect ratios below [`SHORT_WING`] and for the
/// others.
pub const AUTO_SPANWISE: (usize, usize) = (15, 10);

/// Below this aspect ratio the auto mesh takes the short wings' spanwise count.
pub const SHORT_WING: f64 = 1.0;

/// (chordwise panels per surface, spanwise strips) of the auto mesh.
///
/// Measured on the study's grid (t/c 0.04–0.2; AR 0.5, 1, 2, 7, 20; wing alone and
/// D/c 0.4), U_F on this mesh is 0.7–1.4 % above the converged value; 16 × 10 (the
/// coarse preset) is 1.5–3.2 % above it, 24 × 10 1.2–2.3 %. The error is largest for
/// thin sections (the nose) and short wings (the tip): below AR 1 the spanwise error at
/// 10 strips reaches 0.8 %, so short wings get 15. The body does not change the choice
/// (its cases fall inside the wing alone's errors).
pub fn auto_panels(thickness_ratio: f64, aspect_ratio: f64) -> (usize, usize) {
    let chordwise = if thickness_ratio < THIN_SECTION { AUTO_CHORDWISE.0 } else { AUTO_CHORDWISE.1 };
    let spanwise = if aspect_ratio < SHORT_WING { AUTO_SPANWISE.0 } else { AUTO_SPANWISE.1 };
    (chordwise, spanwise)
}

/// A warning when the configuration's mesh is coarser than the auto mesh for its wing
/// (in either count), or `None`. The page shows it at the mesh field; the CLI prints it.
pub fn coarse_mesh_warning(cfg: &super::Config) -> Option<String> {
    if cfg.mesh == super::MeshSpec::Preset(super::MeshPreset::Auto) {
        return None;
    }
    let (nc, ns) = cfg.panels();
    let (ac, asp) = auto_panels(cfg.thickness_ratio, cfg.aspect_ratio);
    (nc < ac || ns < asp).then(|| {
        format!(
            "{nc} × {ns} panels is coarser than the auto mesh ({ac} × {asp}) for t/c {} and AR {}: \
             U_F may be more than 1.5 % high (thin sections and short wings most); \
             the error estimate measures it",
            cfg.thickness_ratio, cfg.aspect_ratio
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{Config, MeshPreset, MeshSpec};

    #[test]
    fn coarse_meshes_are_flagged_and_the_auto_one_is_not() {
        let thin = Config { thickness_ratio: 0.04, ..Config::default() };
        assert!(coarse_mesh_warning(&thin).is_none());
        let coarse = Config { mesh: MeshSpec::Preset(MeshPreset::Coarse), ..thin.clone() };
        assert!(coarse_mesh_warning(&coarse).unwrap().contains("16 × 10"));
        let fine = Config { mesh: MeshSpec::Custom { chordwise: 64, spanwise: 20 }, ..thin };
        assert!(coarse_mesh_warning(&fine).is_none());
    }

    #[test]
    fn thin_sections_and_short_wings_get_more_panels() {
        assert!(auto_panels(0.04, 2.0).0 > auto_panels(0.12, 2.0).0);
        assert!(auto_panels(0.12, 0.5).1 > auto_panels(0.12, 2.0).1);
    }
}
