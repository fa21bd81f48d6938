//! U-g and U-ω graphs of a sweep as a standalone SVG document.

use std::fmt::Write;

use crate::flutter::{Branch, FlutterPoint};

use crate::plot::COLOURS;

/// "Nice" tick values covering [lo, hi].
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    crate::plot::nice_ticks(lo, hi, 6)
}

fn fmt(v: f64) -> String {
    let s = format!("{:.3}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// One panel: x = speed, y = `pick(branch)`.
fn panel(
    out: &mut String,
    x0: f64,
    branches: &[Branch],
    pick: &dyn Fn(&Branch) -> &[f64],
    ylabel: &str,
    zero_line: bool,
    mark: Option<(f64, f64)>,
) {
    let (w, h, left, top) = (420.0, 300.0, x0 + 60.0, 30.0);
    let umin = branches.iter().flat_map(|b| b.speed.first()).cloned().fold(f64::INFINITY, f64::min);
    let umax = branches.iter().flat_map(|b| b.speed.last()).cloned().fold(f64::NEG_INFINITY, f64::max);
    let vals: Vec<f64> = branches.iter().flat_map(|b| pick(b).iter().cloned()).filter(|v| v.is_finite()).collect();
    let (mut ymin, mut ymax) = vals.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    if zero_line {
        ymin = ymin.min(0.0);
        ymax = ymax.max(0.0);
    }
    let pad = 0.05 * (ymax - ymin).max(1e-6);
    ymin -= pad;
    ymax += pad;
    let sx = |u: f64| left + (u - umin) / (umax - umin) * w;
    let sy = |v: f64| top + (ymax - v) / (ymax - ymin) * h;
    let _ = writeln!(out, r##"<rect x="{left}" y="{top}" width="{w}" height="{h}" fill="none" stroke="#444"/>"##);
    for t in ticks(umin, umax) {
        let x = sx(t);
        let _ = writeln!(
            out,
            r##"<line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="#ccc"/><text x="{x}" y="{}" font-size="12" text-anchor="middle">{}</text>"##,
            top,
            top + h,
            top + h + 16.0,
            fmt(t)
        );
    }
    for t in ticks(ymin, ymax) {
        let y = sy(t);
        let _ = writeln!(
            out,
            r##"<line x1="{left}" y1="{y}" x2="{}" y2="{y}" stroke="#ccc"/><text x="{}" y="{}" font-size="12" text-anchor="end">{}</text>"##,
            left + w,
            left - 6.0,
            y + 4.0,
            fmt(t)
        );
    }
    if zero_line {
        let y = sy(0.0);
        let _ = writeln!(
            out,
            r##"<line x1="{left}" y1="{y}" x2="{}" y2="{y}" stroke="#000" stroke-dasharray="4 3"/>"##,
            left + w
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" font-size="13" text-anchor="middle">U/(bω_θ)</text>"#,
        left + w / 2.0,
        top + h + 34.0
    );
    let _ = writeln!(
        out,
        r#"<text x="{}" y="{}" font-size="13" text-anchor="middle" transform="rotate(-90 {} {})">{ylabel}</text>"#,
        x0 + 16.0,
        top + h / 2.0,
        x0 + 16.0,
        top + h / 2.0
    );
    for (i, b) in branches.iter().enumerate() {
        let pts: Vec<String> = b
            .speed
            .iter()
            .zip(pick(b))
            .filter(|(_, v)| v.is_finite())
            .map(|(u, v)| format!("{:.2},{:.2}", sx(*u), sy(*v).clamp(top, top + h)))
            .collect();
        let _ = writeln!(
            out,
            r#"<polyline fill="none" stroke="{}" stroke-width="2" points="{}"/>"#,
            COLOURS[i % COLOURS.len()],
            pts.join(" ")
        );
    }
    if let Some((u, v)) = mark {
        let (x, y) = (sx(u), sy(v));
        let _ = writeln!(
            out,
            r##"<circle cx="{x}" cy="{y}" r="5" fill="none" stroke="#000" stroke-width="2"/><text x="{}" y="{}" font-size="12">U_F = {:.3}</text>"##,
            x + 8.0,
            y - 8.0,
            u
        );
    }
}

/// The U-g (Re λ/ω_θ) and U-ω (Im λ/ω_θ) graphs side by side, one colour per branch,
/// the zero-damping line and the flutter point marked.
pub fn ug_uw(branches: &[Branch], flutter: Option<&FlutterPoint>, title: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="1000" height="420" viewBox="0 0 1000 420" font-family="sans-serif">"#
    );
    let _ = writeln!(
        s,
        r#"<rect width="1000" height="420" fill="white"/><text x="500" y="18" font-size="14" text-anchor="middle">{title}</text>"#
    );
    panel(&mut s, 0.0, branches, &|b| &b.damping, "g = Re λ/ω_θ", true, flutter.map(|f| (f.speed, 0.0)));
    panel(
        &mut s,
        500.0,
        branches,
        &|b| &b.frequency,
        "ω/ω_θ = Im λ/ω_θ",
        false,
        flutter.map(|f| (f.speed, f.frequency)),
    );
    for (i, b) in branches.iter().enumerate() {
        let y = 385.0 + 0.0 * i as f64;
        let x = 80.0 + 130.0 * i as f64;
        let _ = writeln!(
            s,
            r#"<line x1="{x}" y1="{y}" x2="{}" y2="{y}" stroke="{}" stroke-width="3"/><text x="{}" y="{}" font-size="12">branch {}</text>"#,
            x + 24.0,
            COLOURS[i % COLOURS.len()],
            x + 30.0,
            y + 4.0,
            b.mode
        );
    }
    s.push_str("</svg>\n");
    s
}
