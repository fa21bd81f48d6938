//! The formatter every command shares: the timings line and object, the eigenvalues,
//! the divergence line, the flutter point in SI units, JSON, and the files a command
//! writes beside its standard output.

use std::io::{self, Write};

use serde_json::{json, Map, Value};

use bemrom::error::short;
use bemrom::report::{Margin, Timing};
use bemrom::structure::air::SiReference;
use bemrom::{Error, FlutterPoint};

/// The text line of the wall time of each stage, then the total:
/// `  timings    influence 12 ms … total 40 ms`.
pub fn timings(out: &mut dyn Write, timings: &[Timing]) -> io::Result<()> {
    writeln!(out, "  timings   {}", timings.iter().map(|(k, ms)| format!(" {k} {ms:.0} ms")).collect::<String>())
}

/// The JSON `timings` object: milliseconds by stage, and the total.
pub fn timings_json(timings: &[Timing]) -> Map<String, Value> {
    timings.iter().map(|(k, v)| (k.clone(), json!(v))).collect()
}

/// An eigenvalue λ/ω_θ (or any complex number of that size): `-0.016326 +0.394891i`.
pub fn eigenvalue(re: f64, im: f64) -> String {
    format!("{re:+.6} {im:+.6}i")
}

/// The divergence line: `  divergence U_D = 2.6098 bω_θ`, or `none`.
pub fn divergence(out: &mut dyn Write, speed: Option<f64>) -> io::Result<()> {
    match speed {
        Some(u) => writeln!(out, "  divergence U_D = {u:.4} bω_θ"),
        None => writeln!(out, "  divergence none"),
    }
}

/// The flutter point in SI units, for a `--structure` given in them: U_F TAS in m/s and
/// f_F, then EAS, knots and the air.
pub fn si(out: &mut dyn Write, f: &FlutterPoint, reference: &SiReference) -> io::Result<()> {
    let u = reference.speed(f.speed);
    writeln!(
        out,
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
        out,
        "             U_F = {:.2} m/s EAS, {:.1} kn TAS, {:.1} kn EAS ({air})",
        u.eas, u.tas_knots, u.eas_knots
    )
}

/// The flutter margin in SI units: V_D and 1.2 V_D as equivalent airspeeds.
pub fn si_margin(out: &mut dyn Write, m: &Margin, reference: &SiReference) -> io::Result<()> {
    let (vd, req) = (reference.speed(m.design_dive_speed), reference.speed(m.required));
    writeln!(
        out,
        "             V_D = {:.2} m/s EAS ({:.1} kn EAS, {:.2} m/s TAS), 1.2 V_D = {:.2} m/s EAS",
        vd.eas, vd.eas_knots, vd.tas, req.eas
    )
}

/// A value as pretty-printed JSON and a line feed.
pub fn json<T: serde::Serialize + ?Sized>(out: &mut dyn Write, value: &T) -> io::Result<()> {
    writeln!(out, "{}", serde_json::to_string_pretty(value).expect("a result serialises"))
}

/// The errors of the outputs `--output` names (none when each is an output of a wing or
/// of its free flap): checked before any work; whether the wing has the flap's is known
/// once its responses are ([`response_svg`]).
pub fn check_outputs(asked: &[String]) -> Vec<Error> {
    use bemrom::aeroelastic::response::{FLAP_OUTPUTS, OUTPUTS};
    let every: Vec<&str> = OUTPUTS.iter().chain(&FLAP_OUTPUTS).map(|o| o.name).collect();
    bemrom::render::select(&every, asked).err().into_iter().collect()
}

/// Writes to `path` the SVG of the figure `draw` makes of the outputs `asked` (by name,
/// of a result's `names`; none: the figures' default ones).
pub fn response_svg(
    path: &str,
    names: &[&str],
    asked: &[String],
    draw: impl FnOnce(&[usize]) -> bemrom::render::Figure,
) -> Result<(), Error> {
    let selected = bemrom::render::select(names, asked)?;
    file(path, bemrom::render::svg::to_svg(&draw(&selected)))
}

/// Writes a file the command was asked for (`--svg`, `--obj`, `--output`); its error
/// names the path.
pub fn file(path: &str, contents: impl AsRef<[u8]>) -> Result<(), Error> {
    std::fs::write(path, contents).map_err(|e| Error::Io { message: format!("{path}: {e}") })
}
