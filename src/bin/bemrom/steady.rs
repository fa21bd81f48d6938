//! `bemrom steady`: the steady lift of the wing, C_L at an angle of attack and the
//! lift-curve slope (by pressure integration and from the wake's circulation).

use std::io::{self, Write};

use clap::Args;
use serde_json::json;

use bemrom::analysis::{steady_wing, SteadyResult};
use bemrom::report::Timing;
use bemrom::{Case, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;
use crate::timer::StageTimer;

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// Angle of attack in degrees.
    #[arg(long, default_value_t = 5.0, allow_hyphen_values = true)]
    alpha_deg: f64,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let (case, format) = flags.common.checked(&["text", "json"], Vec::new(), Purpose::Steady)?;
    let mut timer = StageTimer::new();
    let r = steady_wing(&case, flags.alpha_deg, &mut |s| timer.stage(s))?;
    let timings = timer.finish();
    match format.as_str() {
        "json" => write_json(out, &case, flags.alpha_deg, &r, &timings)?,
        _ => write_text(out, &case, flags.alpha_deg, &r, &timings)?,
    }
    Ok(())
}

fn write_json(
    out: &mut dyn Write,
    case: &Case,
    alpha_deg: f64,
    r: &SteadyResult,
    timings: &[Timing],
) -> io::Result<()> {
    let (nc, ns) = case.panels();
    let value = json!({
        "alpha_deg": alpha_deg,
        "cl": r.cl,
        "cl_alpha": r.slope.wing,
        "cl_alpha_circulation": r.slope.circulation,
        "panels": {
            "body": r.mesh.body_panels(),
            "wake": r.mesh.wake_panels(),
            "chordwise": nc,
            "spanwise": ns,
        },
        "kernel_evaluations": r.evaluations,
        "timings": output::timings_json(timings),
        "config": case.config(),
    });
    output::json(out, &value)
}

fn write_text(
    out: &mut dyn Write,
    case: &Case,
    alpha_deg: f64,
    r: &SteadyResult,
    timings: &[Timing],
) -> io::Result<()> {
    let (nc, ns) = case.panels();
    writeln!(
        out,
        "bemrom steady: {}, aspect ratio {} (semispan/chord)",
        case.describe(),
        bemrom::error::rounded(case.config().aspect_ratio, 6)
    )?;
    let fuselage = match r.mesh.body_panels() - (2 * nc * ns + nc) {
        0 => String::new(),
        f => format!(" + {f} fuselage"),
    };
    writeln!(
        out,
        "  panels     {} body ({} × {} per surface + {} tip cap{}), {} wake",
        r.mesh.body_panels(),
        nc,
        ns,
        nc,
        fuselage,
        r.mesh.wake_panels()
    )?;
    writeln!(out, "  alpha      {alpha_deg} deg")?;
    writeln!(out, "  C_L        {:.5}", r.cl)?;
    writeln!(out, "  C_L_alpha  {:.5} per rad (pressure integration)", r.slope.wing)?;
    writeln!(out, "             {:.5} per rad (Trefftz plane: wake circulation)", r.slope.circulation)?;
    output::timings(out, timings)?;
    let assembly = timings.iter().find(|t| t.0 == "influence").map(|t| t.1).unwrap_or(f64::NAN);
    writeln!(out, "  assembly   {:.2e} panel-pair evaluations per second", r.evaluations as f64 / (1e-3 * assembly))
}
