//! A discrete gust's time histories from the exact frequency response (docs/method.md
//! §3.12).
//!
//! The wing is linear and, below its flutter speed, stable, so every output is the
//! convolution of the gust's history at the reference point x₀ (the root's leading edge)
//! with the output's impulse response, whose transform is the full-order response
//! H(ω) of [`crate::aeroelastic::response`]. On a grid of N = 2^m samples Δt apart,
//!
//!   y_n = (1/N) Σ_k H(ω_k) W_k e^{2πi kn/N},   W_k = Σ_n w_n e^{−2πi kn/N},
//!
//! with H at the grid's frequencies ω_k = 2πk/(NΔt) (k ≤ N/2, the rest by symmetry, as y
//! is real): the convolution of the sampled gust with the sampled impulse response, exact
//! but for the grid. Δt is at least the discrete-time wake's step δ/U, the finest time
//! the aerodynamic model resolves (its response above k δ = π is an alias). The record is periodic, so it is made long enough for the response
//! to the gust to die out before it wraps: the gust's own length, then the time the
//! least-damped root takes to fall to 10⁻⁴ of its size (9.2/σ), or, with the structure
//! held, the time the gust takes to cross the wing and its wake twice.
//!
//! - **1-cos**: w_g(t) = (W/2)(1 − cos(πUt/H)) for 0 ≤ Ut ≤ 2H (H the gradient
//!   distance, the gust's half length, in b), zero after;
//! - **step**: w_g rises as (W/2)(1 − cos(πUt/H)) over 0 ≤ Ut ≤ H and stays at W (a
//!   sharp-edged gust as H → 0). The record's input is the step for its first half and
//!   zero after, so its first half is the step response when the second half covers the
//!   settling; the history reported is that first half. The edge has a length: a
//!   discontinuity on a grid rings (Gibbs) whatever the grid, and the discrete wake
//!   resolves nothing shorter than its row δ, so H ≥ 2δ is asked of either profile.
//!
//! Contract: [`gust_response`] takes a checked [`GustSpec`], U > 0, the least-damped
//! root's decay rate σ > 0 (or `None` for a held structure) and the wake's length in b;
//! it returns every output's history and its peaks, or an error of `length` (or
//! `speed`) when the record would need more than [`MAX_SAMPLES`] samples.

use faer::c64;
use serde::{Deserialize, Serialize};

use crate::aeroelastic::response::{ResponseInput, ResponseModel};
use crate::error::{short, Error, Result};

/// The most samples a record may have (2^15: the frequency response at 16 385
/// frequencies, about a second natively).
pub const MAX_SAMPLES: usize = 1 << 15;

/// The gust's shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum GustProfile {
    /// (W/2)(1 − cos(πUt/H)) over 0 ≤ Ut ≤ 2H.
    #[serde(rename = "1-cos")]
    OneMinusCosine,
    /// W from t = 0.
    #[serde(rename = "step")]
    Step,
}

/// A discrete gust.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GustSpec {
    /// Its shape.
    pub profile: GustProfile,
    /// H, the gradient distance (half the 1-cos gust's length; the step's rise), in b.
    pub length: f64,
    /// W, the gust's peak velocity, in bω_θ (up).
    pub amplitude: f64,
    /// The structure held: the loads of the gust on the rigid wing alone.
    pub held: bool,
}

impl Default for GustSpec {
    fn default() -> Self {
        GustSpec { profile: GustProfile::OneMinusCosine, length: 12.5, amplitude: 1.0, held: false }
    }
}

impl GustSpec {
    /// Every field's error: a length outside [0.1, 10⁴] b, an amplitude not finite or
    /// outside [−100, 100] bω_θ.
    pub fn check(&self) -> std::result::Result<(), Vec<Error>> {
        let mut errors = Vec::new();
        if !(self.length.is_finite() && (0.1..=1e4).contains(&self.length)) {
            errors.push(Error::invalid("length", short(self.length), "a gradient distance H in [0.1, 10000] b"));
        }
        if !(self.amplitude.is_finite() && self.amplitude.abs() <= 100.0) {
            errors.push(Error::invalid("amplitude", short(self.amplitude), "a gust velocity in [−100, 100] bω_θ"));
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }

    /// w_g at the reference point at time t (U the speed).
    pub fn at(&self, t: f64, u: f64) -> f64 {
        match self.profile {
            GustProfile::OneMinusCosine => {
                let s = u * t;
                if (0.0..=2.0 * self.length).contains(&s) {
                    0.5 * self.amplitude * (1.0 - (std::f64::consts::PI * s / self.length).cos())
                } else {
                    0.0
                }
            }
            GustProfile::Step => {
                let s = u * t;
                if s < 0.0 {
                    0.0
                } else if s < self.length {
                    0.5 * self.amplitude * (1.0 - (std::f64::consts::PI * s / self.length).cos())
                } else {
                    self.amplitude
                }
            }
        }
    }
}

/// One output's history.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GustChannel {
    /// Its name and unit (ResponseModel::outputs).
    pub name: String,
    /// Its unit.
    pub unit: String,
    /// With an SI reference: its SI unit and the factor to it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub si: Option<crate::aeroelastic::response::SiScale>,
    /// Its value at each time.
    pub values: Vec<f64>,
}

/// An output's extremes over the record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Peak {
    /// The output.
    pub name: String,
    /// The largest value and its time.
    pub max: f64,
    /// When.
    pub max_time: f64,
    /// The smallest value.
    pub min: f64,
    /// When.
    pub min_time: f64,
}

/// A gust's time histories.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GustResponse {
    /// U/(bω_θ).
    pub speed: f64,
    /// The gust.
    pub gust: GustSpec,
    /// The times, in 1/ω_θ, from the gust's front at the reference point.
    pub time: Vec<f64>,
    /// w_g at the reference point, bω_θ.
    pub gust_velocity: Vec<f64>,
    /// Every output's history.
    pub outputs: Vec<GustChannel>,
    /// Every output's extremes.
    pub peaks: Vec<Peak>,
    /// With an SI reference: the time scale 1/ω_θ in s and the speed scale bω_θ in m/s
    /// (the outputs' own factors are in theirs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub si: Option<[f64; 2]>,
}

impl GustResponse {
    /// The same with the SI scales of the reference `r`.
    pub fn with_si(
        mut self,
        outputs: &[crate::aeroelastic::response::Output],
        r: &crate::structure::air::SiReference,
    ) -> Self {
        for (c, o) in self.outputs.iter_mut().zip(outputs) {
            let (unit, factor) = o.unit.si(r);
            c.si = Some(crate::aeroelastic::response::SiScale { unit: unit.to_string(), factor });
        }
        self.si = Some([1.0 / r.omega_theta, r.speed_scale()]);
        self
    }
}

/// The time histories of `spec` at speed `u` (module docs and contract); `decay` the
/// least-damped root's rate σ = −Re λ (`None` with the structure held), `wake` the
/// wake's length in b.
pub fn gust_response(
    responses: &ResponseModel,
    spec: &GustSpec,
    u: f64,
    decay: Option<f64>,
    wake: f64,
) -> Result<GustResponse> {
    let delta = responses.time_step(u) * u;
    if spec.length < 2.0 * delta {
        return Err(Error::invalid(
            "length",
            short(spec.length),
            format!(
                "a gradient distance of at least 2δ = {} b: the wake's rows resolve no sharper gust (more wake rows do)",
                short(2.0 * delta)
            ),
        ));
    }
    let crossing = (2.0 * (2.0 + wake)) / u; // the gust across the wing and its wake, twice
    let settle = match (spec.held, decay) {
        (true, _) => crossing,
        (false, Some(sigma)) if sigma > 0.0 => (9.2 / sigma).max(crossing),
        (false, _) => {
            return Err(Error::invalid(
                "speed",
                short(u),
                "a speed below the flutter speed: the wing must be stable for a gust's response to end",
            ))
        }
    };
    let gust_time = match spec.profile {
        GustProfile::OneMinusCosine => 2.0 * spec.length / u,
        GustProfile::Step => settle,
    };
    // The step: the input's half then as long again; the 1-cos: the gust, then the settling.
    let record = gust_time + settle;
    // Δt: 40 samples over the gust (8 over a step's rise) and 10 over the period of the highest mode (the
    // highest frequency the response carries), but not below the wake's own time step
    // δ/U: the discrete-time wake's response above its Nyquist frequency is an alias.
    let top = responses.highest_frequency();
    let rise = match spec.profile {
        GustProfile::OneMinusCosine => gust_time / 40.0,
        GustProfile::Step => spec.length / (8.0 * u),
    };
    let dt = rise.min(2.0 * std::f64::consts::PI / (10.0 * top)).max(responses.time_step(u));
    let needed = (record / dt).ceil() as usize;
    if needed > MAX_SAMPLES {
        let what = match spec.profile {
            GustProfile::OneMinusCosine => "length",
            GustProfile::Step => "speed",
        };
        let value = if what == "length" { short(spec.length) } else { short(u) };
        return Err(Error::invalid(
            what,
            value,
            format!(
                "a record of at most {MAX_SAMPLES} samples: this gust needs {needed} ({} ω_θ⁻¹ at Δt = {}); \
                 a shorter gust, or a speed with a faster-decaying response",
                short(record),
                short(dt)
            ),
        ));
    }
    let n = needed.max(2).next_power_of_two();
    let dt = record / n as f64; // the grid fills the record exactly
    let mut w: Vec<c64> = (0..n)
        .map(|i| {
            let t = i as f64 * dt;
            // The step's record ends at half its length (module docs).
            let v = if spec.profile == GustProfile::Step && t >= gust_time { 0.0 } else { spec.at(t, u) };
            c64::new(v, 0.0)
        })
        .collect();
    crate::linalg::fft::fft(&mut w, false);
    let outputs = responses.outputs();
    let mut spectra = vec![vec![c64::new(0.0, 0.0); n]; outputs.len()];
    for m in 0..=n / 2 {
        let omega = 2.0 * std::f64::consts::PI * m as f64 / (n as f64 * dt);
        let h = responses.at(ResponseInput::Gust, u, omega / u, spec.held);
        for (o, spectrum) in spectra.iter_mut().enumerate() {
            let v = h[o] * w[m];
            spectrum[m] = v;
            if m > 0 && m < n - m {
                spectrum[n - m] = v.conj();
            }
        }
    }
    let shown = match spec.profile {
        GustProfile::OneMinusCosine => n,
        GustProfile::Step => n / 2,
    };
    let time: Vec<f64> = (0..shown).map(|i| i as f64 * dt).collect();
    let gust_velocity = time.iter().map(|&t| spec.at(t, u)).collect();
    let mut channels = Vec::new();
    let mut peaks = Vec::new();
    for (o, mut spectrum) in spectra.into_iter().enumerate() {
        crate::linalg::fft::fft(&mut spectrum, true);
        let values: Vec<f64> = spectrum[..shown].iter().map(|v| v.re / n as f64).collect();
        let (imax, imin) = (0..shown).fold((0, 0), |(a, b), i| {
            (if values[i] > values[a] { i } else { a }, if values[i] < values[b] { i } else { b })
        });
        peaks.push(Peak {
            name: outputs[o].name.to_string(),
            max: values[imax],
            max_time: time[imax],
            min: values[imin],
            min_time: time[imin],
        });
        channels.push(GustChannel {
            name: outputs[o].name.to_string(),
            unit: outputs[o].unit.name().to_string(),
            si: None,
            values,
        });
    }
    Ok(GustResponse { speed: u, gust: spec.clone(), time, gust_velocity, outputs: channels, peaks, si: None })
}
