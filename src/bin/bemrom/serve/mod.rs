//! `bemrom serve`: the web calculator (the repository's www/ and pkg/) on 127.0.0.1,
//! served by [`server`] (std::net alone), its gzip in [`gzip`].

use std::io::Write;
use std::path::PathBuf;

use clap::Args;

use bemrom::Error;

use crate::errors::Errors;

pub mod gzip;
pub mod server;
#[cfg(test)]
mod tests;

#[derive(Args)]
pub struct Flags {
    /// Port to listen on; 0 picks a free one.
    #[arg(long, default_value_t = 8080)]
    port: u16,
    /// Directory holding www/ and pkg/ (default: the source tree bemrom was built
    /// from, else the current directory).
    #[arg(long)]
    root: Option<PathBuf>,
}

/// Binds, prints the URL (flushed, so that a test reading the pipe sees it at once)
/// and serves until killed.
pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let Flags { port, root } = flags;
    let root = root.unwrap_or_else(|| {
        // A `cargo install`ed binary keeps its build's source path; when that tree is
        // gone, serve the current directory.
        let built = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        if built.join("www").is_dir() {
            built
        } else {
            PathBuf::from(".")
        }
    });
    for dir in server::SERVED {
        if !root.join(dir).is_dir() {
            return Err(Error::Io {
                message: format!("{}: no {dir}/ directory to serve (use --root)", root.display()),
            }
            .into());
        }
    }
    let io = |e: std::io::Error| Error::Io { message: format!("serve on 127.0.0.1:{port}: {e}") };
    let listener = server::bind(port).map_err(io)?;
    let port = listener.local_addr().map_err(io)?.port();
    writeln!(
        out,
        "bemrom serve: the calculator at http://127.0.0.1:{port}/ (serving {}/www and pkg; Ctrl-C stops)",
        root.display()
    )?;
    out.flush()?;
    Ok(server::run(listener, root).map_err(io)?)
}
