//! Pictures of one root and of a free response: the deformed wing coloured by its
//! unsteady pressure, the tip section plunging and pitching in 2-D, the tip deflection
//! and twist against time, and the deformed wing as Wavefront OBJ. A section on a
//! trailing-edge flap shows the flap turning about its hinge ([`SectionFlap`]).
//!
//! A root's motion is Re(d e^{iφ}) at phase φ = ωt (d the complex corner displacement
//! of [`crate::aeroelastic::mode_shape::RootMode`], scaled so that its largest
//! magnitude is 1 b): a picture at phase φ shows the corners at r + s Re(d e^{iφ}) for
//! a display scale s. The frame is fixed over a period (the undeformed extent padded by
//! s), so an animation does not jump.

use std::fmt::Write;

use serde::{Deserialize, Serialize};

use super::figure::{minus, Anchor, Figure, Fill, Primitive, Shape, Stroke, Text};
use super::graphs::{axes, border, title_row, Frame};
use super::mesh::View;
use super::plot::{data_range, shaded, FLAP, INK};
use crate::aeroelastic::mode_shape::{RootMode, SectionMode};
use crate::aeroelastic::time_response::TimeResponse;
use crate::config::Config;
use crate::geometry::naca::{chord_stations, section_contour, section_contour_at};
use crate::geometry::Mesh;
use crate::structure::beam::StructuralModes;

type V = [f64; 3];

/// What colours the panels of the mode view.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColourBy {
    /// |ΔC_p|: where the motion loads the wing.
    Amplitude,
    /// Re ΔC_p: the part in phase with the reference (the tip plunge).
    Real,
    /// Im ΔC_p: the part a quarter period ahead.
    Imaginary,
}

impl ColourBy {
    /// Parses `amplitude`, `real` or `imaginary`.
    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "amplitude" => Some(ColourBy::Amplitude),
            "real" => Some(ColourBy::Real),
            "imaginary" => Some(ColourBy::Imaginary),
            _ => None,
        }
    }

    fn label(self) -> &'static str {
        match self {
            ColourBy::Amplitude => "|ΔC_p|",
            ColourBy::Real => "Re ΔC_p",
            ColourBy::Imaginary => "Im ΔC_p",
        }
    }
}

/// The colour of `t` in [0, 1]: a sequential blue–yellow ramp for an amplitude
/// (perceptually ordered, after viridis), a diverging blue–white–red one for a signed
/// value (t = 0.5 is zero).
pub fn ramp(t: f64, signed: bool) -> [f64; 3] {
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let stops: &[[f64; 3]] = if signed {
        &[[49.0, 84.0, 160.0], [140.0, 180.0, 220.0], [247.0, 247.0, 247.0], [240.0, 150.0, 120.0], [178.0, 24.0, 43.0]]
    } else {
        &[[68.0, 1.0, 84.0], [59.0, 82.0, 139.0], [33.0, 145.0, 140.0], [94.0, 201.0, 98.0], [253.0, 231.0, 37.0]]
    };
    let x = t * (stops.len() - 1) as f64;
    let i = (x.floor() as usize).min(stops.len() - 2);
    let f = x - i as f64;
    std::array::from_fn(|k| stops[i][k] * (1.0 - f) + stops[i + 1][k] * f)
}

fn rgb(c: [f64; 3], shade: f64) -> String {
    let s = |v: f64| v * shade + 30.0 * (1.0 - shade);
    format!("rgb({:.0},{:.0},{:.0})", s(c[0]), s(c[1]), s(c[2]))
}

/// The per-panel values and their colour scale: (values, lo, hi, signed).
fn panel_values(root: &RootMode, by: ColourBy) -> (Vec<f64>, f64, f64) {
    let v: Vec<f64> = match by {
        ColourBy::Amplitude => root.cp_re.iter().zip(&root.cp_im).map(|(a, b)| a.hypot(*b)).collect(),
        ColourBy::Real => root.cp_re.clone(),
        ColourBy::Imaginary => root.cp_im.clone(),
    };
    let peak = v.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let peak = if peak > 0.0 { peak } else { 1.0 };
    match by {
        ColourBy::Amplitude => (v, 0.0, peak),
        _ => (v, -peak, peak),
    }
}

/// The corners of the deformed wing at phase `phase` and display scale `scale`.
pub fn deformed_corners(corners: &[f64], root: &RootMode, phase: f64, scale: f64) -> Vec<f64> {
    let (c, s) = (phase.cos(), phase.sin());
    corners
        .iter()
        .zip(root.displacement_re.iter().zip(&root.displacement_im))
        .map(|(r, (re, im))| r + scale * (re * c - im * s))
        .collect()
}

/// The deformed wing of `root` at `phase` (rad) and display `scale` (b for the largest
/// displacement) over the undeformed one (ghosted), the panels coloured by ΔC_p
/// (`by`), with a colour bar; `corners` and `components` as for
/// [`super::mesh_figure`]. In vacuo (no pressure) the panels take their component
/// colours.
pub fn mode_figure(
    corners: &[f64],
    components: &[u8],
    root: &RootMode,
    phase: f64,
    scale: f64,
    by: ColourBy,
    width: f64,
    height: f64,
) -> Figure {
    let mut fig = Figure::new(width, height);
    let view = View::new();
    let quads = |c: &[f64]| -> Vec<[V; 4]> {
        c.chunks_exact(12).map(|q| std::array::from_fn(|m| [q[3 * m], q[3 * m + 1], q[3 * m + 2]])).collect()
    };
    let rest = quads(corners);
    if rest.is_empty() || root.displacement_re.len() != corners.len() {
        fig.text(Text::new("no mode to draw", 0.5 * width, 0.5 * height, 13.0, Anchor::Middle, "#666"));
        return fig;
    }
    let moved = quads(&deformed_corners(corners, root, phase, scale));
    // The frame: the rest extent padded by the display scale in every direction.
    let mut b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
    for q in &rest {
        for p in q {
            let (x, y) = view.project(*p);
            b = [b[0].min(x - scale), b[1].min(y - scale), b[2].max(x + scale), b[3].max(y + scale)];
        }
    }
    let bar = 64.0;
    let (pad, top) = (14.0, 26.0);
    let k = ((width - bar - 2.0 * pad) / (b[2] - b[0])).min((height - top - 2.0 * pad) / (b[3] - b[1]));
    let ox = pad + 0.5 * (width - bar - 2.0 * pad - k * (b[2] - b[0])) - k * b[0];
    let oy = top + pad + 0.5 * (height - top - 2.0 * pad + k * (b[3] - b[1])) + k * b[1];
    let screen = |p: V| {
        let (x, y) = view.project(p);
        [ox + k * x, oy - k * y]
    };
    // The undeformed wing, ghosted: outlines only.
    for q in &rest {
        fig.push(Primitive::Polygon {
            points: q.map(screen).to_vec(),
            fill: Fill::solid("rgba(0,0,0,0)"),
            stroke: Some(Stroke::solid("#9aa3ad", 0.6).alpha(0.35)),
        });
    }
    let in_vacuo = root.cp_re.iter().chain(&root.cp_im).all(|v| *v == 0.0);
    let (values, lo, hi) = panel_values(root, by);
    let signed = by != ColourBy::Amplitude;
    let mut order: Vec<(f64, usize)> = moved
        .iter()
        .enumerate()
        .map(|(i, q)| {
            let c: V = std::array::from_fn(|m| q.iter().map(|p| p[m]).sum::<f64>() / 4.0);
            (c[0] * view.eye[0] + c[1] * view.eye[1] + c[2] * view.eye[2], i)
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    let edge = (k > 6.0).then(|| Stroke::solid("rgb(20,30,50)", 0.5).alpha(0.35));
    for (_, i) in order {
        let [a, bq, c, d] = moved[i];
        let shade = view.shade(a, bq, c, d);
        let colour = if in_vacuo || components.get(i) == Some(&2) {
            super::plot::panel_colour(components.get(i).copied().unwrap_or(0), shade)
        } else {
            rgb(ramp((values[i] - lo) / (hi - lo), signed), 0.25 + 0.75 * shade)
        };
        fig.push(Primitive::Polygon {
            points: [a, bq, c, d].map(screen).to_vec(),
            fill: Fill::solid(&colour),
            stroke: edge.clone(),
        });
    }
    let title = if root.speed == 0.0 {
        format!("in-vacuo mode {}: ω = {:.4} ω_θ", root.branch, root.eigenvalue[1])
    } else {
        format!(
            "branch {} at U = {:.3}: λ = {} {} {:.4}i",
            root.branch,
            root.speed,
            minus(&format!("{:.4}", root.eigenvalue[0])),
            if root.eigenvalue[1] < 0.0 { "−" } else { "+" },
            root.eigenvalue[1].abs()
        )
    };
    fig.text(Text::new(&title, pad, 0.5 * top + 2.0, 13.0, Anchor::Start, INK).bold());
    if !in_vacuo {
        colour_bar(
            &mut fig,
            [width - bar + 8.0, top + pad + 10.0, 14.0, (height - top - 2.0 * pad - 30.0).max(40.0)],
            lo,
            hi,
            signed,
            by,
        );
    }
    fig
}

/// A vertical colour bar at `rect` from `lo` (bottom) to `hi`, labelled.
fn colour_bar(fig: &mut Figure, rect: [f64; 4], lo: f64, hi: f64, signed: bool, by: ColourBy) {
    let [x, y, w, h] = rect;
    let n = 24;
    for i in 0..n {
        let t = (i as f64 + 0.5) / n as f64;
        let y0 = y + h * (1.0 - (i + 1) as f64 / n as f64);
        fig.push(Primitive::Rect {
            rect: [x, y0, w, h / n as f64 + 0.5],
            fill: Some(Fill::solid(&rgb(ramp(t, signed), 1.0))),
            stroke: None,
        });
    }
    fig.push(Primitive::Rect { rect: [x, y, w, h], fill: None, stroke: Some(Stroke::solid("#555", 0.8)) });
    let label = |v: f64| minus(&format!("{v:.2}"));
    fig.text(Text::new(&label(hi), x + w + 4.0, y + 4.0, 10.5, Anchor::Start, INK));
    fig.text(Text::new(&label(lo), x + w + 4.0, y + h - 2.0, 10.5, Anchor::Start, INK));
    if signed {
        fig.text(Text::new("0", x + w + 4.0, y + 0.5 * h, 10.5, Anchor::Start, INK));
    }
    fig.text(Text::new(by.label(), x + 0.5 * w, y - 12.0, 11.0, Anchor::Middle, INK));
    fig.text(Text::new("per b", x + 0.5 * w, y + h + 14.0, 10.0, Anchor::Middle, "#555"));
}

/// A trailing-edge flap on a section of a root (docs/method.md §2.3), for
/// [`section_figure`]: what the page's `Model.root` gives beside the tip and the asked
/// section (`tip_flap`, `section_flap`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionFlap {
    /// The hinge's x in b from the leading edge of the section drawn with chord 2:
    /// 1 + c, Theodorsen's c = 1 − 2c_f.
    pub hinge: f64,
    /// The flap's rotation β about the hinge (trailing edge down), complex amplitude in
    /// rad, scaled as the root's q; 0 for a locked flap.
    pub rotation: [f64; 2],
    /// Locked to the wing.
    pub locked: bool,
}

impl SectionFlap {
    /// The flap of `cfg` on the beam section at the fraction `eta` of the beam from root
    /// to tip in the root of generalised coordinates `q` on `modes`, β = Σ q_i β_i
    /// ([`StructuralModes::flap_rotation`]); `None` without a flap (c_f = 0) or where
    /// the section is outside the flap's span. On the beam's axis η is the fraction of
    /// the exposed semispan, which the flap's ends are given in.
    pub fn of_root(cfg: &Config, modes: &StructuralModes, q: &[[f64; 2]], eta: f64) -> Option<Self> {
        let f = &cfg.flap;
        let slack = 1e-9;
        if f.chord_fraction <= 0.0 || !(eta >= f.span_start - slack && eta <= f.span_end + slack) {
            return None;
        }
        let mut beta = [0.0; 2];
        for (i, qi) in q.iter().enumerate().take(modes.count()) {
            let b = modes.flap_rotation(i);
            beta = [beta[0] + qi[0] * b, beta[1] + qi[1] * b];
        }
        Some(SectionFlap { hinge: 1.0 + f.hinge_position(), rotation: beta, locked: !f.is_free() })
    }
}

/// `p` turned by `angle` nose-up (trailing edge down) about `about`, x downstream, z up.
fn turned(p: [f64; 2], about: [f64; 2], angle: f64) -> [f64; 2] {
    let (dx, dz) = (p[0] - about[0], p[1] - about[1]);
    [about[0] + dx * angle.cos() + dz * angle.sin(), about[1] - dx * angle.sin() + dz * angle.cos()]
}

/// The argument of `a / b` in degrees, in (−180, 180].
fn phase_of(a: [f64; 2], b: [f64; 2]) -> f64 {
    let d = (a[1].atan2(a[0]) - b[1].atan2(b[0])).to_degrees();
    let d = (d + 180.0).rem_euclid(360.0) - 180.0;
    if d == -180.0 {
        180.0
    } else {
        d
    }
}

/// The section of `section` plunging and pitching in 2-D at `phase`: a NACA 00xx of
/// thickness ratio `t` (chord 2 b, leading edge at x = 0), the elastic axis at
/// x = `x_ea`, at rest (ghosted) and displaced by s·Re(h e^{iφ}) and rotated by
/// s·Re(θ e^{iφ}) nose-up for a display scale `scale`; the amplitudes and the phase
/// printed below. On a `flap` the part aft of its hinge is filled in the flap's colour
/// and turned by s·Re(β e^{iφ}) about the hinge (marked ◆), and its amplitude and
/// phase make a fourth row.
pub fn section_figure(
    section: &SectionMode,
    flap: Option<&SectionFlap>,
    t: f64,
    x_ea: f64,
    phase: f64,
    scale: f64,
    width: f64,
    height: f64,
) -> Figure {
    let mut fig = Figure::new(width, height);
    let (c, s) = (phase.cos(), phase.sin());
    let h = scale * (section.plunge[0] * c - section.plunge[1] * s);
    let th = scale * (section.twist[0] * c - section.twist[1] * s);
    // A hinge inside the chord with a finite rotation, or no flap to draw.
    let flap = flap.filter(|f| f.hinge > 0.0 && f.hinge < 2.0 && f.rotation.iter().all(|v| v.is_finite()));
    // With a flap the contour has a station on the hinge (as the mesh has,
    // docs/method.md §2.3), where the flap's part begins.
    let n = 40;
    let unit = match flap {
        Some(f) => section_contour_at(&chord_stations(n, Some(0.5 * f.hinge)), t),
        None => section_contour(n, t),
    };
    let contour: Vec<[f64; 2]> = unit.iter().map(|p| [2.0 * p[0], 2.0 * p[1]]).collect();
    // x downstream to the right, z up; nose-up θ turns the leading edge up.
    let pose = |p: &[f64; 2]| {
        let (dx, z) = (p[0] - x_ea, p[1]);
        [x_ea + dx * th.cos() + z * th.sin(), h - dx * th.sin() + z * th.cos()]
    };
    let text_rows = if flap.is_some() { 4.0 } else { 3.0 } * 17.0;
    let k = ((width - 40.0) / 2.6).min((height - text_rows - 20.0) / (2.0 * scale.max(0.3) + 0.8));
    let (ox, oy) = (0.5 * width - k * 1.0, 0.5 * (height - text_rows) + 6.0);
    let sc = |p: &[f64; 2]| [ox + k * p[0], oy - k * p[1]];
    fig.line(vec![[12.0, oy], [width - 12.0, oy]], Stroke::solid("#c8ccd2", 1.0).dashed(&[4.0, 4.0]));
    fig.push(Primitive::Polygon {
        points: contour.iter().map(sc).collect(),
        fill: Fill::solid("rgba(0,0,0,0)"),
        stroke: Some(Stroke::solid("#9aa3ad", 1.0).alpha(0.6)),
    });
    let wing_fill = Fill::solid("rgb(74,127,181)");
    let ink = Stroke::solid("#1d3b5c", 1.2);
    let mut flap_row = None;
    match flap {
        None => fig.push(Primitive::Polygon {
            points: contour.iter().map(|p| sc(&pose(p))).collect(),
            fill: wing_fill,
            stroke: Some(ink),
        }),
        Some(f) => {
            // The contour runs from the trailing edge (index 0 = 2n) along the lower
            // surface to the leading edge (n) and back: the stations up to the hinge's
            // k_h are the wing's, n − k_h ..= n + k_h, the rest the flap's, each closed
            // across the hinge.
            let xh = 0.5 * f.hinge;
            let kh = unit[n..=2 * n].iter().position(|p| p[0] >= xh).unwrap_or(n);
            let wing = &contour[n - kh..=n + kh];
            let aft = contour[n + kh..2 * n].iter().chain(&contour[..=n - kh]);
            let beta = scale * (f.rotation[0] * c - f.rotation[1] * s);
            let hinge = [f.hinge, 0.0];
            fig.push(Primitive::Polygon {
                points: wing.iter().map(|p| sc(&pose(p))).collect(),
                fill: wing_fill,
                stroke: Some(ink),
            });
            // Outlined in its own colour's dark shade: aft of a thin section's hinge the
            // flap is little more than its outline.
            fig.push(Primitive::Polygon {
                points: aft.map(|p| sc(&pose(&turned(*p, hinge, beta)))).collect(),
                fill: Fill::solid(&shaded(FLAP, 1.0)),
                stroke: Some(Stroke::solid(&shaded(FLAP, 0.45), 1.2)),
            });
            let at = sc(&pose(&hinge));
            fig.push(Primitive::Marker { x: at[0], y: at[1], shape: Shape::Diamond, size: 3.5 });
            let amp = f.rotation[0].hypot(f.rotation[1]);
            flap_row = Some(if f.locked {
                format!("flap locked, hinge at {:.2} c", 0.5 * f.hinge)
            } else if amp > 0.0 && section.plunge.iter().any(|v| *v != 0.0) {
                let lead = minus(&format!("{:.0}", phase_of(f.rotation, section.plunge)));
                format!("flap |β| = {:.2}°, leads plunge by {lead}°", amp.to_degrees())
            } else {
                format!("flap |β| = {:.2}°", amp.to_degrees())
            });
        }
    }
    // The elastic axis, moving with the section.
    let ea = sc(&[x_ea, h]);
    fig.push(Primitive::Marker { x: ea[0], y: ea[1], shape: Shape::Circle, size: 3.5 });
    let amp = |v: [f64; 2]| v[0].hypot(v[1]);
    let rows = [
        format!("plunge |h| = {:.3} b, twist |θ| = {:.2}°", amp(section.plunge), amp(section.twist).to_degrees()),
        format!("twist leads plunge by {}°", minus(&format!("{:.0}", section.phase_deg))),
        format!("y = {:.2} b, motion ×{:.2}", section.station, scale),
    ];
    for (i, r) in rows.iter().chain(&flap_row).enumerate() {
        let size = (width / (0.6 * r.chars().count() as f64)).clamp(9.0, 12.0);
        fig.text(Text::new(r, 0.5 * width, height - text_rows + 10.0 + 17.0 * i as f64, size, Anchor::Middle, INK));
    }
    fig
}

/// The tip deflection (b) and tip twist (degrees) of a free response against time in
/// periods of ω_θ, one graph above the other, with the envelope ±A e^{Re λ t} of the
/// least-stable root fitted to the last period (dashed): a response that follows it
/// has reached that root.
pub fn time_response_figure(r: &TimeResponse, width: f64, height: f64, title: Option<&str>) -> Figure {
    let mut fig = Figure::new(width, height);
    let top = title_row(&mut fig, title);
    if r.time.len() < 2 {
        return fig;
    }
    let twist_deg: Vec<f64> = r.tip_twist.iter().map(|v| v.to_degrees()).collect();
    let x = (r.time[0], *r.time.last().unwrap_or(&1.0));
    let gap = 58.0;
    let h = (height - top - 2.0 * gap) / 2.0;
    let sigma = r.eigenvalue[0] * std::f64::consts::TAU; // per period of ω_θ
    for (row, (values, label, colour)) in
        [(&r.tip_deflection, "tip deflection w / b", "#1f77b4"), (&twist_deg, "tip twist θ (deg)", "#d62728")]
            .into_iter()
            .enumerate()
    {
        // Symmetric about zero: the response oscillates about the rest position.
        let m = 1.08 * values.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let y = if m > 0.0 && m.is_finite() { (-m, m) } else { data_range(values.iter(), true, 0.08) };
        let f = Frame {
            left: 70.0,
            top: top + gap * 0.6 + row as f64 * (h + gap),
            width: width - 90.0,
            height: h.max(40.0),
            x,
            y,
        };
        let title = if row == 0 { "free response" } else { "" };
        axes(&mut fig, &f, "t ω_θ / 2π (periods of the torsion frequency)", label, title);
        fig.push(Primitive::BeginClip(f.rect()));
        // The envelope through the last period's peak.
        let per = (r.time.len() - 1) as f64 / (x.1 - x.0);
        let last = (per.ceil() as usize).min(values.len());
        let peak = values[values.len() - last..].iter().map(|v| v.abs()).fold(0.0, f64::max);
        if peak > 0.0 && sigma.is_finite() {
            let a = peak / (sigma * x.1).exp();
            for sign in [1.0, -1.0] {
                let env: Vec<[f64; 2]> =
                    r.time.iter().map(|t| [f.sx(*t), f.sy(sign * a * (sigma * t).exp())]).collect();
                fig.line(env, Stroke::solid("#555", 1.0).dashed(&[5.0, 4.0]).alpha(0.7));
            }
        }
        let y0 = f.sy(0.0);
        fig.line(vec![[f.left, y0], [f.left + f.width, y0]], Stroke::solid("#000", 0.8).alpha(0.5));
        fig.line(
            r.time.iter().zip(values.iter()).map(|(t, v)| [f.sx(*t), f.sy(*v)]).collect(),
            Stroke::solid(colour, 1.6),
        );
        fig.push(Primitive::EndClip);
        border(&mut fig, &f);
    }
    let note = format!(
        "envelope e^{{Re λ t}}: branch {}, λ = {} {} {:.4}i ω_θ ({})",
        r.branch,
        minus(&format!("{:.4}", r.eigenvalue[0])),
        if r.eigenvalue[1] < 0.0 { "−" } else { "+" },
        r.eigenvalue[1].abs(),
        if r.eigenvalue[0] < 0.0 { "decays" } else { "grows" }
    );
    fig.text(Text::new(&note, width - 20.0, top + gap * 0.6 - 12.0, 11.5, Anchor::End, "#444"));
    fig
}

/// The wing deformed by `root` at `phase` and display `scale` (b), both halves of a
/// half model, as Wavefront OBJ (mesh units), one group per component.
pub fn deformed_obj(mesh: &Mesh, root: &RootMode, phase: f64, scale: f64) -> String {
    let (corners, _) = super::mesh::mesh_arrays(mesh);
    let moved = deformed_corners(&corners, root, phase, scale);
    let mut out = format!(
        "# bemrom: branch {} at U = {} (λ = {} {}i), phase {:.4} rad, largest displacement {} b; mesh units\n",
        root.branch, root.speed, root.eigenvalue[0], root.eigenvalue[1], phase, scale
    );
    let mut vertex = 0usize;
    let mut face = |out: &mut String, q: &[f64], mirror: bool| {
        for m in 0..4 {
            let y = if mirror { -q[3 * m + 1] } else { q[3 * m + 1] };
            let _ = writeln!(out, "v {} {} {}", q[3 * m], y, q[3 * m + 2]);
        }
        // A mirrored face keeps its outward normal when its corners run the other way.
        let f = if mirror { [4, 3, 2, 1] } else { [1, 2, 3, 4] };
        let _ = writeln!(out, "f {} {} {} {}", vertex + f[0], vertex + f[1], vertex + f[2], vertex + f[3]);
        vertex += 4;
    };
    for (comp, name) in [
        (crate::geometry::Component::Wing, "Wing"),
        (crate::geometry::Component::TipCap, "TipCap"),
        (crate::geometry::Component::Body, "Body"),
    ] {
        let list: Vec<usize> = (0..mesh.body_panels()).filter(|&p| mesh.components[p] == comp).collect();
        if list.is_empty() {
            continue;
        }
        let _ = writeln!(out, "g {name}");
        for p in list {
            face(&mut out, &moved[12 * p..12 * p + 12], false);
            if mesh.symmetric {
                face(&mut out, &moved[12 * p..12 * p + 12], true);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::aeroelastic::mode_shape::section_mode;
    use faer::c64;

    /// The default wing with a flap of c_f 0.2 over η 0.5 … `end` (`hinge` "spring" or
    /// "locked"), its beam's 8 lowest modes and the mode the flap turns most in, as the
    /// root's q; the tip section of that mode.
    fn flapped(end: f64, hinge: &str) -> (Config, StructuralModes, Vec<[f64; 2]>, SectionMode) {
        let text = format!(
            r#"{{"flap": {{"chord_fraction": 0.2, "span_start": 0.5, "span_end": {end}, "hinge": "{hinge}"}}}}"#
        );
        let cfg = Config::from_json(&text).expect("valid");
        let modes = crate::model::beam_of(&cfg).modes(8).expect("modes");
        let most = (0..8).max_by(|&i, &j| modes.flap_rotation(i).abs().total_cmp(&modes.flap_rotation(j).abs()));
        let q: Vec<c64> = (0..8).map(|i| c64::new(f64::from(u8::from(Some(i) == most)), 0.0)).collect();
        let tip = section_mode(&modes, &q, modes.beam.root + modes.beam.length);
        (cfg, modes, q.iter().map(|v| [v.re, v.im]).collect(), tip)
    }

    fn figure(tip: &SectionMode, flap: Option<&SectionFlap>) -> Figure {
        section_figure(tip, flap, 0.12, 0.8, 0.7, 0.4, 420.0, 320.0)
    }

    fn markers(fig: &Figure, shape: Shape) -> Vec<[f64; 2]> {
        fig.items
            .iter()
            .filter_map(|p| match p {
                Primitive::Marker { x, y, shape: s, .. } if *s == shape => Some([*x, *y]),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn a_turning_flap_moves_the_section_only_aft_of_its_hinge() {
        let (cfg, modes, q, tip) = flapped(1.0, "spring");
        let flap = SectionFlap::of_root(&cfg, &modes, &q, 1.0).expect("the tip is on the flap");
        assert!(!flap.locked && flap.hinge == 1.6 && flap.rotation[0].abs() > 0.1, "{flap:?}");
        assert!(tip.plunge[0] != 0.0 && tip.twist[0] != 0.0, "{tip:?}");
        let held = SectionFlap { rotation: [0.0, 0.0], ..flap };
        let (turning, still) = (figure(&tip, Some(&flap)), figure(&tip, Some(&held)));
        // The same primitives but the flap's polygon and its row.
        assert_eq!(turning.items.len(), still.items.len());
        let differ: Vec<usize> = (0..still.items.len()).filter(|&i| turning.items[i] != still.items[i]).collect();
        assert_eq!(differ.len(), 2, "{differ:?}");
        let (Primitive::Polygon { points: moved, .. }, Primitive::Polygon { points: rest, .. }) =
            (&turning.items[differ[0]], &still.items[differ[0]])
        else {
            panic!("not the flap's polygon: {:?}", turning.items[differ[0]]);
        };
        assert!(matches!(&turning.items[differ[1]], Primitive::Text(t) if t.string().starts_with("flap |β| = ")));
        // The hinge ◆ on the chord line aft of the elastic axis ●, both with the wing.
        let (hinge, ea) = (markers(&still, Shape::Diamond), markers(&still, Shape::Circle));
        assert!(hinge.len() == 1 && ea.len() == 1 && markers(&turning, Shape::Diamond) == hinge);
        let (hinge, ea) = (hinge[0], ea[0]);
        let chord = [hinge[0] - ea[0], hinge[1] - ea[1]];
        let dist = |p: &[f64; 2]| (p[0] - hinge[0]).hypot(p[1] - hinge[1]);
        for (a, b) in moved.iter().zip(rest) {
            // Held, the flap's points lie aft of the hinge along the section's chord …
            assert!((b[0] - hinge[0]) * chord[0] + (b[1] - hinge[1]) * chord[1] > -1e-9 * dist(&ea).powi(2), "{b:?}");
            // … and turning, each keeps its distance from the hinge: it turns about it.
            assert!(a != b && (dist(a) - dist(b)).abs() < 1e-9 * dist(b).max(1.0), "{a:?} {b:?}");
        }
        // Trailing edge down for β > 0 (screen y down), as a nose-up twist turns it.
        let te = |pts: &[[f64; 2]]| pts.iter().copied().max_by(|p, r| dist(p).total_cmp(&dist(r))).expect("points");
        let down = (te(moved)[1] - te(rest)[1]) * (flap.rotation[0] * 0.7f64.cos() - flap.rotation[1] * 0.7f64.sin());
        assert!(down > 0.0, "{down}");
    }

    #[test]
    fn a_section_off_the_flap_or_without_one_is_drawn_plain() {
        // Outboard of a flap that ends at η = 0.8: no flap at the tip, one inboard.
        let (cfg, modes, q, tip) = flapped(0.8, "spring");
        assert_eq!(SectionFlap::of_root(&cfg, &modes, &q, 1.0), None);
        assert!(SectionFlap::of_root(&cfg, &modes, &q, 0.6).is_some());
        assert_eq!(SectionFlap::of_root(&cfg, &modes, &q, 0.4), None);
        let plain = figure(&tip, None);
        let polygons = plain.items.iter().filter(|p| matches!(p, Primitive::Polygon { .. })).count();
        assert_eq!((polygons, markers(&plain, Shape::Diamond).len(), plain.texts().count()), (2, 0, 3));
        // No flap: none anywhere.
        let (cfg, modes, q, _) = flapped(1.0, "spring");
        let none = Config { flap: crate::config::Flap { chord_fraction: 0.0, ..cfg.flap }, ..cfg };
        assert_eq!(SectionFlap::of_root(&none, &modes, &q, 1.0), None);
        // A locked flap is drawn still, its hinge marked.
        let (cfg, modes, q, tip) = flapped(1.0, "locked");
        let locked = SectionFlap::of_root(&cfg, &modes, &q, 1.0).expect("on the flap");
        assert_eq!(locked, SectionFlap { hinge: 1.6, rotation: [0.0, 0.0], locked: true });
        let fig = figure(&tip, Some(&locked));
        assert_eq!(markers(&fig, Shape::Diamond).len(), 1);
        assert!(fig.texts().any(|t| t.string() == "flap locked, hinge at 0.80 c"));
        // A hinge off the chord is no flap to draw.
        let off = SectionFlap { hinge: 2.5, ..locked };
        assert_eq!(figure(&tip, Some(&off)), figure(&tip, None));
        assert_eq!((phase_of([0.0, 1.0], [1.0, 0.0]), phase_of([-1.0, 0.0], [1.0, 0.0])), (90.0, 180.0));
    }

    #[test]
    fn ramps_run_from_end_to_end() {
        assert_eq!(ramp(0.0, false), [68.0, 1.0, 84.0]);
        assert_eq!(ramp(1.0, false), [253.0, 231.0, 37.0]);
        assert_eq!(ramp(0.5, true), [247.0, 247.0, 247.0]);
        assert_eq!(ramp(f64::NAN, true), ramp(0.0, true));
    }
}
