//! `bemrom mode`: the motion and pressure of one root (the flutter mode by default):
//! its tip and section in text, every panel corner's complex displacement and every
//! panel's ΔC_p in JSON and CSV, and the deformed wing in OBJ frames on request.

use std::io::{self, Write};

use clap::Args;

use bemrom::aeroelastic::mode_shape::RootMode;
use bemrom::error::short;
use bemrom::{Error, Model, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// Speed U/(bω_θ) of the root; 0 for the in-vacuo mode (default: U_F).
    #[arg(long, allow_hyphen_values = true)]
    speed: Option<f64>,
    /// The branch (its in-vacuo mode, 1 = the lowest; default: the flutter branch).
    #[arg(long)]
    branch: Option<usize>,
    /// Span station of the section reported beside the tip, fraction of the span.
    #[arg(long, allow_hyphen_values = true)]
    station: Option<f64>,
    /// Write the deformed wing to Wavefront OBJ: FILE, or FILE_k.obj for k = 0 …
    /// frames−1 over one period.
    #[arg(long)]
    obj: Option<String>,
    /// Frames over one period for --obj.
    #[arg(long, default_value_t = 1)]
    frames: usize,
    /// Largest displacement in the OBJ frames, in semichords.
    #[arg(long, default_value_t = 0.3, allow_hyphen_values = true)]
    scale: f64,
}

impl Flags {
    /// The errors of the command's own flags.
    fn errors(&self) -> Vec<Error> {
        let mut own = Vec::new();
        if !(1..=360).contains(&self.frames) {
            own.push(Error::invalid("frames", self.frames, "an integer in [1, 360]"));
        }
        if !(self.scale.is_finite() && self.scale > 0.0 && self.scale <= 100.0) {
            own.push(Error::invalid("scale", short(self.scale), "a displacement in (0, 100] semichords"));
        }
        own
    }
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let (case, format) = flags.common.checked(&["text", "json", "csv"], flags.errors(), Purpose::Flutter)?;
    let model = Model::build(&case, &mut |_| {})?;
    let (speed, branch) = speed_and_branch(&model, flags.speed, flags.branch)?;
    let m = model.root(speed, branch, flags.station)?;
    if let Some(path) = &flags.obj {
        let mesh = &model.aero().mesh;
        for k in 0..flags.frames {
            let phase = 2.0 * std::f64::consts::PI * k as f64 / flags.frames as f64;
            let text = bemrom::render::deformed_obj(mesh, &m, phase, flags.scale);
            let file = if flags.frames == 1 { path.clone() } else { frame_path(path, k) };
            output::file(&file, text)?;
        }
    }
    match format.as_str() {
        "json" => output::json(out, &m)?,
        "csv" => write_csv(out, &model, &m)?,
        _ => write_text(out, &m, speed, branch)?,
    }
    Ok(())
}

/// The root's speed and branch: those given, else the flutter point's (the ROM's
/// crossing, where its root is neutral: `FlutterPoint::neutral_speed`).
fn speed_and_branch(model: &Model, speed: Option<f64>, branch: Option<usize>) -> Result<(f64, usize), Error> {
    if let (Some(u), Some(b)) = (speed, branch) {
        return Ok((u, b));
    }
    let f = model.analyze(false, &mut |_| {})?.sweep.flutter;
    match (speed, f) {
        (Some(u), f) => Ok((u, branch.or(f.map(|f| f.branch)).unwrap_or(1))),
        (None, Some(f)) => Ok((f.neutral_speed(), branch.unwrap_or(f.branch))),
        (None, None) => Err(Error::invalid(
            "speed",
            "none given",
            "a speed: there is no flutter point in the swept range to default to",
        )),
    }
}

/// A line each panel corner: its position, complex displacement and its panel's ΔC_p.
fn write_csv(out: &mut dyn Write, model: &Model, m: &RootMode) -> io::Result<()> {
    writeln!(out, "panel,corner,x,y,z,dx_re,dy_re,dz_re,dx_im,dy_im,dz_im,cp_re,cp_im")?;
    for (p, panel) in model.aero().mesh.panels.iter().enumerate() {
        for (c, r) in panel.corners.iter().enumerate() {
            let i = 12 * p + 3 * c;
            let (re, im) = (&m.displacement_re[i..i + 3], &m.displacement_im[i..i + 3]);
            writeln!(
                out,
                "{p},{c},{},{},{},{},{},{},{},{},{},{},{}",
                r.x, r.y, r.z, re[0], re[1], re[2], im[0], im[1], im[2], m.cp_re[p], m.cp_im[p]
            )?;
        }
    }
    Ok(())
}

fn write_text(out: &mut dyn Write, m: &RootMode, speed: f64, branch: usize) -> io::Result<()> {
    let [re, im] = m.eigenvalue;
    let amp = |v: [f64; 2]| v[0].hypot(v[1]);
    writeln!(out, "bemrom mode: branch {branch} at U = {} bω_θ", short(speed))?;
    writeln!(out, "  eigenvalue λ/ω_θ = {} (damping Re λ, frequency Im λ)", output::eigenvalue(re, im))?;
    for (name, s) in [("tip", &m.tip), ("section", &m.section)] {
        writeln!(
            out,
            "  {name:<8} y = {:.4} b: plunge {:.4} b, twist {:.4} rad ({:.2} deg), twist leads plunge by {:+.1} deg",
            s.station,
            amp(s.plunge),
            amp(s.twist),
            amp(s.twist).to_degrees(),
            s.phase_deg
        )?;
    }
    let peak = m.cp_re.iter().zip(&m.cp_im).map(|(a, b)| a.hypot(*b)).fold(0.0, f64::max);
    writeln!(out, "  |ΔC_p|   up to {peak:.4} per b of the largest displacement (1 b)")
}

/// `dir/name_k.ext` for frame k of `dir/name.ext` (`name_k` without an extension).
fn frame_path(path: &str, k: usize) -> String {
    let p = std::path::Path::new(path);
    let stem = p.file_stem().map_or(String::new(), |s| s.to_string_lossy().into_owned());
    let name = match p.extension() {
        Some(ext) => format!("{stem}_{k}.{}", ext.to_string_lossy()),
        None => format!("{stem}_{k}"),
    };
    p.with_file_name(name).to_string_lossy().into_owned()
}
