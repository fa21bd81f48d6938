//! `bemrom config` and `bemrom parameters`: the resolved configuration as JSON, and the
//! table of its fields.

use std::io::Write;

use bemrom::config::schema;
use bemrom::Purpose;

use crate::common::Common;
use crate::errors::Errors;

/// `bemrom config`'s flags: the configuration's own.
pub type Flags = Common;

/// Prints the configuration (defaults, the file, and the flags applied) as JSON,
/// whatever the format (text, the default, or json).
pub fn run(common: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let (case, _) = common.checked(&["text", "json"], Vec::new(), Purpose::Steady)?;
    writeln!(out, "{}", case.config().to_json())?;
    Ok(())
}

/// Prints the parameter table (Markdown): every configuration field with its symbol,
/// meaning, unit, default and valid range.
pub fn parameters(out: &mut dyn Write) -> Result<(), Errors> {
    write!(out, "{}", schema::markdown_table())?;
    Ok(())
}
