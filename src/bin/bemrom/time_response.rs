//! `bemrom time-response`: the free response at one speed from an initial disturbance
//! of the wing, exact for the linear system (the matrix exponential of the state
//! matrix): the tip's deflection and twist against time.

use std::io::{self, Write};

use clap::Args;

use bemrom::aeroelastic::time_response::{TimeResponse, TimeResponseSpec};
use bemrom::error::short;
use bemrom::{Model, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// Speed U/(bω_θ).
    #[arg(long, allow_hyphen_values = true)]
    speed: f64,
    /// Duration in periods of ω_θ (t ω_θ/2π).
    #[arg(long, default_value_t = 20.0, allow_hyphen_values = true)]
    duration: f64,
    /// The disturbance: tip-twist, tip-plunge or mode:N.
    #[arg(long, default_value = "tip-twist")]
    initial: String,
    /// Its size: tip twist in rad, tip deflection in b, or the modal coordinate.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    amplitude: f64,
    /// Samples a period of ω_θ.
    #[arg(long, default_value_t = 40)]
    samples_per_period: usize,
    /// Also draw the tip deflection and twist against time to this SVG file.
    #[arg(long)]
    svg: Option<String>,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let Flags { common, speed, duration, initial, amplitude, samples_per_period, svg } = flags;
    let spec = TimeResponseSpec { speed, duration, initial, amplitude, samples_per_period };
    let own = spec.check().err().unwrap_or_default();
    let (case, format) = common.checked(&["text", "json", "csv"], own, Purpose::Flutter)?;
    let model = Model::build(&case, &mut |_| {})?;
    let r = model.time_response(&spec).map_err(Errors)?;
    if let Some(path) = &svg {
        let title = format!("{}, U = {} bω_θ, from {}", case.describe(), short(speed), r.initial);
        let figure = bemrom::render::time_response_figure(&r, 1000.0, 420.0, Some(&title));
        output::file(path, bemrom::render::svg::to_svg(&figure))?;
    }
    match format.as_str() {
        "json" => output::json(out, &r)?,
        "csv" => {
            writeln!(out, "time,tip_deflection,tip_twist")?;
            for i in 0..r.time.len() {
                writeln!(out, "{},{},{}", r.time[i], r.tip_deflection[i], r.tip_twist[i])?;
            }
        }
        _ => write_text(out, &r, speed)?,
    }
    Ok(())
}

fn write_text(out: &mut dyn Write, r: &TimeResponse, speed: f64) -> io::Result<()> {
    let n = r.time.len() - 1;
    writeln!(
        out,
        "bemrom time-response: U = {} bω_θ from {} ({}), {} periods of ω_θ",
        short(speed),
        r.initial,
        short(r.amplitude),
        short(r.time[n])
    )?;
    writeln!(
        out,
        "  least-stable root: branch {}, λ/ω_θ = {} ({})",
        r.branch,
        output::eigenvalue(r.eigenvalue[0], r.eigenvalue[1]),
        if r.eigenvalue[0] < 0.0 { "decays" } else { "grows" }
    )?;
    writeln!(out, "  at the end: tip deflection {:+.5e} b, tip twist {:+.5e} rad", r.tip_deflection[n], r.tip_twist[n])
}
