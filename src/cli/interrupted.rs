//! The error of a command stopped by Ctrl-C (`run`, `sweep`): the program
//! exits 130, with or without the viewer layer.

/// A command stopped by Ctrl-C before it wrote its output; exit 130.
#[derive(Debug)]
pub struct Interrupted;

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("interrupted")
    }
}

impl std::error::Error for Interrupted {}
