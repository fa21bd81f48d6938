//! `bemrom validate`: the validation table, analytic and reference values beside ours,
//! in Markdown or JSON.

use std::io::Write;

use clap::{Args, ValueEnum};

use bemrom::reference::validation::{
    flutter_table, markdown, planform_table, steady_table, typical_section_table, unsteady_table, wing_body_table,
};

use crate::errors::Errors;
use crate::output;

#[derive(Args)]
pub struct Flags {
    /// Output format.
    #[arg(long, value_enum, default_value_t = TableFormat::Markdown)]
    format: TableFormat,
}

#[derive(Clone, Copy, ValueEnum)]
enum TableFormat {
    Markdown,
    Json,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let mut rows = steady_table()?;
    rows.extend(unsteady_table()?);
    rows.extend(typical_section_table()?);
    rows.extend(flutter_table()?);
    rows.extend(wing_body_table()?);
    rows.extend(planform_table()?);
    match flags.format {
        TableFormat::Markdown => write!(out, "{}", markdown(&rows))?,
        TableFormat::Json => output::json(out, &rows)?,
    }
    Ok(())
}
