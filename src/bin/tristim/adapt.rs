//! `tristim adapt`: a stub so that this branch compiles alone; cliconv's
//! adapt.rs replaces it on merge (same two items).

use clap::Args;

use crate::CliError;

/// Chromatic adaptation of XYZ (provided by cliconv's adapt.rs).
#[derive(Debug, Args)]
pub struct AdaptArgs {}

pub fn run(
    _args: AdaptArgs,
    _input: impl std::io::BufRead,
    _out: &mut impl std::io::Write,
) -> Result<(), CliError> {
    Err(CliError::Usage(
        "adapt is not built into this binary".into(),
    ))
}
