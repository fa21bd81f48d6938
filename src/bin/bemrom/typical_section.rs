//! `bemrom typical-section`: the 2-D plunge–pitch typical section of the same Table 1
//! parameters, the reference the 3-D results approach as the span grows; with a free
//! flap, the plunge–pitch–flap section (its third branch the flap-like one).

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
        // The same branch and flutter types, numbered alike, as `flutter`'s report; with a
        // free flap also which branch is the flap's and what each branch is like.
        let mut value =
            json!({"aero": flags.aero, "flutter": r.flutter, "divergence": r.divergence, "branches": r.branches});
        if let Some(flap) = r.flap_branch {
            value["flap_branch"] = json!(flap);
            value["labels"] = json!(r.branches.iter().map(|b| r.label(b.mode)).collect::<Vec<_>>());
        }
        output::json(out, &value)?;
    } else {
        write_text(out, &flags.aero, &case, &r)?;
    }
    Ok(())
}

fn write_text(out: &mut dyn Write, aero: &str, case: &Case, r: &SectionResult) -> io::Result<()> {
    let cfg = case.config();
    let free = r.flap_branch.is_some();
    let flap = if free {
        let f = &cfg.flap;
        format!(
            "; flap c_f {} ω_β/ω_θ {} x_β {} r_β {}",
            short(f.chord_fraction),
            short(f.frequency_ratio),
            short(f.unbalance),
            short(f.gyration)
        )
    } else {
        String::new()
    };
    writeln!(
        out,
        "bemrom typical-section: {aero} aerodynamics, σ {} a {} x_α {} μ̃ {} r_α {}{flap}",
        short(cfg.sigma),
        short(cfg.a),
        short(cfg.x_alpha),
        short(cfg.mass_ratio),
        short(cfg.r_alpha)
    )?;
    match &r.flutter {
        Some(f) => {
            let branch = if free { format!(", branch {} ({})", f.branch, r.label(f.branch)) } else { String::new() };
            writeln!(
                out,
                "  flutter    U_F = {:.4} bω_θ, ω_F = {:.4} ω_θ, k_F = {:.4}{branch}",
                f.speed, f.frequency, f.reduced_frequency
            )?
        }
        None => writeln!(out, "  flutter    none up to U = {}", short(cfg.speeds.max))?,
    }
    output::divergence(out, r.divergence)?;
    if free {
        // Each branch from the first to the last speed, the flap's among them.
        for b in &r.branches {
            let (first, last) = (0, b.speed.len() - 1);
            writeln!(
                out,
                "  branch {} {:<9} ω {:.4} → {:.4} ω_θ, Re λ {:.4} → {:.4} ω_θ over U = {} … {}",
                b.mode,
                format!("({})", r.label(b.mode)),
                b.frequency[first],
                b.frequency[last],
                b.damping[first],
                b.damping[last],
                short(b.speed[first]),
                short(b.speed[last])
            )?;
        }
    }
    if let (Some(reference), Some(f)) = (case.si(), &r.flutter) {
        output::si(out, f, reference)?;
    }
    Ok(())
}
