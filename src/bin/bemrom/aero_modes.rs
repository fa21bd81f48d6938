//! `bemrom aero-modes`: the aerodynamic eigenmodes, the discrete-time eigenvalues z
//! nearest 1 and their continuous-time values, the kept ones marked beside the next
//! rejected candidates.

use std::io::{self, Write};

use clap::Args;
use faer::c64;
use serde_json::{json, Value};

use bemrom::analysis::{AeroModel, AeroOptions};
use bemrom::report::Timing;
use bemrom::{Error, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;
use crate::timer::StageTimer;

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// Also list this many rejected eigenvalues beyond the kept ones.
    #[arg(long, default_value_t = 10)]
    extra: usize,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let (case, format) = flags.common.checked(&["text", "json"], Vec::new(), Purpose::Aero)?;
    let mut timer = StageTimer::new();
    let model = AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |s| timer.stage(s))?;
    let timings = timer.finish();
    let rows = rows(&model, flags.extra)?;
    match format.as_str() {
        "json" => {
            let value = json!({
                "delta": model.delta,
                "wake_panels": model.mesh.wake_panels(),
                "body_panels": model.mesh.body_panels(),
                "modes": rows,
                "timings": output::timings_json(&timings),
            });
            output::json(out, &value)?
        }
        _ => write_text(out, &model, &rows, &timings)?,
    }
    Ok(())
}

/// One row a mode: the kept ones, then `extra` of the next candidates beyond the cut,
/// for context.
fn rows(model: &AeroModel, extra: usize) -> Result<Vec<Value>, Error> {
    let delta = model.delta;
    let kept: Vec<c64> = model.modes.iter().map(|m| m.z).collect();
    let more = bemrom::aero::modes::arnoldi_eigenvalues(
        &model.pencil,
        kept.len() + extra,
        (6 * (kept.len() + extra) + 60).min(model.pencil.dim()),
    )?;
    let rejected: Vec<c64> =
        more.into_iter().filter(|z| kept.iter().all(|k| (k - z).norm() > 1e-6)).take(extra).collect();
    let row = |z: &c64, kept: bool, residual: Option<f64>| {
        let lam = z.ln() / delta; // continuous time, per b/U
        let kappa = bemrom::aero::rom::continuous_rate(*z, delta).0; // the ROM's κ = −λ
        json!({"z": [z.re, z.im], "abs_z": z.norm(), "lambda": [lam.re, lam.im], "kappa": [kappa.re, kappa.im], "kept": kept, "residual": residual})
    };
    Ok(model
        .modes
        .iter()
        .map(|m| row(&m.z, true, Some(m.residual)))
        .chain(rejected.iter().map(|z| row(z, false, None)))
        .collect())
}

fn write_text(out: &mut dyn Write, model: &AeroModel, rows: &[Value], timings: &[Timing]) -> io::Result<()> {
    writeln!(
        out,
        "bemrom aero-modes: {} body, {} wake panels, δ = {} b, {} modes kept",
        model.mesh.body_panels(),
        model.mesh.wake_panels(),
        model.delta,
        model.modes.len()
    )?;
    writeln!(out, "  {:>4} {:>22} {:>8} {:>24} {:>9}", "", "z", "|z|", "λ b/U = ln z / δ", "residual")?;
    let number = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    for (i, r) in rows.iter().enumerate() {
        let (z, l) = (&r["z"], &r["lambda"]);
        writeln!(
            out,
            "  {:>4} {:>10.6} {:+10.6}i {:>8.5} {:>10.5} {:+10.5}i {:>9} {}",
            i + 1,
            number(&z[0]),
            number(&z[1]),
            number(&r["abs_z"]),
            number(&l[0]),
            number(&l[1]),
            r["residual"].as_f64().map(|v| format!("{v:.1e}")).unwrap_or_default(),
            if r["kept"].as_bool() == Some(true) { "kept" } else { "" }
        )?;
    }
    output::timings(out, timings)
}
