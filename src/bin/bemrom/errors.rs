//! The errors of a run, every one of them reported at once.

use bemrom::Error;

/// Every error of a run: an invalid configuration reports all of its fields at once.
/// Empty when the output's reader has gone (`bemrom flutter --format csv | head`):
/// the run stops there, quietly.
pub struct Errors(pub Vec<Error>);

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
