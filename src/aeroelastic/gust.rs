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

use crate::aeroelastic::design_gust::DesignGust;
use crate::aeroelastic::response::{ResponseInput, ResponseModel};
use crate::error::{short, Error, Result};
use crate::structure::air::SiReference;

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
    /// A certification rule's gust (SI only): its velocity replaces `amplitude`, and
    /// CS-23's length `length` ([`crate::aeroelastic::design_gust`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub design: Option<DesignGust>,
    /// H in m (SI only): replaces `length`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// W as an equivalent airspeed in m/s (SI only): replaces `amplitude`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude_eas: Option<f64>,
}

impl Default for GustSpec {
    fn default() -> Self {
        GustSpec {
            profile: GustProfile::OneMinusCosine,
            length: 12.5,
            amplitude: 1.0,
            held: false,
            design: None,
            length_m: None,
            amplitude_eas: None,
        }
    }
}

impl GustSpec {
    /// Every field's error: a length outside [0.1, 10⁴] b, an amplitude not finite or
    /// outside [−100, 100] bω_θ, a rule's.
    pub fn check(&self) -> std::result::Result<(), Vec<Error>> {
        let errors = self.errors(true);
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }

    /// The fields' errors, the length's if `length`.
    fn errors(&self, length: bool) -> Vec<Error> {
        let mut errors = Vec::new();
        if length && !(self.length.is_finite() && (0.1..=1e4).contains(&self.length)) {
            errors.push(Error::invalid("length", short(self.length), "a gradient distance H in [0.1, 10000] b"));
        }
        if !(self.amplitude.is_finite() && self.amplitude.abs() <= 100.0) {
            errors.push(Error::invalid("amplitude", short(self.amplitude), "a gust velocity in [−100, 100] bω_θ"));
        }
        if let Some(h) = self.length_m.filter(|h| !(h.is_finite() && (0.01..=1e5).contains(h))) {
            errors.push(Error::invalid("length_m", short(h), "a gradient distance H in [0.01, 100000] m"));
        }
        if let Some(w) = self.amplitude_eas.filter(|w| !(w.is_finite() && w.abs() <= 100.0)) {
            errors.push(Error::invalid("amplitude_eas", short(w), "a gust velocity in [−100, 100] m/s EAS"));
        }
        if let Some(d) = &self.design {
            errors.extend(d.check());
        }
        errors
    }

    /// The gust in the model's units: its SI length and velocity converted, or a rule's
    /// velocity (and CS-23's length), from the wing's SI reference, mean chord c̄ (b) and
    /// lift slope a (per radian). An error naming the SI field without an SI structure
    /// (a rule's without an altitude).
    pub fn resolved(&self, wing: &WingScales) -> Result<GustSpec> {
        self.check_reference(wing.reference.as_ref())?;
        let Some(r) = wing.reference.as_ref().filter(|_| self.in_si()) else { return Ok(self.clone()) };
        let altitude = r.atmosphere.as_ref().map(|a| a.altitude);
        let b = r.semichord;
        let mut length = self.length_m.map_or(self.length, |h| h / b);
        let mut amplitude = self.amplitude_eas.map_or(self.amplitude, |w| r.from_eas(w));
        if let Some(d) = &self.design {
            length = d.prescribed_length(wing.mean_chord * b).map_or(length, |h| h / b);
            let v = d.velocity(length * b, altitude.unwrap_or(0.0), r.density, wing.mean_chord * b, wing.lift_slope)?;
            amplitude = v / r.speed_scale();
        }
        Ok(GustSpec { length, amplitude, length_m: None, amplitude_eas: None, ..self.clone() })
    }

    /// Whether the gust has a field in SI units (a rule, `length_m`, `amplitude_eas`).
    fn in_si(&self) -> bool {
        self.design.is_some() || self.length_m.is_some() || self.amplitude_eas.is_some()
    }

    /// The error of an SI field without an SI reference (a rule's without an altitude):
    /// what [`GustSpec::resolved`] refuses, checkable before a model is built.
    pub fn check_reference(&self, reference: Option<&SiReference>) -> Result<()> {
        let (field, value) = match (&self.design, self.length_m, self.amplitude_eas) {
            (Some(d), ..) => ("design", d.rule.name().to_string()),
            (None, Some(h), _) => ("length_m", short(h)),
            (None, None, Some(w)) => ("amplitude_eas", short(w)),
            (None, None, None) => return Ok(()),
        };
        match reference {
            Some(r) if self.design.is_none() || r.atmosphere.is_some() => Ok(()),
            _ => Err(Error::invalid(
                field,
                value,
                if self.design.is_some() {
                    "a structure in SI units at an altitude (--structure with --altitude; the page's SI form): the rules' gusts are in m/s EAS at an altitude"
                } else {
                    "a structure in SI units (--structure; the page's SI form)"
                },
            )),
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
    pub fn with_si(mut self, outputs: &[crate::aeroelastic::response::Output], r: &SiReference) -> Self {
        for (c, si) in self.outputs.iter_mut().zip(crate::aeroelastic::response::si_scales(outputs, r)) {
            c.si = Some(si);
        }
        self.si = Some(crate::aeroelastic::response::record_scales(r));
        self
    }
}

/// What a rule's gust needs of the wing: its SI reference (with the altitude's
/// atmosphere), its mean chord c̄ = S/s in b and its lift slope a per radian.
#[derive(Debug, Clone)]
pub struct WingScales {
    /// The SI reference, where the wing has one.
    pub reference: Option<SiReference>,
    /// c̄, b.
    pub mean_chord: f64,
    /// dC_L/dα, per radian.
    pub lift_slope: f64,
}

/// The sampled frequency response a record is built from: every output's H(ω_m) at the
/// grid's frequencies ω_m = 2πm/(NΔt), m ≤ N/2.
struct Grid {
    n: usize,
    dt: f64,
    /// h[m][o].
    h: Vec<Vec<c64>>,
}

/// The record a gust needs: (the gust's own time, the record's length, the longest
/// usable time step), module docs.
fn record_of(responses: &ResponseModel, spec: &GustSpec, u: f64, settle: f64) -> (f64, f64, f64) {
    let gust_time = match spec.profile {
        GustProfile::OneMinusCosine => 2.0 * spec.length / u,
        GustProfile::Step => settle,
    };
    // Δt: 40 samples over the gust (8 over a step's rise) and 10 over the period of the
    // highest mode (the highest frequency the response carries), but not below the
    // wake's own time step δ/U: the discrete-time wake's response above its Nyquist
    // frequency is an alias.
    let rise = match spec.profile {
        GustProfile::OneMinusCosine => gust_time / 40.0,
        GustProfile::Step => spec.length / (8.0 * u),
    };
    let top = responses.highest_frequency();
    let dt = rise.min(2.0 * std::f64::consts::PI / (10.0 * top)).max(responses.time_step(u));
    // The step: the input's half then as long again; the 1-cos: the gust, then the settling.
    (gust_time, gust_time + settle, dt)
}

/// The settling time (module docs), or an error of `speed` for an unstable wing.
fn settling(spec: &GustSpec, u: f64, decay: Option<f64>, wake: f64) -> Result<f64> {
    let crossing = (2.0 * (2.0 + wake)) / u; // the gust across the wing and its wake, twice
    match (spec.held, decay) {
        (true, _) => Ok(crossing),
        (false, Some(sigma)) if sigma > 0.0 => Ok((9.2 / sigma).max(crossing)),
        (false, _) => Err(Error::invalid(
            "speed",
            short(u),
            "a speed below the flutter speed: the wing must be stable for a gust's response to end",
        )),
    }
}

/// The error of a gust shorter than the wake's rows resolve.
fn check_length(responses: &ResponseModel, length: f64, u: f64) -> Result<()> {
    let delta = responses.time_step(u) * u;
    if length < 2.0 * delta {
        return Err(Error::invalid(
            "length",
            short(length),
            format!(
                "a gradient distance of at least 2δ = {} b: the wake's rows resolve no sharper gust (more wake rows do)",
                short(2.0 * delta)
            ),
        ));
    }
    Ok(())
}

impl Grid {
    /// The grid of a record of length `record` at steps of at most `dt`: an error of
    /// `field` (with `value`) beyond [`MAX_SAMPLES`], before any response is computed.
    fn new(
        responses: &ResponseModel,
        u: f64,
        held: bool,
        record: f64,
        dt: f64,
        field: &'static str,
        value: String,
    ) -> Result<Grid> {
        let needed = (record / dt).ceil() as usize;
        if needed > MAX_SAMPLES {
            return Err(Error::invalid(
                field,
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
        let h = (0..=n / 2)
            .map(|m| {
                let omega = 2.0 * std::f64::consts::PI * m as f64 / (n as f64 * dt);
                responses.at(ResponseInput::Gust, u, omega / u, held)
            })
            .collect();
        Ok(Grid { n, dt, h })
    }

    /// Every output's history of `spec` (its record ending at `gust_time` for a step)
    /// and the times shown: y = IFFT(H · FFT(w)).
    fn histories(&self, spec: &GustSpec, u: f64, gust_time: f64) -> (Vec<f64>, Vec<Vec<f64>>) {
        let (n, dt) = (self.n, self.dt);
        let mut w: Vec<c64> = (0..n)
            .map(|i| {
                let t = i as f64 * dt;
                // The step's record ends at half its length (module docs).
                let v = if spec.profile == GustProfile::Step && t >= gust_time { 0.0 } else { spec.at(t, u) };
                c64::new(v, 0.0)
            })
            .collect();
        crate::linalg::fft::fft(&mut w, false);
        let outputs = self.h.first().map_or(0, Vec::len);
        let shown = match spec.profile {
            GustProfile::OneMinusCosine => n,
            GustProfile::Step => n / 2,
        };
        let time: Vec<f64> = (0..shown).map(|i| i as f64 * dt).collect();
        let values = (0..outputs)
            .map(|o| {
                let mut spectrum = vec![c64::new(0.0, 0.0); n];
                for (m, h) in self.h.iter().enumerate() {
                    let v = h[o] * w[m];
                    spectrum[m] = v;
                    if m > 0 && m < n - m {
                        spectrum[n - m] = v.conj();
                    }
                }
                crate::linalg::fft::fft(&mut spectrum, true);
                spectrum[..shown].iter().map(|v| v.re / n as f64).collect()
            })
            .collect();
        (time, values)
    }
}

/// The extremes of `values` over `time`.
fn peak(name: &str, time: &[f64], values: &[f64]) -> Peak {
    let (imax, imin) = (0..values.len()).fold((0, 0), |(a, b), i| {
        (if values[i] > values[a] { i } else { a }, if values[i] < values[b] { i } else { b })
    });
    Peak { name: name.to_string(), max: values[imax], max_time: time[imax], min: values[imin], min_time: time[imin] }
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
    check_length(responses, spec.length, u)?;
    let settle = settling(spec, u, decay, wake)?;
    let (gust_time, record, dt) = record_of(responses, spec, u, settle);
    let (field, value) = match spec.profile {
        GustProfile::OneMinusCosine => ("length", short(spec.length)),
        GustProfile::Step => ("speed", short(u)),
    };
    let grid = Grid::new(responses, u, spec.held, record, dt, field, value)?;
    let (time, values) = grid.histories(spec, u, gust_time);
    let outputs = responses.outputs();
    let gust_velocity = time.iter().map(|&t| spec.at(t, u)).collect();
    let peaks = outputs.iter().zip(&values).map(|(o, v)| peak(o.name, &time, v)).collect();
    let channels = outputs
        .iter()
        .zip(values)
        .map(|(o, values)| GustChannel { name: o.name.to_string(), unit: o.unit.name().to_string(), si: None, values })
        .collect();
    Ok(GustResponse { speed: u, gust: spec.clone(), time, gust_velocity, outputs: channels, peaks, si: None })
}

/// The most gust lengths a tuned sweep computes.
pub const MAX_LENGTHS: usize = 200;

/// A sweep of a gust over its gradient distance H: the "tuned" gust is the H of the
/// largest peak of an output.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TunedSpec {
    /// The gust (its `length` is swept).
    pub gust: GustSpec,
    /// The shortest H, b; `None`: CS-25's 9 m with that rule, else 2.5 b or the
    /// shortest the wake resolves, 2δ, whichever is longer.
    pub length_min: Option<f64>,
    /// The longest H, b; `None`: CS-25's 107 m with that rule, else 100 b.
    pub length_max: Option<f64>,
    /// The number of lengths, evenly spaced.
    pub count: usize,
}

impl Default for TunedSpec {
    fn default() -> Self {
        TunedSpec { gust: GustSpec::default(), length_min: None, length_max: None, count: 12 }
    }
}

impl TunedSpec {
    /// Every field's error, the gust's and the sweep's (lengths in [0.1, 10⁴] b, the
    /// first not above the last, a count in [1, 200]).
    pub fn check(&self) -> std::result::Result<(), Vec<Error>> {
        let mut errors = self.gust.errors(false);
        let ok = |h: Option<f64>| h.is_none_or(|h| h.is_finite() && (0.1..=1e4).contains(&h));
        if !ok(self.length_min) {
            errors.push(Error::invalid(
                "length_min",
                short(self.length_min.unwrap_or(0.0)),
                "a gradient distance in [0.1, 10000] b",
            ));
        }
        if !ok(self.length_max) || matches!((self.length_min, self.length_max), (Some(a), Some(b)) if b < a) {
            errors.push(Error::invalid(
                "length_max",
                short(self.length_max.unwrap_or(0.0)),
                "a gradient distance in [length_min, 10000] b",
            ));
        }
        if !(1..=MAX_LENGTHS).contains(&self.count) {
            errors.push(Error::invalid("count", self.count, format!("a number of lengths in [1, {MAX_LENGTHS}]")));
        }
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }

    /// The lengths swept, b: evenly spaced over the range (module docs of
    /// [`crate::aeroelastic::design_gust`] for CS-25's), the reference's semichord `b` m;
    /// a default range starts at `shortest` (2δ) at the least.
    pub fn lengths(&self, semichord: Option<f64>, shortest: f64) -> Vec<f64> {
        let cs25 = self.gust.design.as_ref().is_some_and(|d| d.rule == crate::aeroelastic::design_gust::Rule::Cs25);
        let (lo, hi) = match (cs25, semichord) {
            (true, Some(b)) => (
                crate::aeroelastic::design_gust::CS25_LENGTHS.0 / b,
                crate::aeroelastic::design_gust::CS25_LENGTHS.1 / b,
            ),
            _ => (2.5f64.max(shortest), 100.0f64.max(shortest)),
        };
        let (lo, hi) = (self.length_min.unwrap_or(lo), self.length_max.unwrap_or(hi));
        if self.count == 1 {
            return vec![lo];
        }
        (0..self.count).map(|i| lo + (hi - lo) * i as f64 / (self.count - 1) as f64).collect()
    }
}

/// One output's peaks over the sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TunedChannel {
    /// The output.
    pub name: String,
    /// Its unit.
    pub unit: String,
    /// With an SI reference: its SI unit and the factor to it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub si: Option<crate::aeroelastic::response::SiScale>,
    /// The largest value at each length.
    pub max: Vec<f64>,
    /// The smallest.
    pub min: Vec<f64>,
    /// The length (b) of the largest |value|: the tuned gust's.
    pub critical_length: f64,
}

/// A tuned-gust sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TunedGust {
    /// U/(bω_θ).
    pub speed: f64,
    /// The gust (its length the first of the sweep's).
    pub gust: GustSpec,
    /// The gradient distances H, b.
    pub lengths: Vec<f64>,
    /// The gust's velocity W at each, bω_θ (a rule's varies with H).
    pub amplitudes: Vec<f64>,
    /// Every output's peaks.
    pub outputs: Vec<TunedChannel>,
    /// As [`GustResponse::si`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub si: Option<[f64; 2]>,
}

impl TunedGust {
    /// The same with the SI scales of the reference `r`.
    pub fn with_si(mut self, outputs: &[crate::aeroelastic::response::Output], r: &SiReference) -> Self {
        for (c, si) in self.outputs.iter_mut().zip(crate::aeroelastic::response::si_scales(outputs, r)) {
            c.si = Some(si);
        }
        self.si = Some(crate::aeroelastic::response::record_scales(r));
        self
    }
}

/// The peaks of every output over the gusts `gusts` (resolved, one per length) at speed
/// `u`: one frequency response on the grid of the longest record at the finest step,
/// then one transform per gust and output. An error of `length_max` where the grid
/// would exceed [`MAX_SAMPLES`].
pub fn tuned_gust(
    responses: &ResponseModel,
    gusts: &[GustSpec],
    u: f64,
    decay: Option<f64>,
    wake: f64,
) -> Result<TunedGust> {
    let first = gusts.first().ok_or_else(|| Error::invalid("count", 0, "at least one length"))?;
    for g in gusts {
        check_length(responses, g.length, u).map_err(|_| {
            Error::invalid(
                "length_min",
                short(g.length),
                format!("a gradient distance of at least 2δ = {} b", short(2.0 * responses.time_step(u) * u)),
            )
        })?;
    }
    let settle = settling(first, u, decay, wake)?;
    let records: Vec<(f64, f64, f64)> = gusts.iter().map(|g| record_of(responses, g, u, settle)).collect();
    let record = records.iter().map(|r| r.1).fold(0.0, f64::max);
    let dt = records.iter().map(|r| r.2).fold(f64::INFINITY, f64::min);
    let longest = gusts.iter().map(|g| g.length).fold(0.0, f64::max);
    let grid = Grid::new(responses, u, first.held, record, dt, "length_max", short(longest))?;
    let outputs = responses.outputs();
    let mut channels: Vec<TunedChannel> = outputs
        .iter()
        .map(|o| TunedChannel {
            name: o.name.to_string(),
            unit: o.unit.name().to_string(),
            si: None,
            max: Vec::new(),
            min: Vec::new(),
            critical_length: first.length,
        })
        .collect();
    for (g, r) in gusts.iter().zip(&records) {
        let (time, values) = grid.histories(g, u, r.0);
        for (c, v) in channels.iter_mut().zip(&values) {
            let p = peak(&c.name, &time, v);
            c.max.push(p.max);
            c.min.push(p.min);
        }
    }
    for c in &mut channels {
        let worst = (0..gusts.len())
            .max_by(|&i, &j| c.max[i].abs().max(c.min[i].abs()).total_cmp(&c.max[j].abs().max(c.min[j].abs())))
            .unwrap_or(0);
        c.critical_length = gusts[worst].length;
    }
    Ok(TunedGust {
        speed: u,
        gust: first.clone(),
        lengths: gusts.iter().map(|g| g.length).collect(),
        amplitudes: gusts.iter().map(|g| g.amplitude).collect(),
        outputs: channels,
        si: None,
    })
}
