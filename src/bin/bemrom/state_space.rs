//! `bemrom state-space`: the aeroelastic system at one speed as a state space, written
//! as JSON, a MATLAB script or numpy, or summarised in text.

use std::io::Write;

use clap::Args;

use bemrom::aeroelastic::export::StateSpace;
use bemrom::error::short;
use bemrom::Purpose;

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// The speed U/(bω_θ), in (0, 1000]; default the sweep's flutter crossing (the ROM's, where this system is neutral).
    #[arg(long, allow_hyphen_values = true)]
    speed: Option<f64>,
    /// A vertical gust as two more inputs (gust_velocity, gust_acceleration) with the
    /// states of its delay chain.
    #[arg(long)]
    gust: bool,
    /// Write the export to this file instead of standard output.
    #[arg(long)]
    output: Option<String>,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let own = flags.speed.and_then(|u| bemrom::aeroelastic::export::check_speed(u).err()).into_iter().collect();
    let (case, format) = flags.common.checked(&["text", "json", "matlab", "python"], own, Purpose::Flutter)?;
    let s = if flags.gust {
        let model = bemrom::Model::build(&case, &mut |_| {})?;
        bemrom::analysis::gust_state_space(&model, flags.speed, &mut |_| {})?
    } else {
        bemrom::analysis::state_space(&case, flags.speed, &mut |_| {})?
    };
    let text = match format.as_str() {
        "json" => s.to_json() + "\n",
        "matlab" => s.to_matlab(),
        "python" => s.to_python(),
        _ => summary(&s),
    };
    match &flags.output {
        Some(path) => output::file(path, text)?,
        None => write!(out, "{text}")?,
    }
    Ok(())
}

/// The text form of a state-space export: its sizes and names, and the eigenvalues of A,
/// the least stable first.
fn summary(s: &StateSpace) -> String {
    let n = s.states.len();
    let a = faer::Mat::from_fn(n, n, |i, j| s.a[i][j]);
    let mut out = format!(
        "bemrom state-space at U = {} bω_θ: {n} states ({} … {}), {} inputs ({}), {} outputs ({})\n",
        short(s.speed),
        s.states.first().map_or("", |x| x),
        s.states.last().map_or("", |x| x),
        s.inputs.len(),
        s.inputs.join(", "),
        s.outputs.len(),
        s.outputs.join(", ")
    );
    out.push_str("  units: ");
    out.push_str(&s.units);
    out.push('\n');
    match a.eigenvalues() {
        Ok(mut ev) => {
            ev.retain(|z| z.im >= 0.0);
            ev.sort_by(|x, y| y.re.total_cmp(&x.re));
            out.push_str("  eigenvalues of A (upper half plane, least stable first), λ/ω_θ:\n");
            for z in ev.iter().take(12) {
                out.push_str(&format!("    {}\n", output::eigenvalue(z.re, z.im)));
            }
        }
        Err(e) => out.push_str(&format!("  eigenvalues of A: {e:?}\n")),
    }
    out.push_str("  --format json, matlab or python writes the matrices (--output FILE)\n");
    out
}
