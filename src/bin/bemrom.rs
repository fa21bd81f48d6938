//! `bemrom`: the command-line flutter calculator.
//!
//! Every subcommand reads the same configuration as the web page (`--config FILE`, JSON;
//! absent fields take the paper's defaults), then applies the flags on top of it.

use std::io::Write;
use std::process::ExitCode;
use std::time::Instant;

use clap::{Args, Parser, Subcommand, ValueEnum};
use serde_json::json;

use bemrom::analysis::steady_wing;
use bemrom::analysis::{AeroModel, AeroOptions, AeroSolver};
use bemrom::case::SiStructure;
use bemrom::config::{schema, Config};
use bemrom::error::short;
use bemrom::reference::validation::{
    flutter_table, markdown, planform_table, steady_table, typical_section_table, unsteady_table, wing_body_table,
};
use bemrom::structure::air::{structure_in_air, Air, SiReference};
use bemrom::{Case, Error, Purpose, Sources};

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
    Serve {
        /// Port to listen on; 0 picks a free one.
        #[arg(long, default_value_t = 8080)]
        port: u16,
        /// Directory holding www/ and pkg/ (default: the source tree bemrom was built
        /// from, else the current directory).
        #[arg(long)]
        root: Option<std::path::PathBuf>,
    },
    /// Steady lift of the wing: C_L at an angle of attack and the lift-curve slope.
    Steady {
        #[command(flatten)]
        common: Common,
        /// Angle of attack in degrees.
        #[arg(long, default_value_t = 5.0, allow_hyphen_values = true)]
        alpha_deg: f64,
    },
    /// Aerodynamic eigenmodes: the discrete-time eigenvalues z nearest 1 and their
    /// continuous-time values, with the kept ones marked.
    AeroModes {
        #[command(flatten)]
        common: Common,
        /// Also list this many rejected eigenvalues beyond the kept ones.
        #[arg(long, default_value_t = 10)]
        extra: usize,
    },
    /// Harmonic response to a rigid motion: complex lift and moment coefficients.
    Response {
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
    },
    /// Flutter analysis: the P-method sweep of the aeroelastic ROM over the speed.
    Flutter {
        #[command(flatten)]
        common: Common,
        /// Include every root at every speed in the JSON output.
        #[arg(long)]
        all_roots: bool,
        /// Also write the U-g and U-ω graphs to this SVG file.
        #[arg(long)]
        svg: Option<String>,
        /// Estimate the discretisation error of U_F from two more runs, with 1.5× the
        /// chordwise panels and 1.5× the strips (JSON: flutter.speed_error; docs/validation.md).
        #[arg(long)]
        error_estimate: bool,
    },
    /// A parameter study: U_F, ω_F and U_D against one numeric field (KEY from the
    /// parameter table), optionally one curve for each value of a second field; the
    /// points run on threads, a structural field keeping the aerodynamic ROM.
    Study {
        #[command(flatten)]
        common: Common,
        /// The field to vary (a key of `bemrom parameters`, e.g. aspect_ratio, x_alpha).
        #[arg(long)]
        param: String,
        /// Its values: MIN:MAX:N (N evenly spaced, ends included) or V1,V2,….
        #[arg(long, allow_hyphen_values = true)]
        values: String,
        /// A second field and its values, one curve each: KEY=V1,V2,… (e.g.
        /// body_diameter_ratio=0,0.4).
        #[arg(long, value_name = "KEY=V1,V2")]
        series: Option<String>,
        /// Also draw U_F and ω_F against the field to this SVG file.
        #[arg(long)]
        svg: Option<String>,
    },
    /// The aeroelastic system at one speed as a state space, q̄̇ = A q̄ + B u,
    /// y = C q̄ + D u (states q̇, q, c; inputs the modal forces; outputs the tip
    /// deflection and twist and q), with its speed-dependent form P₀, P₁, R₀, R₁, R₂, E.
    /// --format json, matlab (a .m script) or python (numpy); text summarises it.
    StateSpace {
        #[command(flatten)]
        common: Common,
        /// The speed U/(bω_θ), in (0, 1000]; default the flutter speed of the sweep.
        #[arg(long, allow_hyphen_values = true)]
        speed: Option<f64>,
        /// Write the export to this file instead of standard output.
        #[arg(long)]
        output: Option<String>,
    },
    /// The motion and pressure of one root: the flutter mode by default. JSON and CSV
    /// give the complex displacement of every panel corner and ΔC_p on every panel.
    Mode {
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
    },
    /// The free response at one speed from an initial disturbance of the wing, exact
    /// for the linear system (the matrix exponential of the state matrix).
    TimeResponse {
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
    },
    /// The 2-D plunge–pitch typical section of the same Table 1 parameters: the
    /// reference the 3-D results approach as the span grows.
    TypicalSection {
        #[command(flatten)]
        common: Common,
        /// Aerodynamics: theodorsen (exact, p-k), jones (two-lag, P-method) or steady.
        #[arg(long, default_value = "theodorsen")]
        aero: String,
    },
    /// The panel mesh: counts, closure and areas; `--svg` draws it, `--obj` exports it.
    Mesh {
        #[command(flatten)]
        common: Common,
        /// Write an axonometric picture of the mesh (the half model, as analysed) to this
        /// SVG file.
        #[arg(long)]
        svg: Option<String>,
        /// Write the panels (both halves) to this Wavefront OBJ file.
        #[arg(long)]
        obj: Option<String>,
    },
    /// Prints the configuration (defaults, the file, and the flags applied) as JSON.
    Config {
        #[command(flatten)]
        common: Common,
    },
    /// Prints the parameter table (Markdown): every configuration field with its
    /// symbol, meaning, unit, default and valid range, as in the README.
    Parameters,
    /// Computes the validation table (analytic and reference values beside ours).
    Validate {
        /// Output format.
        #[arg(long, value_enum, default_value_t = TableFormat::Markdown)]
        format: TableFormat,
    },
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

#[derive(Clone, Copy, ValueEnum)]
enum TableFormat {
    Markdown,
    Json,
}

/// Flags shared by every analysis: they override the configuration file.
#[derive(Args)]
struct Common {
    /// JSON configuration file (fields as in `bemrom config`).
    #[arg(long)]
    config: Option<String>,
    /// The configuration's fields: one flag each, from the parameter table.
    #[command(flatten)]
    fields: FieldFlags,
    /// Any configuration field, KEY=VALUE (dotted keys for nested fields, e.g.
    /// fuselage.length=8); may be repeated. Applied after the field flags.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Speeds of the sweep, MIN:MAX:N (U/(bω_θ)): speeds.min, speeds.max, speeds.count.
    #[arg(long, allow_hyphen_values = true)]
    speeds: Option<String>,
    /// A structure in SI units (JSON: ei, gj, mass, inertia, elastic_axis,
    /// centre_of_gravity, chord, semispan, density; optionally the tip's ei_tip, gj_tip,
    /// mass_tip, inertia_tip, linear from the root); it replaces the Table 1 parameters,
    /// the beam's taper and the aspect ratio, and results are also printed in m/s and Hz.
    #[arg(long)]
    structure: Option<String>,
    /// The air of a --structure: the 1976 standard atmosphere at this geometric altitude,
    /// in km (0 to 20); it replaces the structure's density.
    #[arg(long, value_name = "KM", allow_hyphen_values = true)]
    altitude: Option<f64>,
    /// The air of a --structure: this density in kg/m³; it replaces the structure's.
    #[arg(long, value_name = "KG_PER_M3", allow_hyphen_values = true)]
    density: Option<f64>,
    /// The design dive speed V_D of a --structure as an equivalent airspeed in m/s
    /// (sets design_dive_speed, in bω_θ, for the flutter margin).
    #[arg(long, value_name = "M_PER_S", allow_hyphen_values = true)]
    dive_speed_eas: Option<f64>,
    /// Output format: text or json (flutter also csv; state-space json, matlab, python).
    #[arg(long, default_value = "text")]
    format: String,
}

/// One `--flag VALUE` per parameter of the table ([`schema::PARAMS`]): the flag is the
/// key with `-` for `.` and `_`, its help the parameter's meaning, unit and range, its
/// values for a choice the table's. Parsed by [`schema::set`] like `--set`.
struct FieldFlags {
    /// (key, text) for every flag given, in the table's order.
    given: Vec<(&'static str, String)>,
}

impl clap::FromArgMatches for FieldFlags {
    fn from_arg_matches(matches: &clap::ArgMatches) -> Result<Self, clap::Error> {
        let given = schema::PARAMS
            .iter()
            .filter_map(|p| matches.get_one::<String>(p.key).map(|v| (p.key, v.clone())))
            .collect();
        Ok(FieldFlags { given })
    }
    fn update_from_arg_matches(&mut self, matches: &clap::ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(matches)?;
        Ok(())
    }
}

impl Args for FieldFlags {
    fn augment_args(mut cmd: clap::Command) -> clap::Command {
        for p in schema::PARAMS.iter() {
            let unit = if p.unit.is_empty() || p.unit == "–" { String::new() } else { format!(", in {}", p.unit) };
            let mut arg = clap::Arg::new(p.key)
                .long(p.flag())
                .value_name(p.kind().to_uppercase())
                .help(format!("{} {}{unit}: {} (default {})", p.symbol, p.meaning, p.valid(), p.default_value()))
                .help_heading("Configuration");
            // `--aspect-ratio -1` or `-inf` reaches the range check, which names the
            // field, instead of clap's "unexpected argument".
            if !matches!(p.access, schema::Access::Choice { .. }) {
                arg = arg.allow_hyphen_values(true);
            }
            if let Some(alias) = p.alias {
                arg = arg.visible_alias(alias);
            }
            if let schema::Access::Choice { choices, .. } = p.access {
                arg = arg.value_parser(clap::builder::PossibleValuesParser::new(choices.iter().map(|c| c.value)));
            }
            cmd = cmd.arg(arg);
        }
        cmd
    }
    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl Common {
    /// The case: defaults or the file, the field flags, `--set`, `--speeds`,
    /// `--structure` in its air; every error at once ([`Case::from_sources`]).
    fn case(&self, purpose: Purpose) -> Result<Case, Errors> {
        let config = match &self.config {
            Some(path) => {
                let text = bemrom::config::read_file(path)?;
                Config::from_json_all(&text).map_err(|errors| {
                    let in_file = |e| match e {
                        Error::Parse { message } => Error::Parse { message: format!("{path}: {message}") },
                        Error::UnknownKey { key, hint } => Error::Parse {
                            message: format!("{path}: {}", bemrom::error::unknown_key_text(&key, &hint)),
                        },
                        e => e,
                    };
                    Errors(errors.into_iter().map(in_file).collect())
                })?
            }
            None => Config::default(),
        };
        let sources = Sources {
            config,
            fields: self.fields.given.iter().map(|(k, v)| (k.to_string(), v.clone())).collect(),
            pairs: self.set.clone(),
            speeds: self.speeds.clone(),
            structure: self.structure()?,
            purpose,
        };
        Case::from_sources(&sources).map_err(Errors)
    }

    /// The `--structure` file in the air of `--altitude` or `--density` (else its own
    /// density), with `--dive-speed-eas`; the air's flags without a structure are an
    /// error of theirs.
    fn structure(&self) -> Result<Option<SiStructure>, Error> {
        let air = Air::from_fields(self.altitude, self.density)?;
        let Some(path) = &self.structure else {
            let flag = match (air, self.dive_speed_eas) {
                (Some(Air::Altitude(_)), _) => Some(("altitude", "--altitude")),
                (Some(Air::Density(_)), _) => Some(("density", "--density")),
                (None, Some(_)) => Some(("dive_speed_eas", "--dive-speed-eas")),
                (None, None) => None,
            };
            return match flag {
                Some((name, flag)) => Err(Error::invalid(
                    name,
                    format!("{flag} without --structure"),
                    "a --structure file in SI units beside it (the dimensionless analysis has no air)",
                )),
                None => Ok(None),
            };
        };
        let text = bemrom::config::read_file(path)?;
        let (structure, atmosphere) = structure_in_air(&text, air).map_err(|e| match e {
            Error::Parse { message } => Error::Parse { message: format!("{path}: {message}") },
            e => e,
        })?;
        Ok(Some(SiStructure { structure, atmosphere, dive_speed_eas: self.dive_speed_eas }))
    }

    /// The case and the output format (one of `formats`), checked before any work with
    /// the errors of the command's own flags (`own`): every error at once.
    fn checked(&self, formats: &[&str], mut own: Vec<Error>, purpose: Purpose) -> Result<(Case, String), Errors> {
        if !formats.contains(&self.format.as_str()) {
            own.insert(0, Error::invalid("format", bemrom::error::quoted(&self.format), format!("one of {formats:?}")));
        }
        match self.case(purpose) {
            Ok(case) if own.is_empty() => Ok((case, self.format.clone())),
            Ok(_) => Err(Errors(own)),
            Err(Errors(mut errors)) => {
                errors.extend(own);
                Err(Errors(errors))
            }
        }
    }
}

/// Records the wall time of each stage as the pipeline announces it.
struct StageTimer {
    start: Instant,
    marks: Vec<(String, Instant)>,
}

impl StageTimer {
    fn new() -> Self {
        StageTimer { start: Instant::now(), marks: Vec::new() }
    }
    fn stage(&mut self, name: &str) {
        self.marks.push((name.to_string(), Instant::now()));
    }
    /// Milliseconds per stage (the report's unit), then the total.
    fn finish(&self) -> Vec<(String, f64)> {
        let ms = |t: Instant| 1e3 * (t - self.start).as_secs_f64();
        let starts: Vec<(String, f64)> = self.marks.iter().map(|(name, t)| (name.clone(), ms(*t))).collect();
        let end = ms(Instant::now());
        let mut out = bemrom::report::stage_durations(&starts, end);
        out.push(("total".into(), end));
        out
    }
}

/// `bemrom serve`: binds, prints the URL (flushed, so that a test reading the pipe
/// sees it at once) and serves until killed.
fn serve(stdout: &mut dyn Write, port: u16, root: Option<std::path::PathBuf>) -> Result<(), Errors> {
    let root = root.unwrap_or_else(|| {
        // A `cargo install`ed binary keeps its build's source path; when that tree is
        // gone, serve the current directory.
        let built = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        if built.join("www").is_dir() {
            built
        } else {
            std::path::PathBuf::from(".")
        }
    });
    for dir in bemrom::serve::SERVED {
        if !root.join(dir).is_dir() {
            return Err(Error::Io {
                message: format!("{}: no {dir}/ directory to serve (use --root)", root.display()),
            }
            .into());
        }
    }
    let io = |e: std::io::Error| Error::Io { message: format!("serve on 127.0.0.1:{port}: {e}") };
    let listener = bemrom::serve::bind(port).map_err(io)?;
    let port = listener.local_addr().map_err(io)?.port();
    writeln!(
        stdout,
        "bemrom serve: the calculator at http://127.0.0.1:{port}/ (serving {}/www and pkg; Ctrl-C stops)",
        root.display()
    )?;
    stdout.flush()?;
    Ok(bemrom::serve::run(listener, root).map_err(io)?)
}

/// Runs a command, writing its output to `stdout`.
fn run(cli: Cli, stdout: &mut dyn Write) -> Result<(), Errors> {
    match cli.command {
        Command::Serve { port, root } => serve(stdout, port, root)?,
        Command::Steady { common, alpha_deg } => {
            let (case, format) = common.checked(&["text", "json"], Vec::new(), Purpose::Steady)?;
            let cfg = case.config();
            let mut timer = StageTimer::new();
            let r = steady_wing(&case, alpha_deg, &mut |s| timer.stage(s))?;
            let timings = timer.finish();
            let (nc, ns) = case.panels();
            let total = timings.last().map(|t| t.1).unwrap_or(0.0);
            let assembly = timings.iter().find(|t| t.0 == "influence").map(|t| t.1).unwrap_or(f64::NAN);
            match format.as_str() {
                "json" => {
                    let t: serde_json::Map<String, serde_json::Value> =
                        timings.iter().map(|(k, v)| (k.clone(), json!(v))).collect();
                    let out = json!({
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
                        "timings": t,
                        "config": cfg,
                    });
                    writeln!(stdout, "{}", serde_json::to_string_pretty(&out).expect("JSON value serialises"))?;
                }
                _ => {
                    writeln!(
                        stdout,
                        "bemrom steady: {}, aspect ratio {} (semispan/chord)",
                        case.describe(),
                        cfg.aspect_ratio
                    )?;
                    writeln!(
                        stdout,
                        "  panels     {} body ({} × {} per surface + {} tip cap{}), {} wake",
                        r.mesh.body_panels(),
                        nc,
                        ns,
                        nc,
                        match r.mesh.body_panels() - (2 * nc * ns + nc) {
                            0 => String::new(),
                            f => format!(" + {f} fuselage"),
                        },
                        r.mesh.wake_panels()
                    )?;
                    writeln!(stdout, "  alpha      {alpha_deg} deg")?;
                    writeln!(stdout, "  C_L        {:.5}", r.cl)?;
                    writeln!(stdout, "  C_L_alpha  {:.5} per rad (pressure integration)", r.slope.wing)?;
                    writeln!(
                        stdout,
                        "             {:.5} per rad (Trefftz plane: wake circulation)",
                        r.slope.circulation
                    )?;
                    writeln!(
                        stdout,
                        "  timings   {}",
                        timings.iter().map(|(k, ms)| format!(" {k} {ms:.0} ms")).collect::<String>()
                    )?;
                    writeln!(
                        stdout,
                        "  assembly   {:.2e} panel-pair evaluations per second",
                        r.evaluations as f64 / (1e-3 * assembly)
                    )?;
                    let _ = total;
                }
            }
        }
        Command::AeroModes { common, extra } => {
            let (case, format) = common.checked(&["text", "json"], Vec::new(), Purpose::Aero)?;
            let mut timer = StageTimer::new();
            let model = AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |s| timer.stage(s))?;
            let timings = timer.finish();
            let delta = model.delta;
            let kept: Vec<faer::c64> = model.modes.iter().map(|m| m.z).collect();
            // The next candidates beyond the cut, for context.
            let more = bemrom::aero::modes::arnoldi_eigenvalues(
                &model.pencil,
                kept.len() + extra,
                (6 * (kept.len() + extra) + 60).min(model.pencil.dim()),
            )?;
            let rejected: Vec<faer::c64> =
                more.into_iter().filter(|z| kept.iter().all(|k| (k - z).norm() > 1e-6)).take(extra).collect();
            let row = |z: &faer::c64, kept: bool, residual: Option<f64>| {
                let lam = z.ln() / delta; // continuous time, per b/U
                let kappa = bemrom::aero::rom::continuous_rate(*z, delta).0; // the ROM's κ = −λ
                json!({"z": [z.re, z.im], "abs_z": z.norm(), "lambda": [lam.re, lam.im], "kappa": [kappa.re, kappa.im], "kept": kept, "residual": residual})
            };
            let rows: Vec<serde_json::Value> = model
                .modes
                .iter()
                .map(|m| row(&m.z, true, Some(m.residual)))
                .chain(rejected.iter().map(|z| row(z, false, None)))
                .collect();
            match format.as_str() {
                "json" => {
                    let t: serde_json::Map<String, serde_json::Value> =
                        timings.iter().map(|(k, v)| (k.clone(), json!(v))).collect();
                    let out = json!({
                        "delta": delta,
                        "wake_panels": model.mesh.wake_panels(),
                        "body_panels": model.mesh.body_panels(),
                        "modes": rows,
                        "timings": t,
                    });
                    writeln!(stdout, "{}", serde_json::to_string_pretty(&out).expect("JSON value serialises"))?;
                }
                _ => {
                    writeln!(
                        stdout,
                        "bemrom aero-modes: {} body, {} wake panels, δ = {} b, {} modes kept",
                        model.mesh.body_panels(),
                        model.mesh.wake_panels(),
                        delta,
                        kept.len()
                    )?;
                    writeln!(
                        stdout,
                        "  {:>4} {:>22} {:>8} {:>24} {:>9}",
                        "", "z", "|z|", "λ b/U = ln z / δ", "residual"
                    )?;
                    for (i, r) in rows.iter().enumerate() {
                        let z = &r["z"];
                        let l = &r["lambda"];
                        writeln!(
                            stdout,
                            "  {:>4} {:>10.6} {:+10.6}i {:>8.5} {:>10.5} {:+10.5}i {:>9} {}",
                            i + 1,
                            z[0].as_f64().unwrap_or(f64::NAN),
                            z[1].as_f64().unwrap_or(f64::NAN),
                            r["abs_z"].as_f64().unwrap_or(f64::NAN),
                            l[0].as_f64().unwrap_or(f64::NAN),
                            l[1].as_f64().unwrap_or(f64::NAN),
                            r["residual"].as_f64().map(|v| format!("{v:.1e}")).unwrap_or_default(),
                            if r["kept"].as_bool() == Some(true) { "kept" } else { "" }
                        )?;
                    }
                    writeln!(
                        stdout,
                        "  timings   {}",
                        timings.iter().map(|(k, ms)| format!(" {k} {ms:.0} ms")).collect::<String>()
                    )?;
                }
            }
        }
        Command::Response { common, motion, reduced_frequency, axis, solver } => {
            let mut own = Vec::new();
            if !(reduced_frequency.is_finite() && (0.0..=10.0).contains(&reduced_frequency)) {
                own.push(Error::invalid("reduced_frequency", reduced_frequency, "a finite number in [0, 10]"));
            }
            if !(axis.is_finite() && (-1.0..=2.0).contains(&axis)) {
                own.push(Error::invalid("axis", axis, "a chord fraction in [-1, 2]"));
            }
            let (case, format) = common.checked(&["text", "json"], own, Purpose::Aero)?;
            let model = AeroModel::build(case.wing(), case.config(), AeroOptions::default(), &mut |_| {})?;
            let x = axis * model.mesh.chord;
            let m = match motion {
                MotionKind::Pitch => bemrom::aero::motion::pitch(&model.mesh, x),
                MotionKind::Plunge => bemrom::aero::motion::plunge(&model.mesh),
            };
            let which = match solver {
                SolverKind::Rom => AeroSolver::Rom,
                SolverKind::RomDiscrete => AeroSolver::RomDiscrete,
                SolverKind::Full => AeroSolver::FullOrder,
            };
            let r = model.harmonic_response(&m, x, reduced_frequency, which);
            match format.as_str() {
                "json" => {
                    let out = json!({
                        "motion": if motion == MotionKind::Pitch { "pitch" } else { "plunge" },
                        "reduced_frequency": reduced_frequency,
                        "axis": axis,
                        "cl": [r.cl.re, r.cl.im],
                        "cm": [r.cm.re, r.cm.im],
                        "section_cl": r.section_cl.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>(),
                        "aero_modes": model.modes.len(),
                    });
                    writeln!(stdout, "{}", serde_json::to_string_pretty(&out).expect("JSON value serialises"))?;
                }
                _ => {
                    writeln!(
                        stdout,
                        "bemrom response: unit {} at k = {reduced_frequency}, axis at {axis} c",
                        if motion == MotionKind::Pitch { "pitch (rad, nose-up)" } else { "plunge (b, up)" }
                    )?;
                    writeln!(
                        stdout,
                        "  C_L = {:+.5} {:+.5}i   (|C_L| {:.5}, phase {:+.2} deg)",
                        r.cl.re,
                        r.cl.im,
                        r.cl.norm(),
                        r.cl.arg().to_degrees()
                    )?;
                    writeln!(stdout, "  C_M = {:+.5} {:+.5}i   about the axis, nose-up", r.cm.re, r.cm.im)?;
                }
            }
        }
        Command::Flutter { common, all_roots, svg, error_estimate } => {
            let (case, format) = common.checked(&["text", "json", "csv"], Vec::new(), Purpose::Flutter)?;
            let cfg = case.config();
            let mut timer = StageTimer::new();
            let run = if error_estimate { bemrom::analysis::flutter_with_error } else { bemrom::analysis::flutter };
            let r = run(&case, all_roots, &mut |s| timer.stage(s))?;
            let timings = timer.finish();
            let (nc, ns) = case.panels();
            if let Some(path) = &svg {
                let title = format!("{}, aspect ratio {}, {} × {} panels", case.describe(), cfg.aspect_ratio, nc, ns);
                let vd = Some(cfg.design_dive_speed);
                let curves = bemrom::render::Curves::sweep(&r.sweep.branches, r.sweep.flutter.as_ref())
                    .with_frequencies(&r.frequencies)
                    .with_design_dive_speed(vd);
                // A structure in SI units: the speed axis in m/s TAS.
                let speed_axis = case.si().and_then(bemrom::render::SpeedAxis::tas);
                let overlays = bemrom::render::Overlays { speed_axis, ..Default::default() };
                let figure = bemrom::render::ug_uw_figure(&curves, &overlays, 1000.0, 460.0, Some(&title));
                let doc = bemrom::render::svg::to_svg(&figure);
                std::fs::write(path, doc).map_err(|e| Error::Io { message: format!("{path}: {e}") })?;
            }
            let unstable_at_start = r.sweep.unstable_at_start.clone();
            let report = bemrom::report::Report::new(r, &case, timings);
            let reference = case.si();
            for w in &report.warnings {
                eprintln!("warning: {w}");
            }
            match format.as_str() {
                "json" => writeln!(stdout, "{}", report.to_json())?,
                "csv" => write!(stdout, "{}", report.csv())?,
                _ => {
                    writeln!(stdout,
                        "bemrom flutter: {}, aspect ratio {}, {} × {} panels a surface ({} body, {} wake), {} aerodynamic states",
                        case.describe(), cfg.aspect_ratio, nc, ns, report.mesh.body, report.mesh.wake, report.aero_states
                    )?;
                    writeln!(
                        stdout,
                        "  in-vacuo frequencies ω/ω_θ: {}",
                        report.frequencies.iter().map(|w| format!("{w:.5}")).collect::<Vec<_>>().join(", ")
                    )?;
                    match &report.flutter {
                        Some(f) => writeln!(
                            stdout,
                            "  flutter    U_F = {:.4}{} bω_θ, ω_F = {:.4} ω_θ, k_F = {:.4}, branch {}",
                            f.speed,
                            f.speed_error.map_or(String::new(), |e| format!(" ± {e:.4} (mesh)")),
                            f.frequency,
                            f.reduced_frequency,
                            f.branch
                        )?,
                        None if !unstable_at_start.is_empty() => writeln!(
                            stdout,
                            "  flutter    below U = {} (branch {} already unstable there)",
                            short(cfg.speeds.min),
                            unstable_at_start.iter().map(|b| b.to_string()).collect::<Vec<_>>().join(", ")
                        )?,
                        None => writeln!(
                            stdout,
                            "  flutter    none in U = {} … {}",
                            short(cfg.speeds.min),
                            short(cfg.speeds.max)
                        )?,
                    }
                    match report.divergence {
                        Some(u) => writeln!(stdout, "  divergence U_D = {u:.4} bω_θ")?,
                        None => writeln!(stdout, "  divergence none")?,
                    }
                    if let Some(m) = &report.margin {
                        let clears = match m.clears {
                            Some(true) => "clears",
                            Some(false) => "does not clear",
                            None => "cannot tell",
                        };
                        writeln!(
                            stdout,
                            "  margin     V_D = {:.4} bω_θ, 1.2 V_D = {:.4}: {clears} ({})",
                            m.design_dive_speed, m.required, m.verdict
                        )?;
                    }
                    if let (Some(reference), Some(f)) = (&reference, &report.flutter) {
                        si(stdout, f, reference)?;
                    }
                    if let (Some(reference), Some(m)) = (&reference, &report.margin) {
                        let (vd, req) = (reference.speed(m.design_dive_speed), reference.speed(m.required));
                        writeln!(
                            stdout,
                            "             V_D = {:.2} m/s EAS ({:.1} kn EAS, {:.2} m/s TAS), 1.2 V_D = {:.2} m/s EAS",
                            vd.eas, vd.eas_knots, vd.tas, req.eas
                        )?;
                    }
                    writeln!(
                        stdout,
                        "  timings   {}",
                        report.timings.iter().map(|(k, ms)| format!(" {k} {ms:.0} ms")).collect::<String>()
                    )?;
                }
            }
        }
        Command::Study { common, param, values, series, svg } => {
            use bemrom::study::{SeriesSpec, StudySpec, Values};
            let mut own = Vec::new();
            let series = match series.as_deref().map(|s| s.split_once('=')) {
                None => None,
                Some(Some((key, vs))) => {
                    Some(SeriesSpec { param: key.trim().to_string(), values: Values::Text(vs.to_string()) })
                }
                Some(None) => {
                    own.push(Error::invalid(
                        "study.series",
                        bemrom::error::quoted(series.as_deref().unwrap_or_default()),
                        "KEY=V1,V2,…, e.g. body_diameter_ratio=0,0.4",
                    ));
                    None
                }
            };
            let (case, format) = common.checked(&["text", "json", "csv"], own, Purpose::Flutter)?;
            let spec = StudySpec { param, values: Values::Text(values), series };
            let start = Instant::now();
            let plan = bemrom::study::plan(&case, &spec)?;
            let threads = bemrom::study::threads_for(&plan);
            let r = bemrom::study::run_plan(&plan, threads)?;
            let elapsed = start.elapsed().as_secs_f64();
            if let Some(path) = &svg {
                let title = format!("{}, {}", case.describe(), bemrom::study::describe(&r));
                let figure = bemrom::render::study_figure(&r, 1000.0, 560.0, Some(&title));
                let doc = bemrom::render::svg::to_svg(&figure);
                std::fs::write(path, doc).map_err(|e| Error::Io { message: format!("{path}: {e}") })?;
            }
            match format.as_str() {
                "json" => writeln!(stdout, "{}", r.to_json())?,
                "csv" => write!(stdout, "{}", r.csv())?,
                _ => {
                    writeln!(
                        stdout,
                        "bemrom study: {}, {} points on {threads} threads in {elapsed:.2} s",
                        bemrom::study::describe(&r),
                        r.points.len()
                    )?;
                    let mut last = None;
                    for p in &r.points {
                        if let (Some(s), Some(field)) = (p.series, &r.series) {
                            if last != Some(s.to_bits()) {
                                writeln!(stdout, "  {} = {}", field.key, short(s))?;
                                last = Some(s.to_bits());
                            }
                        }
                        let f = match &p.flutter {
                            Some(f) => {
                                format!("U_F = {:.4} bω_θ, ω_F = {:.4} ω_θ, branch {}", f.speed, f.frequency, f.branch)
                            }
                            None => "no flutter point in the sweep".to_string(),
                        };
                        let d = p.divergence.map_or(String::new(), |u| format!(", U_D = {u:.4}"));
                        writeln!(stdout, "  {} = {:<10} {f}{d}", r.param.key, short(p.value))?;
                    }
                    for s in &r.switches {
                        writeln!(
                            stdout,
                            "  branch switch {} → {} between {} = {} and {}",
                            s.from,
                            s.to,
                            r.param.key,
                            short(s.between[0]),
                            short(s.between[1])
                        )?;
                    }
                }
            }
        }
        Command::StateSpace { common, speed, output } => {
            let own = speed.and_then(|u| bemrom::aeroelastic::export::check_speed(u).err()).into_iter().collect();
            let (case, format) = common.checked(&["text", "json", "matlab", "python"], own, Purpose::Flutter)?;
            let s = bemrom::analysis::state_space(&case, speed, &mut |_| {})?;
            let text = match format.as_str() {
                "json" => s.to_json() + "\n",
                "matlab" => s.to_matlab(),
                "python" => s.to_python(),
                _ => state_space_summary(&s),
            };
            match output {
                Some(path) => std::fs::write(&path, text).map_err(|e| Error::Io { message: format!("{path}: {e}") })?,
                None => write!(stdout, "{text}")?,
            }
        }
        Command::TypicalSection { common, aero } => {
            let kind = bemrom::reference::typical_section::SectionAero::parse(&aero);
            let (case, format) =
                common.checked(&["text", "json"], kind.clone().err().into_iter().collect(), Purpose::Steady)?;
            let cfg = case.config();
            let kind = kind?;
            let r = bemrom::reference::typical_section::analyze(cfg, kind, &cfg.speeds.values())?;
            if format == "json" {
                // The same branch and flutter types, numbered alike, as `flutter`'s report.
                let out =
                    json!({"aero": aero, "flutter": r.flutter, "divergence": r.divergence, "branches": r.branches});
                writeln!(stdout, "{}", serde_json::to_string_pretty(&out).expect("JSON value serialises"))?;
            } else {
                writeln!(
                    stdout,
                    "bemrom typical-section: {aero} aerodynamics, σ {} a {} x_α {} μ̃ {} r_α {}",
                    short(cfg.sigma),
                    short(cfg.a),
                    short(cfg.x_alpha),
                    short(cfg.mass_ratio),
                    short(cfg.r_alpha)
                )?;
                match &r.flutter {
                    Some(f) => writeln!(
                        stdout,
                        "  flutter    U_F = {:.4} bω_θ, ω_F = {:.4} ω_θ, k_F = {:.4}",
                        f.speed, f.frequency, f.reduced_frequency
                    )?,
                    None => writeln!(stdout, "  flutter    none up to U = {}", short(cfg.speeds.max))?,
                }
                match r.divergence {
                    Some(u) => writeln!(stdout, "  divergence U_D = {u:.4} bω_θ")?,
                    None => writeln!(stdout, "  divergence none")?,
                }
                if let (Some(reference), Some(f)) = (case.si(), &r.flutter) {
                    si(stdout, f, reference)?;
                }
            }
        }
        Command::Mode { common, speed, branch, station, obj, frames, scale } => {
            let mut own = Vec::new();
            if !(1..=360).contains(&frames) {
                own.push(Error::invalid("frames", frames, "an integer in [1, 360]"));
            }
            if !(scale.is_finite() && scale > 0.0 && scale <= 100.0) {
                own.push(Error::invalid("scale", short(scale), "a displacement in (0, 100] semichords"));
            }
            let (case, format) = common.checked(&["text", "json", "csv"], own, Purpose::Flutter)?;
            let model = bemrom::Model::build(&case, &mut |_| {})?;
            let (speed, branch) = match (speed, branch) {
                (Some(u), Some(b)) => (u, b),
                _ => {
                    let f = model.analyze(false, &mut |_| {})?.sweep.flutter;
                    match (speed, f) {
                        (Some(u), f) => (u, branch.or(f.map(|f| f.branch)).unwrap_or(1)),
                        (None, Some(f)) => (f.speed, branch.unwrap_or(f.branch)),
                        (None, None) => {
                            return Err(Error::invalid(
                                "speed",
                                "none given",
                                "a speed: there is no flutter point in the swept range to default to",
                            )
                            .into())
                        }
                    }
                }
            };
            let m = model.root(speed, branch, station)?;
            if let Some(path) = &obj {
                let mesh = &model.aero().mesh;
                for k in 0..frames {
                    let phase = 2.0 * std::f64::consts::PI * k as f64 / frames as f64;
                    let text = bemrom::render::deformed_obj(mesh, &m, phase, scale);
                    let file = if frames == 1 { path.clone() } else { frame_path(path, k) };
                    std::fs::write(&file, text).map_err(|e| Error::Io { message: format!("{file}: {e}") })?;
                }
            }
            match format.as_str() {
                "json" => writeln!(stdout, "{}", serde_json::to_string_pretty(&m).expect("a root serialises"))?,
                "csv" => {
                    writeln!(stdout, "panel,corner,x,y,z,dx_re,dy_re,dz_re,dx_im,dy_im,dz_im,cp_re,cp_im")?;
                    for (p, panel) in model.aero().mesh.panels.iter().enumerate() {
                        for (c, r) in panel.corners.iter().enumerate() {
                            let i = 12 * p + 3 * c;
                            let (re, im) = (&m.displacement_re[i..i + 3], &m.displacement_im[i..i + 3]);
                            writeln!(
                                stdout,
                                "{p},{c},{},{},{},{},{},{},{},{},{},{},{}",
                                r.x, r.y, r.z, re[0], re[1], re[2], im[0], im[1], im[2], m.cp_re[p], m.cp_im[p]
                            )?;
                        }
                    }
                }
                _ => {
                    let [re, im] = m.eigenvalue;
                    let amp = |v: [f64; 2]| v[0].hypot(v[1]);
                    writeln!(stdout, "bemrom mode: branch {branch} at U = {} bω_θ", short(speed))?;
                    writeln!(stdout, "  eigenvalue λ/ω_θ = {re:+.6} {im:+.6}i (damping Re λ, frequency Im λ)")?;
                    for (name, s) in [("tip", &m.tip), ("section", &m.section)] {
                        writeln!(
                            stdout,
                            "  {name:<8} y = {:.4} b: plunge {:.4} b, twist {:.4} rad ({:.2} deg), twist leads plunge by {:+.1} deg",
                            s.station,
                            amp(s.plunge),
                            amp(s.twist),
                            amp(s.twist).to_degrees(),
                            s.phase_deg
                        )?;
                    }
                    let peak = m.cp_re.iter().zip(&m.cp_im).map(|(a, b)| a.hypot(*b)).fold(0.0, f64::max);
                    writeln!(stdout, "  |ΔC_p|   up to {peak:.4} per b of the largest displacement (1 b)")?;
                }
            }
        }
        Command::TimeResponse { common, speed, duration, initial, amplitude, samples_per_period, svg } => {
            let spec = bemrom::aeroelastic::time_response::TimeResponseSpec {
                speed,
                duration,
                initial,
                amplitude,
                samples_per_period,
            };
            let own = spec.check().err().unwrap_or_default();
            let (case, format) = common.checked(&["text", "json", "csv"], own, Purpose::Flutter)?;
            let model = bemrom::Model::build(&case, &mut |_| {})?;
            let r = model.time_response(&spec).map_err(Errors)?;
            if let Some(path) = &svg {
                let title = format!("{}, U = {} bω_θ, from {}", case.describe(), short(speed), r.initial);
                let figure = bemrom::render::time_response_figure(&r, 1000.0, 420.0, Some(&title));
                std::fs::write(path, bemrom::render::svg::to_svg(&figure))
                    .map_err(|e| Error::Io { message: format!("{path}: {e}") })?;
            }
            match format.as_str() {
                "json" => writeln!(stdout, "{}", serde_json::to_string_pretty(&r).expect("a response serialises"))?,
                "csv" => {
                    writeln!(stdout, "time,tip_deflection,tip_twist")?;
                    for i in 0..r.time.len() {
                        writeln!(stdout, "{},{},{}", r.time[i], r.tip_deflection[i], r.tip_twist[i])?;
                    }
                }
                _ => {
                    let n = r.time.len() - 1;
                    writeln!(
                        stdout,
                        "bemrom time-response: U = {} bω_θ from {} ({}), {} periods of ω_θ",
                        short(speed),
                        r.initial,
                        short(r.amplitude),
                        short(r.time[n])
                    )?;
                    writeln!(
                        stdout,
                        "  least-stable root: branch {}, λ/ω_θ = {:+.6} {:+.6}i ({})",
                        r.branch,
                        r.eigenvalue[0],
                        r.eigenvalue[1],
                        if r.eigenvalue[0] < 0.0 { "decays" } else { "grows" }
                    )?;
                    writeln!(
                        stdout,
                        "  at the end: tip deflection {:+.5e} b, tip twist {:+.5e} rad",
                        r.tip_deflection[n], r.tip_twist[n]
                    )?;
                }
            }
        }
        Command::Mesh { common, svg, obj } => {
            let (case, format) = common.checked(&["text", "json"], Vec::new(), Purpose::Steady)?;
            let cfg = case.config();
            let mesh = case.wing().mesh();
            let count = |c: bemrom::geometry::Component| mesh.components.iter().filter(|x| **x == c).count();
            use bemrom::geometry::Component::{Body, TipCap, Wing};
            let closure = mesh.closure().norm() / mesh.wetted_area();
            let summary = json!({
                "wing": count(Wing), "tip_cap": count(TipCap), "body": count(Body),
                "wake": mesh.wake_panels(), "strips": mesh.strips(),
                "closure": closure,
                "wetted_area": 2.0 * mesh.wetted_area(), "reference_area": mesh.reference_area,
            });
            if format == "json" {
                writeln!(stdout, "{}", serde_json::to_string_pretty(&summary).expect("json"))?;
            } else {
                writeln!(
                    stdout,
                    "bemrom mesh: {} wing + {} tip-cap + {} body panels a half, {} wake panels ({} strips)",
                    count(Wing),
                    count(TipCap),
                    count(Body),
                    mesh.wake_panels(),
                    mesh.strips()
                )?;
                writeln!(
                    stdout,
                    "  closure |Σ s n|/S = {:.1e}, wetted area (both halves) {:.4} b², exposed reference area {:.4} b²",
                    closure,
                    2.0 * mesh.wetted_area(),
                    mesh.reference_area
                )?;
            }
            let title = if cfg.body_diameter_ratio > 0.0 {
                format!("wing-body: AR {}{}, D/c {}", cfg.aspect_ratio, case.planform_text(), cfg.body_diameter_ratio)
            } else {
                format!("wing alone: AR {}{}", cfg.aspect_ratio, case.planform_text())
            };
            if let Some(path) = svg {
                let (corners, components) = bemrom::render::mesh_arrays(&mesh);
                let height = bemrom::render::fitted_height(&corners, &components, 900.0, &title);
                let figure = bemrom::render::mesh_figure(&corners, &components, 900.0, height, &title);
                let text = bemrom::render::svg::to_svg(&figure);
                std::fs::write(&path, text).map_err(|e| Error::Io { message: format!("{path}: {e}") })?;
            }
            if let Some(path) = obj {
                let text = bemrom::render::mesh_obj(&mesh);
                std::fs::write(&path, text).map_err(|e| Error::Io { message: format!("{path}: {e}") })?;
            }
        }
        Command::Config { common } => {
            // JSON whatever the format (text, the default, or json).
            writeln!(
                stdout,
                "{}",
                common.checked(&["text", "json"], Vec::new(), Purpose::Steady)?.0.config().to_json()
            )?;
        }
        Command::Parameters => write!(stdout, "{}", schema::markdown_table())?,
        Command::Validate { format } => {
            let mut rows = steady_table()?;
            rows.extend(unsteady_table()?);
            rows.extend(typical_section_table()?);
            rows.extend(flutter_table()?);
            rows.extend(wing_body_table()?);
            rows.extend(planform_table()?);
            match format {
                TableFormat::Markdown => write!(stdout, "{}", markdown(&rows))?,
                TableFormat::Json => {
                    writeln!(stdout, "{}", serde_json::to_string_pretty(&rows).expect("rows serialise"))?
                }
            }
        }
    }
    Ok(())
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

/// The flutter point in SI units, for a `--structure` given in them: U_F TAS in m/s and
/// f_F, then EAS, knots and the air.
fn si(stdout: &mut dyn Write, f: &bemrom::FlutterPoint, reference: &SiReference) -> std::io::Result<()> {
    let u = reference.speed(f.speed);
    writeln!(
        stdout,
        "  in SI      U_F = {:.2} m/s, f_F = {:.3} Hz (b = {} m, ω_θ = {:.3} rad/s)",
        u.tas,
        reference.hertz(f.frequency),
        reference.semichord,
        reference.omega_theta
    )?;
    let air = match reference.atmosphere {
        Some(a) => format!(
            "ISA {} km: ρ = {:.5} kg/m³, T = {:.2} K, a = {:.2} m/s, Mach {:.3}",
            short(a.altitude / 1000.0),
            a.density,
            a.temperature,
            a.speed_of_sound,
            u.mach.unwrap_or(f64::NAN)
        ),
        None => format!("ρ = {} kg/m³", short(reference.density)),
    };
    writeln!(
        stdout,
        "             U_F = {:.2} m/s EAS, {:.1} kn TAS, {:.1} kn EAS ({air})",
        u.eas, u.tas_knots, u.eas_knots
    )
}

/// The text form of a state-space export: its sizes and names, and the eigenvalues of A,
/// the least stable first.
fn state_space_summary(s: &bemrom::aeroelastic::export::StateSpace) -> String {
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
                out.push_str(&format!("    {:+.6} {:+.6}i\n", z.re, z.im));
            }
        }
        Err(e) => out.push_str(&format!("  eigenvalues of A: {e:?}\n")),
    }
    out.push_str("  --format json, matlab or python writes the matrices (--output FILE)\n");
    out
}

/// Every error of a run: an invalid configuration reports all of its fields at once.
/// Empty when the output's reader has gone (`bemrom flutter --format csv | head`):
/// the run stops there, quietly.
struct Errors(Vec<Error>);

impl From<Error> for Errors {
    fn from(e: Error) -> Self {
        Errors(vec![e])
    }
}

impl From<std::io::Error> for Errors {
    fn from(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            Errors(Vec::new())
        } else {
            Errors(vec![Error::Io { message: format!("standard output: {e}") }])
        }
    }
}

fn main() -> ExitCode {
    // Through one locked handle, with every write error returned (`println!` panics on
    // a closed pipe).
    let mut stdout = std::io::stdout().lock();
    let result = run(Cli::parse(), &mut stdout).and_then(|()| Ok(stdout.flush()?));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader has gone: nothing more to say, and no one to say it to.
        Err(Errors(errors)) if errors.is_empty() => ExitCode::SUCCESS,
        Err(Errors(errors)) => {
            for e in errors {
                eprintln!("error: {e}");
            }
            ExitCode::from(2)
        }
    }
}
