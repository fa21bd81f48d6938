//! `bemrom response`: the harmonic response to a rigid motion of the wing, its complex
//! lift and moment coefficients (and the sections' lift in JSON).

use std::io::{self, Write};

use clap::{Args, ValueEnum};
use faer::c64;
use serde_json::json;

use bemrom::analysis::{AeroModel, AeroOptions, AeroSolver};
use bemrom::{Error, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// The motion: pitch (nose-up, about --axis) or plunge (up).
    #[arg(long, value_enum, default_value_t = MotionKind::Pitch)]
    motion: MotionKind,
    /// Reduced frequency k = ωb/U.
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    reduced_frequency: f64,
    /// Pitch axis and moment reference, as a fraction of the chord from the leading edge.
    #[arg(long, default_value_t = 0.4, allow_hyphen_values = true)]
    axis: f64,
    /// Which model answers: the ROM (as in flutter), its discrete-time form, or the full-order model.
    #[arg(long, value_enum, default_value_t = SolverKind::Rom)]
    solver: SolverKind,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum MotionKind {
    Pitch,
    Plunge,
}

#[derive(Clone, Copy, ValueEnum)]
enum SolverKind {
    Rom,
    RomDiscrete,
    Full,
}

impl Flags {
    /// The errors of the command's own flags.
    fn errors(&self) -> Vec<Error> {
        let (k, axis) = (self.reduced_frequency, self.axis);
        let mut own = Vec::new();
        if !(k.is_finite() && (0.0..=10.0).contains(&k)) {
            own.push(Error::invalid("reduced_frequency", k, "a finite number in [0, 10]"));
        }
        if !(axis.is_finite() && (-1.0..=2.0).contains(&axis)) {
            own.push(Error::invalid("axis", axis, "a chord fraction in [-1, 2]"));
        }
        own
    }
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let (case, format) = flags.common.checked(&["text", "json"], flags.errors(), Purpose::Aero)?;
    let model = AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {})?;
    let x = flags.axis * model.mesh.chord;
    let m = match flags.motion {
        MotionKind::Pitch => bemrom::aero::motion::pitch(&model.mesh, x),
        MotionKind::Plunge => bemrom::aero::motion::plunge(&model.mesh),
    };
    let which = match flags.solver {
        SolverKind::Rom => AeroSolver::Rom,
        SolverKind::RomDiscrete => AeroSolver::RomDiscrete,
        SolverKind::Full => AeroSolver::FullOrder,
    };
    let r = model.harmonic_response(&m, x, flags.reduced_frequency, which);
    match format.as_str() {
        "json" => {
            let value = json!({
                "motion": if flags.motion == MotionKind::Pitch { "pitch" } else { "plunge" },
                "reduced_frequency": flags.reduced_frequency,
                "axis": flags.axis,
                "cl": [r.cl.re, r.cl.im],
                "cm": [r.cm.re, r.cm.im],
                "section_cl": r.section_cl.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>(),
                "aero_modes": model.modes.len(),
            });
            output::json(out, &value)?
        }
        _ => write_text(out, &flags, r.cl, r.cm)?,
    }
    Ok(())
}

/// The coefficients of lift `cl` and moment `cm`.
fn write_text(out: &mut dyn Write, flags: &Flags, cl: c64, cm: c64) -> io::Result<()> {
    writeln!(
        out,
        "bemrom response: unit {} at k = {}, axis at {} c",
        if flags.motion == MotionKind::Pitch { "pitch (rad, nose-up)" } else { "plunge (b, up)" },
        flags.reduced_frequency,
        flags.axis
    )?;
    writeln!(
        out,
        "  C_L = {:+.5} {:+.5}i   (|C_L| {:.5}, phase {:+.2} deg)",
        cl.re,
        cl.im,
        cl.norm(),
        cl.arg().to_degrees()
    )?;
    writeln!(out, "  C_M = {:+.5} {:+.5}i   about the axis, nose-up", cm.re, cm.im)
}
