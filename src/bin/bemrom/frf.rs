//! `bemrom frf`: the frequency response of the wing's outputs to a vertical gust or to
//! its flap's command, from the full-order aerodynamics: gain and phase over k.

use std::io::{self, Write};

use clap::{Args, ValueEnum};

use bemrom::aeroelastic::response::{FrequencyResponse, ResponseInput};
use bemrom::analysis::FrfSpec;
use bemrom::{Model, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Clone, Copy, ValueEnum)]
enum Input {
    /// A vertical gust w_g (bω_θ), its front at the root's leading edge at t = 0.
    Gust,
    /// The flap's command β_c (rad).
    Flap,
}

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// The input.
    #[arg(long, value_enum, default_value = "gust")]
    input: Input,
    /// Speed U/(bω_θ); default 0.8 U_F (the sweep's last speed without a flutter point).
    #[arg(long, allow_hyphen_values = true)]
    speed: Option<f64>,
    /// The lowest reduced frequency k = ωb/U.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    k_min: f64,
    /// The highest.
    #[arg(long, default_value_t = 2.0, allow_hyphen_values = true)]
    k_max: f64,
    /// The number of frequencies, log-spaced.
    #[arg(long, default_value_t = 60)]
    points: usize,
    /// Hold the structure: the input's loads on the rigid wing alone.
    #[arg(long)]
    held: bool,
    /// Also draw the gain and phase of the outputs against k to this SVG file.
    #[arg(long)]
    svg: Option<String>,
    /// An output drawn in --svg, by its name in the text (repeatable; default
    /// lift_coefficient, root_bending_moment, root_torque and tip_deflection).
    #[arg(long = "output", value_name = "NAME", requires = "svg")]
    outputs: Vec<String>,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let Flags { common, input, speed, k_min, k_max, points, held, svg, outputs } = flags;
    let input = match input {
        Input::Gust => ResponseInput::Gust,
        Input::Flap => ResponseInput::FlapCommand,
    };
    let spec = FrfSpec { input, speed, k_min, k_max, points, held };
    let mut own = spec.check().err().unwrap_or_default();
    own.extend(output::check_outputs(&outputs));
    let (case, format) = common.checked(&["text", "json", "csv"], own, Purpose::Flutter)?;
    let model = Model::build(&case, &mut |_| {})?;
    let r = bemrom::analysis::frequency_response(&model, &spec, &mut |_| {}).map_err(Errors)?;
    if let Some(path) = &svg {
        let names: Vec<&str> = r.outputs.iter().map(|o| o.name.as_str()).collect();
        let to = if input == ResponseInput::Gust { "a gust" } else { "the flap's command" };
        let title = format!("{}: the response to {to}", case.describe());
        output::response_svg(path, &names, &outputs, |s| {
            bemrom::render::bode_figure(&r, s, 1000.0, 640.0, Some(&title))
        })?;
    }
    match format.as_str() {
        "json" => output::json(out, &r)?,
        "csv" => write_csv(out, &r)?,
        _ => write_text(out, &r)?,
    }
    Ok(())
}

fn write_csv(out: &mut dyn Write, r: &FrequencyResponse) -> io::Result<()> {
    let mut header = vec!["k".to_string(), "omega".to_string()];
    for o in &r.outputs {
        header.push(format!("{}_gain", o.name));
        header.push(format!("{}_phase_deg", o.name));
    }
    writeln!(out, "{}", header.join(","))?;
    for i in 0..r.k.len() {
        let mut row = vec![format!("{}", r.k[i]), format!("{}", r.omega[i])];
        for o in &r.outputs {
            row.push(format!("{}", o.gain[i]));
            row.push(format!("{}", o.phase[i]));
        }
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}

fn write_text(out: &mut dyn Write, r: &FrequencyResponse) -> io::Result<()> {
    writeln!(
        out,
        "bemrom frf: {} input ({}) at U = {:.4} bω_θ{}, {} frequencies k = {:.4} … {:.4}",
        r.input,
        r.input_unit,
        r.speed,
        if r.held { ", structure held" } else { "" },
        r.k.len(),
        r.k[0],
        r.k[r.k.len() - 1]
    )?;
    // Each output's largest gain and where.
    for o in &r.outputs {
        let (i, g) = o.gain.iter().enumerate().fold((0, 0.0), |best, (i, g)| if *g > best.1 { (i, *g) } else { best });
        writeln!(
            out,
            "  {:<20} peak gain {:.5e} {} per {} at k = {:.4} (ω = {:.4} ω_θ), phase {:+.1}°",
            o.name, g, o.unit, r.input_unit, r.k[i], r.omega[i], o.phase[i]
        )?;
    }
    Ok(())
}
