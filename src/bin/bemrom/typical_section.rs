//! `bemrom typical-section`: the 2-D plunge–pitch typical section of the same Table 1
//! parameters, the reference the 3-D results approach as the span grows.

use std::io::{self, Write};

use clap::Args;
use serde_json::json;

use bemrom::error::short;
use bemrom::reference::typical_section::{analyze, SectionAero};
use bemrom::{Case, Purpose, SectionResult};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// Aerodynamics: theodorsen (exact, p-k), jones (two-lag, P-method) or steady.
    #[arg(long, default_value = "theodorsen")]
    aero: String,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let kind = SectionAero::parse(&flags.aero);
    let own = kind.clone().err().into_iter().collect();
    let (case, format) = flags.common.checked(&["text", "json"], own, Purpose::Steady)?;
    let cfg = case.config();
    let r = analyze(&case, kind?, &cfg.speeds.values())?;
    if format == "json" {
        // The same branch and flutter types, numbered alike, as `flutter`'s report.
        let value =
            json!({"aero": flags.aero, "flutter": r.flutter, "divergence": r.divergence, "branches": r.branches});
        output::json(out, &value)?;
    } else {
        write_text(out, &flags.aero, &case, &r)?;
    }
    Ok(())
}

fn write_text(out: &mut dyn Write, aero: &str, case: &Case, r: &SectionResult) -> io::Result<()> {
    let cfg = case.config();
    writeln!(
        out,
        "bemrom typical-section: {aero} aerodynamics, σ {} a {} x_α {} μ̃ {} r_α {}",
        short(cfg.sigma),
        short(cfg.a),
        short(cfg.x_alpha),
        short(cfg.mass_ratio),
        short(cfg.r_alpha)
    )?;
    match &r.flutter {
        Some(f) => writeln!(
            out,
            "  flutter    U_F = {:.4} bω_θ, ω_F = {:.4} ω_θ, k_F = {:.4}",
            f.speed, f.frequency, f.reduced_frequency
        )?,
        None => writeln!(out, "  flutter    none up to U = {}", short(cfg.speeds.max))?,
    }
    output::divergence(out, r.divergence)?;
    if let (Some(reference), Some(f)) = (case.si(), &r.flutter) {
        output::si(out, f, reference)?;
    }
    Ok(())
}
