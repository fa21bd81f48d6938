//! `bemrom gust`: a discrete gust's (1-cos or step) time histories of the wing's outputs
//! and their peaks, from the full-order frequency response.

use std::io::{self, Write};

use clap::{Args, ValueEnum};

use bemrom::aeroelastic::design_gust::{DesignGust, DesignSpeed, Rule};
use bemrom::aeroelastic::gust::{GustProfile, GustResponse, GustSpec, TunedGust, TunedSpec};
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

#[derive(Clone, Copy, ValueEnum)]
enum Design {
    /// CS-25.341(a): U_ref F_g (H/107 m)^{1/6} at the altitude, H from 9 to 107 m.
    #[value(name = "cs-25")]
    Cs25,
    /// CS-23.341: K_g U_de at the altitude, H = 12.5 c̄.
    #[value(name = "cs-23")]
    Cs23,
}

#[derive(Clone, Copy, ValueEnum)]
enum Condition {
    /// At V_C: the rule's velocity.
    Cruise,
    /// At V_D: half of it.
    Dive,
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
    /// H in m (with --structure): replaces --length.
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    length_m: Option<f64>,
    /// W as an equivalent airspeed in m/s (with --structure): replaces --amplitude.
    #[arg(long, value_name = "M_PER_S", allow_hyphen_values = true)]
    amplitude_eas: Option<f64>,
    /// A certification rule's design gust (with --structure and --altitude): its
    /// velocity replaces --amplitude (CS-23's length --length too).
    #[arg(long, value_enum)]
    design: Option<Design>,
    /// The design speed the rule's gust is met at.
    #[arg(long, value_enum, default_value = "cruise")]
    condition: Condition,
    /// CS-25's flight profile alleviation factor F_g, in (0, 1].
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    flight_profile_factor: f64,
    /// CS-23's wing loading W/S in N/m² (for Pratt's K_g).
    #[arg(long, value_name = "N_PER_M2", default_value_t = 2000.0, allow_hyphen_values = true)]
    wing_loading: f64,
    /// The tuned gust: each output's peaks over a sweep of H (--lengths) instead of one
    /// gust's histories.
    #[arg(long)]
    tuned: bool,
    /// The sweep of --tuned, MIN:MAX:N in b (default 9 to 107 m with --design cs-25,
    /// else 2.5:100:12).
    #[arg(long)]
    lengths: Option<String>,
    /// Also draw the gust and the outputs' histories (with --tuned: their peaks against
    /// H) to this SVG file.
    #[arg(long)]
    svg: Option<String>,
    /// An output drawn in --svg, by its name in the text (repeatable; default
    /// lift_coefficient, root_bending_moment, root_torque and tip_deflection).
    #[arg(long = "output", value_name = "NAME", requires = "svg")]
    outputs: Vec<String>,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let Flags {
        common,
        length,
        amplitude,
        profile,
        speed,
        held,
        length_m,
        amplitude_eas,
        design,
        condition,
        flight_profile_factor,
        wing_loading,
        tuned,
        lengths,
        svg,
        outputs,
    } = flags;
    let profile = match profile {
        Profile::OneMinusCosine => GustProfile::OneMinusCosine,
        Profile::Step => GustProfile::Step,
    };
    let design = design.map(|rule| DesignGust {
        rule: match rule {
            Design::Cs25 => Rule::Cs25,
            Design::Cs23 => Rule::Cs23,
        },
        condition: match condition {
            Condition::Cruise => DesignSpeed::Cruise,
            Condition::Dive => DesignSpeed::Dive,
        },
        flight_profile_factor,
        wing_loading,
    });
    let gust = GustSpec { profile, length, amplitude, held, design, length_m, amplitude_eas };
    if tuned {
        let (spec, mut errors) = tuned_spec(gust, lengths.as_deref());
        errors.extend(output::check_outputs(&outputs));
        let (model, format) = built(common, errors, speed, &spec.gust)?;
        let r = bemrom::analysis::tuned_gust(&model, &spec, speed, &mut |_| {}).map_err(Errors)?;
        if let Some(path) = &svg {
            let names: Vec<&str> = r.outputs.iter().map(|o| o.name.as_str()).collect();
            let height = 120.0 + 190.0 * bemrom::render::select(&names, &outputs)?.len() as f64;
            let title = model.case().describe();
            output::response_svg(path, &names, &outputs, |s| {
                bemrom::render::tuned_figure(&r, s, 1000.0, height, Some(&title))
            })?;
        }
        return match format.as_str() {
            "json" => Ok(output::json(out, &r)?),
            "csv" => Ok(write_tuned_csv(out, &r)?),
            _ => Ok(write_tuned_text(out, &r)?),
        };
    }
    let mut errors = gust.check().err().unwrap_or_default();
    if lengths.is_some() {
        errors.push(bemrom::Error::invalid("lengths", "without --tuned", "--tuned beside it (a sweep of H)"));
    }
    errors.extend(output::check_outputs(&outputs));
    let (model, format) = built(common, errors, speed, &gust)?;
    let r = bemrom::analysis::gust(&model, &gust, speed, &mut |_| {}).map_err(Errors)?;
    if let Some(path) = &svg {
        let names: Vec<&str> = r.outputs.iter().map(|o| o.name.as_str()).collect();
        // A graph an output below the gust's.
        let height = 200.0 + 190.0 * bemrom::render::select(&names, &outputs)?.len() as f64;
        let title = model.case().describe();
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

/// The model of the case, its flags' errors (`own`) and the speed's reported with the
/// case's, all at once, and the gust's SI fields against the case's units: every check
/// before any work.
fn built(
    common: Common,
    mut own: Vec<bemrom::Error>,
    speed: Option<f64>,
    gust: &GustSpec,
) -> Result<(Model, String), Errors> {
    if let Some(e) = speed.and_then(|u| bemrom::aeroelastic::export::check_speed(u).err()) {
        own.push(e);
    }
    let (case, format) = common.checked(&["text", "json", "csv"], own, Purpose::Flutter)?;
    gust.check_reference(case.si())?;
    Ok((Model::build(&case, &mut |_| {})?, format))
}

/// The sweep of `--tuned` and its fields' errors.
fn tuned_spec(gust: GustSpec, lengths: Option<&str>) -> (TunedSpec, Vec<bemrom::Error>) {
    let mut spec = TunedSpec { gust, ..TunedSpec::default() };
    let mut errors = Vec::new();
    if let Some(text) = lengths {
        let parts: Vec<&str> = text.split(':').collect();
        match parts.as_slice() {
            [a, b, n] => match (a.parse::<f64>(), b.parse::<f64>(), n.parse::<usize>()) {
                (Ok(a), Ok(b), Ok(n)) => {
                    (spec.length_min, spec.length_max, spec.count) = (Some(a), Some(b), n);
                }
                _ => errors.push(bemrom::Error::invalid(
                    "lengths",
                    bemrom::error::quoted(text),
                    "MIN:MAX:N, e.g. 5:100:12",
                )),
            },
            _ => {
                errors.push(bemrom::Error::invalid("lengths", bemrom::error::quoted(text), "MIN:MAX:N, e.g. 5:100:12"))
            }
        }
    }
    errors.extend(spec.check().err().unwrap_or_default());
    (spec, errors)
}

fn write_tuned_csv(out: &mut dyn Write, r: &TunedGust) -> io::Result<()> {
    let names: Vec<String> =
        r.outputs.iter().flat_map(|o| [format!("{}_max", o.name), format!("{}_min", o.name)]).collect();
    writeln!(out, "length,gust_velocity,{}", names.join(","))?;
    for i in 0..r.lengths.len() {
        let values: Vec<String> =
            r.outputs.iter().flat_map(|o| [format!("{}", o.max[i]), format!("{}", o.min[i])]).collect();
        writeln!(out, "{},{},{}", r.lengths[i], r.amplitudes[i], values.join(","))?;
    }
    Ok(())
}

fn write_tuned_text(out: &mut dyn Write, r: &TunedGust) -> io::Result<()> {
    writeln!(
        out,
        "bemrom gust --tuned: {} gusts, H = {:.4} … {:.4} b at U = {:.4} bω_θ{}",
        r.lengths.len(),
        r.lengths.first().copied().unwrap_or(0.0),
        r.lengths.last().copied().unwrap_or(0.0),
        r.speed,
        match r.si {
            Some([seconds, speed]) => format!(
                " (H = {:.2} … {:.2} m, U = {:.2} m/s TAS)",
                r.lengths.first().copied().unwrap_or(0.0) * speed * seconds,
                r.lengths.last().copied().unwrap_or(0.0) * speed * seconds,
                r.speed * speed
            ),
            None => String::new(),
        }
    )?;
    for o in &r.outputs {
        let i = r.lengths.iter().position(|&h| h == o.critical_length).unwrap_or(0);
        let worst = if o.max[i].abs() >= o.min[i].abs() { o.max[i] } else { o.min[i] };
        write!(
            out,
            "  {:<20} tuned H = {:.3} b (W = {:.4} bω_θ): {:+.5e} {}",
            o.name, o.critical_length, r.amplitudes[i], worst, o.unit
        )?;
        match (&o.si, r.si) {
            (Some(si), Some([seconds, speed])) => {
                let (h, w) = (o.critical_length * speed * seconds, r.amplitudes[i] * speed);
                writeln!(out, "; H = {h:.2} m, W = {w:.2} m/s: {:+.4e} {}", worst * si.factor, si.unit)?
            }
            _ => writeln!(out)?,
        }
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
