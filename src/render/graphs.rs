//! The U-g and U-ω graphs of a sweep as a [`Figure`]: side by side on a wide sheet,
//! stacked on a narrow one; one colour per structural branch with a legend below, the
//! zero-damping line, the flutter point marked and labelled, and the optional overlays
//! (the 2-D typical section dashed, broken where its p-k iteration did not converge; the
//! wing alone dotted) drawn lighter under the analysis.

use super::figure::{clip_polyline, minus, text_width, Anchor, Figure, Fill, Primitive, Shape, Stroke, Text};
use super::plot::{colour, damping_range, data_range, nice_step, nice_ticks, tick_label, AXIS, GRID, INK, MUTED};
use crate::aeroelastic::flutter::{Branch, FlutterPoint};
use crate::reference::typical_section::SectionResult;
use crate::structure::air::SiReference;

/// One curve of the graphs: a branch's speeds with its damping and frequency.
#[derive(Debug, Clone, Copy, Default)]
pub struct Curve<'a> {
    /// The branch's number in the legend (1 = lowest in-vacuo mode).
    pub mode: usize,
    /// U/(bω_θ).
    pub speed: &'a [f64],
    /// g = Re λ/ω_θ.
    pub damping: &'a [f64],
    /// ω/ω_θ = Im λ/ω_θ.
    pub frequency: &'a [f64],
    /// Where false, the values are only indicative and the line is broken there; empty
    /// when every point is good.
    pub converged: &'a [bool],
}

impl<'a> From<&'a Branch> for Curve<'a> {
    fn from(b: &'a Branch) -> Self {
        Curve { mode: b.mode, speed: &b.speed, damping: &b.damping, frequency: &b.frequency, converged: &b.converged }
    }
}

/// A flutter point: where it is marked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mark {
    /// U_F/(bω_θ).
    pub speed: f64,
    /// ω_F/ω_θ.
    pub frequency: f64,
}

/// A root selected on the graphs (the one the mode view shows): ringed on both.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Selected {
    /// U/(bω_θ).
    pub speed: f64,
    /// Re λ/ω_θ.
    pub damping: f64,
    /// Im λ/ω_θ.
    pub frequency: f64,
}

/// The curves of one analysis, its flutter point and in-vacuo frequencies (for the
/// legend; may be empty).
#[derive(Debug, Clone, Default)]
pub struct Curves<'a> {
    /// The branches, in colour order.
    pub branches: Vec<Curve<'a>>,
    /// The flutter point, if any.
    pub flutter: Option<Mark>,
    /// In-vacuo frequencies ω_i/ω_θ; branch `mode` is labelled with entry `mode − 1`.
    pub frequencies: &'a [f64],
    /// The design dive speed V_D/(bω_θ): V_D and 1.2 V_D are marked across the graphs
    /// ([`design_speed_markers`]).
    pub design_dive_speed: Option<f64>,
    /// The selected root, if any.
    pub selected: Option<Selected>,
}

impl<'a> Curves<'a> {
    /// The branches and flutter point of a sweep.
    pub fn sweep(branches: &'a [Branch], flutter: Option<&FlutterPoint>) -> Self {
        Curves {
            branches: branches.iter().map(Curve::from).collect(),
            flutter: flutter.map(|f| Mark { speed: f.speed, frequency: f.frequency }),
            frequencies: &[],
            design_dive_speed: None,
            selected: None,
        }
    }

    /// The same curves with V_D and 1.2 V_D marked (none for `None` or V_D ≤ 0).
    pub fn with_design_dive_speed(mut self, vd: Option<f64>) -> Self {
        self.design_dive_speed = vd.filter(|v| v.is_finite() && *v > 0.0);
        self
    }

    /// The same curves with the in-vacuo frequencies in the legend.
    pub fn with_frequencies(mut self, frequencies: &'a [f64]) -> Self {
        self.frequencies = frequencies;
        self
    }

    /// The 2-D typical section's branches (bending-like mode 1, torsion-like mode 2)
    /// and flutter point: the same types as a sweep's.
    pub fn section(r: &'a SectionResult) -> Self {
        Self::sweep(&r.branches, r.flutter.as_ref())
    }
}

/// Curves drawn lighter under the analysis.
#[derive(Debug, Clone, Default)]
pub struct Overlays<'a> {
    /// The 2-D typical section (Theodorsen): dashed.
    pub section: Option<Curves<'a>>,
    /// The wing alone beside a wing-body analysis: dotted.
    pub wing_alone: Option<Curves<'a>>,
    /// The open loop beside a closed loop's analysis (a feedback law through the flap):
    /// dash-dotted.
    pub open_loop: Option<Curves<'a>>,
    /// The U-g graph alone, across the whole sheet (an embedded element's compact view);
    /// both graphs when false.
    pub damping_only: bool,
    /// A dimensional speed axis (a wing in SI units): ticks and labels in its unit; the
    /// data and the frames stay in U/(bω_θ). `None`: the dimensionless axis.
    pub speed_axis: Option<SpeedAxis>,
}

/// The speed axis of a wing in physical units: U/(bω_θ) × `scale` in `unit`.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedAxis {
    /// The axis's units per unit of U/(bω_θ).
    pub scale: f64,
    /// The axis label.
    pub label: String,
    /// The unit after a speed in a callout (`m/s`).
    pub unit: String,
}

impl SpeedAxis {
    /// The true airspeed in m/s of an SI reference: U·bω_θ (docs/method.md §2). `None`
    /// for a scale that is not a finite positive number.
    pub fn tas(reference: &SiReference) -> Option<Self> {
        let scale = reference.speed_scale();
        (scale.is_finite() && scale > 0.0).then(|| SpeedAxis { scale, label: "U, m/s TAS".into(), unit: "m/s".into() })
    }

    /// The axis's value of a speed U/(bω_θ).
    fn at(&self, u: f64) -> f64 {
        u * self.scale
    }
}

const SECTION_DASH: [f64; 2] = [7.0, 4.0];
const WING_DASH: [f64; 2] = [2.0, 3.0];
const OPEN_DASH: [f64; 4] = [9.0, 3.0, 2.0, 3.0];
const LEGEND_ROW: f64 = 20.0;
/// Margins of a graph in its cell: left (tick labels and axis label), right, top
/// (title), bottom (tick labels and axis label).
const MARGINS: (f64, f64, f64, f64) = (62.0, 14.0, 30.0, 44.0);
/// Height of the figure's title row, when there is a title.
const TITLE_ROW: f64 = 24.0;

/// Data-to-screen mapping of one graph.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Frame {
    pub left: f64,
    pub top: f64,
    pub width: f64,
    pub height: f64,
    /// Data range across.
    pub x: (f64, f64),
    /// Data range up.
    pub y: (f64, f64),
}

impl Frame {
    pub fn sx(&self, u: f64) -> f64 {
        self.left + (u - self.x.0) / (self.x.1 - self.x.0) * self.width
    }
    pub fn sy(&self, v: f64) -> f64 {
        self.top + (self.y.1 - v) / (self.y.1 - self.y.0) * self.height
    }
    pub fn rect(&self) -> [f64; 4] {
        [self.left, self.top, self.width, self.height]
    }
}

/// Which graph: U-g or U-ω.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    Damping,
    Frequency,
}

impl Kind {
    fn pick<'a>(self, c: &Curve<'a>) -> &'a [f64] {
        match self {
            Kind::Damping => c.damping,
            Kind::Frequency => c.frequency,
        }
    }
}

/// One legend entry's sample.
#[derive(Debug, Clone, PartialEq)]
enum Sample {
    Line(Stroke),
    Marker(Shape),
}

/// Where everything goes: computed before anything is painted, so that tests can read it.
#[derive(Debug, Clone)]
pub(crate) struct Plan {
    /// The two graphs: kind, title, frame.
    pub graphs: Vec<(Kind, String, Frame)>,
    legend: Vec<(Sample, String)>,
    /// Legend entry positions (left end of the sample, row centre).
    legend_at: Vec<[f64; 2]>,
}

/// Lays the legend out in rows across `[left, left + width]` from `top`: each entry's
/// position and the height taken.
fn legend_rows(entries: &[(Sample, String)], left: f64, top: f64, width: f64) -> (Vec<[f64; 2]>, f64) {
    let (mut x, mut y) = (left, top + 0.5 * LEGEND_ROW);
    let mut at = Vec::new();
    for (_, text) in entries {
        let w = legend_width(text);
        if x + w > left + width && x > left {
            x = left;
            y += LEGEND_ROW;
        }
        at.push([x, y]);
        x += w;
    }
    (at, y + 0.5 * LEGEND_ROW - top)
}

fn legend_width(text: &str) -> f64 {
    30.0 + text_width(&super::figure::spans(text), 12.0, false) + 18.0
}

pub(crate) fn plan(main: &Curves, overlays: &Overlays, width: f64, height: f64, title: Option<&str>) -> Plan {
    let mut legend: Vec<(Sample, String)> = main
        .branches
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let f0 = b.mode.checked_sub(1).and_then(|m| main.frequencies.get(m));
            let text = match f0 {
                Some(f0) => format!("branch {} (ω_0 = {:.3})", b.mode, f0),
                None => format!("branch {}", b.mode),
            };
            (Sample::Line(Stroke::solid(colour(i), 2.2)), text)
        })
        .collect();
    if overlays.section.is_some() {
        legend.push((
            Sample::Line(Stroke::solid("#666", 1.6).dashed(&SECTION_DASH)),
            "2-D typical section (Theodorsen)".into(),
        ));
    }
    if overlays.wing_alone.is_some() {
        legend.push((Sample::Line(Stroke::solid("#666", 1.6).dashed(&WING_DASH)), "wing alone".into()));
    }
    if overlays.open_loop.is_some() {
        legend.push((Sample::Line(Stroke::solid("#666", 1.6).dashed(&OPEN_DASH)), "open loop (no feedback)".into()));
    }
    if main.flutter.is_some() {
        legend.push((Sample::Marker(Shape::Circle), "flutter point".into()));
    }
    let (ml, mr, mt, mb) = MARGINS;
    let title_h = if title.is_some_and(|t| !t.is_empty()) { TITLE_ROW } else { 0.0 };
    let (_, legend_h) = legend_rows(&legend, ml, 0.0, width - ml - mr);
    let graphs_h = height - title_h - legend_h - 10.0;
    let (legend_at, _) = legend_rows(&legend, ml, title_h + graphs_h + 4.0, width - ml - mr);

    let count = if overlays.damping_only { 1 } else { 2 };
    let side_by_side = count == 2 && width >= 720.0;
    let (gw, gh) = match (count, side_by_side) {
        (1, _) => (width, graphs_h),
        (_, true) => (0.5 * width, graphs_h),
        _ => (width, 0.5 * graphs_h),
    };
    let mut x = data_range(main.branches.iter().flat_map(|b| b.speed.iter()), false, 0.0);
    if x.0 > 0.0 && x.0 < 0.05 * (x.1 - x.0) {
        // A sweep from 0.1 to 5 reads better on an axis from 0.
        x.0 = 0.0;
    }
    if let Some(vd) = main.design_dive_speed {
        // 1.2 V_D beyond the sweep stays in sight: the gap shows the range falls short.
        let hi = DIVE_FACTORS[1] * vd;
        if hi.is_finite() && hi > x.1 {
            x.1 = hi + 0.03 * (hi - x.0);
        }
    }
    let (damp, cut) = damping_range(main.branches.iter().flat_map(|b| b.damping.iter()), 0.06);
    let damp_title = if cut {
        format!("U-g: damping (axis cut at g = {})", minus(&format!("{:.2}", damp.0)))
    } else {
        "U-g: damping".into()
    };
    let freq = data_range(main.branches.iter().flat_map(|b| b.frequency.iter()), true, 0.04);
    let graphs = [(Kind::Damping, damp_title, damp), (Kind::Frequency, "U-ω: frequency".to_string(), freq)]
        .into_iter()
        .take(count)
        .enumerate()
        .map(|(i, (kind, title, y))| {
            let (ox, oy) = if side_by_side { (i as f64 * gw, title_h) } else { (0.0, title_h + i as f64 * gh) };
            let frame = Frame {
                left: ox + ml,
                top: oy + mt,
                width: (gw - ml - mr).max(10.0),
                height: (gh - mt - mb).max(10.0),
                x,
                y,
            };
            (kind, title, frame)
        })
        .collect();
    Plan { graphs, legend, legend_at }
}

/// One polyline per branch and run of good points, cut at the frame; NaN/∞ values and
/// unconverged points break the line.
fn curves(fig: &mut Figure, f: &Frame, set: &Curves, kind: Kind, stroke: &Stroke) {
    for (i, b) in set.branches.iter().enumerate() {
        let stroke = Stroke { colour: colour(i).into(), ..stroke.clone() };
        let mut runs: Vec<Vec<[f64; 2]>> = vec![Vec::new()];
        for (k, (u, v)) in b.speed.iter().zip(kind.pick(b)).enumerate() {
            if u.is_finite() && v.is_finite() && b.converged.get(k) != Some(&false) {
                runs.last_mut().expect("never empty").push([f.sx(*u), f.sy(*v)]);
            } else if !runs.last().expect("never empty").is_empty() {
                runs.push(Vec::new());
            }
        }
        for run in runs {
            for piece in clip_polyline(&run, f.rect()) {
                fig.line(piece, stroke.clone());
            }
        }
    }
}

/// A label in a white box, right of and above (x, y), or left of it when it would leave
/// the frame; `below` = Some(k) puts it in the k-th slot under the point instead, so that
/// the overlays' labels stack rather than overlap.
fn callout(fig: &mut Figure, f: &Frame, text: &str, x: f64, y: f64, size: f64, below: Option<usize>) {
    let label = Text::new(text, 0.0, 0.0, size, Anchor::Start, INK).bold();
    let w = label.width() + 8.0;
    let h = size + 6.0;
    let bx = if x + 8.0 + w <= f.left + f.width { x + 8.0 } else { x - 8.0 - w };
    let bx = bx.clamp(f.left + 2.0, (f.left + f.width - w - 2.0).max(f.left + 2.0));
    let by = match below {
        Some(k) => y + 8.0 + k as f64 * (h + 3.0),
        None => y - 8.0 - h,
    };
    // A frame lower than the label (a small canvas): at its top, as across.
    let by = by.clamp(f.top + 2.0, (f.top + f.height - h - 2.0).max(f.top + 2.0));
    fig.push(Primitive::Rect {
        rect: [bx + 0.5, by + 0.5, w - 1.0, h - 1.0],
        fill: Some(Fill { colour: "#ffffff".into(), opacity: 0.92 }),
        stroke: Some(Stroke::solid("#999", 1.0)),
    });
    fig.text(Text { x: bx + 4.0, y: by + 0.5 * h, ..label });
}

/// The grid, the ticks and their labels, the axis labels and the title of one graph.
pub(crate) fn axes(fig: &mut Figure, f: &Frame, xlabel: &str, ylabel: &str, title: &str) {
    scaled_axes(fig, f, 1.0, xlabel, ylabel, title);
}

/// [`axes`] with the ticks across at nice values of x × `xscale` (a dimensional speed
/// axis over data in U/(bω_θ)).
pub(crate) fn scaled_axes(fig: &mut Figure, f: &Frame, xscale: f64, xlabel: &str, ylabel: &str, title: &str) {
    // Grid and ticks: at least 55 px between ticks across, 42 px up.
    let xt = ((f.width / 55.0) as usize).clamp(2, 10);
    let yt = ((f.height / 42.0) as usize).clamp(2, 8);
    let (x0, x1) = (f.x.0 * xscale, f.x.1 * xscale);
    let (xstep, ystep) = (nice_step(x0, x1, xt), nice_step(f.y.0, f.y.1, yt));
    let (bottom, right) = (f.top + f.height, f.left + f.width);
    for t in nice_ticks(x0, x1, xt) {
        let x = f.sx(t / xscale).round() + 0.5;
        fig.line(vec![[x, f.top], [x, bottom]], Stroke::solid(GRID, 1.0));
        fig.line(vec![[x, bottom], [x, bottom + 4.0]], Stroke::solid(AXIS, 1.0));
        fig.text(Text::new(&minus(&tick_label(t, xstep)), x, bottom + 13.0, 11.0, Anchor::Middle, MUTED));
    }
    for t in nice_ticks(f.y.0, f.y.1, yt) {
        let y = f.sy(t).round() + 0.5;
        fig.line(vec![[f.left, y], [right, y]], Stroke::solid(GRID, 1.0));
        fig.line(vec![[f.left - 4.0, y], [f.left, y]], Stroke::solid(AXIS, 1.0));
        fig.text(Text::new(&minus(&tick_label(t, ystep)), f.left - 6.0, y, 11.0, Anchor::End, MUTED));
    }
    fig.text(Text::new(xlabel, f.left + 0.5 * f.width, bottom + 31.0, 12.5, Anchor::Middle, INK));
    fig.text(Text::new(ylabel, f.left - 44.0, f.top + 0.5 * f.height, 12.5, Anchor::Middle, INK).rotated(-90.0));
    fig.text(Text::new(title, f.left, f.top - 12.0, 13.0, Anchor::Start, INK).bold());
}

/// The frame's border, painted last.
pub(crate) fn border(fig: &mut Figure, f: &Frame) {
    fig.push(Primitive::Rect {
        rect: [f.left + 0.5, f.top + 0.5, f.width - 1.0, f.height - 1.0],
        fill: None,
        stroke: Some(Stroke::solid(AXIS, 1.0)),
    });
}

fn graph(fig: &mut Figure, kind: Kind, title: &str, f: &Frame, main: &Curves, overlays: &Overlays) {
    let (bottom, right) = (f.top + f.height, f.left + f.width);
    let ylabel = match kind {
        Kind::Damping => "g = Re λ / ω_θ",
        Kind::Frequency => "ω / ω_θ = Im λ / ω_θ",
    };
    match &overlays.speed_axis {
        Some(axis) => scaled_axes(fig, f, axis.scale, &axis.label, ylabel, title),
        None => axes(fig, f, "U / (b ω_θ)", ylabel, title),
    }
    // A speed in a callout: U/(bω_θ), or the axis's unit.
    let speed = |u: f64| match &overlays.speed_axis {
        Some(axis) => format!("{:.1} {}", axis.at(u), axis.unit),
        None => format!("{u:.3}"),
    };

    fig.push(Primitive::BeginClip(f.rect()));
    if kind == Kind::Damping {
        // The zero-damping line: above it a branch is unstable.
        let y = f.sy(0.0);
        fig.line(vec![[f.left, y], [right, y]], Stroke::solid("#000", 1.2));
        fig.text(Text::new("unstable ↑", right - 6.0, y - 9.0, 10.5, Anchor::End, "#777"));
        fig.text(Text::new("stable ↓", right - 6.0, y + 9.0, 10.5, Anchor::End, "#777"));
    }
    // Overlays first, light and dashed, so that the analysis is drawn over them.
    if let Some(w) = &overlays.wing_alone {
        curves(fig, f, w, kind, &Stroke::solid(INK, 1.6).dashed(&WING_DASH).alpha(0.55));
    }
    if let Some(s) = &overlays.section {
        curves(fig, f, s, kind, &Stroke::solid(INK, 1.6).dashed(&SECTION_DASH).alpha(0.5));
    }
    if let Some(o) = &overlays.open_loop {
        curves(fig, f, o, kind, &Stroke::solid(INK, 1.6).dashed(&OPEN_DASH).alpha(0.55));
    }
    if let Some(vd) = main.design_dive_speed {
        design_speed_markers(fig, f, vd);
    }
    curves(fig, f, main, kind, &Stroke::solid(INK, 2.2));
    // The flutter speed across the graph, then the points on top.
    if let Some(p) = main.flutter {
        let x = f.sx(p.speed);
        fig.line(vec![[x, f.top], [x, bottom]], Stroke::solid("#000", 1.0).dashed(&[3.0, 3.0]).alpha(0.45));
    }
    fig.push(Primitive::EndClip);
    let at = |p: &Mark| (f.sx(p.speed), if kind == Kind::Damping { f.sy(0.0) } else { f.sy(p.frequency) });
    let marked = [(&overlays.section, "2-D"), (&overlays.wing_alone, "wing alone"), (&overlays.open_loop, "open loop")];
    let marked = marked.iter().filter_map(|(set, name)| set.as_ref().and_then(|s| s.flutter).map(|p| (p, *name)));
    for (slot, (p, name)) in marked.enumerate() {
        let (x, y) = at(&p);
        fig.push(Primitive::Marker { x, y, shape: Shape::Diamond, size: 6.0 });
        let text = match kind {
            Kind::Damping => format!("{name} U_F = {}", speed(p.speed)),
            Kind::Frequency => format!("{name} ω_F = {:.3}", p.frequency),
        };
        callout(fig, f, &text, x, y, 11.0, Some(slot));
    }
    if let Some(p) = main.flutter {
        let (x, y) = at(&p);
        fig.push(Primitive::Marker { x, y, shape: Shape::Circle, size: 5.5 });
        let text = match kind {
            Kind::Damping => format!("U_F = {}", speed(p.speed)),
            Kind::Frequency => format!("U_F = {}, ω_F = {:.3}", speed(p.speed), p.frequency),
        };
        callout(fig, f, &text, x, y, 12.0, None);
    }
    if let Some(r) = main.selected {
        let (x, y) = (f.sx(r.speed), f.sy(if kind == Kind::Damping { r.damping } else { r.frequency }));
        if (f.left..=right).contains(&x) && (f.top..=bottom).contains(&y) {
            // A white halo under a dark ring: visible on any branch colour.
            fig.line(ring(x, y, 9.0), Stroke::solid("#fff", 4.5));
            fig.line(ring(x, y, 9.0), Stroke::solid(SELECTED, 2.0));
        }
    }
    border(fig, f);
}

/// The colour of the selected root's ring.
pub(crate) const SELECTED: &str = "#111";

/// A closed circle of radius `r` about (x, y), as a 32-gon.
fn ring(x: f64, y: f64, r: f64) -> Vec<[f64; 2]> {
    (0..=32)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / 32.0;
            [x + r * t.cos(), y + r * t.sin()]
        })
        .collect()
}

/// V_D and the speed a flutter analysis must clear, 1.2 V_D ([`crate::report::MARGIN_FACTOR`]).
const DIVE_FACTORS: [f64; 2] = [1.0, 1.2];
/// The markers' colour: apart from the branches' palette and the flutter line's black.
const DIVE_COLOUR: &str = "#a04a00";

/// V_D and 1.2 V_D as labelled vertical lines across the frame `f` (drawn inside the
/// graph's clip, under the curves): V_D dashed, 1.2 V_D dotted and heavier, each label
/// at the top, right of its line or left of it near the frame's right edge, the second
/// a row lower so that close lines keep their labels apart.
pub(crate) fn design_speed_markers(fig: &mut Figure, f: &Frame, vd: f64) {
    let labels = ["V_D", "1.2 V_D"];
    let dashes: [&[f64]; 2] = [&[6.0, 3.0], &[2.0, 2.5]];
    for (k, factor) in DIVE_FACTORS.iter().enumerate() {
        let u = factor * vd;
        if !(u >= f.x.0 && u <= f.x.1) {
            continue;
        }
        let x = f.sx(u).round() + 0.5;
        fig.line(
            vec![[x, f.top], [x, f.top + f.height]],
            Stroke::solid(DIVE_COLOUR, 1.2 + 0.4 * k as f64).dashed(dashes[k]),
        );
        let label = Text::new(labels[k], x + 4.0, f.top + 11.0 + 14.0 * k as f64, 11.0, Anchor::Start, DIVE_COLOUR);
        let label = if x + 4.0 + label.width() > f.left + f.width - 2.0 {
            Text { x: x - 4.0, anchor: Anchor::End, ..label }
        } else {
            label
        };
        fig.text(label);
    }
}

/// The title of a sheet of graphs stacked below it (the study's, the free response's),
/// centred on a 24 px row at the top when given and not empty; returns the height the
/// row takes (0 without a title).
pub(crate) fn title_row(fig: &mut Figure, title: Option<&str>) -> f64 {
    match title.filter(|t| !t.is_empty()) {
        Some(t) => {
            fig.text(Text::plain(t, 0.5 * fig.width, 13.0, 14.0, Anchor::Middle, INK));
            24.0
        }
        None => 0.0,
    }
}

/// The U-g (damping g = Re λ/ω_θ) and U-ω (frequency Im λ/ω_θ) graphs of `main` on a
/// `width` × `height` sheet, with `overlays` under them and `title` (taken literally) on
/// top when given. The damping axis is cut at −4 × the largest damping when branches are
/// much more heavily damped than the crossing region, and the graph's title says so.
pub fn ug_uw_figure(main: &Curves, overlays: &Overlays, width: f64, height: f64, title: Option<&str>) -> Figure {
    let mut fig = Figure::new(width, height);
    if let Some(t) = title.filter(|t| !t.is_empty()) {
        fig.text(Text::plain(t, 0.5 * width, 0.5 * TITLE_ROW + 1.0, 14.0, Anchor::Middle, INK));
    }
    if main.branches.is_empty() {
        fig.text(Text::new("no branches to draw", 0.5 * width, 0.5 * height, 13.0, Anchor::Middle, "#666"));
        return fig;
    }
    let plan = plan(main, overlays, width, height, title);
    for (kind, title, frame) in &plan.graphs {
        graph(&mut fig, *kind, title, frame, main, overlays);
    }
    for ((sample, text), [x, y]) in plan.legend.iter().zip(&plan.legend_at) {
        match sample {
            Sample::Line(stroke) => fig.line(vec![[*x, *y], [x + 24.0, *y]], stroke.clone()),
            Sample::Marker(shape) => fig.push(Primitive::Marker { x: x + 12.0, y: *y, shape: *shape, size: 5.5 }),
        }
        fig.text(Text::new(text, x + 30.0, *y, 12.0, Anchor::Start, INK));
    }
    fig
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sweep like the default case's: four branches over U = 0.1 … 5, branch 2
    /// crossing g = 0 at U = 2.742 with ω = 0.596.
    fn sweep(heavy: bool) -> Vec<Branch> {
        let speed: Vec<f64> = (0..50).map(|i| 0.1 + 0.1 * i as f64).collect();
        (1..=4)
            .map(|mode| {
                let damping = speed
                    .iter()
                    .map(|u| match mode {
                        2 => 0.05 * (u - 2.742),
                        1 if heavy => -0.5 * u * u,
                        _ => -0.01 * mode as f64 * u,
                    })
                    .collect();
                let frequency = speed.iter().map(|u| 0.4 * mode as f64 + 0.02 * u).collect();
                Branch { mode, speed: speed.clone(), damping, frequency, converged: Vec::new() }
            })
            .collect()
    }

    fn flutter() -> FlutterPoint {
        FlutterPoint {
            speed: 2.742,
            frequency: 0.596,
            reduced_frequency: 0.217,
            branch: 2,
            speed_error: None,
            rom_speed: None,
            rom_frequency: None,
        }
    }

    fn section() -> SectionResult {
        let speed: Vec<f64> = (0..50).map(|i| 0.1 + 0.1 * i as f64).collect();
        let b = |mode: usize, k: f64| Branch {
            mode,
            speed: speed.clone(),
            damping: speed.iter().map(|u| k * (u - 2.2)).collect(),
            frequency: speed.iter().map(|u| 0.5 + 0.01 * k * u).collect(),
            // Not converged in the middle: the line is broken there.
            converged: speed.iter().map(|u| !(3.0..3.5).contains(u)).collect(),
        };
        SectionResult {
            flutter: Some(FlutterPoint {
                speed: 2.2,
                frequency: 0.654,
                reduced_frequency: 0.3,
                branch: 2,
                speed_error: None,
                rom_speed: None,
                rom_frequency: None,
            }),
            divergence: None,
            branches: vec![b(1, -0.02), b(2, 0.04)],
            flap_branch: None,
        }
    }

    const SIZES: [(f64, f64); 5] = [(1000.0, 460.0), (868.0, 400.0), (719.0, 640.0), (480.0, 600.0), (1400.0, 500.0)];

    fn inside(fig: &Figure) {
        for p in &fig.items {
            if let Some(b) = p.bounds() {
                assert!(
                    b[0] >= 0.0 && b[1] >= 0.0 && b[2] <= fig.width && b[3] <= fig.height,
                    "outside the {}×{} sheet: {b:?} {p:?}",
                    fig.width,
                    fig.height
                );
            }
        }
    }

    /// A graph lower than the flutter point's label (an embedded element 200 px high)
    /// places the label without a panic (`clamp` with min > max would panic).
    #[test]
    fn small_sheets_draw_without_a_panic() {
        let (branches, f) = (sweep(false), flutter());
        let heavy = sweep(true);
        for b in [&branches, &heavy] {
            let main = Curves::sweep(b, Some(&f)).with_frequencies(&[0.399, 1.022, 2.44, 3.135]);
            for w in [1.0, 40.0, 120.0, 200.0, 330.0, 700.0] {
                for h in [1.0, 30.0, 100.0, 150.0, 200.0] {
                    for damping_only in [false, true] {
                        let o = Overlays { damping_only, ..Overlays::default() };
                        let fig = ug_uw_figure(&main, &o, w, h, None);
                        assert!(!fig.items.is_empty(), "{w}×{h}");
                    }
                }
            }
        }
    }

    #[test]
    fn every_primitive_is_inside_the_sheet() {
        let (branches, f, s) = (sweep(false), flutter(), section());
        let heavy = sweep(true);
        let freqs = [0.399, 1.022, 2.44, 3.135];
        for (w, h) in SIZES {
            for b in [&branches, &heavy] {
                let main = Curves::sweep(b, Some(&f)).with_frequencies(&freqs);
                let wing = Curves::sweep(&branches, Some(&f));
                let overlays =
                    Overlays { section: Some(Curves::section(&s)), wing_alone: Some(wing), ..Overlays::default() };
                inside(&ug_uw_figure(&main, &overlays, w, h, Some("a title")));
                inside(&ug_uw_figure(&main, &Overlays::default(), w, h, None));
                let only = Overlays { damping_only: true, ..Overlays::default() };
                inside(&ug_uw_figure(&main, &only, w, h, None));
            }
        }
        // Nothing to draw: a message, still inside.
        let fig = ug_uw_figure(&Curves::default(), &Overlays::default(), 500.0, 300.0, None);
        inside(&fig);
        assert!(fig.texts().any(|t| t.string() == "no branches to draw"));
    }

    #[test]
    fn one_legend_entry_per_branch_and_overlay() {
        let (branches, f, s) = (sweep(false), flutter(), section());
        let freqs = [0.399, 1.022, 2.44, 3.135];
        let main = Curves::sweep(&branches, Some(&f)).with_frequencies(&freqs);
        let overlays = Overlays { section: Some(Curves::section(&s)), wing_alone: None, ..Overlays::default() };
        for (w, h) in SIZES {
            let fig = ug_uw_figure(&main, &overlays, w, h, None);
            let entries: Vec<String> = fig.texts().map(|t| t.string()).filter(|t| t.starts_with("branch ")).collect();
            assert_eq!(
                entries,
                ["branch 1 (ω0 = 0.399)", "branch 2 (ω0 = 1.022)", "branch 3 (ω0 = 2.440)", "branch 4 (ω0 = 3.135)"]
            );
            let count = |s: &str| fig.texts().filter(|t| t.string() == s).count();
            assert_eq!(count("2-D typical section (Theodorsen)"), 1);
            assert_eq!(count("flutter point"), 1);
            assert_eq!(count("wing alone"), 0);
            // Legend entries never overlap one another.
            let boxes: Vec<[f64; 4]> = fig
                .texts()
                .filter(|t| {
                    t.string().starts_with("branch ") || t.string().contains("section") || t.string() == "flutter point"
                })
                .map(|t| t.bounds())
                .collect();
            assert_disjoint(&boxes);
        }
        // Without frequencies: the bare branch number.
        let fig = ug_uw_figure(&Curves::sweep(&branches, None), &Overlays::default(), 900.0, 400.0, None);
        assert_eq!(fig.texts().filter(|t| t.string().starts_with("branch ")).count(), 4);
        assert!(fig.texts().any(|t| t.string() == "branch 1"));
        assert!(!fig.texts().any(|t| t.string() == "flutter point"));
    }

    #[test]
    fn the_open_loop_is_drawn_dash_dotted_with_its_flutter_point() {
        let (branches, f) = (sweep(false), flutter());
        let main = Curves::sweep(&branches, Some(&f));
        let open_point = FlutterPoint::crossing(0.8 * f.speed, f.frequency, f.branch);
        let open = Curves::sweep(&branches, Some(&open_point));
        let overlays = Overlays { open_loop: Some(open), ..Overlays::default() };
        let fig = ug_uw_figure(&main, &overlays, 1000.0, 460.0, None);
        let count = |s: &str| fig.texts().filter(|t| t.string() == s).count();
        assert_eq!(count("open loop (no feedback)"), 1);
        let callout = format!("open loop UF = {:.3}", open_point.speed);
        assert_eq!(count(&callout), 1, "{:?}", fig.texts().map(|t| t.string()).collect::<Vec<_>>());
        // Its curves in both graphs and its legend sample, one per branch plus one.
        let dashed = fig
            .items
            .iter()
            .filter(|p| matches!(p, Primitive::Polyline { stroke, .. } if stroke.dash == OPEN_DASH))
            .count();
        assert!(dashed > 2 * branches.len(), "{dashed}");
        inside(&fig);
        // Without it: none of these.
        let fig = ug_uw_figure(&main, &Overlays::default(), 1000.0, 460.0, None);
        assert!(!fig.texts().any(|t| t.string().starts_with("open loop")));
    }

    fn assert_disjoint(boxes: &[[f64; 4]]) {
        for (i, a) in boxes.iter().enumerate() {
            for b in &boxes[i + 1..] {
                let apart = a[2] <= b[0] || b[2] <= a[0] || a[3] <= b[1] || b[3] <= a[1];
                assert!(apart, "overlap: {a:?} {b:?}");
            }
        }
    }

    /// The tick labels of the graph whose frame is `f`, with their positions: (value,
    /// x, y).
    fn tick_labels(fig: &Figure, f: &Frame, across: bool) -> Vec<(f64, f64, f64)> {
        fig.texts()
            .filter(|t| {
                if across {
                    (t.y - (f.top + f.height + 13.0)).abs() < 1e-9
                        && t.x >= f.left - 1.0
                        && t.x <= f.left + f.width + 1.0
                } else {
                    (t.x - (f.left - 6.0)).abs() < 1e-9
                        && t.anchor == Anchor::End
                        && t.y >= f.top - 1.0
                        && t.y <= f.top + f.height + 1.0
                }
            })
            .filter_map(|t| t.string().replace('−', "-").parse::<f64>().ok().map(|v| (v, t.x, t.y)))
            .collect()
    }

    /// Data value → pixel by linear interpolation between the first and last tick labels.
    fn through_ticks(ticks: &[(f64, f64, f64)], value: f64, across: bool) -> f64 {
        let (a, b) = (ticks[0], ticks[ticks.len() - 1]);
        let (pa, pb) = if across { (a.1, b.1) } else { (a.2, b.2) };
        // Ticks are drawn at round(v) + 0.5, between v and v + 1: half a pixel right or low.
        pa + (value - a.0) / (b.0 - a.0) * (pb - pa) - 0.5
    }

    #[test]
    fn a_dimensional_speed_axis_reads_the_flutter_speed_in_its_unit() {
        // b = 0.9144 m, ω_θ = 25 rad/s: bω_θ = 22.86 m/s, U_F = 2.742 → 62.68 m/s TAS.
        let (branches, f) = (sweep(false), flutter());
        let main = Curves::sweep(&branches, Some(&f));
        let reference = SiReference { semichord: 0.9144, omega_theta: 25.0, density: 1.0, atmosphere: None };
        let axis = SpeedAxis::tas(&reference).unwrap();
        assert_eq!(axis.scale, 0.9144 * 25.0);
        let si = Overlays { speed_axis: Some(axis.clone()), ..Overlays::default() };
        for (w, h) in SIZES {
            let fig = ug_uw_figure(&main, &si, w, h, None);
            inside(&fig);
            let p = plan(&main, &si, w, h, None);
            for (_, _, frame) in &p.graphs {
                // The tick labels are nice numbers of m/s (not of bω_θ: 22.86 m/s is not
                // one), and the flutter marker sits where they put 62.68 m/s (1 px).
                let ticks = tick_labels(&fig, frame, true);
                assert!(ticks.len() >= 2, "{w}×{h}: {ticks:?}");
                let step = ticks[1].0 - ticks[0].0;
                assert!([1.0, 2.0, 2.5, 5.0].iter().any(|m| {
                    let mag = 10f64.powf(step.log10().floor());
                    (step - m * mag).abs() < 1e-9 * step
                }));
                assert!(ticks.iter().all(|t| (t.0 / step - (t.0 / step).round()).abs() < 1e-9), "{ticks:?}");
                let x = through_ticks(&ticks, f.speed * axis.scale, true);
                let marker = fig
                    .items
                    .iter()
                    .find_map(|q| match q {
                        Primitive::Marker { x: mx, y, shape: Shape::Circle, .. }
                            if (frame.top..=frame.top + frame.height).contains(y)
                                && (frame.left..=frame.left + frame.width).contains(mx) =>
                        {
                            Some(*mx)
                        }
                        _ => None,
                    })
                    .unwrap();
                assert!((marker - x).abs() < 1.0, "{w}×{h}: marker at {marker}, ticks put it at {x}");
                // The frames stay in U/(bω_θ): the page's hit-testing reads them.
                assert!(frame.x.1 < 10.0);
            }
            let texts: Vec<String> = fig.texts().map(|t| t.string()).collect();
            assert_eq!(texts.iter().filter(|t| *t == "U, m/s TAS").count(), 2, "{texts:?}");
            assert!(texts.iter().any(|t| t == "UF = 62.7 m/s"), "{texts:?}");
            assert!(!texts.iter().any(|t| t == "U / (b ωθ)"));
        }
        // Without the axis, the dimensionless one.
        let fig = ug_uw_figure(&main, &Overlays::default(), 1000.0, 460.0, None);
        assert!(fig.texts().any(|t| t.string() == "U / (b ωθ)"));
        assert!(fig.texts().any(|t| t.string() == "UF = 2.742"));
        assert!(!fig.texts().any(|t| t.string().contains("m/s")));
        // A scale that is no speed gives no axis.
        assert!(SpeedAxis::tas(&SiReference { omega_theta: f64::NAN, ..reference }).is_none());
    }

    #[test]
    fn the_flutter_marker_is_at_the_crossing() {
        let (branches, f) = (sweep(false), flutter());
        let main = Curves::sweep(&branches, Some(&f));
        for (w, h) in SIZES {
            let fig = ug_uw_figure(&main, &Overlays::default(), w, h, None);
            let p = plan(&main, &Overlays::default(), w, h, None);
            let circles: Vec<(f64, f64)> = fig
                .items
                .iter()
                .filter_map(|p| match p {
                    Primitive::Marker { x, y, shape: Shape::Circle, .. } => Some((*x, *y)),
                    _ => None,
                })
                .collect();
            // One in each graph and one in the legend.
            assert_eq!(circles.len(), 3, "{circles:?}");
            for ((kind, _, frame), (x, y)) in p.graphs.iter().zip(&circles) {
                // Read back through the printed ticks (they are rounded to the half pixel).
                let across = tick_labels(&fig, frame, true);
                let up = tick_labels(&fig, frame, false);
                assert!(across.len() >= 3 && up.len() >= 3, "{across:?} {up:?}");
                assert!((through_ticks(&across, f.speed, true) - x).abs() <= 0.5 + 1e-9, "{w}×{h}: x {x}");
                let value = if *kind == Kind::Damping { 0.0 } else { f.frequency };
                assert!((through_ticks(&up, value, false) - y).abs() <= 0.5 + 1e-9, "{w}×{h}: y {y} {up:?} {frame:?}");
                assert!((frame.sx(f.speed) - x).abs() < 1e-9);
            }
            // Labelled: U_F in the U-g graph, U_F and ω_F in the U-ω graph.
            assert!(fig.texts().any(|t| t.string() == "UF = 2.742"));
            assert!(fig.texts().any(|t| t.string() == "UF = 2.742, ωF = 0.596"));
        }
    }

    #[test]
    fn the_damping_axis_is_cut_when_branches_are_heavily_damped() {
        let f = flutter();
        let heavy = sweep(true);
        let main = Curves::sweep(&heavy, Some(&f));
        let fig = ug_uw_figure(&main, &Overlays::default(), 1000.0, 460.0, None);
        let p = plan(&main, &Overlays::default(), 1000.0, 460.0, None);
        let (_, title, frame) = &p.graphs[0];
        // Branch 1 goes down to g = −12.5; the largest damping is 0.05·(5 − 2.742).
        let floor = -4.0 * 0.05 * (5.0 - 2.742);
        assert!((frame.y.0 - (floor - 0.06 * (0.1129 - floor))).abs() < 1e-3, "{:?}", frame.y);
        assert_eq!(title, "U-g: damping (axis cut at g = −0.49)");
        assert!(fig.texts().any(|t| t.string() == *title));
        // The branch that leaves the axis is cut at the frame's bottom edge.
        let bottom = frame.top + frame.height;
        let blue: Vec<&Vec<[f64; 2]>> = fig
            .items
            .iter()
            .filter_map(|p| match p {
                Primitive::Polyline { points, stroke } if stroke.colour == colour(0) && stroke.width == 2.2 => {
                    Some(points)
                }
                _ => None,
            })
            .collect();
        let last = blue[0].last().expect("points");
        assert!((last[1] - bottom).abs() < 1e-9, "{last:?} {bottom}");
        // Mild damping: no cut.
        let mild = sweep(false);
        let p = plan(&Curves::sweep(&mild, Some(&f)), &Overlays::default(), 1000.0, 460.0, None);
        assert_eq!(p.graphs[0].1, "U-g: damping");
    }

    #[test]
    fn tick_labels_do_not_overlap() {
        let f = flutter();
        for b in [sweep(false), sweep(true)] {
            let main = Curves::sweep(&b, Some(&f));
            for w in [360.0, 480.0, 640.0, 719.0, 720.0, 868.0, 1000.0, 1600.0] {
                for h in [300.0, 400.0, 700.0] {
                    let fig = ug_uw_figure(&main, &Overlays::default(), w, h, None);
                    let p = plan(&main, &Overlays::default(), w, h, None);
                    for (_, _, frame) in &p.graphs {
                        for across in [true, false] {
                            let labels = tick_labels(&fig, frame, across);
                            assert!(!labels.is_empty(), "{w}×{h}: {labels:?}");
                            let boxes: Vec<[f64; 4]> = fig
                                .texts()
                                .filter(|t| labels.iter().any(|l| l.1 == t.x && l.2 == t.y))
                                .map(|t| {
                                    let b = t.bounds();
                                    // At least 4 px between labels.
                                    [b[0] - 2.0, b[1] - 2.0, b[2] + 2.0, b[3] + 2.0]
                                })
                                .collect();
                            assert_disjoint(&boxes);
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn overlays_are_lighter_dashed_and_broken_where_not_converged() {
        let (branches, f, s) = (sweep(false), flutter(), section());
        let main = Curves::sweep(&branches, Some(&f));
        let overlays = Overlays {
            section: Some(Curves::section(&s)),
            wing_alone: Some(Curves::sweep(&branches, None)),
            ..Overlays::default()
        };
        let fig = ug_uw_figure(&main, &overlays, 1000.0, 460.0, None);
        let lines = |dash: &[f64]| -> Vec<&Stroke> {
            fig.items
                .iter()
                .filter_map(|p| match p {
                    Primitive::Polyline { stroke, points } if stroke.dash == dash && points.len() > 2 => Some(stroke),
                    _ => None,
                })
                .collect()
        };
        // The section: two branches, each broken once by the unconverged points, in two graphs.
        let dashed = lines(&SECTION_DASH);
        assert_eq!(dashed.len(), 2 * 2 * 2, "{dashed:?}");
        assert!(dashed.iter().all(|s| s.opacity == 0.5));
        // The wing alone: four unbroken branches in two graphs, dotted.
        let dotted = lines(&WING_DASH);
        assert_eq!(dotted.len(), 4 * 2);
        assert!(dotted.iter().all(|s| s.opacity == 0.55));
        // Its flutter point is none: only the section's diamond, in each graph.
        let diamonds =
            fig.items.iter().filter(|p| matches!(p, Primitive::Marker { shape: Shape::Diamond, .. })).count();
        assert_eq!(diamonds, 2);
        assert!(fig.texts().any(|t| t.string() == "2-D UF = 2.200"));
        assert!(fig.texts().any(|t| t.string() == "2-D ωF = 0.654"));
    }

    #[test]
    fn v_d_and_1_2_v_d_are_marked_in_both_graphs_at_their_speeds() {
        let (branches, f) = (sweep(false), flutter());
        let dive = |fig: &Figure| -> Vec<(f64, f64)> {
            fig.items
                .iter()
                .filter_map(|p| match p {
                    Primitive::Polyline { points, stroke } if stroke.colour == DIVE_COLOUR => {
                        assert_eq!(points[0][0], points[1][0], "vertical");
                        Some((points[0][0], points[1][1] - points[0][1]))
                    }
                    _ => None,
                })
                .collect()
        };
        for (w, h) in SIZES {
            // V_D = 2 and 1.2 V_D = 2.4 inside the sweep's range: two lines a graph, the
            // frame's height, at the frame's x of the speed, labelled inside the sheet.
            let main = Curves::sweep(&branches, Some(&f)).with_design_dive_speed(Some(2.0));
            let fig = ug_uw_figure(&main, &Overlays::default(), w, h, None);
            let p = plan(&main, &Overlays::default(), w, h, None);
            let lines = dive(&fig);
            assert_eq!(lines.len(), 4, "{w}×{h}: {lines:?}");
            for (g, (_, _, frame)) in p.graphs.iter().enumerate() {
                for (k, u) in [2.0, 2.4].iter().enumerate() {
                    let (x, height) = lines[2 * g + k];
                    // Snapped as the ticks are, to the pixel's centre: round(x) + 0.5.
                    assert_eq!(x, frame.sx(*u).round() + 0.5, "{w}×{h}: {x} vs {}", frame.sx(*u));
                    assert_eq!(height, frame.height);
                }
            }
            assert_eq!(fig.texts().filter(|t| t.string() == "VD").count(), 2);
            assert_eq!(fig.texts().filter(|t| t.string() == "1.2 VD").count(), 2);
            inside(&fig);
            // 1.2 V_D = 7.2 beyond the sweep (U ≤ 5): the speed axis reaches it.
            let far = Curves::sweep(&branches, Some(&f)).with_design_dive_speed(Some(6.0));
            let p = plan(&far, &Overlays::default(), w, h, None);
            assert!(p.graphs[0].2.x.1 >= 7.2, "{:?}", p.graphs[0].2.x);
            let fig = ug_uw_figure(&far, &Overlays::default(), w, h, None);
            assert_eq!(dive(&fig).len(), 4);
            inside(&fig);
        }
        // None, zero or NaN: nothing marked, the axis as before.
        for vd in [None, Some(0.0), Some(f64::NAN)] {
            let main = Curves::sweep(&branches, Some(&f)).with_design_dive_speed(vd);
            assert!(dive(&ug_uw_figure(&main, &Overlays::default(), 1000.0, 460.0, None)).is_empty());
        }
    }

    #[test]
    fn narrow_sheets_stack_the_graphs() {
        let (branches, f) = (sweep(false), flutter());
        let main = Curves::sweep(&branches, Some(&f));
        let wide = plan(&main, &Overlays::default(), 1000.0, 460.0, None);
        assert_eq!(wide.graphs[0].2.top, wide.graphs[1].2.top);
        assert!(wide.graphs[1].2.left > wide.graphs[0].2.left + wide.graphs[0].2.width);
        let narrow = plan(&main, &Overlays::default(), 500.0, 700.0, None);
        assert_eq!(narrow.graphs[0].2.left, narrow.graphs[1].2.left);
        assert!(narrow.graphs[1].2.top > narrow.graphs[0].2.top + narrow.graphs[0].2.height);
    }

    #[test]
    fn damping_only_takes_the_whole_sheet() {
        let (branches, f) = (sweep(false), flutter());
        let main = Curves::sweep(&branches, Some(&f));
        let only = Overlays { damping_only: true, ..Overlays::default() };
        for (w, h) in [(1000.0, 460.0), (360.0, 260.0)] {
            let p = plan(&main, &only, w, h, None);
            assert_eq!(p.graphs.len(), 1);
            let (kind, _, frame) = &p.graphs[0];
            assert_eq!(*kind, Kind::Damping);
            // The margins alone are left around it: across, the whole sheet; up, from the
            // top of the two graphs' plan to the bottom of its lower graph (the legend
            // below is the same).
            let (ml, mr, _, _) = MARGINS;
            assert!((frame.left - ml).abs() < 1e-9 && (frame.width - (w - ml - mr)).abs() < 1e-9, "{frame:?}");
            let both = plan(&main, &Overlays::default(), w, h, None);
            let (first, last) = (&both.graphs[0].2, &both.graphs[1].2);
            assert_eq!(frame.top, first.top);
            assert!((frame.top + frame.height - (last.top + last.height)).abs() < 1e-9, "{frame:?} against {last:?}");
            // One graph's primitives: the flutter point once, not twice.
            let fig = ug_uw_figure(&main, &only, w, h, None);
            inside(&fig);
            let circles =
                fig.items.iter().filter(|p| matches!(p, Primitive::Marker { shape: Shape::Circle, .. })).count();
            assert_eq!(circles, 2, "the flutter point and its legend sample");
            assert!(fig.texts().all(|t| !t.string().starts_with("U-ω")));
        }
    }
}
