//! Analytic and independently computed reference values (docs/method.md §7).
//!
//! Tests and the validation table compare against these; nothing in the solver uses them.

/// Surface perturbation potential of an ellipsoid of revolution in axial flow, per unit
/// U x: φ = k U x on the surface with k = α₀/(2 − α₀),
/// α₀ = 2(1 − e²)/e³ · (½ ln((1 + e)/(1 − e)) − e), e² = 1 − (b/a)² (Lamb, §373).
/// The sphere's limit is k = ½.
pub fn ellipsoid_potential_factor(semi_axis: f64, radius: f64) -> f64 {
    let e2 = 1.0 - (radius / semi_axis).powi(2);
    if e2 < 1e-6 {
        // Series about the sphere: α₀ = 2/3 − (4/15)e² + O(e⁴).
        let alpha0 = 2.0 / 3.0 - 4.0 / 15.0 * e2;
        return alpha0 / (2.0 - alpha0);
    }
    let e = e2.sqrt();
    let alpha0 = 2.0 * (1.0 - e2) / (e2 * e) * (0.5 * ((1.0 + e) / (1.0 - e)).ln() - e);
    alpha0 / (2.0 - alpha0)
}

/// C_p on an ellipsoid of revolution in axial flow at a point with unit normal n: the
/// surface velocity is (1 + k) U times the tangential part of x̂, so
/// C_p = 1 − (1 + k)²(1 − n_x²). For the sphere, 1 − (9/4) sin²θ.
pub fn ellipsoid_cp(k: f64, normal_x: f64) -> f64 {
    1.0 - (1.0 + k).powi(2) * (1.0 - normal_x * normal_x)
}

/// 2-D NACA 0012 (closed trailing edge) lift-curve slope per radian, Morino panels
/// extrapolated in panel count (docs/method.md §7).
pub const NACA0012_CL_ALPHA_2D: f64 = 6.92;

/// 2-D NACA 0012 minimum pressure coefficient at α = 0 (at x/c ≈ 0.12).
pub const NACA0012_CP_MIN_2D: f64 = -0.414;

/// Thin rectangular wings, lifting-surface C_Lα per radian, by our aspect ratio
/// (semispan/chord): 1 → 2.473, 3.5 → 4.418 (docs/method.md §7).
pub const THIN_WING_CL_ALPHA: [(f64, f64); 2] = [(1.0, 2.473), (3.5, 4.418)];

/// 12 % NACA 0012 wings on a reflection plane, an independent source–doublet panel code
/// (circulation lift, extrapolated in the mesh), C_Lα per radian by our aspect ratio:
/// 1 → 2.667, 2 → 3.866, 3.5 → 4.723 (docs/method.md §7).
pub const THICK_WING_CL_ALPHA: [(f64, f64); 3] = [(1.0, 2.667), (2.0, 3.866), (3.5, 4.723)];

/// Flat-plate flutter speeds U_F/(bω_θ) of the Table 1 wing by our aspect ratio, from an
/// independent doublet lattice + P-K (4 modes, reflection plane, the kernel's integrals
/// exact, extrapolated in both box counts; ±0.06 %, ±0.11 %, ±0.14 %; docs/method.md §7).
pub const DLM_FLUTTER_SPEED: [(f64, f64); 3] = [(1.0, 3.3322), (2.0, 2.8677), (7.0, 2.4512)];

/// Divergence speeds U_D/(bω_θ) of the Table 1 cantilever with a NACA 0012 section, by our
/// aspect ratio: Prandtl's lifting line with the section's inviscid lift slope and
/// aerodynamic centre (C_lα = 1.1012 · 2π, x_ac = 0.2613 c by a 2-D panel method)
/// coupled to the beam's St Venant torsion (docs/method.md §7): 20 → 3.0626,
/// 100 → 2.9131 (the flat-plate typical section's 2.8868 is AR → ∞ with C_lα = 2π).
pub const LIFTING_LINE_DIVERGENCE: [(f64, f64); 2] = [(20.0, 3.0626), (100.0, 2.9131)];

/// Strip theory with Theodorsen on the Table 1 cantilever: U_F/(bω_θ) as AR → ∞.
pub const STRIP_THEORY_FLUTTER_SPEED: f64 = 2.2635;

/// Theodorsen's C(k) = F + iG at k = 0.05, 0.1, 0.2, 0.5, 1 (docs/method.md §7): (k, F, G).
pub const THEODORSEN: [(f64, f64, f64); 5] = [
    (0.05, 0.909009, -0.130644),
    (0.1, 0.831924, -0.172302),
    (0.2, 0.727580, -0.188624),
    (0.5, 0.597936, -0.150710),
    (1.0, 0.539435, -0.100273),
];

/// Wagner's φ(s), s = Ut/b (docs/method.md §7): (s, φ).
pub const WAGNER: [(f64, f64); 7] =
    [(0.0, 0.5), (1.0, 0.6006), (2.0, 0.6693), (5.0, 0.7882), (10.0, 0.8750), (20.0, 0.9366), (50.0, 0.9768)];

/// Thin (flat-plate) trapezoidal wings on a reflection plane, vortex-lattice C_Lα per
/// radian on the exposed half-wing area (`scripts/planform_vlm.py`: Katz & Plotkin
/// §12.3 horseshoe lattice, 8 × 20, 16 × 40 and 32 × 80 panels, extrapolated in 1/n;
/// the last two lattices differ by 0.3–0.4 %). Rows: (aspect_ratio = semispan / root
/// chord, taper ratio λ, quarter-chord sweep Λ in degrees, C_Lα). The unswept
/// lattice agrees with [`THIN_WING_CL_ALPHA`]'s independent lifting-surface values: on
/// its 8 × 20 and 16 × 40 lattices, extrapolated, 2.475 and 4.421 for those two wings
/// (0.1 % from 2.473 and 4.418).
pub const PLANFORM_VLM_CL_ALPHA: [(f64, f64, f64, f64); 6] = [
    (2.0, 1.0, 0.0, 3.6123),
    (2.0, 1.0, 30.0, 3.3717),
    (2.0, 1.0, 45.0, 2.9939),
    (2.0, 1.0, -30.0, 3.3718),
    (2.0, 0.5, 0.0, 4.1675),
    (2.0, 0.5, 30.0, 3.9015),
];

/// The lift-curve slope of a thin swept wing by the Helmbold–Diederich (Polhamus)
/// formula as DATCOM gives it (USAF Stability and Control DATCOM §4.1.3.2; Polhamus,
/// NACA TN 3911, 1957): C_Lα = 2πA / (2 + √(A²(1 + tan²Λ_{c/2})/κ² + 4)), per radian,
/// with A the full-span aspect ratio, Λ_{c/2} the mid-chord sweep and κ = c_lα/2π the
/// section's lift slope over the thin aerofoil's (1 here). DATCOM quotes it within
/// about ±5 % of test data for subsonic wings.
pub fn helmbold_diederich(full_aspect_ratio: f64, tan_half_chord_sweep: f64, kappa: f64) -> f64 {
    let a = full_aspect_ratio;
    2.0 * std::f64::consts::PI * a
        / (2.0 + (a * a * (1.0 + tan_half_chord_sweep * tan_half_chord_sweep) / (kappa * kappa) + 4.0).sqrt())
}
