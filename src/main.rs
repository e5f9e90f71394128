//! The `wishbone` command line: parse, run, print any error with its whole
//! chain, and exit 2 on error (0 on success, 130 when interrupted, 3 when
//! `run` lost its viewer, 4 when some models failed and the others printed). A closed stdout (`wishbone modes | head`) ends the
//! program quietly.

use std::process::ExitCode;

fn main() -> ExitCode {
    match wishbone::cli::main() {
        Ok(code) => code,
        Err(e) if is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) if e.is::<wishbone::cli::Interrupted>() => {
            eprintln!("error: {e:#}");
            ExitCode::from(130)
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn is_broken_pipe(e: &anyhow::Error) -> bool {
    use std::io::ErrorKind::BrokenPipe;
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == BrokenPipe)
            // JSON is written by serde_json, whose error hides the io error's kind
            || c.downcast_ref::<serde_json::Error>()
                .is_some_and(|j| j.io_error_kind() == Some(BrokenPipe))
    })
}
