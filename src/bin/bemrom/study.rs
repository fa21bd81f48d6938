//! `bemrom study`: a parameter study, U_F, ω_F and U_D against one numeric field,
//! optionally one curve for each value of a second field, the points on threads.

use std::io::{self, Write};
use std::time::Instant;

use clap::Args;

use bemrom::error::short;
use bemrom::study::{SeriesSpec, StudyResult, StudySpec, Values};
use bemrom::{Error, Purpose};

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Args)]
pub struct Flags {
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
}

/// The `--series KEY=V1,V2,…` of the study, or its error.
fn series(flag: Option<&str>) -> Result<Option<SeriesSpec>, Error> {
    match flag.map(|s| (s, s.split_once('='))) {
        None => Ok(None),
        Some((_, Some((key, vs)))) => {
            Ok(Some(SeriesSpec { param: key.trim().to_string(), values: Values::Text(vs.to_string()) }))
        }
        Some((s, None)) => {
            Err(Error::invalid("study.series", bemrom::error::quoted(s), "KEY=V1,V2,…, e.g. body_diameter_ratio=0,0.4"))
        }
    }
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let (series, own) = match series(flags.series.as_deref()) {
        Ok(series) => (series, Vec::new()),
        Err(e) => (None, vec![e]),
    };
    let (case, format) = flags.common.checked(&["text", "json", "csv"], own, Purpose::Flutter)?;
    let spec = StudySpec { param: flags.param, values: Values::Text(flags.values), series };
    let start = Instant::now();
    let plan = bemrom::study::plan(&case, &spec)?;
    let threads = bemrom::study::threads_for(&plan);
    let r = bemrom::study::run_plan(&plan, threads)?;
    let elapsed = start.elapsed().as_secs_f64();
    if let Some(path) = &flags.svg {
        let title = format!("{}, {}", case.describe(), bemrom::study::describe(&r));
        let figure = bemrom::render::study_figure(&r, 1000.0, 560.0, Some(&title));
        output::file(path, bemrom::render::svg::to_svg(&figure))?;
    }
    match format.as_str() {
        "json" => writeln!(out, "{}", r.to_json())?,
        "csv" => write!(out, "{}", r.csv())?,
        _ => write_text(out, &r, threads, elapsed)?,
    }
    Ok(())
}

/// The study in text: a line a point (under a heading for each value of the series),
/// then the branch switches.
fn write_text(out: &mut dyn Write, r: &StudyResult, threads: usize, elapsed: f64) -> io::Result<()> {
    writeln!(
        out,
        "bemrom study: {}, {} points on {threads} threads in {elapsed:.2} s",
        bemrom::study::describe(r),
        r.points.len()
    )?;
    let mut last = None;
    for p in &r.points {
        if let (Some(s), Some(field)) = (p.series, &r.series) {
            if last != Some(s.to_bits()) {
                writeln!(out, "  {} = {}", field.key, short(s))?;
                last = Some(s.to_bits());
            }
        }
        let f = match &p.flutter {
            Some(f) => format!("U_F = {:.4} bω_θ, ω_F = {:.4} ω_θ, branch {}", f.speed, f.frequency, f.branch),
            None => "no flutter point in the sweep".to_string(),
        };
        let d = p.divergence.map_or(String::new(), |u| format!(", U_D = {u:.4}"));
        writeln!(out, "  {} = {:<10} {f}{d}", r.param.key, short(p.value))?;
    }
    for s in &r.switches {
        writeln!(
            out,
            "  branch switch {} → {} between {} = {} and {}",
            s.from,
            s.to,
            r.param.key,
            short(s.between[0]),
            short(s.between[1])
        )?;
    }
    Ok(())
}
