//! The figure of a parameter study ([`crate::study`]): U_F (with U_D dashed where the
//! wing diverges) and ω_F against the field studied, one curve a series value, the
//! base configuration's value marked, and each branch switch marked between the two
//! points whose flutter branches differ. The CLI's `study --svg` and the page's study
//! view paint the same figure.

use super::figure::{Anchor, Figure, Fill, Primitive, Stroke, Text};
use super::graphs::{axes, border, title_row, Frame};
use super::plot::{colour, data_range, nice_step, nice_ticks, INK};
use crate::study::StudyResult;

/// Colour of the base configuration's value line.
const CURRENT: &str = "#888";

/// The label of a field: its symbol, and its unit when it has one.
fn label(symbol: &str, unit: &str) -> String {
    if unit.is_empty() || unit == "–" {
        symbol.to_string()
    } else {
        format!("{symbol} ({unit})")
    }
}

/// The study figure on a `width` × `height` sheet, `title` on top when given.
pub fn study_figure(r: &StudyResult, width: f64, height: f64, title: Option<&str>) -> Figure {
    let mut fig = Figure::new(width, height);
    let top = title_row(&mut fig, title);
    let curves: Vec<Option<f64>> = match &r.series {
        Some(s) => s.values.iter().map(|v| Some(*v)).collect(),
        None => vec![None],
    };
    let xs = r.param.values.iter().chain(std::iter::once(&r.param.current));
    let x = data_range(xs, false, 0.03);
    let speeds: Vec<f64> =
        r.points.iter().flat_map(|p| p.flutter.map(|f| f.speed).into_iter().chain(p.divergence)).collect();
    let freqs: Vec<f64> = r.points.iter().filter_map(|p| p.flutter.map(|f| f.frequency)).collect();
    let gap = 62.0;
    let legend = 22.0;
    // Two frames, a gap between them, the x label's 40 px below the second.
    let h = ((height - top - legend - 1.55 * gap - 40.0) / 2.0).max(40.0);
    let xlabel = label(&r.param.symbol, &r.param.unit);
    let rows: [(&str, &str, Vec<f64>); 2] = [
        ("U / (b ω_θ)", "flutter speed U_F (solid) and divergence speed U_D (dashed)", speeds),
        ("ω_F / ω_θ", "flutter frequency ω_F", freqs),
    ];
    for (row, (ylabel, heading, values)) in rows.iter().enumerate() {
        let (lo, hi) = data_range(values.iter(), row == 0, 0.08);
        let lo = if row == 0 { 0.0 } else { lo };
        // A narrow range (ω_F often varies by a few per cent) gets at least two ticks:
        // its ends moved out to the tick step that `axes` chooses.
        let yt = ((h / 42.0) as usize).clamp(2, 8);
        let (lo, hi) = if nice_ticks(lo, hi, yt).len() < 2 {
            let step = nice_step(lo, hi, yt);
            ((lo / step).floor() * step, (hi / step).ceil() * step)
        } else {
            (lo, hi)
        };
        let f = Frame {
            left: 70.0,
            top: top + legend + gap * 0.55 + row as f64 * (h + gap),
            width: width - 95.0,
            height: h,
            x,
            y: (lo, hi),
        };
        axes(&mut fig, &f, &xlabel, ylabel, heading);
        fig.push(Primitive::BeginClip(f.rect()));
        // The base configuration's value.
        if r.param.current.is_finite() {
            let cx = f.sx(r.param.current).round() + 0.5;
            fig.line(vec![[cx, f.top], [cx, f.top + f.height]], Stroke::solid(CURRENT, 1.2).dashed(&[3.0, 3.0]));
            if row == 0 {
                // At the foot, where U_F's axis from 0 leaves room (U_D runs along the top).
                fig.text(Text::new("current", cx - 4.0, f.top + f.height - 10.0, 10.5, Anchor::End, CURRENT));
            }
        }
        for (i, s) in curves.iter().enumerate() {
            let c = colour(i);
            let pts: Vec<_> = r.points.iter().filter(|p| p.series.map(f64::to_bits) == s.map(f64::to_bits)).collect();
            let pick = |p: &crate::study::StudyPoint| -> Option<f64> {
                p.flutter.map(|fl| if row == 0 { fl.speed } else { fl.frequency })
            };
            // A curve is broken where a point has no flutter point.
            let mut run: Vec<[f64; 2]> = Vec::new();
            for p in &pts {
                match pick(p) {
                    Some(v) => run.push([f.sx(p.value), f.sy(v)]),
                    None if !run.is_empty() => fig.line(std::mem::take(&mut run), Stroke::solid(c, 2.0)),
                    None => {}
                }
            }
            if !run.is_empty() {
                fig.line(run, Stroke::solid(c, 2.0));
            }
            if row == 0 {
                let mut run: Vec<[f64; 2]> = Vec::new();
                for p in &pts {
                    match p.divergence {
                        Some(u) => run.push([f.sx(p.value), f.sy(u)]),
                        None if !run.is_empty() => {
                            fig.line(std::mem::take(&mut run), Stroke::solid(c, 1.5).dashed(&[6.0, 4.0]))
                        }
                        None => {}
                    }
                }
                if !run.is_empty() {
                    fig.line(run, Stroke::solid(c, 1.5).dashed(&[6.0, 4.0]));
                }
            }
            for p in &pts {
                if let Some(v) = pick(p) {
                    let (px, py) = (f.sx(p.value), f.sy(v));
                    fig.push(Primitive::Rect {
                        rect: [px - 2.5, py - 2.5, 5.0, 5.0],
                        fill: Some(Fill::solid(c)),
                        stroke: Some(Stroke::solid("#fff", 0.8)),
                    });
                }
            }
            // Branch switches: a line midway between the two points, labelled.
            for (k, sw) in r.switches.iter().filter(|w| w.series.map(f64::to_bits) == s.map(f64::to_bits)).enumerate() {
                let sx = f.sx(0.5 * (sw.between[0] + sw.between[1])).round() + 0.5;
                fig.line(vec![[sx, f.top], [sx, f.top + f.height]], Stroke::solid(c, 1.2).dashed(&[2.0, 3.0]));
                if row == 0 {
                    let y = f.top + f.height - 10.0 - 14.0 * (i + k) as f64;
                    let t = format!("branch {} → {}", sw.from, sw.to);
                    let t = Text::new(&t, sx + 4.0, y, 10.5, Anchor::Start, c);
                    let t = if sx + 4.0 + t.width() > f.left + f.width {
                        Text { x: sx - 4.0, anchor: Anchor::End, ..t }
                    } else {
                        t
                    };
                    fig.text(t);
                }
            }
        }
        fig.push(Primitive::EndClip);
        border(&mut fig, &f);
    }
    // The legend: one entry a curve.
    let mut lx = 70.0;
    let ly = top + 12.0;
    for (i, s) in curves.iter().enumerate() {
        let text = match (s, &r.series) {
            (Some(v), Some(field)) => format!("{} = {}", field.symbol, crate::error::short(*v)),
            _ => "U_F, ω_F".to_string(),
        };
        fig.line(vec![[lx, ly], [lx + 22.0, ly]], Stroke::solid(colour(i), 2.0));
        let t = Text::new(&text, lx + 28.0, ly, 12.0, Anchor::Start, INK);
        lx += 28.0 + t.width() + 22.0;
        fig.text(t);
    }
    fig
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aeroelastic::flutter::FlutterPoint;
    use crate::study::{Field, StudyPoint, Switch};

    fn point(value: f64, series: f64, speed: f64, branch: usize) -> StudyPoint {
        StudyPoint {
            value,
            series: Some(series),
            flutter: Some(FlutterPoint {
                speed,
                frequency: 0.5,
                reduced_frequency: 0.5 / speed,
                branch,
                speed_error: None,
                rom_speed: None,
                rom_frequency: None,
            }),
            divergence: None,
            warnings: Vec::new(),
            stages: Vec::new(),
        }
    }

    #[test]
    fn one_curve_a_series_value_and_the_switch_labelled() {
        let field = |key: &str, values: Vec<f64>| Field {
            key: key.into(),
            symbol: key.into(),
            unit: "–".into(),
            current: values[0],
            values,
        };
        let r = StudyResult {
            param: field("x", vec![1.0, 2.0, 3.0]),
            series: Some(field("s", vec![0.0, 0.4])),
            points: vec![point(1.0, 0.0, 2.0, 1), point(2.0, 0.0, 2.5, 1), point(3.0, 0.0, 3.0, 2)]
                .into_iter()
                .chain([point(1.0, 0.4, 2.2, 1), point(2.0, 0.4, 2.6, 1), point(3.0, 0.4, 3.1, 1)])
                .collect(),
            switches: vec![Switch { series: Some(0.0), between: [2.0, 3.0], from: 1, to: 2 }],
            held_mesh: None,
        };
        // ω_F from 0.5855 to 0.6151 (the aspect-ratio study's): one tick of 0.02 inside.
        let mut r = r;
        for p in r.points.iter_mut() {
            let f = p.flutter.as_mut().unwrap();
            f.frequency = 0.5855 + 0.0148 * (p.value - 1.0);
        }
        let fig = study_figure(&r, 800.0, 460.0, Some("t"));
        let texts: Vec<String> = fig.texts().map(|t| t.string()).collect();
        assert!(texts.iter().any(|t| t == "branch 1 → 2"), "{texts:?}");
        assert!(texts.iter().any(|t| t == "s = 0.4"), "{texts:?}");
        // Each curve a polyline of three points in each graph.
        let three = fig
            .items
            .iter()
            .filter(|p| matches!(p, Primitive::Polyline { points, stroke } if points.len() == 3 && stroke.width == 2.0))
            .count();
        assert_eq!(three, 4);
        // The flat ω_F graph still has two ticks or more.
        let labels: Vec<String> = fig.texts().map(|t| t.string()).filter(|t| t.starts_with("0.")).collect();
        assert!(labels.len() >= 2, "{labels:?}");
    }
}
