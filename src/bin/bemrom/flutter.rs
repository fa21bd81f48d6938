//! `bemrom flutter`: the flutter analysis, the P-method sweep of the aeroelastic ROM
//! over the speed: U_F, ω_F, U_D and the margin to 1.2 V_D, in text, JSON or CSV, with
//! the U-g and U-ω graphs on request.

use std::io::{self, Write};

use clap::Args;

use bemrom::error::short;
use bemrom::report::Report;
use bemrom::{Case, FlutterResult, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;
use crate::timer::StageTimer;

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// Include every root at every speed in the JSON output.
    #[arg(long)]
    all_roots: bool,
    /// Also write the U-g and U-ω graphs to this SVG file.
    #[arg(long)]
    svg: Option<String>,
    /// Estimate the discretisation error of U_F from two more runs, with 1.5× the
    /// chordwise panels and 1.5× the strips (JSON: flutter.speed_error; docs/validation.md).
    #[arg(long)]
    error_estimate: bool,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let (case, format) = flags.common.checked(&["text", "json", "csv"], Vec::new(), Purpose::Flutter)?;
    let mut timer = StageTimer::new();
    let analysis = if flags.error_estimate { bemrom::analysis::flutter_with_error } else { bemrom::analysis::flutter };
    let r = analysis(&case, flags.all_roots, &mut |s| timer.stage(s))?;
    let timings = timer.finish();
    if let Some(path) = &flags.svg {
        output::file(path, svg(&case, &r))?;
    }
    let unstable_at_start = r.sweep.unstable_at_start.clone();
    let report = Report::new(r, &case, timings);
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    match format.as_str() {
        "json" => writeln!(out, "{}", report.to_json())?,
        "csv" => write!(out, "{}", report.csv())?,
        _ => write_text(out, &case, &report, &unstable_at_start)?,
    }
    Ok(())
}

/// The U-g and U-ω graphs, the speed axis in m/s TAS for a structure in SI units.
fn svg(case: &Case, r: &FlutterResult) -> String {
    let cfg = case.config();
    let (nc, ns) = case.panels();
    let title = format!(
        "{}, aspect ratio {}, {} × {} panels",
        case.describe(),
        bemrom::error::rounded(cfg.aspect_ratio, 6),
        nc,
        ns
    );
    let vd = Some(cfg.design_dive_speed);
    let curves = bemrom::render::Curves::sweep(&r.sweep.branches, r.sweep.flutter.as_ref())
        .with_frequencies(&r.frequencies)
        .with_design_dive_speed(vd);
    let speed_axis = case.si().and_then(bemrom::render::SpeedAxis::tas);
    // With a feedback law the open loop is drawn under the closed loop's curves.
    let open_loop = r.open_loop.as_ref().map(|o| bemrom::render::Curves::sweep(&o.branches, o.flutter.as_ref()));
    let overlays = bemrom::render::Overlays { speed_axis, open_loop, ..Default::default() };
    let figure = bemrom::render::ug_uw_figure(&curves, &overlays, 1000.0, 460.0, Some(&title));
    bemrom::render::svg::to_svg(&figure)
}

/// The report in text: the case, the frequencies, the flutter and divergence speeds,
/// the margin, the results in SI units and the timings.
fn write_text(out: &mut dyn Write, case: &Case, report: &Report, unstable_at_start: &[usize]) -> io::Result<()> {
    let (nc, ns) = case.panels();
    writeln!(
        out,
        "bemrom flutter: {}, aspect ratio {}, {} × {} panels a surface ({} body, {} wake), {} aerodynamic states",
        case.describe(),
        bemrom::error::rounded(case.config().aspect_ratio, 6),
        nc,
        ns,
        report.mesh.body,
        report.mesh.wake,
        report.aero_states
    )?;
    writeln!(
        out,
        "  in-vacuo frequencies ω/ω_θ: {}",
        report.frequencies.iter().map(|w| format!("{w:.5}")).collect::<Vec<_>>().join(", ")
    )?;
    writeln!(
        out,
        "  mass shares plunge/pitch %: {}",
        report
            .mass_shares
            .iter()
            .map(|m| format!("{:.1}/{:.1}", 100.0 * m.plunge, 100.0 * m.pitch))
            .collect::<Vec<_>>()
            .join(", ")
    )?;
    writeln!(out, "  flutter    {}", flutter_text(case, report, unstable_at_start))?;
    output::divergence(out, report.divergence)?;
    if let Some(f) = &report.flap {
        let d = &f.derivatives;
        writeln!(
            out,
            "  flap       dC_L/dβ = {:.4}, dC_h/dβ = {:.4}, dC_h/dα = {:.4} per rad (steady; dC_L/dα = {:.4}); branch {} is the flap's",
            d.lift, d.hinge, d.hinge_alpha, d.lift_alpha, f.branch
        )?;
        if let Some(sec) = &report.section {
            let point = sec.flutter.as_ref().map_or("no flutter in the sweep".to_string(), |p| {
                format!(
                    "U_F = {:.4} bω_θ, ω_F = {:.4} ω_θ, branch {} ({})",
                    p.speed,
                    p.frequency,
                    p.branch,
                    sec.label.as_deref().unwrap_or("")
                )
            });
            writeln!(out, "  2-D section with the flap (Theodorsen): {point}")?;
        }
        if let Some(u) = f.reach_speed {
            let reach: Vec<String> = f.reach.iter().enumerate().map(|(i, r)| format!("{} {r:.3}", i + 1)).collect();
            writeln!(out, "  flap reach into the open loop's branches at U = {u:.4}: {}", reach.join(", "))?;
        }
    }
    if let Some(o) = &report.open_loop {
        let flutter = o.flutter.as_ref().map_or("none in the sweep".to_string(), |f| {
            format!("U_F = {:.4} bω_θ, ω_F = {:.4} ω_θ, branch {}", f.speed, f.frequency, f.branch)
        });
        let divergence = o.divergence.map_or("none".to_string(), |u| format!("{u:.4} bω_θ"));
        writeln!(out, "  open loop  {flutter}; U_D = {divergence} (the lines above are the closed loop's)")?;
    }
    if let Some(m) = &report.margin {
        writeln!(
            out,
            "  margin     V_D = {:.4} bω_θ, 1.2 V_D = {:.4}: {}",
            m.design_dive_speed,
            m.required,
            m.summary()
        )?;
    }
    if let (Some(reference), Some(f)) = (case.si(), &report.flutter) {
        output::si(out, f, reference)?;
    }
    if let (Some(reference), Some(m)) = (case.si(), &report.margin) {
        output::si_margin(out, m, reference)?;
    }
    output::timings(out, &report.timings)
}

/// The flutter point, or why there is none in the sweep.
fn flutter_text(case: &Case, report: &Report, unstable_at_start: &[usize]) -> String {
    let speeds = &case.config().speeds;
    match &report.flutter {
        Some(f) => format!(
            "U_F = {:.4}{} bω_θ, ω_F = {:.4} ω_θ, k_F = {:.4}, branch {}{}",
            f.speed,
            f.speed_error.map_or(String::new(), |e| format!(" ± {e:.4} (mesh)")),
            f.frequency,
            f.reduced_frequency,
            f.branch,
            f.rom_speed.map_or(String::new(), |u| format!(" (full order; the ROM's curves cross at {u:.4})"))
        ),
        None if !unstable_at_start.is_empty() => format!(
            "below U = {} (branch {} already unstable there)",
            short(speeds.min),
            unstable_at_start.iter().map(|b| b.to_string()).collect::<Vec<_>>().join(", ")
        ),
        None => format!("none in U = {} … {}", short(speeds.min), short(speeds.max)),
    }
}
