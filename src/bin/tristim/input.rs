//! Resolving `NAME|FILE` arguments and parsing small argument forms.

use std::path::Path;

use tristimulus::spectrum::{MultiSpectrum, SpectralShape, io::read_csv};

use crate::CliError;

/// Spectra from a CSV file if `arg` names one, else the built-in dataset of
/// that name.
pub fn spectra(arg: &str) -> Result<(String, MultiSpectrum), CliError> {
    if Path::new(arg).is_file() {
        return Ok((arg.to_string(), read_csv(arg)?));
    }
    match MultiSpectrum::named(arg) {
        Ok(s) => Ok((arg.to_string(), s)),
        Err(e) if looks_like_path(arg) => Err(CliError::Usage(format!(
            "no file {arg:?} (and no dataset of that name: {e})"
        ))),
        Err(e) => Err(e.into()),
    }
}

fn looks_like_path(arg: &str) -> bool {
    arg.contains(std::path::MAIN_SEPARATOR) || arg.ends_with(".csv") || arg.ends_with(".txt")
}

/// Parses `START,END,STEP` (nm) into a shape.
pub fn shape(arg: &str, what: &str) -> Result<SpectralShape, CliError> {
    let parts = numbers(arg, what)?;
    match parts[..] {
        [start, end, step] => Ok(SpectralShape::new(start, end, step)?),
        _ => Err(CliError::Usage(format!(
            "{what} {arg:?}: expected START,END,STEP in nm, e.g. 360,830,1"
        ))),
    }
}

/// Parses comma-separated numbers, naming `what` on failure.
pub fn numbers(arg: &str, what: &str) -> Result<Vec<f64>, CliError> {
    arg.split(',')
        .map(|p| {
            let p = p.trim();
            p.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    CliError::Usage(format!("{what} {arg:?}: {p:?} is not a finite number"))
                })
        })
        .collect()
}
