//! The `wishbone` command line: parse, run, print any error with its whole
//! chain, and exit 2 on error (0 on success, 130 when interrupted).

use std::process::ExitCode;

fn main() -> ExitCode {
    match wishbone::cli::main() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
