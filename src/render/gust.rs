//! The figures of the responses to gusts (docs/method.md §3.12): a discrete gust's time
//! histories ([`gust_figure`]), the frequency response as a Bode plot ([`bode_figure`])
//! continuous turbulence's spectra ([`psd_figure`]) and the peaks of a tuned-gust sweep
//! ([`tuned_figure`]), for the CLI's `gust`, `frf`, `turbulence` and `gust --tuned`
//! `--svg` and the page's gust view.
//!
//! Each builder draws the outputs `selected` (indices into the result's `outputs`, as
//! [`select`] makes them from names; an index out of range is skipped) and reads a
//! result's SI scales where it has them (a wing in SI units): then the axes are in s,
//! m/s, N, N·m, m and Hz. Outputs of different units share the logarithmic axes of the
//! Bode plot and the spectra, each labelled in the legend; the time histories get a
//! graph each.

use super::figure::{clip_polyline, minus, text_width, Anchor, Figure, Primitive, Shape, Stroke, Text};
use super::graphs::{border, title_row, Frame};
use super::plot::{colour, data_range, nice_step, nice_ticks, tick_label, AXIS, GRID, INK, MUTED};
use crate::aeroelastic::gust::{GustResponse, TunedGust};
use crate::aeroelastic::response::{FrequencyResponse, SiScale};
use crate::aeroelastic::turbulence::{Spectrum, TurbulenceResponse};
use crate::error::{quoted, Error};

/// The outputs a figure draws when none are asked for: the lift, the root's bending
/// moment and torque and the tip's deflection.
pub const DEFAULT_OUTPUTS: [&str; 4] = ["lift_coefficient", "root_bending_moment", "root_torque", "tip_deflection"];

/// The indices in `available` (a result's output names) of the outputs `asked`, in the
/// order asked and once each; none asked: those of [`DEFAULT_OUTPUTS`] it has. An
/// unknown name is an error of `output` listing the names.
pub fn select(available: &[&str], asked: &[String]) -> Result<Vec<usize>, Error> {
    if asked.is_empty() {
        return Ok(DEFAULT_OUTPUTS.iter().filter_map(|d| available.iter().position(|a| a == d)).collect());
    }
    let mut out = Vec::new();
    for name in asked {
        match available.iter().position(|a| a == name) {
            Some(i) if !out.contains(&i) => out.push(i),
            Some(_) => {}
            None => {
                return Err(Error::invalid("output", quoted(name), format!("one of {}", available.join(", "))));
            }
        }
    }
    Ok(out)
}

/// An output's name as a figure shows it (markup: `C_L`).
pub fn output_label(name: &str) -> String {
    match name {
        "lift_coefficient" => "C_L".into(),
        "moment_coefficient" => "C_m".into(),
        "root_shear" => "root shear".into(),
        "root_bending_moment" => "root bending moment".into(),
        "root_torque" => "root torque".into(),
        "tip_deflection" => "tip deflection".into(),
        "tip_twist" => "tip twist".into(),
        "tip_acceleration" => "tip acceleration".into(),
        "flap_angle" => "flap angle".into(),
        "hinge_moment" => "hinge moment".into(),
        other => other.replace('_', " "),
    }
}

/// A unit as a figure shows it (markup): `rho*b^4*omega_theta^2` → `ρ·b⁴·ω_θ²`, `N*m` →
/// `N·m`, `m/s^2` → `m/s²`; a dimensionless `-` is empty.
pub fn unit_label(unit: &str) -> String {
    if unit == "-" || unit.is_empty() {
        return String::new();
    }
    let u = unit.replace("omega_theta", "ω_θ").replace("rho", "ρ").replace('*', "·");
    let u = u.replace("^2", "²").replace("^3", "³").replace("^4", "⁴").replace("^5", "⁵");
    // A response per unit input: "- per m/s" is "per m/s".
    u.strip_prefix("- ").map(str::to_string).unwrap_or(u)
}

/// `v` with four significant digits, a power of ten beyond 10⁻³ … 10⁵ (`1.234×10⁻⁵`).
pub fn number(v: f64) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    if v == 0.0 {
        return "0".into();
    }
    let e = v.abs().log10().floor() as i32;
    if (-3..5).contains(&e) {
        return minus(&format!("{:.*}", (3 - e).max(0) as usize, v));
    }
    let m = v / 10f64.powi(e);
    // 9.9996 rounds to 10.000: one power more.
    let (m, e) = if (m.abs() * 1000.0).round() >= 10000.0 { (m / 10.0, e + 1) } else { (m, e) };
    format!("{}×10{}", minus(&format!("{m:.3}")), superscript(e))
}

/// An integer in superscript digits (`−4` → `⁻⁴`).
fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let digits = n.unsigned_abs().to_string().chars().map(|c| DIGITS[c as usize - '0' as usize]).collect::<String>();
    if n < 0 {
        format!("⁻{digits}")
    } else {
        digits
    }
}

/// A decade's tick label: `0.01` … `1000` on an axis within them (`plain`), else `10⁻⁴`.
fn decade_label(n: i32, plain: bool) -> String {
    match n {
        -3..=-1 if plain => format!("{}", 10f64.powi(n)),
        0..=3 if plain => format!("{}", 10i64.pow(n as u32)),
        _ => format!("10{}", superscript(n)),
    }
}

/// A value's SI factor and unit where it has one, else 1 and the unit as given.
fn scale_of<'a>(si: Option<&'a SiScale>, unit: &'a str) -> (f64, &'a str) {
    match si {
        Some(s) => (s.factor, s.unit.as_str()),
        None => (1.0, unit),
    }
}

/// A linear axis whose values reach `largest` in size shown in units of 10^(3m) when they
/// are below 10⁻² or from 10⁴ (tick labels of a few digits): the power, 0 within.
fn engineering_power(largest: f64) -> i32 {
    if !(largest.is_finite() && largest > 0.0) || (1e-2..1e4).contains(&largest) {
        return 0;
    }
    3 * (largest.log10() / 3.0).floor() as i32
}

/// `label (unit)` with the power of ten the values are shown in (`root shear (×10³ N)`);
/// no brackets for a dimensionless value shown as it is.
fn axis_label(label: &str, unit: &str, power: i32) -> String {
    let unit = unit_label(unit);
    let scale = if power == 0 { String::new() } else { format!("×10{}", superscript(power)) };
    let inner = match (scale.is_empty(), unit.is_empty()) {
        (false, false) => format!("{scale} {unit}"),
        _ => format!("{scale}{unit}"),
    };
    match (label.is_empty(), inner.is_empty()) {
        (_, true) => label.to_string(),
        (true, false) => inner,
        (false, false) => format!("{label} ({inner})"),
    }
}

/// One axis of a graph: its data range (in decades when logarithmic).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
    /// A linear axis's tick step, when not the nice one its length allows.
    step: Option<f64>,
}

impl Axis {
    fn linear((lo, hi): (f64, f64)) -> Self {
        Axis { lo, hi, log: false, step: None }
    }

    /// The decades from below the smallest positive finite value to above the largest,
    /// at most `span` of them below the largest (a gain that falls to zero would squash
    /// the rest); `None` without a positive value.
    fn decades<'a>(values: impl IntoIterator<Item = &'a f64>, span: f64) -> Option<Self> {
        let (lo, hi) = values
            .into_iter()
            .filter(|v| v.is_finite() && **v > 0.0)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
        if !hi.is_finite() {
            return None;
        }
        let hi = (hi.log10() + 1e-9).ceil();
        let lo = (lo.log10() - 1e-9).floor().max(hi - span).min(hi - 1.0);
        Some(Axis { lo, hi, log: true, step: None })
    }

    /// A value on the frame's scale (log10 of it on a logarithmic axis; `None` for a
    /// value a logarithmic axis cannot show).
    fn at(&self, v: f64) -> Option<f64> {
        match (self.log, v.is_finite()) {
            (_, false) => None,
            (true, true) if v > 0.0 => Some(v.log10()),
            (true, true) => None,
            (false, true) => Some(v),
        }
    }
}

/// A graph: its frame (in the axes' own scales) and its axes.
struct Graph {
    frame: Frame,
    x: Axis,
    y: Axis,
}

impl Graph {
    fn new(left: f64, top: f64, width: f64, height: f64, x: Axis, y: Axis) -> Self {
        let y = with_two_ticks(y, height);
        let frame =
            Frame { left, top, width: width.max(10.0), height: height.max(10.0), x: (x.lo, x.hi), y: (y.lo, y.hi) };
        Graph { frame, x, y }
    }

    /// A point on screen, if both axes can show it.
    fn point(&self, x: f64, y: f64) -> Option<[f64; 2]> {
        Some([self.frame.sx(self.x.at(x)?), self.frame.sy(self.y.at(y)?)])
    }

    /// The curve through (xs, ys) as polylines cut at the frame, broken where a point
    /// cannot be shown or where `breaks(i)` says the curve jumps between i − 1 and i.
    fn curve(&self, fig: &mut Figure, xs: &[f64], ys: &[f64], stroke: &Stroke, breaks: &dyn Fn(usize) -> bool) {
        let mut runs: Vec<Vec<[f64; 2]>> = vec![Vec::new()];
        for (i, (x, y)) in xs.iter().zip(ys).enumerate() {
            match self.point(*x, *y) {
                Some(p) if !breaks(i) => runs.last_mut().expect("never empty").push(p),
                Some(p) => runs.push(vec![p]),
                None => runs.push(Vec::new()),
            }
        }
        for run in runs {
            for piece in clip_polyline(&run, self.frame.rect()) {
                fig.line(piece, stroke.clone());
            }
        }
    }

    /// The grid, the ticks and their labels, the axis labels (the x axis's only with
    /// `xlabel`) and the graph's title.
    fn axes(&self, fig: &mut Figure, xlabel: Option<&str>, ylabel: &str, title: &str) {
        let f = &self.frame;
        let (bottom, right) = (f.top + f.height, f.left + f.width);
        for (value, label, major) in ticks(&self.x, f.width, 55.0) {
            let x = f.sx(value).round() + 0.5;
            fig.line(vec![[x, f.top], [x, bottom]], Stroke::solid(GRID, 1.0).alpha(if major { 1.0 } else { 0.5 }));
            if major {
                fig.line(vec![[x, bottom], [x, bottom + 4.0]], Stroke::solid(AXIS, 1.0));
            }
            if let (Some(label), Some(_)) = (label, xlabel) {
                fig.text(Text::new(&label, x, bottom + 13.0, 11.0, Anchor::Middle, MUTED));
            }
        }
        for (value, label, major) in ticks(&self.y, f.height, 34.0) {
            let y = f.sy(value).round() + 0.5;
            fig.line(vec![[f.left, y], [right, y]], Stroke::solid(GRID, 1.0).alpha(if major { 1.0 } else { 0.5 }));
            if major {
                fig.line(vec![[f.left - 4.0, y], [f.left, y]], Stroke::solid(AXIS, 1.0));
            }
            if let Some(label) = label {
                fig.text(Text::new(&label, f.left - 6.0, y, 11.0, Anchor::End, MUTED));
            }
        }
        if let Some(xlabel) = xlabel {
            fig.text(Text::new(xlabel, f.left + 0.5 * f.width, bottom + 31.0, 12.5, Anchor::Middle, INK));
        }
        if !ylabel.is_empty() {
            let size = if text_width(&super::figure::spans(ylabel), 12.0, false) > f.height { 10.5 } else { 12.0 };
            fig.text(
                Text::new(ylabel, f.left - 50.0, f.top + 0.5 * f.height, size, Anchor::Middle, INK).rotated(-90.0),
            );
        }
        if !title.is_empty() {
            fig.text(Text::new(title, f.left, f.top - 11.0, 12.5, Anchor::Start, INK).bold());
        }
    }
}

/// A linear axis with its ends moved out to the tick step when the nice ticks of its
/// `length` would be fewer than two (a gust of 44.8 m/s on a graph 90 px high).
fn with_two_ticks(a: Axis, length: f64) -> Axis {
    let n = ((length / 34.0) as usize).clamp(2, 10);
    if a.log || a.step.is_some() || nice_ticks(a.lo, a.hi, n).len() >= 2 {
        return a;
    }
    let step = nice_step(a.lo, a.hi, n);
    Axis { lo: (a.lo / step).floor() * step, hi: (a.hi / step).ceil() * step, ..a }
}

/// The ticks of an axis `length` px long, at least `gap` px apart: (value on the frame's
/// scale, label or none, major). A logarithmic axis has its decades (every second or
/// more when they are crowded) and, where a decade is wide enough, lines at 2 … 9 of it
/// (labelled 2 and 5 on an axis of two decades or less).
fn ticks(a: &Axis, length: f64, gap: f64) -> Vec<(f64, Option<String>, bool)> {
    if let (false, Some(step)) = (a.log, a.step) {
        let first = (a.lo / step).ceil() as i64;
        let last = (a.hi / step + 1e-9).floor() as i64;
        return (first..=last).map(|k| k as f64 * step).map(|t| (t, Some(minus(&tick_label(t, step))), true)).collect();
    }
    if !a.log {
        let n = ((length / gap) as usize).clamp(2, 10);
        let step = nice_step(a.lo, a.hi, n);
        return nice_ticks(a.lo, a.hi, n).into_iter().map(|t| (t, Some(minus(&tick_label(t, step))), true)).collect();
    }
    let decades = (a.hi - a.lo).max(1e-9);
    let per = length / decades;
    let every = (gap / per).ceil().max(1.0) as i32;
    let mut out = Vec::new();
    let (first, last) = (a.lo.ceil() as i32, a.hi.floor() as i32);
    // One style of label on an axis: decimals within 0.001 … 1000, else powers.
    let plain = first >= -3 && last <= 3;
    for n in first..=last {
        let label = (n.rem_euclid(every) == 0).then(|| minus(&decade_label(n, plain)));
        out.push((n as f64, label, true));
    }
    if per >= 60.0 {
        for n in (a.lo.floor() as i32)..=last {
            for m in 2..=9 {
                let v = n as f64 + (m as f64).log10();
                if v > a.lo && v < a.hi {
                    let label = (decades <= 2.0 && (m == 2 || m == 5))
                        .then(|| minus(&format!("{}", m as f64 * 10f64.powi(n))).trim_end_matches(".0").to_string());
                    out.push((v, label, false));
                }
            }
        }
    }
    out
}

/// The margins of every graph: left (tick labels and the rotated label), right, and below
/// the last (tick labels and the x label).
const LEFT: f64 = 78.0;
const RIGHT: f64 = 18.0;
const BOTTOM: f64 = 44.0;
/// A graph's title row above it.
const HEADING: f64 = 24.0;

/// A legend in rows across the sheet from `top`, each entry a line sample and a text:
/// returns its height.
fn legend(fig: &mut Figure, entries: &[(Stroke, String)], top: f64) -> f64 {
    let (left, width) = (LEFT, fig.width - LEFT - RIGHT);
    let row = 19.0;
    let (mut x, mut y) = (left, top + 0.5 * row);
    for (stroke, text) in entries {
        let w = 30.0 + text_width(&super::figure::spans(text), 12.0, false) + 20.0;
        if x + w > left + width && x > left {
            x = left;
            y += row;
        }
        fig.line(vec![[x, y], [x + 24.0, y]], stroke.clone());
        fig.text(Text::new(text, x + 30.0, y, 12.0, Anchor::Start, INK));
        x += w;
    }
    if entries.is_empty() {
        0.0
    } else {
        y + 0.5 * row - top + 4.0
    }
}

/// The stroke of the `n`-th selected output.
fn pen(n: usize) -> Stroke {
    Stroke::solid(colour(n), 1.8)
}

/// The time histories of a discrete gust: the gust's velocity at the root's leading edge
/// on top, then a graph a selected output with its extremes marked (circles) and given
/// in its title; time in 1/ω_θ, or in s for a wing in SI units.
pub fn gust_figure(r: &GustResponse, selected: &[usize], width: f64, height: f64, title: Option<&str>) -> Figure {
    let mut fig = Figure::new(width, height);
    let top = title_row(&mut fig, title);
    let chosen: Vec<usize> = selected.iter().copied().filter(|&i| i < r.outputs.len()).collect();
    if r.time.len() < 2 {
        fig.text(Text::new("no history to draw", 0.5 * width, 0.5 * height, 13.0, Anchor::Middle, "#666"));
        return fig;
    }
    let [seconds, speed] = r.si.unwrap_or([1.0, 1.0]);
    let si = r.si.is_some();
    let time: Vec<f64> = r.time.iter().map(|t| t * seconds).collect();
    let x = Axis::linear((time[0], settled(r, &chosen) * seconds));
    let xlabel = if si {
        "time t (s), from the gust's front at the root's leading edge"
    } else {
        "time t ω_θ, from the gust's front at the root's leading edge"
    };
    let tlabel = |t: f64| if si { format!("{} s", number(t * seconds)) } else { number(t) };
    // The gust's graph is 0.6 of an output's.
    let weights: Vec<f64> = std::iter::once(0.6).chain(chosen.iter().map(|_| 1.0)).collect();
    let total: f64 = weights.iter().sum();
    let rows = weights.len() as f64;
    let room = height - top - BOTTOM - rows * (HEADING + 8.0);
    let mut y = top + HEADING + 4.0;
    for (row, weight) in weights.iter().enumerate() {
        let h = (room * weight / total).max(20.0);
        let last = row + 1 == weights.len();
        let (values, factor, unit, name, peak) = if row == 0 {
            (&r.gust_velocity, speed, if si { "m/s" } else { "b*omega_theta" }, "gust velocity w_g".to_string(), None)
        } else {
            let c = &r.outputs[chosen[row - 1]];
            let (factor, unit) = scale_of(c.si.as_ref(), &c.unit);
            (&c.values, factor, unit, output_label(&c.name), r.peaks.iter().find(|p| p.name == c.name))
        };
        let largest = values.iter().fold(0.0f64, |m, v| m.max((v * factor).abs()));
        let power = engineering_power(largest);
        let shown = factor / 10f64.powi(power);
        let ys: Vec<f64> = values.iter().map(|v| v * shown).collect();
        let g = Graph::new(LEFT, y, width - LEFT - RIGHT, h, x, Axis::linear(data_range(ys.iter(), true, 0.08)));
        let heading = match peak {
            Some(p) => format!(
                "{name}: max {} at t = {}, min {} at t = {}",
                number(p.max * factor),
                tlabel(p.max_time),
                number(p.min * factor),
                tlabel(p.min_time)
            ),
            None => gust_heading(r),
        };
        // The name and unit up the side where they fit, else the unit (the title names it).
        let full = axis_label(&name, unit, power);
        let ylabel =
            if text_width(&super::figure::spans(&full), 12.0, false) <= h { full } else { axis_label("", unit, power) };
        g.axes(&mut fig, last.then_some(xlabel), &ylabel, &heading);
        fig.push(Primitive::BeginClip(g.frame.rect()));
        let zero = g.frame.sy(0.0);
        fig.line(
            vec![[g.frame.left, zero], [g.frame.left + g.frame.width, zero]],
            Stroke::solid("#000", 0.8).alpha(0.5),
        );
        let stroke = if row == 0 { Stroke::solid("#555", 1.8) } else { pen(row - 1) };
        g.curve(&mut fig, &time, &ys, &stroke, &|_| false);
        fig.push(Primitive::EndClip);
        if let Some(p) = peak {
            for (t, v) in [(p.max_time, p.max), (p.min_time, p.min)] {
                if let Some([px, py]) = g.point(t * seconds, v * shown) {
                    fig.push(Primitive::Marker { x: px, y: py, shape: Shape::Circle, size: 3.5 });
                }
            }
        }
        border(&mut fig, &g.frame);
        y += h + HEADING + 8.0;
    }
    fig
}

/// The time by which the gust and every output drawn have settled to within 1 % of their
/// largest excursion from their final values (and 10 % more; a step's outputs settle to
/// their static values, a 1-cos gust's to zero): the record runs on until the slowest
/// root has decayed to 10⁻⁴ (docs/method.md §3.12), far past what a reader needs.
fn settled(r: &GustResponse, chosen: &[usize]) -> f64 {
    let end = *r.time.last().unwrap_or(&1.0);
    // The final value: the last tenth's mean (a record's last samples may carry a
    // little of its periodic wrap).
    let last_away = |values: &[f64]| -> f64 {
        let tail = &values[values.len() - (values.len() / 10).max(1)..];
        let last = tail.iter().sum::<f64>() / tail.len() as f64;
        let most = values.iter().fold(0.0f64, |m, v| m.max((v - last).abs()));
        let head = &values[..values.len() - tail.len()];
        head.iter().rposition(|v| (v - last).abs() > 0.01 * most).map_or(0.0, |i| r.time[i])
    };
    let t = chosen
        .iter()
        .map(|&i| last_away(&r.outputs[i].values))
        .chain(std::iter::once(last_away(&r.gust_velocity)))
        .fold(0.0, f64::max);
    (1.1 * t).min(end).max(r.time[1])
}

/// The gust's graph's title: its profile, H, W and the speed (in m, m/s for a wing in SI
/// units: H b = H (bω_θ)(1/ω_θ)).
fn gust_heading(r: &GustResponse) -> String {
    let g = &r.gust;
    let profile = if g.profile == crate::aeroelastic::gust::GustProfile::Step { "step" } else { "1-cos" };
    let held = if g.held { ", structure held" } else { "" };
    match r.si {
        Some([seconds, speed]) => format!(
            "{profile} gust: H = {} m, W = {} m/s at U = {} m/s{held}",
            number(g.length * speed * seconds),
            number(g.amplitude * speed),
            number(r.speed * speed)
        ),
        None => format!(
            "{profile} gust: H = {} b, W = {} bω_θ at U = {} bω_θ{held}",
            crate::error::short(g.length),
            crate::error::short(g.amplitude),
            number(r.speed)
        ),
    }
}

/// The gain and the phase of a frequency response against the reduced frequency k
/// (both logarithmic but the phase), a curve a selected output and a legend with their
/// units per the input's (per m/s of gust for a wing in SI units); the phase is broken
/// where it wraps at ±180°.
pub fn bode_figure(r: &FrequencyResponse, selected: &[usize], width: f64, height: f64, title: Option<&str>) -> Figure {
    let mut fig = Figure::new(width, height);
    let top = title_row(&mut fig, title);
    let chosen: Vec<usize> = selected.iter().copied().filter(|&i| i < r.outputs.len()).collect();
    let gust = r.input == "gust";
    let per = |c: &crate::aeroelastic::response::ResponseChannel| -> (f64, String) {
        match &c.si {
            Some(s) => (s.factor, s.unit.clone()),
            None => (1.0, format!("{} per {}", c.unit, r.input_unit)),
        }
    };
    let entries: Vec<(Stroke, String)> = chosen
        .iter()
        .enumerate()
        .map(|(n, &i)| {
            let c = &r.outputs[i];
            (pen(n), format!("{} ({})", output_label(&c.name), unit_label(&per(c).1)))
        })
        .collect();
    let legend_h = legend(&mut fig, &entries, top + 2.0);
    let gains: Vec<Vec<f64>> = chosen
        .iter()
        .map(|&i| {
            let (factor, _) = per(&r.outputs[i]);
            r.outputs[i].gain.iter().map(|g| g * factor).collect()
        })
        .collect();
    let x = Axis::decades(r.k.iter(), 12.0);
    let Some(x) = x.filter(|_| !chosen.is_empty()) else {
        fig.text(Text::new("no response to draw", 0.5 * width, 0.5 * height, 13.0, Anchor::Middle, "#666"));
        return fig;
    };
    // k's own range, not its decades': the grid asked for is what is drawn.
    let (k0, k1) = r.k.iter().filter(|k| **k > 0.0).fold((f64::INFINITY, 0.0f64), |(a, b), k| (a.min(*k), b.max(*k)));
    let x = if k1 > k0 { Axis { lo: k0.log10(), hi: k1.log10(), ..x } } else { x };
    let room = height - top - legend_h - BOTTOM - 2.0 * (HEADING + 8.0);
    let (h_gain, h_phase) = ((0.6 * room).max(40.0), (0.4 * room).max(36.0));
    let y_gain =
        Axis::decades(gains.iter().flatten(), 8.0).unwrap_or(Axis { lo: -1.0, hi: 1.0, log: true, step: None });
    let input = if gust { "the gust" } else { "the flap's command" };
    let gain_title = format!("gain: output per unit of {input}{}", if r.held { " (structure held)" } else { "" });
    let g = Graph::new(LEFT, top + legend_h + HEADING + 4.0, width - LEFT - RIGHT, h_gain, x, y_gain);
    g.axes(&mut fig, None, "gain |y / input|", &gain_title);
    fig.push(Primitive::BeginClip(g.frame.rect()));
    for (n, gain) in gains.iter().enumerate() {
        g.curve(&mut fig, &r.k, gain, &pen(n), &|_| false);
    }
    fig.push(Primitive::EndClip);
    border(&mut fig, &g.frame);
    let p = Graph::new(
        LEFT,
        g.frame.top + g.frame.height + HEADING + 8.0,
        width - LEFT - RIGHT,
        h_phase,
        x,
        Axis { step: Some(90.0), ..Axis::linear((-180.0, 180.0)) },
    );
    p.axes(&mut fig, Some("reduced frequency k = ωb/U"), "phase (°)", "phase, degrees");
    fig.push(Primitive::BeginClip(p.frame.rect()));
    for (n, &i) in chosen.iter().enumerate() {
        let phase = &r.outputs[i].phase;
        let wraps = |j: usize| j > 0 && (phase[j] - phase[j - 1]).abs() > 180.0;
        p.curve(&mut fig, &r.k, phase, &pen(n), &wraps);
    }
    fig.push(Primitive::EndClip);
    border(&mut fig, &p.frame);
    fig
}

/// Continuous turbulence's spectra on logarithmic axes: the gust's Φ_w on top, then the
/// selected outputs' Φ_y = |H|² Φ_w with their RMS in the legend, against the reduced
/// frequency k = Ωb (per unit k), or for a wing in SI units against the frequency in Hz
/// (per Hz: Φ(f) = Φ(k) 2π/(U ω_θ) in Table 1's units, so that ∫ Φ df is still σ²).
pub fn psd_figure(r: &TurbulenceResponse, selected: &[usize], width: f64, height: f64, title: Option<&str>) -> Figure {
    let mut fig = Figure::new(width, height);
    let top = title_row(&mut fig, title);
    let chosen: Vec<usize> = selected.iter().copied().filter(|&i| i < r.outputs.len()).collect();
    let si = r.si;
    // k → Hz and the density per unit k → per Hz.
    let (to_x, per_x) = match si {
        Some([seconds, _]) => {
            let hz = r.speed / (std::f64::consts::TAU * seconds);
            (hz, 1.0 / hz)
        }
        None => (1.0, 1.0),
    };
    let xs: Vec<f64> = r.k.iter().map(|k| k * to_x).collect();
    let rms = |i: usize| -> (f64, String) {
        let c = &r.outputs[i];
        let (factor, unit) = scale_of(c.si.as_ref(), &c.unit);
        (c.rms * factor, unit_label(unit))
    };
    let entries: Vec<(Stroke, String)> = chosen
        .iter()
        .enumerate()
        .map(|(n, &i)| {
            let (v, unit) = rms(i);
            (
                pen(n),
                format!(
                    "{}: RMS {}{}{}",
                    output_label(&r.outputs[i].name),
                    number(v),
                    if unit.is_empty() { "" } else { " " },
                    unit
                ),
            )
        })
        .collect();
    let legend_h = legend(&mut fig, &entries, top + 2.0);
    let Some(x) = Axis::decades(xs.iter(), 14.0) else {
        fig.text(Text::new("no spectrum to draw", 0.5 * width, 0.5 * height, 13.0, Anchor::Middle, "#666"));
        return fig;
    };
    // From LΩ = 0.03, where Φ_w is flat (the grid starts lower, for the variance).
    let x0 = xs[0].max(0.03 / r.turbulence.scale * to_x);
    let x1 = *xs.last().unwrap_or(&xs[0]);
    let x = if x1 > x0 && x0 > 0.0 { Axis { lo: x0.log10(), hi: x1.log10(), ..x } } else { x };
    let room = height - top - legend_h - BOTTOM - 2.0 * (HEADING + 8.0);
    let (h_gust, h_out) = ((0.3 * room).max(36.0), (0.7 * room).max(40.0));
    let t = &r.turbulence;
    let [seconds, speed] = si.unwrap_or([1.0, 1.0]);
    let form = if t.spectrum == Spectrum::Dryden { "Dryden" } else { "von Kármán" };
    let gust_title = match si {
        Some(_) => format!(
            "gust Φ_w: {form}, σ_w = {} m/s, L = {} m; the grid holds {:.2} % of σ_w²",
            number(t.intensity * speed),
            number(t.scale * speed * seconds),
            100.0 * r.covered
        ),
        None => format!(
            "gust Φ_w: {form}, σ_w = {} bω_θ, L = {} b; the grid holds {:.2} % of σ_w²",
            crate::error::short(t.intensity),
            crate::error::short(t.scale),
            100.0 * r.covered
        ),
    };
    let gust_psd: Vec<f64> = r.gust_psd.iter().map(|v| v * speed * speed * per_x).collect();
    let gust_unit = if si.is_some() { "(m/s)²/Hz" } else { "(bω_θ)² per unit k" };
    let y_gust = Axis::decades(gust_psd.iter(), 10.0).unwrap_or(Axis { lo: -1.0, hi: 1.0, log: true, step: None });
    let g = Graph::new(LEFT, top + legend_h + HEADING + 4.0, width - LEFT - RIGHT, h_gust, x, y_gust);
    g.axes(&mut fig, None, &format!("Φ_w, {gust_unit}"), &gust_title);
    fig.push(Primitive::BeginClip(g.frame.rect()));
    g.curve(&mut fig, &xs, &gust_psd, &Stroke::solid("#555", 1.8), &|_| false);
    fig.push(Primitive::EndClip);
    border(&mut fig, &g.frame);
    let psds: Vec<Vec<f64>> = chosen
        .iter()
        .map(|&i| {
            let c = &r.outputs[i];
            let (factor, _) = scale_of(c.si.as_ref(), &c.unit);
            c.psd.iter().map(|v| v * factor * factor * per_x).collect()
        })
        .collect();
    let y = Axis::decades(psds.iter().flatten(), 10.0).unwrap_or(Axis { lo: -1.0, hi: 1.0, log: true, step: None });
    let o = Graph::new(LEFT, g.frame.top + g.frame.height + HEADING + 8.0, width - LEFT - RIGHT, h_out, x, y);
    let (xlabel, ylabel) = if si.is_some() {
        ("frequency f (Hz)", "Φ_y, (output unit)²/Hz")
    } else {
        ("reduced frequency k = Ωb = ωb/U", "Φ_y, (output unit)² per unit k")
    };
    let held = if r.held { ", structure held" } else { "" };
    let heading = match si {
        Some(_) => format!("outputs' spectra Φ_y = |H|² Φ_w at U = {} m/s{held}", number(r.speed * speed)),
        None => format!("outputs' spectra Φ_y = |H|² Φ_w at U = {} bω_θ{held}", number(r.speed)),
    };
    o.axes(&mut fig, Some(xlabel), ylabel, &heading);
    fig.push(Primitive::BeginClip(o.frame.rect()));
    for (n, psd) in psds.iter().enumerate() {
        o.curve(&mut fig, &xs, psd, &pen(n), &|_| false);
    }
    fig.push(Primitive::EndClip);
    border(&mut fig, &o.frame);
    fig
}

/// A tuned-gust sweep: each selected output's peaks, its largest value (solid) and the
/// size of its smallest (dashed), against the gradient distance H, the critical H (the
/// largest |value|'s) marked and given in the graph's title; above them the gust's
/// velocity against H when a rule makes it vary. H in b (m), W in bω_θ (m/s) for a wing
/// in SI units.
pub fn tuned_figure(r: &TunedGust, selected: &[usize], width: f64, height: f64, title: Option<&str>) -> Figure {
    let mut fig = Figure::new(width, height);
    let top = title_row(&mut fig, title);
    let chosen: Vec<usize> = selected.iter().copied().filter(|&i| i < r.outputs.len()).collect();
    if r.lengths.is_empty() {
        fig.text(Text::new("no sweep to draw", 0.5 * width, 0.5 * height, 13.0, Anchor::Middle, "#666"));
        return fig;
    }
    let [seconds, speed] = r.si.unwrap_or([1.0, 1.0]);
    let si = r.si.is_some();
    let metres = speed * seconds; // b in m: (bω_θ)(1/ω_θ)
    let hs: Vec<f64> = r.lengths.iter().map(|h| h * metres).collect();
    let x = Axis::linear(data_range(hs.iter(), false, 0.03));
    let (h_unit, w_unit) = if si { ("m", "m/s") } else { ("b", "bω_θ") };
    let xlabel = format!("gradient distance H ({h_unit})");
    let (w_lo, w_hi) = r.amplitudes.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), w| (a.min(*w), b.max(*w)));
    let varies = w_hi - w_lo > 1e-9 * w_hi.abs().max(1e-300);
    let entries = [
        (Stroke::solid(INK, 1.8), "largest value (max)".to_string()),
        (Stroke::solid(INK, 1.6).dashed(&[6.0, 4.0]), "size of the smallest, |min|".to_string()),
    ];
    let legend_h = legend(&mut fig, &entries, top + 2.0);
    let weights: Vec<f64> = varies.then_some(0.6).into_iter().chain(chosen.iter().map(|_| 1.0)).collect();
    let total: f64 = weights.iter().sum::<f64>().max(1.0);
    let room = height - top - legend_h - BOTTOM - weights.len() as f64 * (HEADING + 8.0);
    let mut y = top + legend_h + HEADING + 4.0;
    let held = if r.gust.held { ", structure held" } else { "" };
    let at_speed = if si {
        format!("U = {} m/s{held}", number(r.speed * speed))
    } else {
        format!("U = {} bω_θ{held}", number(r.speed))
    };
    let mut row = 0;
    if varies {
        let h = (room * 0.6 / total).max(20.0);
        let ws: Vec<f64> = r.amplitudes.iter().map(|w| w * speed).collect();
        let g = Graph::new(LEFT, y, width - LEFT - RIGHT, h, x, Axis::linear(data_range(ws.iter(), true, 0.08)));
        let last = chosen.is_empty();
        g.axes(&mut fig, last.then_some(xlabel.as_str()), w_unit, &format!("the rule's gust velocity W at {at_speed}"));
        fig.push(Primitive::BeginClip(g.frame.rect()));
        g.curve(&mut fig, &hs, &ws, &Stroke::solid("#555", 1.8), &|_| false);
        fig.push(Primitive::EndClip);
        border(&mut fig, &g.frame);
        y += h + HEADING + 8.0;
        row += 1;
    }
    for (n, &i) in chosen.iter().enumerate() {
        let c = &r.outputs[i];
        let last = row + 1 == weights.len();
        let h = (room / total).max(20.0);
        let (factor, unit) = scale_of(c.si.as_ref(), &c.unit);
        let max: Vec<f64> = c.max.iter().map(|v| v * factor).collect();
        let min: Vec<f64> = c.min.iter().map(|v| (v * factor).abs()).collect();
        let largest = max.iter().chain(&min).fold(0.0f64, |m, v| m.max(v.abs()));
        let power = engineering_power(largest);
        let shown = 10f64.powi(-power);
        let (max, min): (Vec<f64>, Vec<f64>) =
            (max.iter().map(|v| v * shown).collect(), min.iter().map(|v| v * shown).collect());
        let g = Graph::new(
            LEFT,
            y,
            width - LEFT - RIGHT,
            h,
            x,
            Axis::linear(data_range(max.iter().chain(&min), true, 0.08)),
        );
        let name = output_label(&c.name);
        // The critical H: the sweep's length nearest the core's (it is one of them).
        let k = (0..r.lengths.len())
            .min_by(|&a, &b| {
                (r.lengths[a] - c.critical_length).abs().total_cmp(&(r.lengths[b] - c.critical_length).abs())
            })
            .unwrap_or(0);
        let worst = if c.max[k].abs() >= c.min[k].abs() { c.max[k] } else { c.min[k] };
        let heading = format!(
            "{name}: tuned H = {} {h_unit}, {} {}{}",
            number(c.critical_length * metres),
            if worst >= 0.0 { "max" } else { "min" },
            number(worst * factor),
            if unit_label(unit).is_empty() { String::new() } else { format!(" {}", unit_label(unit)) },
        );
        let heading = if row == 0 { format!("{heading} ({at_speed})") } else { heading };
        let full = axis_label(&name, unit, power);
        let ylabel =
            if text_width(&super::figure::spans(&full), 12.0, false) <= h { full } else { axis_label("", unit, power) };
        g.axes(&mut fig, last.then_some(xlabel.as_str()), &ylabel, &heading);
        fig.push(Primitive::BeginClip(g.frame.rect()));
        let cx = g.frame.sx(hs[k]).round() + 0.5;
        fig.line(
            vec![[cx, g.frame.top], [cx, g.frame.top + g.frame.height]],
            Stroke::solid("#000", 1.0).dashed(&[3.0, 3.0]).alpha(0.5),
        );
        g.curve(&mut fig, &hs, &max, &pen(n), &|_| false);
        g.curve(&mut fig, &hs, &min, &pen(n).dashed(&[6.0, 4.0]), &|_| false);
        for (j, (a, b)) in max.iter().zip(&min).enumerate() {
            for v in [a, b] {
                if let Some([px, py]) = g.point(hs[j], *v) {
                    fig.push(Primitive::Rect {
                        rect: [px - 2.0, py - 2.0, 4.0, 4.0],
                        fill: Some(super::figure::Fill::solid(colour(n))),
                        stroke: None,
                    });
                }
            }
        }
        fig.push(Primitive::EndClip);
        if let Some([px, py]) = g.point(hs[k], worst.abs() * factor * shown) {
            fig.push(Primitive::Marker { x: px, y: py, shape: Shape::Circle, size: 4.5 });
        }
        border(&mut fig, &g.frame);
        y += h + HEADING + 8.0;
        row += 1;
    }
    fig
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aeroelastic::gust::{GustChannel, GustProfile, GustSpec, Peak, TunedChannel};
    use crate::aeroelastic::response::ResponseChannel;
    use crate::aeroelastic::turbulence::{TurbulenceChannel, TurbulenceSpec};

    const NAMES: [&str; 3] = ["lift_coefficient", "root_bending_moment", "tip_twist"];
    const UNITS: [&str; 3] = ["-", "rho*b^5*omega_theta^2", "rad"];

    /// A decaying oscillation after a 1-cos gust of H = 10 b at U = 2, each output its
    /// own size.
    fn gust() -> GustResponse {
        let spec = GustSpec { profile: GustProfile::OneMinusCosine, length: 10.0, ..GustSpec::default() };
        let time: Vec<f64> = (0..400).map(|i| 0.25 * i as f64).collect();
        let outputs: Vec<GustChannel> = (0..3)
            .map(|o| GustChannel {
                name: NAMES[o].into(),
                unit: UNITS[o].into(),
                si: None,
                values: time.iter().map(|t| 10f64.powi(o as i32) * (-0.05 * t).exp() * (0.7 * t).sin()).collect(),
            })
            .collect();
        let peaks = outputs
            .iter()
            .map(|c| {
                let (imax, imin) = (0..time.len()).fold((0, 0), |(a, b), i| {
                    (if c.values[i] > c.values[a] { i } else { a }, if c.values[i] < c.values[b] { i } else { b })
                });
                Peak {
                    name: c.name.clone(),
                    max: c.values[imax],
                    max_time: time[imax],
                    min: c.values[imin],
                    min_time: time[imin],
                }
            })
            .collect();
        let gust_velocity = time.iter().map(|t| spec.at(*t, 2.0)).collect();
        GustResponse { speed: 2.0, gust: spec, time, gust_velocity, outputs, peaks, si: None }
    }

    /// A lightly damped resonance at k = 0.3 over k = 0.001 … 3.
    fn frf() -> FrequencyResponse {
        let k: Vec<f64> = (0..120).map(|i| 10f64.powf(-3.0 + 3.5 * i as f64 / 119.0)).collect();
        let outputs = (0..3)
            .map(|o| {
                let z: Vec<faer::c64> = k
                    .iter()
                    .map(|&k| {
                        let s = faer::c64::new(0.0, k / 0.3);
                        faer::c64::new(10f64.powi(o as i32), 0.0) / (s * s + s * 0.1 + 1.0)
                    })
                    .collect();
                ResponseChannel {
                    name: NAMES[o].into(),
                    unit: UNITS[o].into(),
                    si: None,
                    re: z.iter().map(|v| v.re).collect(),
                    im: z.iter().map(|v| v.im).collect(),
                    gain: z.iter().map(|v| v.norm()).collect(),
                    phase: z.iter().map(|v| v.im.atan2(v.re).to_degrees()).collect(),
                }
            })
            .collect();
        FrequencyResponse {
            speed: 2.0,
            input: "gust".into(),
            input_unit: "b*omega_theta".into(),
            held: false,
            omega: k.iter().map(|k| 2.0 * k).collect(),
            k,
            outputs,
        }
    }

    fn turbulence() -> TurbulenceResponse {
        let spec = TurbulenceSpec { spectrum: Spectrum::VonKarman, intensity: 1.0, scale: 500.0 };
        let k: Vec<f64> = (0..300).map(|i| 10f64.powf(-5.7 + 6.2 * i as f64 / 299.0)).collect();
        let gust_psd: Vec<f64> = k.iter().map(|&x| spec.density(x)).collect();
        let outputs = (0..3)
            .map(|o| TurbulenceChannel {
                name: NAMES[o].into(),
                unit: UNITS[o].into(),
                si: None,
                rms: 2.0 * 10f64.powi(o as i32),
                a_bar: 2.0 * 10f64.powi(o as i32),
                crossings: 0.03,
                psd: gust_psd
                    .iter()
                    .zip(&k)
                    .map(|(g, k)| g * 100f64.powi(o as i32) / (1.0 + (k / 0.3).powi(4)))
                    .collect(),
            })
            .collect();
        TurbulenceResponse { speed: 2.0, turbulence: spec, held: false, k, gust_psd, covered: 0.996, outputs, si: None }
    }

    /// A sweep of H = 2 … 24 b whose bending peaks at H = 10 b and whose twist's
    /// smallest value is the larger in size; a rule's W growing with H.
    fn tuned() -> TunedGust {
        let lengths: Vec<f64> = (0..12).map(|i| 2.0 + 2.0 * i as f64).collect();
        let channel = |o: usize, max: Vec<f64>, min: Vec<f64>, critical: f64| TunedChannel {
            name: NAMES[o].into(),
            unit: UNITS[o].into(),
            si: None,
            max,
            min,
            critical_length: critical,
        };
        let bump = |h: f64| 100.0 * (-((h - 10.0) / 6.0).powi(2)).exp();
        let outputs = vec![
            channel(0, lengths.iter().map(|h| 1.0 + 0.01 * h).collect(), vec![-0.1; 12], 24.0),
            channel(
                1,
                lengths.iter().map(|&h| bump(h)).collect(),
                lengths.iter().map(|&h| -0.3 * bump(h)).collect(),
                10.0,
            ),
            channel(2, vec![0.1; 12], lengths.iter().map(|h| -0.01 * h).collect(), 24.0),
        ];
        TunedGust {
            speed: 2.0,
            gust: GustSpec::default(),
            amplitudes: lengths.iter().map(|h| 0.5 * (h / 24.0).powf(1.0 / 6.0)).collect(),
            lengths,
            outputs,
            si: None,
        }
    }

    fn inside(fig: &Figure) {
        for p in &fig.items {
            if let Some(b) = p.bounds() {
                assert!(
                    b[0] >= -0.5 && b[1] >= -0.5 && b[2] <= fig.width + 0.5 && b[3] <= fig.height + 0.5,
                    "outside the {}×{} sheet: {b:?} {p:?}",
                    fig.width,
                    fig.height
                );
            }
        }
    }

    fn texts(fig: &Figure) -> Vec<String> {
        fig.texts().map(|t| t.string()).collect()
    }

    #[test]
    fn outputs_are_selected_by_name_in_the_order_asked() {
        let names = ["lift_coefficient", "moment_coefficient", "root_bending_moment", "root_torque", "tip_deflection"];
        assert_eq!(select(&names, &[]).unwrap(), vec![0, 2, 3, 4]);
        let asked = ["tip_deflection", "lift_coefficient", "tip_deflection"].map(String::from);
        assert_eq!(select(&names, &asked).unwrap(), vec![4, 0]);
        let e = select(&names, &["flap_angle".to_string()]).unwrap_err();
        assert_eq!(e.parameter(), Some("output"));
        assert!(e.to_string().contains("root_torque"), "{e}");
    }

    #[test]
    fn numbers_and_units_read_as_printed() {
        assert_eq!(number(2.24015), "2.240");
        assert_eq!(number(-54.6258), "−54.63");
        assert_eq!(number(104.808), "104.8");
        assert_eq!(number(9432.0), "9432");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(-1.37392e-4), "−1.374×10⁻⁴");
        assert_eq!(number(9.99996e5), "1.000×10⁶");
        assert_eq!(unit_label("rho*b^4*omega_theta^2"), "ρ·b⁴·ω_θ²");
        assert_eq!(unit_label("N*m per m/s"), "N·m per m/s");
        assert_eq!(unit_label("- per m/s"), "per m/s");
        assert_eq!(unit_label("-"), "");
        assert_eq!(unit_label("m/s^2"), "m/s²");
        assert_eq!(axis_label("root shear", "N", 3), "root shear (×10³ N)");
        assert_eq!(axis_label("C_L", "-", 0), "C_L");
        assert_eq!(engineering_power(9432.0), 0);
        assert_eq!(engineering_power(2.5e5), 3);
        assert_eq!(engineering_power(3e-4), -6);
    }

    #[test]
    fn logarithmic_axes_label_their_decades_in_one_style() {
        let a = Axis::decades(&[0.002, 3.0], 12.0).unwrap();
        assert_eq!((a.lo, a.hi), (-3.0, 1.0));
        let labels: Vec<String> = ticks(&a, 800.0, 55.0).into_iter().filter_map(|t| t.1).collect();
        assert_eq!(labels, ["0.001", "0.01", "0.1", "1", "10"]);
        // Beyond 10³: powers throughout, every second decade when they are crowded.
        let b = Axis { lo: -6.0, hi: 6.0, log: true, step: None };
        let labels: Vec<String> = ticks(&b, 300.0, 34.0).into_iter().filter_map(|t| t.1).collect();
        assert_eq!(labels, ["10⁻⁶", "10⁻⁴", "10⁻²", "10⁰", "10²", "10⁴", "10⁶"]);
        // A gain that falls to zero: no more than the span asked below the largest.
        let c = Axis::decades(&[1e-30, 0.0, 250.0], 8.0).unwrap();
        assert_eq!((c.lo, c.hi), (-5.0, 3.0));
        assert!(Axis::decades(&[0.0, -1.0, f64::NAN], 8.0).is_none());
    }

    #[test]
    fn a_gust_s_histories_get_a_graph_each_with_their_extremes_marked() {
        let r = gust();
        let fig = gust_figure(&r, &[0, 1, 2], 1000.0, 760.0, Some("wing"));
        inside(&fig);
        let t = texts(&fig);
        assert!(t.iter().any(|s| s.starts_with("1-cos gust: H = 10 b, W = 1 bωθ at U = 2.000 bωθ")), "{t:?}");
        let p = &r.peaks[1];
        let heading = format!("root bending moment: max {} at t = {}", number(p.max), number(p.max_time));
        assert!(t.iter().any(|s| s.starts_with(&heading)), "{heading} in {t:?}");
        let markers = fig.items.iter().filter(|p| matches!(p, Primitive::Marker { .. })).count();
        assert_eq!(markers, 6, "a max and a min of each output");
        // Four frames (the gust's and three), and the time axis cut where the outputs
        // have decayed to 1 % (e^{−0.05 t} = 0.01 at t ≈ 92; the record runs to 100).
        let frames =
            fig.items.iter().filter(|p| matches!(p, Primitive::Rect { fill: None, stroke: Some(_), .. })).count();
        assert_eq!(frames, 4);
        assert!(settled(&r, &[0, 1, 2]) < 99.0 && settled(&r, &[0, 1, 2]) > 80.0, "{}", settled(&r, &[0, 1, 2]));
        // In SI: seconds and the outputs' units.
        let mut si = r.clone();
        si.si = Some([0.05, 10.0]);
        for c in si.outputs.iter_mut() {
            c.si = Some(SiScale { unit: if c.unit == "-" { "-".into() } else { "N*m".into() }, factor: 2.0 });
        }
        let t = texts(&gust_figure(&si, &[1], 1000.0, 500.0, None));
        assert!(t.iter().any(|s| s.starts_with("time t (s)")), "{t:?}");
        assert!(
            t.iter().any(|s| s.contains(&format!(
                "max {} at t = {} s",
                number(2.0 * p.max),
                number(0.05 * p.max_time)
            ))),
            "{t:?}"
        );
        assert!(t.iter().any(|s| s.starts_with("1-cos gust: H = 5.000 m, W = 10.00 m/s")), "{t:?}");
    }

    #[test]
    fn the_bode_plot_has_a_curve_an_output_and_breaks_its_phase_where_it_wraps() {
        let mut r = frf();
        // A phase that wraps: the third output's falling to −300°, shown as +60°.
        let n = r.k.len();
        for (j, p) in r.outputs[2].phase.iter_mut().enumerate() {
            *p = (-300.0 * j as f64 / (n - 1) as f64 + 180.0).rem_euclid(360.0) - 180.0;
        }
        let fig = bode_figure(&r, &[0, 2], 900.0, 600.0, None);
        inside(&fig);
        let t = texts(&fig);
        assert!(t.iter().any(|s| s == "CL (per b·ωθ)"), "{t:?}");
        assert!(t.iter().any(|s| s == "tip twist (rad per b·ωθ)"), "{t:?}");
        for label in ["−180", "−90", "0", "90", "180"] {
            assert!(t.iter().any(|s| s == label), "phase tick {label}: {t:?}");
        }
        let lines = |colour: &str| {
            fig.items
                .iter()
                .filter(|p| matches!(p, Primitive::Polyline { stroke, points } if stroke.colour == colour && points.len() > 2))
                .count()
        };
        // The first output: one gain curve and one phase curve; the third: its phase in two.
        assert_eq!(lines(colour(0)), 2);
        assert_eq!(lines(colour(1)), 3);
    }

    #[test]
    fn the_spectra_are_per_hertz_in_si_and_hold_the_rms_in_the_legend() {
        let r = turbulence();
        let fig = psd_figure(&r, &[0, 1], 1000.0, 620.0, Some("wing"));
        inside(&fig);
        let t = texts(&fig);
        assert!(t.iter().any(|s| s == "CL: RMS 2.000"), "{t:?}");
        assert!(t.iter().any(|s| s.starts_with("gust Φw: von Kármán, σw = 1 bωθ, L = 500 b")), "{t:?}");
        let mut si = r.clone();
        si.si = Some([0.05, 10.0]);
        for c in si.outputs.iter_mut() {
            c.si = Some(SiScale { unit: "N*m".into(), factor: 3.0 });
        }
        let t = texts(&psd_figure(&si, &[1], 1000.0, 620.0, None));
        assert!(t.iter().any(|s| s == "root bending moment: RMS 60.00 N·m"), "{t:?}");
        assert!(t.iter().any(|s| s == "frequency f (Hz)"), "{t:?}");
        assert!(t.iter().any(|s| s.contains("σw = 10.00 m/s, L = 250.0 m")), "{t:?}");
    }

    #[test]
    fn the_tuned_gust_s_peaks_are_drawn_against_h_with_the_critical_h_marked() {
        let r = tuned();
        let fig = tuned_figure(&r, &[1, 2], 1000.0, 700.0, Some("wing"));
        inside(&fig);
        let t = texts(&fig);
        assert!(t.iter().any(|s| s == "root bending moment: tuned H = 10.00 b, max 100.0 ρ·b⁵·ωθ²"), "{t:?}");
        assert!(t.iter().any(|s| s == "tip twist: tuned H = 24.00 b, min −0.2400 rad"), "{t:?}");
        assert!(t.iter().any(|s| s.starts_with("the rule's gust velocity W at U = 2.000 bωθ")), "{t:?}");
        assert!(t.iter().any(|s| s == "gradient distance H (b)"), "{t:?}");
        // A circle at each critical H, on the larger curve: the bending's max at 10 b.
        let circles: Vec<[f64; 2]> = fig
            .items
            .iter()
            .filter_map(|p| match p {
                Primitive::Marker { x, y, .. } => Some([*x, *y]),
                _ => None,
            })
            .collect();
        assert_eq!(circles.len(), 2);
        let bending = fig
            .items
            .iter()
            .find_map(|p| match p {
                Primitive::Polyline { points, stroke } if stroke.colour == colour(0) && stroke.dash.is_empty() => {
                    Some(points[4])
                }
                _ => None,
            })
            .expect("the bending's max curve");
        assert!((circles[0][0] - bending[0]).abs() < 1e-9 && (circles[0][1] - bending[1]).abs() < 1e-9);
        // In SI: H in m, W in m/s; a constant W has no graph.
        let mut si = r.clone();
        si.si = Some([0.05, 10.0]);
        si.amplitudes = vec![0.5; 12];
        let t = texts(&tuned_figure(&si, &[1], 1000.0, 500.0, None));
        assert!(t.iter().any(|s| s == "gradient distance H (m)"), "{t:?}");
        assert!(t.iter().any(|s| s.starts_with("root bending moment: tuned H = 5.000 m")), "{t:?}");
        assert!(!t.iter().any(|s| s.starts_with("the rule's gust velocity")), "{t:?}");
    }

    #[test]
    fn small_sheets_and_empty_selections_draw_without_a_panic() {
        for (w, h) in [(200.0, 120.0), (60.0, 40.0), (1000.0, 700.0)] {
            for sel in [&[][..], &[0, 1, 2][..], &[7][..]] {
                gust_figure(&gust(), sel, w, h, None);
                bode_figure(&frf(), sel, w, h, Some("t"));
                psd_figure(&turbulence(), sel, w, h, None);
                tuned_figure(&tuned(), sel, w, h, None);
            }
        }
        let mut empty = gust();
        empty.time.truncate(1);
        assert!(texts(&gust_figure(&empty, &[0], 500.0, 400.0, None)).contains(&"no history to draw".to_string()));
    }
}
