//! The case of a run, resolved from its sources: the defaults or `--config`, the field
//! flags, `--set`, `--speeds` and a `--structure` in SI units in its air; every error at
//! once, with the user's field names ([`Case::from_sources`]).

use clap::Args;

use bemrom::case::SiStructure;
use bemrom::config::{schema, Config};
use bemrom::structure::air::{structure_in_air, Air};
use bemrom::{Case, Error, Purpose, Sources};

use crate::errors::Errors;

/// Flags shared by every analysis: they override the configuration file.
#[derive(Args)]
pub struct Common {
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
    /// mass_tip, inertia_tip, linear from the root; point_masses in kg, m, kg·m²); it
    /// replaces the Table 1 parameters, the beam's taper and the aspect ratio, and results
    /// are also printed in m/s and Hz.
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
pub struct FieldFlags {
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
        let mut inside = None;
        let config = match &self.config {
            Some(path) => {
                let (text, structure) = bemrom::structure::air::split_structure(&bemrom::config::read_file(path)?)?;
                inside = structure.map(|s| (path.clone(), s));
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
            structure: self.structure(inside)?,
            purpose,
        };
        Case::from_sources(&sources).map_err(Errors)
    }

    /// The `--structure` file (or the configuration file's `structure`, `inside`: its
    /// path and text) in the air of `--altitude` or `--density` (else its own density),
    /// with `--dive-speed-eas`; the air's flags without a structure are an error of theirs.
    fn structure(&self, inside: Option<(String, String)>) -> Result<Option<SiStructure>, Error> {
        let air = Air::from_fields(self.altitude, self.density)?;
        let given = match (&self.structure, inside) {
            (Some(_), Some((path, _))) => {
                return Err(Error::invalid(
                    "structure",
                    format!("--structure beside the structure in {path}"),
                    "one structure: the --structure file or the configuration's `structure`",
                ))
            }
            (Some(path), None) => Some((path.clone(), bemrom::config::read_file(path)?)),
            (None, inside) => inside,
        };
        let Some((path, text)) = given else {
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
        let (structure, atmosphere) = structure_in_air(&text, air).map_err(|e| match e {
            Error::Parse { message } => Error::Parse { message: format!("{path}: {message}") },
            e => e,
        })?;
        Ok(Some(SiStructure { structure, atmosphere, dive_speed_eas: self.dive_speed_eas }))
    }

    /// The case and the output format (one of `formats`), checked before any work with
    /// the errors of the command's own flags (`own`): every error at once.
    pub fn checked(&self, formats: &[&str], mut own: Vec<Error>, purpose: Purpose) -> Result<(Case, String), Errors> {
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
