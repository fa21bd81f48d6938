//! `bemrom`: the command-line flutter calculator.
//!
//! Every subcommand reads the same configuration as the web page (`--config FILE`, JSON;
//! absent fields take the paper's defaults), then applies the flags on top of it.
//!
//! Each command is a module with its flags and a `run` that resolves the case, calls the
//! library and writes the result through the one formatter:
//!
//! * `main`: the command line and its dispatch, the exit status;
//! * [`common`]: the flags every analysis shares and the [`bemrom::Case`] they resolve to;
//! * [`errors`]: every error of a run, reported at once;
//! * [`output`]: the shared formatter (the timings line, eigenvalues, SI units, JSON, files);
//! * [`timer`]: the wall time of the pipeline's stages;
//! * [`flutter`]: the flutter sweep, U_F, U_D and the margin, with the U-g and U-ω graphs;
//! * [`study`]: a parameter study, U_F, ω_F and U_D against a field;
//! * [`state_space`]: the system at one speed as a state space (JSON, MATLAB, numpy);
//! * [`mode`]: the motion and pressure of one root, and the deformed wing in OBJ;
//! * [`time_response`]: the free response from an initial disturbance;
//! * [`steady`]: the steady lift and the lift-curve slope;
//! * [`aero_modes`]: the aerodynamic eigenmodes, kept and rejected;
//! * [`response`]: the harmonic loads of a rigid motion;
//! * [`frf`]: the frequency response to a gust or to the flap's command;
//! * [`gust`]: a discrete gust's time histories and peak loads;
//! * [`turbulence`]: continuous turbulence: the outputs' RMS, Ā and N₀;
//! * [`typical_section`]: the 2-D typical section of the same parameters;
//! * [`mesh`]: the panel mesh's counts and areas, drawn in SVG, exported in OBJ;
//! * [`config`]: the resolved configuration as JSON, and the parameter table;
//! * [`validate`]: the validation table;
//! * [`serve`]: the web calculator on 127.0.0.1, with its static file server and gzip.

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod aero_modes;
mod common;
mod config;
mod errors;
mod flutter;
mod frf;
mod gust;
mod mesh;
mod mode;
mod output;
mod response;
mod serve;
mod state_space;
mod steady;
mod study;
mod time_response;
mod timer;
mod turbulence;
mod typical_section;
mod validate;

use errors::Errors;

#[derive(Parser)]
#[command(
    name = "bemrom",
    version,
    about = "Panel-method flutter calculator for thick wings and wing-body combinations"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Serves the web calculator (the repository's www/ and pkg/) on 127.0.0.1.
    Serve(serve::Flags),
    /// Steady lift of the wing: C_L at an angle of attack and the lift-curve slope.
    Steady(steady::Flags),
    /// Aerodynamic eigenmodes: the discrete-time eigenvalues z nearest 1 and their
    /// continuous-time values, with the kept ones marked.
    AeroModes(aero_modes::Flags),
    /// Harmonic response to a rigid motion: complex lift and moment coefficients.
    Response(response::Flags),
    /// Flutter analysis: the P-method sweep of the aeroelastic ROM over the speed.
    Flutter(flutter::Flags),
    /// A parameter study: U_F, ω_F and U_D against one numeric field (KEY from the
    /// parameter table), optionally one curve for each value of a second field; the
    /// points run on threads, a structural field keeping the aerodynamic ROM.
    Study(study::Flags),
    /// The aeroelastic system at one speed as a state space, q̄̇ = A q̄ + B u,
    /// y = C q̄ + D u (states q̇, q, c; inputs the modal forces; outputs the tip
    /// deflection and twist and q), with its speed-dependent form P₀, P₁, R₀, R₁, R₂, E.
    /// --format json, matlab (a .m script) or python (numpy); text summarises it.
    StateSpace(state_space::Flags),
    /// The motion and pressure of one root: the flutter mode by default. JSON and CSV
    /// give the complex displacement of every panel corner and ΔC_p on every panel.
    Mode(mode::Flags),
    /// The frequency response of the wing's outputs (C_L, C_m, the root's shear, bending
    /// moment and torque, the tip's deflection, twist and acceleration, a flap's angle and
    /// hinge moment) to a vertical gust or to the flap's command, full order.
    Frf(frf::Flags),
    /// A discrete gust (1-cos of gradient distance H, or a step rising over H): the time
    /// histories of the same outputs and their peaks, from the full-order response.
    Gust(gust::Flags),
    /// Continuous turbulence (von Kármán or Dryden): every output's RMS, Ā and N₀ and
    /// its spectrum, from the full-order response.
    Turbulence(turbulence::Flags),
    /// The free response at one speed from an initial disturbance of the wing, exact
    /// for the linear system (the matrix exponential of the state matrix).
    TimeResponse(time_response::Flags),
    /// The 2-D plunge–pitch typical section of the same Table 1 parameters: the
    /// reference the 3-D results approach as the span grows.
    TypicalSection(typical_section::Flags),
    /// The panel mesh: counts, closure and areas; `--svg` draws it, `--obj` exports it.
    Mesh(mesh::Flags),
    /// Prints the configuration (defaults, the file, and the flags applied) as JSON.
    Config(config::Flags),
    /// Prints the parameter table (Markdown): every configuration field with its
    /// symbol, meaning, unit, default and valid range, as in the README.
    Parameters,
    /// Computes the validation table (analytic and reference values beside ours).
    Validate(validate::Flags),
}

/// Runs a command, writing its output to `out`.
fn run(cli: Cli, out: &mut dyn Write) -> Result<(), Errors> {
    match cli.command {
        Command::Serve(flags) => serve::run(flags, out),
        Command::Steady(flags) => steady::run(flags, out),
        Command::AeroModes(flags) => aero_modes::run(flags, out),
        Command::Response(flags) => response::run(flags, out),
        Command::Flutter(flags) => flutter::run(flags, out),
        Command::Study(flags) => study::run(flags, out),
        Command::StateSpace(flags) => state_space::run(flags, out),
        Command::Mode(flags) => mode::run(flags, out),
        Command::Frf(flags) => frf::run(flags, out),
        Command::Gust(flags) => gust::run(flags, out),
        Command::Turbulence(flags) => turbulence::run(flags, out),
        Command::TimeResponse(flags) => time_response::run(flags, out),
        Command::TypicalSection(flags) => typical_section::run(flags, out),
        Command::Mesh(flags) => mesh::run(flags, out),
        Command::Config(flags) => config::run(flags, out),
        Command::Parameters => config::parameters(out),
        Command::Validate(flags) => validate::run(flags, out),
    }
}

fn main() -> ExitCode {
    // Through one locked handle, with every write error returned (`println!` panics on
    // a closed pipe).
    let mut stdout = std::io::stdout().lock();
    let result = run(Cli::parse(), &mut stdout).and_then(|()| Ok(stdout.flush()?));
    let code = match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader has gone: nothing more to say, and no one to say it to.
        Err(Errors(errors)) if errors.is_empty() => ExitCode::SUCCESS,
        Err(Errors(errors)) => {
            for e in errors {
                eprintln!("error: {e}");
            }
            ExitCode::from(2)
        }
    };
    #[cfg(feature = "audit")]
    audit();
    code
}

/// With `BEMROM_AUDIT` set, the counts of [`bemrom::audit`] as the last line on stderr:
/// tests/cli.rs holds a run to one check of its case and one conversion of its SI
/// structure.
#[cfg(feature = "audit")]
fn audit() {
    if std::env::var_os("BEMROM_AUDIT").is_some() {
        let c = bemrom::audit::counts();
        eprintln!("audit: validations={} si_conversions={}", c.validations, c.si_conversions);
    }
}
