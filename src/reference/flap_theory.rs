//! Theodorsen's flap functions T₁ … T₁₄ and the loads of a thin section with a
//! trailing-edge flap in incompressible flow (Theodorsen, "General theory of aerodynamic
//! instability and the mechanism of flutter", NACA Rep. 496, 1935; docs/method.md §7).
//!
//! # Conventions
//!
//! Lengths in semichords b, measured from mid-chord, aft positive: the elastic axis at a,
//! the hinge at c = 1 − 2c_f (c_f the flap chord over the chord). Plunge h positive down,
//! pitch α positive nose-up, the flap angle β relative to the chord positive trailing
//! edge down; lift L positive up, the moment M_α about the elastic axis positive
//! nose-up, the hinge moment M_β positive trailing edge down (the sense of β).
//!
//! # The functions (NACA Rep. 496's numbering)
//!
//! With s = √(1 − c²) and φ = arccos c:
//!
//! ```text
//! T₁  = −⅓ s (2 + c²) + c φ
//! T₂  = c (1 − c²) − s (1 + c²) φ + c φ²
//! T₃  = −(⅛ + c²) φ² + ¼ c s φ (7 + 2c²) − ⅛ (1 − c²)(5c² + 4)
//! T₄  = −φ + c s
//! T₅  = −(1 − c²) − φ² + 2 c s φ
//! T₇  = −(⅛ + c²) φ + ⅛ c s (7 + 2c²)
//! T₈  = −⅓ s (2c² + 1) + c φ
//! T₉  = ½ [⅓ s³ + a T₄]
//! T₁₀ = s + φ
//! T₁₁ = φ (1 − 2c) + s (2 − c)
//! T₁₂ = s (2 + c) − φ (2c + 1)
//! T₁₃ = ½ [−T₇ − (c − a) T₁]
//! T₁₄ = 1/16 + ½ a c
//! ```
//!
//! T₉'s s³ = (1 − c²)^{3/2} (not √(1 − c²)); T₆ does not enter the loads and is not
//! defined here.
//!
//! # The loads (ρ the air density, U the speed, C = C(k) Theodorsen's function)
//!
//! ```text
//! L   = ρb²[π(ḧ + Uα̇ − baα̈) − U T₄ β̇ − b T₁ β̈] + 2πρUb C Q,
//! M_α = −ρb²[πb(½ − a)Uα̇ + πb²(⅛ + a²)α̈ − πab ḧ + (T₄ + T₁₀)U²β
//!            + (T₁ − T₈ − (c − a)T₄ + ½T₁₁)Ub β̇ − (T₇ + (c − a)T₁)b² β̈]
//!       + 2πρUb²(a + ½) C Q,
//! M_β = −ρb²[(−2T₉ − T₁ + T₄(a − ½))Ub α̇ + 2T₁₃ b² α̈ + (1/π)(T₅ − T₄T₁₀)U²β
//!            − (1/2π) T₄T₁₁ Ub β̇ − (1/π) T₃ b² β̈ − T₁ b ḧ]
//!       − ρUb² T₁₂ C Q,
//! Q   = ḣ + Uα + b(½ − a)α̇ + (1/π)T₁₀ Uβ + (b/2π)T₁₁ β̇,
//! ```
//!
//! Q/U being the angle of attack the circulation sees (without a flap, the downwash
//! angle at the three-quarter chord). Without a flap (β ≡ 0) L and M_α are the plunge–pitch section's
//! ([`crate::reference::typical_section`]). Two checks of the signs: the steady lift of a
//! flap deflection is C_lβ = 2T₁₀ = 2(s + φ) per radian, and its moment about the quarter
//! chord C_m¼,β = −½(T₄ + T₁₀) = −½(1 + c)s — thin-airfoil theory's 2(π − θ_h + sin θ_h)
//! and −½ sin θ_h (1 − cos θ_h) with the hinge at x = −cos θ_h (cos θ_h = −c); the
//! apparent-mass matrix of the three motions is symmetric (−T₁ in h–β,
//! −(T₇ + (c − a)T₁) = 2T₁₃ in α–β); and as k → ∞ (C → ½) the symmetric part of the
//! whole aerodynamic damping is πU wwᵀ with w the weights of Q on q̇ (1, ½ − a, T₁₁/2π):
//! the power given to the fluid is that shed into the wake, πU|wᵀq̇|².
//!
//! [`FlapFunctions::loads`] writes the loads as matrices of the equations of motion with
//! the loads moved to the left (b = ρ = 1): the non-circulatory part M_a q̈ + U B_a q̇ +
//! U² K_a q, and the circulatory one 2πU C(k) r (wᵀq̇ + U vᵀq), for q = (h, α, β).

use std::f64::consts::PI;

/// Theodorsen's flap functions for the hinge at c and the elastic axis at a (semichords
/// aft of mid-chord; the values that depend on a are T₉, T₁₃, T₁₄).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlapFunctions {
    /// The hinge, c.
    pub c: f64,
    /// The elastic axis, a.
    pub a: f64,
    /// T₁.
    pub t1: f64,
    /// T₂.
    pub t2: f64,
    /// T₃.
    pub t3: f64,
    /// T₄.
    pub t4: f64,
    /// T₅.
    pub t5: f64,
    /// T₇.
    pub t7: f64,
    /// T₈.
    pub t8: f64,
    /// T₉.
    pub t9: f64,
    /// T₁₀.
    pub t10: f64,
    /// T₁₁.
    pub t11: f64,
    /// T₁₂.
    pub t12: f64,
    /// T₁₃.
    pub t13: f64,
    /// T₁₄.
    pub t14: f64,
}

/// The aerodynamic loads of the plunge–pitch–flap section as the matrices of the
/// equations of motion (b = ρ = 1), rows and columns in the order (h, α, β), the loads
/// moved to the left-hand side (the plunge row carries +L, the pitch row −M_α, the
/// flap row −M_β): apparent mass `mass`, non-circulatory damping U·`damping` and
/// stiffness U²·`stiffness`, and the circulatory load 2πU C(k)·`rows`·Q with
/// Q = `rate`·q̇ + U·`angle`·q.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionLoads {
    /// Apparent mass M_a.
    pub mass: [[f64; 3]; 3],
    /// Non-circulatory damping per unit speed, B_a.
    pub damping: [[f64; 3]; 3],
    /// Non-circulatory stiffness per unit speed squared, K_a.
    pub stiffness: [[f64; 3]; 3],
    /// How the circulatory load 2πUC·Q enters each row: 1, −(½ + a), T₁₂/2π.
    pub rows: [f64; 3],
    /// Q's weights on q̇: 1, ½ − a, T₁₁/2π.
    pub rate: [f64; 3],
    /// Q's weights on U q: 0, 1, T₁₀/π.
    pub angle: [f64; 3],
}

impl FlapFunctions {
    /// The functions for the hinge at `c` (−1 ≤ c ≤ 1) and the elastic axis at `a`.
    pub fn new(c: f64, a: f64) -> Self {
        let s = (1.0 - c * c).sqrt();
        let phi = c.acos();
        let c2 = c * c;
        let t1 = -s * (2.0 + c2) / 3.0 + c * phi;
        let t2 = c * (1.0 - c2) - s * (1.0 + c2) * phi + c * phi * phi;
        let t3 =
            -(0.125 + c2) * phi * phi + 0.25 * c * s * phi * (7.0 + 2.0 * c2) - 0.125 * (1.0 - c2) * (5.0 * c2 + 4.0);
        let t4 = -phi + c * s;
        let t5 = -(1.0 - c2) - phi * phi + 2.0 * c * s * phi;
        let t7 = -(0.125 + c2) * phi + 0.125 * c * s * (7.0 + 2.0 * c2);
        let t8 = -s * (2.0 * c2 + 1.0) / 3.0 + c * phi;
        let t9 = 0.5 * (s * s * s / 3.0 + a * t4);
        let t10 = s + phi;
        let t11 = phi * (1.0 - 2.0 * c) + s * (2.0 - c);
        let t12 = s * (2.0 + c) - phi * (2.0 * c + 1.0);
        let t13 = 0.5 * (-t7 - (c - a) * t1);
        let t14 = 1.0 / 16.0 + 0.5 * a * c;
        FlapFunctions { c, a, t1, t2, t3, t4, t5, t7, t8, t9, t10, t11, t12, t13, t14 }
    }

    /// The steady lift of a flap deflection, C_lβ = 2T₁₀ per radian.
    pub fn lift_slope(&self) -> f64 {
        2.0 * self.t10
    }

    /// The steady moment of a flap deflection about the quarter chord,
    /// C_m¼,β = −½(T₄ + T₁₀) per radian (nose-up positive).
    pub fn quarter_chord_moment_slope(&self) -> f64 {
        -0.5 * (self.t4 + self.t10)
    }

    /// The loads of Theodorsen's equations (module doc) as matrices, b = ρ = 1.
    pub fn loads(&self) -> SectionLoads {
        let (a, c) = (self.a, self.c);
        let t = self;
        let mass = [
            [PI, -PI * a, -t.t1],
            [-PI * a, PI * (0.125 + a * a), -(t.t7 + (c - a) * t.t1)],
            [-t.t1, 2.0 * t.t13, -t.t3 / PI],
        ];
        let damping = [
            [0.0, PI, -t.t4],
            [0.0, PI * (0.5 - a), t.t1 - t.t8 - (c - a) * t.t4 + 0.5 * t.t11],
            [0.0, -2.0 * t.t9 - t.t1 + t.t4 * (a - 0.5), -t.t4 * t.t11 / (2.0 * PI)],
        ];
        let stiffness = [[0.0; 3], [0.0, 0.0, t.t4 + t.t10], [0.0, 0.0, (t.t5 - t.t4 * t.t10) / PI]];
        SectionLoads {
            mass,
            damping,
            stiffness,
            rows: [1.0, -(0.5 + a), t.t12 / (2.0 * PI)],
            rate: [1.0, 0.5 - a, t.t11 / (2.0 * PI)],
            angle: [0.0, 1.0, t.t10 / PI],
        }
    }
}

/// Thin-airfoil theory's steady lift slope of a flap hinged at x = c (semichords from
/// mid-chord), 2(π − θ_h + sin θ_h) with cos θ_h = −c (Glauert): independent of the
/// T-functions, for their check.
pub fn thin_airfoil_flap_lift_slope(c: f64) -> f64 {
    let theta = (-c).acos();
    2.0 * (PI - theta + theta.sin())
}

/// Thin-airfoil theory's steady quarter-chord moment slope of a flap hinged at x = c,
/// −½ sin θ_h (1 − cos θ_h) with cos θ_h = −c.
pub fn thin_airfoil_flap_moment_slope(c: f64) -> f64 {
    let theta = (-c).acos();
    -0.5 * theta.sin() * (1.0 - theta.cos())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The values at c = 0.6, a = −0.4 (Theodorsen & Garrick's example section).
    #[test]
    fn functions_match_the_tabulated_values() {
        let t = FlapFunctions::new(0.6, -0.4);
        let table = [
            ("T1", t.t1, -0.072956),
            ("T3", t.t3, -0.021994),
            ("T4", t.t4, -0.447295),
            ("T5", t.t5, -0.609673),
            ("T7", t.t7, 0.013462),
            ("T8", t.t8, 0.097710),
            ("T9", t.t9, 0.174792),
            ("T10", t.t10, 1.727295),
            ("T11", t.t11, 0.934541),
            ("T12", t.t12, 0.039951),
            ("T13", t.t13, 0.029747),
        ];
        for (name, got, want) in table {
            // Six decimals printed: half a unit of the last one.
            assert!((got - want).abs() <= 0.5e-6, "{name}: {got}, not {want}");
        }
        assert!((t.t14 - (1.0 / 16.0 - 0.12)).abs() < 1e-15);
    }

    #[test]
    fn steady_slopes_are_thin_airfoil_theory_s() {
        let t = FlapFunctions::new(0.6, -0.4);
        assert!((t.lift_slope() - 3.4546).abs() < 0.5e-4, "{}", t.lift_slope());
        assert!((t.quarter_chord_moment_slope() + 0.640).abs() < 1e-12, "{}", t.quarter_chord_moment_slope());
        for i in 0..=40 {
            let c = -0.95 + 0.0475 * i as f64;
            let t = FlapFunctions::new(c, 0.1);
            let s = (1.0 - c * c).sqrt();
            assert!((t.lift_slope() - 2.0 * (s + c.acos())).abs() < 1e-14);
            assert!((t.lift_slope() - thin_airfoil_flap_lift_slope(c)).abs() < 1e-13, "C_lβ at c = {c}");
            assert!((t.quarter_chord_moment_slope() + 0.5 * (1.0 + c) * s).abs() < 1e-14);
            assert!(
                (t.quarter_chord_moment_slope() - thin_airfoil_flap_moment_slope(c)).abs() < 1e-13,
                "C_m at c = {c}"
            );
        }
        // A flap of the whole chord (c → −1) is the plate: C_lβ → 2π; none (c → 1): 0.
        assert!((FlapFunctions::new(-1.0, 0.0).lift_slope() - 2.0 * PI).abs() < 1e-12);
        assert!(FlapFunctions::new(1.0, 0.0).lift_slope().abs() < 1e-12);
    }

    #[test]
    fn loads_are_the_plunge_pitch_section_s_and_symmetric_in_the_apparent_mass() {
        let (c, a) = (0.6, -0.2);
        let l = FlapFunctions::new(c, a).loads();
        // The plunge–pitch block: π[[1, −a], [−a, ⅛ + a²]], damping π[[0, 1], [0, ½ − a]].
        assert_eq!(l.mass[0][..2], [PI, -PI * a]);
        assert_eq!(l.mass[1][..2], [-PI * a, PI * (0.125 + a * a)]);
        assert_eq!((l.damping[0][1], l.damping[1][1]), (PI, PI * (0.5 - a)));
        for r in 0..3 {
            for col in 0..3 {
                assert!((l.mass[r][col] - l.mass[col][r]).abs() < 1e-15, "M_a[{r}][{col}]");
            }
        }
        // The apparent mass is positive definite (kinetic energy of the fluid).
        let m = l.mass;
        let d2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let d3 = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        assert!(m[0][0] > 0.0 && d2 > 0.0 && d3 > 0.0, "{m:?}");
        // Steady, per U²β: the lift 2π·T₁₀/π = C_lβ (C_l = L/(ρU²b)), and about the
        // quarter chord (a = −½) the moment 2C_m¼,β (C_m = M/(½ρU²(2b)²)).
        let q = FlapFunctions::new(c, -0.5);
        let lq = q.loads();
        let lift_beta = 2.0 * PI * lq.rows[0] * lq.angle[2];
        assert!((lift_beta - q.lift_slope()).abs() < 1e-14);
        let moment_beta = -(lq.stiffness[1][2] + 2.0 * PI * lq.rows[1] * lq.angle[2]);
        assert!((moment_beta - 2.0 * q.quarter_chord_moment_slope()).abs() < 1e-14);
    }

    #[test]
    fn steady_hinge_moments_match_a_vortex_lattice() {
        // The steady hinge moment coefficients on the flap's chord (1 − c)b, trailing edge
        // down positive, C_h = M_β/(½ρU²(1 − c)²b²): of α, −T₁₂ U²α; of β,
        // −(T₅ − T₄T₁₀ + T₁₀T₁₂)U²β/π. Against an independent 2-D vortex lattice (hinge on
        // a box edge, 20/40/80 boxes, Richardson-extrapolated; it recovers thin-airfoil
        // theory's c_lβ to 3e-5): c_lβ 3.45462, C_hα −0.49942, C_hβ −0.92293 at c = 0.6.
        let t = FlapFunctions::new(0.6, -0.2);
        let l = t.loads();
        let steady = |r: usize, col: usize| l.stiffness[r][col] + 2.0 * PI * l.rows[r] * l.angle[col];
        let per_flap_chord = 0.5 * (1.0 - t.c) * (1.0 - t.c);
        let (c_h_alpha, c_h_beta) = (-steady(2, 1) / per_flap_chord, -steady(2, 2) / per_flap_chord);
        assert!((t.lift_slope() - 3.45462).abs() < 1e-4, "{}", t.lift_slope());
        assert!((c_h_alpha + 0.49942).abs() < 1e-4, "C_hα {c_h_alpha}");
        assert!((c_h_beta + 0.92293).abs() < 1e-4, "C_hβ {c_h_beta}");
    }

    #[test]
    fn high_frequency_damping_is_the_wake_s_alone() {
        // As k → ∞ (C → ½) the power the section gives the fluid per cycle is πU|wᵀq̇|²
        // (w = `rate`): the symmetric part of the whole damping, non-circulatory plus
        // ½·2π r wᵀ, is πwwᵀ. It ties the flap's non-circulatory damping terms (T₁, T₄,
        // T₈, T₉, T₁₁) to the circulatory weights (T₁₁, T₁₂): a sign or factor slip in
        // any of them breaks it.
        for (c, a) in [(0.6, -0.4), (0.6, -0.2), (0.4, 0.1), (0.7, -0.6), (-0.3, 0.5), (0.9, 0.2)] {
            let l = FlapFunctions::new(c, a).loads();
            for r in 0..3 {
                for col in 0..3 {
                    let whole = |i: usize, j: usize| l.damping[i][j] + PI * l.rows[i] * l.rate[j];
                    let symmetric = 0.5 * (whole(r, col) + whole(col, r));
                    let wake = PI * l.rate[r] * l.rate[col];
                    assert!((symmetric - wake).abs() < 1e-14, "c {c} a {a}: [{r}][{col}] {symmetric} vs {wake}");
                }
            }
        }
    }
}
