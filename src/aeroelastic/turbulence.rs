//! Continuous turbulence: the von Kármán and Dryden spectra of the vertical gust, and the
//! spectra, RMS values and zero crossings of every output from the exact frequency
//! response (docs/method.md §3.12).
//!
//! With the gust's one-sided spectrum Φ_w(Ω) in the spatial frequency Ω = ω/U (per b),
//! normalised so that ∫₀^∞ Φ_w dΩ = σ_w²,
//!
//!   von Kármán: Φ_w = σ_w² (L/π) [1 + (8/3)(1.339 LΩ)²] / [1 + (1.339 LΩ)²]^{11/6},
//!   Dryden:     Φ_w = σ_w² (L/π) [1 + 3(LΩ)²] / [1 + (LΩ)²]²,
//!
//! an output's spectrum is Φ_y = |H|² Φ_w, its RMS σ_y = (∫ Φ_y dΩ)^{1/2} (Ā = σ_y/σ_w)
//! and its rate of zero crossings N₀ = (1/2π)(∫ ω² Φ_y dΩ / ∫ Φ_y dΩ)^{1/2} (per 1/ω_θ),
//! by the trapezoidal rule on a grid of reduced frequencies k = Ω b, log-spaced from
//! min(10⁻⁴, 10⁻³/L) to the wake's Nyquist k δ = π (beyond which the model says nothing;
//! the spectrum's tail, ∝ Ω^{−5/3} and Ω^{−2}, is left out, and `covered` is the share of
//! σ_w² the grid holds).
//!
//! Contract: [`turbulence`] takes a checked [`TurbulenceSpec`] and U below the flutter
//! speed; the grid of [`POINTS`] frequencies resolves a root of damping ratio ζ with
//! about 2ζ/(ln(k_max/k_min)/POINTS) points across its half-power band.

use serde::{Deserialize, Serialize};

use crate::aeroelastic::response::{ResponseInput, ResponseModel};
use crate::error::{short, Error};

/// The frequencies of the integration grid.
pub const POINTS: usize = 3000;

/// The gust spectrum's form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Spectrum {
    /// von Kármán's.
    VonKarman,
    /// Dryden's.
    Dryden,
}

/// Continuous turbulence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TurbulenceSpec {
    /// The spectrum.
    pub spectrum: Spectrum,
    /// σ_w, the gust's RMS velocity, bω_θ.
    pub intensity: f64,
    /// L, the scale of turbulence, in b.
    pub scale: f64,
}

impl Default for TurbulenceSpec {
    fn default() -> Self {
        TurbulenceSpec { spectrum: Spectrum::VonKarman, intensity: 1.0, scale: 500.0 }
    }
}

impl TurbulenceSpec {
    /// Every field's error: σ_w finite in (0, 100] bω_θ, L in [1, 10⁶] b.
    pub fn check(&self) -> Result<(), Vec<Error>> {
        let mut errors = Vec::new();
        if !(self.intensity.is_finite() && self.intensity > 0.0 && self.intensity <= 100.0) {
            errors.push(Error::invalid("intensity", short(self.intensity), "an RMS gust velocity in (0, 100] bω_θ"));
        }
        if !(self.scale.is_finite() && (1.0..=1e6).contains(&self.scale)) {
            errors.push(Error::invalid("scale", short(self.scale), "a scale of turbulence in [1, 1e6] b"));
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }

    /// Φ_w(Ω), one-sided, per unit Ω (b⁻¹).
    pub fn density(&self, omega: f64) -> f64 {
        let (s2, l) = (self.intensity * self.intensity, self.scale);
        match self.spectrum {
            Spectrum::VonKarman => {
                let x = 1.339 * l * omega;
                s2 * l / std::f64::consts::PI * (1.0 + 8.0 / 3.0 * x * x) / (1.0 + x * x).powf(11.0 / 6.0)
            }
            Spectrum::Dryden => {
                let x = l * omega;
                s2 * l / std::f64::consts::PI * (1.0 + 3.0 * x * x) / (1.0 + x * x).powi(2)
            }
        }
    }
}

/// One output's statistics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TurbulenceChannel {
    /// The output's name.
    pub name: String,
    /// Its unit.
    pub unit: String,
    /// With an SI reference: its SI unit and the factor that takes σ_y to it (Φ_y takes
    /// its square; Ā per m/s is σ_y's factor over bω_θ).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub si: Option<crate::aeroelastic::response::SiScale>,
    /// σ_y.
    pub rms: f64,
    /// Ā = σ_y/σ_w, per bω_θ.
    pub a_bar: f64,
    /// N₀, zero crossings per unit time (ω_θ).
    pub crossings: f64,
    /// Φ_y at each k, per unit Ω.
    pub psd: Vec<f64>,
}

/// Turbulence statistics of every output.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TurbulenceResponse {
    /// U/(bω_θ).
    pub speed: f64,
    /// The turbulence.
    pub turbulence: TurbulenceSpec,
    /// Whether the structure was held.
    pub held: bool,
    /// The reduced frequencies k = Ωb of the grid.
    pub k: Vec<f64>,
    /// Φ_w at each k.
    pub gust_psd: Vec<f64>,
    /// ∫ Φ_w dΩ over the grid against σ_w²: the share the grid covers.
    pub covered: f64,
    /// Every output's statistics.
    pub outputs: Vec<TurbulenceChannel>,
    /// With an SI reference: the time scale 1/ω_θ in s and the speed scale bω_θ in m/s,
    /// as a gust's record has them (the outputs' own factors are in theirs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub si: Option<[f64; 2]>,
}

impl TurbulenceResponse {
    /// The same with the SI scales of the reference `r`.
    pub fn with_si(
        mut self,
        outputs: &[crate::aeroelastic::response::Output],
        r: &crate::structure::air::SiReference,
    ) -> Self {
        for (c, si) in self.outputs.iter_mut().zip(crate::aeroelastic::response::si_scales(outputs, r)) {
            c.si = Some(si);
        }
        self.si = Some(crate::aeroelastic::response::record_scales(r));
        self
    }
}

/// The statistics of `spec` at speed `u` (module docs): the responses of the flexible
/// wing (or, `held`, the rigid one's loads).
pub fn turbulence(responses: &ResponseModel, spec: &TurbulenceSpec, u: f64, held: bool) -> TurbulenceResponse {
    let k_max = std::f64::consts::PI / (responses.time_step(u) * u);
    let (a, b) = (1e-4f64.min(1e-3 / spec.scale).ln(), k_max.ln());
    let k: Vec<f64> = (0..POINTS).map(|i| (a + (b - a) * i as f64 / (POINTS - 1) as f64).exp()).collect();
    let gust: Vec<f64> = k.iter().map(|&x| spec.density(x)).collect();
    let values: Vec<Vec<faer::c64>> = k.iter().map(|&x| responses.at(ResponseInput::Gust, u, x, held)).collect();
    let trapezoid =
        |f: &dyn Fn(usize) -> f64| -> f64 { (1..k.len()).map(|i| 0.5 * (f(i) + f(i - 1)) * (k[i] - k[i - 1])).sum() };
    let covered = trapezoid(&|i| gust[i]) / (spec.intensity * spec.intensity);
    let outputs = responses
        .outputs()
        .iter()
        .enumerate()
        .map(|(o, out)| {
            let psd: Vec<f64> = (0..k.len()).map(|i| values[i][o].norm_sqr() * gust[i]).collect();
            let m0 = trapezoid(&|i| psd[i]);
            // ω = kU: the second moment in time frequency.
            let m2 = trapezoid(&|i| (k[i] * u).powi(2) * psd[i]);
            let rms = m0.sqrt();
            TurbulenceChannel {
                name: out.name.to_string(),
                unit: out.unit.name().to_string(),
                si: None,
                rms,
                a_bar: rms / spec.intensity,
                crossings: if m0 > 0.0 { (m2 / m0).sqrt() / (2.0 * std::f64::consts::PI) } else { 0.0 },
                psd,
            }
        })
        .collect();
    TurbulenceResponse { speed: u, turbulence: spec.clone(), held, k, gust_psd: gust, covered, outputs, si: None }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_spectra_hold_the_variance() {
        // ∫₀^∞ Φ_w dΩ = σ_w² (the forms' normalisation): on a log grid over 14 decades of
        // LΩ, 1 % (the von Kármán tail beyond LΩ = 10⁷ holds 2e-5 of it).
        for spectrum in [Spectrum::VonKarman, Spectrum::Dryden] {
            let spec = TurbulenceSpec { spectrum, intensity: 1.7, scale: 300.0 };
            let n = 20000;
            let k: Vec<f64> =
                (0..n).map(|i| 10f64.powf(-7.0 + 14.0 * i as f64 / (n - 1) as f64) / spec.scale).collect();
            let total: f64 =
                (1..n).map(|i| 0.5 * (spec.density(k[i]) + spec.density(k[i - 1])) * (k[i] - k[i - 1])).sum();
            let ratio = total / (spec.intensity * spec.intensity);
            assert!((ratio - 1.0).abs() < 0.01, "{spectrum:?}: ∫Φ = {ratio} σ²");
        }
    }

    #[test]
    fn a_simulated_record_has_the_spectrum_s_rms() {
        // Dryden turbulence made in the time domain, by its shaping filter
        // G(s) = σ √(L/U) (1 + √3 T s)/(1 + T s)², T = L/U, driven by white noise (δ(τ) its
        // autocorrelation, 1/2π its two-sided spectrum in ω: samples of variance 1/Δt held
        // over Δt), then passed through
        // the wing's exact response by FFT: each output's variance over 16 records of 2^15
        // samples against σ_y² from the spectrum's integral. The records' scatter gives the
        // standard error of their mean (about 1.5 % of σ_y²); bound three of them. The
        // first tenth of each response (the periodic convolution's wrap) is dropped.
        use crate::case::Case;
        use crate::model::Model;
        use faer::c64;
        let m = Model::build(&Case::new(crate::config::Config::default()).unwrap(), &mut |_| {}).unwrap();
        let responses = m.response_model();
        let (u, l, sigma) = (2.0, 20.0, 1.0);
        let spec = TurbulenceSpec { spectrum: Spectrum::Dryden, intensity: sigma, scale: l };
        let from_psd = turbulence(responses, &spec, u, false);
        let names = ["lift_coefficient", "root_bending_moment", "tip_deflection"];
        let outputs: Vec<usize> =
            names.iter().map(|n| responses.outputs().iter().position(|o| o.name == *n).unwrap()).collect();
        let (n, dt) = (1usize << 15, 0.1);
        let h: Vec<Vec<c64>> = (0..=n / 2)
            .map(|j| {
                responses.at(ResponseInput::Gust, u, 2.0 * std::f64::consts::PI * j as f64 / (n as f64 * dt) / u, false)
            })
            .collect();
        let t = l / u;
        let (a, gain) = (3f64.sqrt() * t, sigma * (l / u).sqrt());
        let records = 16;
        let mut variances = vec![Vec::new(); names.len()];
        let mut gust_variance = Vec::new();
        for r in 0..records {
            // Unit-variance white samples: uniform on [−½, ½) times √12.
            let noise = crate::seeded::uniform(n, 0x5eed + r as u64);
            let (mut x1, mut x2) = (0.0f64, 0.0f64);
            let f = |x1: f64, x2: f64, xi: f64| (x2, (xi - x1 - 2.0 * t * x2) / (t * t));
            let sub = 8;
            let hs = dt / sub as f64;
            // A settled filter: run it over ten time constants first.
            let warm = (10.0 * t / dt) as usize;
            let mut w = Vec::with_capacity(n);
            for i in 0..n + warm {
                let xi = noise[i % n] * 12f64.sqrt() / dt.sqrt();
                for _ in 0..sub {
                    let k1 = f(x1, x2, xi);
                    let k2 = f(x1 + 0.5 * hs * k1.0, x2 + 0.5 * hs * k1.1, xi);
                    let k3 = f(x1 + 0.5 * hs * k2.0, x2 + 0.5 * hs * k2.1, xi);
                    let k4 = f(x1 + hs * k3.0, x2 + hs * k3.1, xi);
                    x1 += hs / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                    x2 += hs / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
                }
                if i >= warm {
                    w.push(gain * (x1 + a * x2));
                }
            }
            gust_variance.push(w.iter().map(|v| v * v).sum::<f64>() / n as f64);
            let mut spectrum: Vec<c64> = w.iter().map(|&v| c64::new(v, 0.0)).collect();
            crate::linalg::fft::fft(&mut spectrum, false);
            for (slot, &o) in outputs.iter().enumerate() {
                let mut y = vec![c64::new(0.0, 0.0); n];
                for (j, hj) in h.iter().enumerate() {
                    y[j] = hj[o] * spectrum[j];
                    if j > 0 && j < n - j {
                        y[n - j] = y[j].conj();
                    }
                }
                crate::linalg::fft::fft(&mut y, true);
                let kept = &y[n / 10..];
                variances[slot].push(kept.iter().map(|v| (v.re / n as f64).powi(2)).sum::<f64>() / kept.len() as f64);
            }
        }
        let stats = |v: &[f64]| {
            let mean = v.iter().sum::<f64>() / v.len() as f64;
            let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64;
            (mean, (var / v.len() as f64).sqrt())
        };
        let (gv, gse) = stats(&gust_variance);
        assert!((gv - sigma * sigma).abs() < 3.0 * gse, "the simulated gust: σ² {gv} ± {gse}");
        for (slot, &o) in outputs.iter().enumerate() {
            let (mean, se) = stats(&variances[slot]);
            let expected = from_psd.outputs[o].rms.powi(2);
            assert!(se < 0.03 * mean, "{}: the records' standard error {se} of {mean}", names[slot]);
            assert!((mean - expected).abs() < 3.0 * se, "{}: σ_y² {mean} ± {se} against {expected}", names[slot]);
        }
    }
}
