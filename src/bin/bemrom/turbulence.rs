//! `bemrom turbulence`: continuous turbulence (von Kármán or Dryden): every output's RMS,
//! Ā and zero-crossing rate N₀, and its spectrum, from the full-order frequency response.

use std::io::{self, Write};

use clap::{Args, ValueEnum};

use bemrom::aeroelastic::turbulence::{Spectrum, TurbulenceResponse, TurbulenceSpec};
use bemrom::{Model, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Clone, Copy, ValueEnum)]
enum Form {
    /// von Kármán's spectrum.
    VonKarman,
    /// Dryden's.
    Dryden,
}

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// σ_w, the RMS vertical gust velocity, in bω_θ.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    intensity: f64,
    /// L, the scale of turbulence, in b (762 m is 500 b of a 1.5 m semichord).
    #[arg(long, default_value_t = 500.0, allow_hyphen_values = true)]
    scale: f64,
    /// The spectrum's form.
    #[arg(long, value_enum, default_value = "von-karman")]
    spectrum: Form,
    /// Speed U/(bω_θ); default 0.8 U_F (the sweep's last speed without a flutter point).
    #[arg(long, allow_hyphen_values = true)]
    speed: Option<f64>,
    /// Hold the structure: the gust's loads on the rigid wing alone.
    #[arg(long)]
    held: bool,
    /// Also draw the gust's and the outputs' spectra to this SVG file.
    #[arg(long)]
    svg: Option<String>,
    /// An output drawn in --svg, by its name in the text (repeatable; default
    /// lift_coefficient, root_bending_moment, root_torque and tip_deflection).
    #[arg(long = "output", value_name = "NAME", requires = "svg")]
    outputs: Vec<String>,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let Flags { common, intensity, scale, spectrum, speed, held, svg, outputs } = flags;
    let spectrum = match spectrum {
        Form::VonKarman => Spectrum::VonKarman,
        Form::Dryden => Spectrum::Dryden,
    };
    let spec = TurbulenceSpec { spectrum, intensity, scale };
    let mut own = spec.check().err().unwrap_or_default();
    if let Some(e) = speed.and_then(|u| bemrom::aeroelastic::export::check_speed(u).err()) {
        own.push(e);
    }
    own.extend(output::check_outputs(&outputs));
    let (case, format) = common.checked(&["text", "json", "csv"], own, Purpose::Flutter)?;
    let model = Model::build(&case, &mut |_| {})?;
    let r = bemrom::analysis::turbulence(&model, &spec, speed, held, &mut |_| {}).map_err(Errors)?;
    if let Some(path) = &svg {
        let names: Vec<&str> = r.outputs.iter().map(|o| o.name.as_str()).collect();
        let title = case.describe();
        output::response_svg(path, &names, &outputs, |s| {
            bemrom::render::psd_figure(&r, s, 1000.0, 640.0, Some(&title))
        })?;
    }
    match format.as_str() {
        "json" => output::json(out, &r)?,
        "csv" => {
            let names: Vec<&str> = r.outputs.iter().map(|o| o.name.as_str()).collect();
            writeln!(out, "k,gust_psd,{}", names.join(","))?;
            for i in 0..r.k.len() {
                let v: Vec<String> = r.outputs.iter().map(|o| format!("{}", o.psd[i])).collect();
                writeln!(out, "{},{},{}", r.k[i], r.gust_psd[i], v.join(","))?;
            }
        }
        _ => write_text(out, &r)?,
    }
    Ok(())
}

fn write_text(out: &mut dyn Write, r: &TurbulenceResponse) -> io::Result<()> {
    let t = &r.turbulence;
    writeln!(
        out,
        "bemrom turbulence: {} spectrum, σ_w = {} bω_θ, L = {} b at U = {:.4} bω_θ{}; the grid holds {:.2} % of σ_w²",
        if t.spectrum == Spectrum::Dryden { "Dryden" } else { "von Kármán" },
        t.intensity,
        t.scale,
        r.speed,
        if r.held { ", structure held" } else { "" },
        100.0 * r.covered
    )?;
    for o in &r.outputs {
        writeln!(
            out,
            "  {:<20} RMS {:.5e}  Ā {:.5e}  N₀ {:.4} per ω_θ⁻¹  ({})",
            o.name, o.rms, o.a_bar, o.crossings, o.unit
        )?;
    }
    Ok(())
}
