//! Modified strip theory for the swept cantilever: an independent estimate of the sweep
//! trend of the flutter speed (docs/validation.md, "Planform"; docs/method.md §2.2).
//!
//! After Barmby, Cunningham & Garrick, "Study of effects of sweep on the flutter of
//! cantilever wings", NACA Report 1014 (1951): the wing is cut into strips normal to the
//! elastic axis, each a 2-D section in the flow component normal to the axis,
//! U_n = U cos Λ, with the normal semichord b_n = b cos Λ (b streamwise) and Theodorsen's
//! loads (Hodges & Pierce, *Introduction to Structural Dynamics and Aeroelasticity*,
//! Eq. 5.310, h down, L up, M nose-up about the elastic axis at b_n a):
//!
//!   L = πρb_n²(ḧ + U_n α̇ − b_n a α̈) + 2πρU_n b_n C(k_n) Q,
//!   M = πρb_n²(b_n a ḧ − U_n b_n(½ − a) α̇ − b_n²(⅛ + a²) α̈) + 2πρU_n b_n²(a + ½) C(k_n) Q,
//!   Q = ḣ + U sin Λ ∂h/∂s + U_n α + b_n(½ − a) α̇,   k_n = ω b_n/U_n = ω b/U,
//!
//! where U sin Λ ∂h/∂s is the spanwise flow over the bending slope: the incidence
//! −w′ tan Λ that a bent swept-back wing loses (the main effect of sweep in their
//! analysis). Their further spanwise-flow terms (in ∂α/∂s and in the apparent mass) and
//! any 3-D effect (the tip, the root triangle) are left out, so this is an estimate of
//! the trend, not of bemrom's numbers: the comparison divides each by its own unswept
//! value. The structure is bemrom's beam (the same modes), so only the aerodynamics
//! differs. Flutter by the k-method: for each k the eigenvalues Z = (1 + ig)/ω² of
//! Ω⁻²(I + A(k)), with A(k) the generalised aerodynamic matrix at ω = 1, U = b/k; the
//! flutter point is where a branch's g crosses zero upward as U = ωb/k grows (exact at
//! g = 0).

use faer::{c64, Mat};

use crate::error::{Error, Result};
use crate::reference::theodorsen::theodorsen;
use crate::structure::beam::StructuralModes;

/// The strip-theory flutter point: U_F/(bω_θ) and ω_F/ω_θ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripFlutter {
    /// Flutter speed U/(b ω_θ) (streamwise b).
    pub speed: f64,
    /// Flutter frequency ω/ω_θ.
    pub frequency: f64,
}

/// Gauss–Legendre 4-point rule on [0, 1].
const GAUSS4: [(f64, f64); 4] = [
    (0.069_431_844_202_973_71, 0.173_927_422_568_726_93),
    (0.330_009_478_207_571_9, 0.326_072_577_431_273_07),
    (0.669_990_521_792_428_1, 0.326_072_577_431_273_07),
    (0.930_568_155_797_026_3, 0.173_927_422_568_726_93),
];

/// The generalised aerodynamic matrix A(k) (n_q × n_q) of the beam's modes at ω = 1,
/// U = b/k, ρ = 1: the modal forces are ω² A q. `b` is the streamwise semichord, `a` the
/// elastic axis (fraction of the semichord aft of mid-chord).
pub fn aero_matrix(modes: &StructuralModes, k: f64, b: f64, a: f64) -> Mat<c64> {
    let beam = &modes.beam;
    let nq = modes.count();
    let (sin, cos) = beam.sweep.sin_cos();
    let u = b / k;
    let (un, bn) = (u * cos, b * cos);
    let c = theodorsen(k);
    let i = c64::new(0.0, 1.0);
    let pi = std::f64::consts::PI;
    let mut out = Mat::<c64>::zeros(nq, nq);
    for e in 0..beam.elements.count() {
        let h = beam.elements.length(e);
        for &(xi, wt) in &GAUSS4 {
            let s = beam.elements.station(e, xi);
            let shapes: Vec<_> = (0..nq).map(|m| modes.at(m, s)).collect();
            for (j, mj) in shapes.iter().enumerate() {
                // Mode j's motion at ω = 1: h = −w, α = θ.
                let hh = c64::new(-mj.w, 0.0);
                let alpha = c64::new(mj.theta, 0.0);
                let (hdd, ad, add) = (-hh, i * alpha, -alpha);
                let q = i * hh + c64::new(-u * sin * mj.slope, 0.0) + alpha * un + ad * (bn * (0.5 - a));
                let lift = (hdd + ad * un - add * (bn * a)) * (pi * bn * bn) + c * q * (2.0 * pi * un * bn);
                let moment = (hdd * (bn * a) - ad * (un * bn * (0.5 - a)) - add * (bn * bn * (0.125 + a * a)))
                    * (pi * bn * bn)
                    + c * q * (2.0 * pi * un * bn * bn * (a + 0.5));
                for (r, mi) in shapes.iter().enumerate() {
                    out[(r, j)] += (lift * mi.w + moment * mi.theta) * (wt * h);
                }
            }
        }
    }
    out
}

/// The flutter point of the beam's modes in modified strip theory (module doc), for the
/// streamwise semichord `b` and elastic axis `a`; the reduced frequency is swept from
/// 3 down to 0.02.
pub fn flutter(modes: &StructuralModes, b: f64, a: f64) -> Result<StripFlutter> {
    let nq = modes.count();
    let omega2: Vec<f64> = modes.frequencies.iter().map(|w| w * w).collect();
    // (ω, g) of every branch at k, the branches in the order of their ω.
    let roots = |k: f64| -> Result<Vec<(f64, f64)>> {
        let aero = aero_matrix(modes, k, b, a);
        let m = Mat::<c64>::from_fn(nq, nq, |r, j| {
            let id = if r == j { 1.0 } else { 0.0 };
            (aero[(r, j)] + c64::new(id, 0.0)) / omega2[r]
        });
        let ev = m.eigenvalues().map_err(|e| Error::Numerical { what: format!("strip theory: {e:?}") })?;
        let mut out: Vec<(f64, f64)> =
            ev.iter().filter(|z| z.re > 0.0).map(|z| (1.0 / z.re.sqrt(), z.im / z.re)).collect();
        out.sort_by(|x, y| y.0.total_cmp(&x.0));
        Ok(out)
    };
    let ks: Vec<f64> = (0..).map(|n| 3.0 * 0.98f64.powi(n)).take_while(|&k| k > 0.02).collect();
    let mut previous = roots(ks[0])?;
    let mut best: Option<StripFlutter> = None;
    for w in ks.windows(2) {
        let now = roots(w[1])?;
        // Match each branch to the nearest ω of the previous step.
        for &(om, g) in &now {
            let Some(&(om0, g0)) = previous.iter().min_by(|x, y| (x.0 - om).abs().total_cmp(&(y.0 - om).abs())) else {
                continue;
            };
            if g0 <= 0.0 && g > 0.0 {
                // Linear interpolation in k of g = 0 (the steps are 2 % apart).
                let t = g0 / (g0 - g);
                let k = w[0] + (w[1] - w[0]) * t;
                let omega = om0 + (om - om0) * t;
                let speed = omega * b / k;
                if best.is_none_or(|f| speed < f.speed) {
                    best = Some(StripFlutter { speed, frequency: omega });
                }
            }
        }
        previous = now;
    }
    best.ok_or_else(|| Error::Numerical { what: "strip theory: no flutter for k in [0.02, 3]".into() })
}
