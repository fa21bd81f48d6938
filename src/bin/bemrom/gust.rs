//! `bemrom gust`: a discrete gust's (1-cos or step) time histories of the wing's outputs
//! and their peaks, from the full-order frequency response.

use std::io::{self, Write};

use clap::{Args, ValueEnum};

use bemrom::aeroelastic::gust::{GustProfile, GustResponse, GustSpec};
use bemrom::{Model, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Clone, Copy, ValueEnum)]
enum Profile {
    /// (W/2)(1 − cos(πUt/H)) over 0 ≤ Ut ≤ 2H.
    #[value(name = "1-cos")]
    OneMinusCosine,
    /// A rise over H to W, held.
    Step,
}

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// H, the gradient distance in b (half the 1-cos gust's length; the step's rise).
    #[arg(long, default_value_t = 12.5, allow_hyphen_values = true)]
    length: f64,
    /// W, the gust's peak velocity in bω_θ (up).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    amplitude: f64,
    /// The gust's shape.
    #[arg(long, value_enum, default_value = "1-cos")]
    profile: Profile,
    /// Speed U/(bω_θ); default 0.8 U_F (the sweep's last speed without a flutter point).
    #[arg(long, allow_hyphen_values = true)]
    speed: Option<f64>,
    /// Hold the structure: the gust's loads on the rigid wing alone.
    #[arg(long)]
    held: bool,
    /// Also draw the gust and the outputs' histories to this SVG file.
    #[arg(long)]
    svg: Option<String>,
    /// An output drawn in --svg, by its name in the text (repeatable; default
    /// lift_coefficient, root_bending_moment, root_torque and tip_deflection).
    #[arg(long = "output", value_name = "NAME", requires = "svg")]
    outputs: Vec<String>,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let Flags { common, length, amplitude, profile, speed, held, svg, outputs } = flags;
    let profile = match profile {
        Profile::OneMinusCosine => GustProfile::OneMinusCosine,
        Profile::Step => GustProfile::Step,
    };
    let spec = GustSpec { profile, length, amplitude, held };
    let mut own = spec.check().err().unwrap_or_default();
    if let Some(e) = speed.and_then(|u| bemrom::aeroelastic::export::check_speed(u).err()) {
        own.push(e);
    }
    own.extend(output::check_outputs(&outputs));
    let (case, format) = common.checked(&["text", "json", "csv"], own, Purpose::Flutter)?;
    let model = Model::build(&case, &mut |_| {})?;
    let r = bemrom::analysis::gust(&model, &spec, speed, &mut |_| {}).map_err(Errors)?;
    if let Some(path) = &svg {
        let names: Vec<&str> = r.outputs.iter().map(|o| o.name.as_str()).collect();
        // A graph an output below the gust's.
        let height = 200.0 + 190.0 * bemrom::render::select(&names, &outputs)?.len() as f64;
        let title = case.describe();
        output::response_svg(path, &names, &outputs, |s| {
            bemrom::render::gust_figure(&r, s, 1000.0, height, Some(&title))
        })?;
    }
    match format.as_str() {
        "json" => output::json(out, &r)?,
        "csv" => write_csv(out, &r)?,
        _ => write_text(out, &r)?,
    }
    Ok(())
}

fn write_csv(out: &mut dyn Write, r: &GustResponse) -> io::Result<()> {
    let names: Vec<&str> = r.outputs.iter().map(|o| o.name.as_str()).collect();
    writeln!(out, "time,gust_velocity,{}", names.join(","))?;
    for i in 0..r.time.len() {
        let values: Vec<String> = r.outputs.iter().map(|o| format!("{}", o.values[i])).collect();
        writeln!(out, "{},{},{}", r.time[i], r.gust_velocity[i], values.join(","))?;
    }
    Ok(())
}

fn write_text(out: &mut dyn Write, r: &GustResponse) -> io::Result<()> {
    let g = &r.gust;
    writeln!(
        out,
        "bemrom gust: {} gust, H = {} b, W = {} bω_θ at U = {:.4} bω_θ{}; {} samples over {:.1} ω_θ⁻¹{}",
        if g.profile == GustProfile::Step { "step" } else { "1-cos" },
        g.length,
        g.amplitude,
        r.speed,
        if g.held { ", structure held" } else { "" },
        r.time.len(),
        r.time.last().copied().unwrap_or(0.0),
        match r.si {
            // b = (bω_θ)(1/ω_θ).
            Some([seconds, speed]) => format!(
                " (H = {:.2} m, W = {:.3} m/s, U = {:.2} m/s TAS)",
                g.length * speed * seconds,
                g.amplitude * speed,
                r.speed * speed
            ),
            None => String::new(),
        }
    )?;
    for (p, o) in r.peaks.iter().zip(&r.outputs) {
        write!(
            out,
            "  {:<20} max {:+.5e} at t = {:.2}, min {:+.5e} at t = {:.2}  ({})",
            p.name, p.max, p.max_time, p.min, p.min_time, o.unit
        )?;
        // With a structure in SI units: the peaks in N, N·m, m, m/s², the times in s.
        match (&o.si, r.si) {
            (Some(si), Some([seconds, _])) => writeln!(
                out,
                "; {:+.4e} {} at {:.3} s, {:+.4e} {} at {:.3} s",
                p.max * si.factor,
                si.unit,
                p.max_time * seconds,
                p.min * si.factor,
                si.unit,
                p.min_time * seconds
            )?,
            _ => writeln!(out)?,
        }
    }
    Ok(())
}
