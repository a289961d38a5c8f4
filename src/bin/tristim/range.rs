//! The one range syntax of the CLI, `START:END:STEP` (`--range` of the
//! spectrum commands and of `recover`, `--theta-deg` of `brdf albedo`,
//! `--spectral-range` of `render`), and the comma forms that releases
//! documented before it (`360,830,1`, `360,830`), still accepted.

use tristimulus::spectrum::SpectralShape;

use crate::CliError;

/// A range as given: START and END, and STEP when the form has one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub start: f64,
    pub end: f64,
    pub step: Option<f64>,
}

/// Parses `START:END:STEP` or `START:END` (`STEP` then `None`), or the same
/// with commas (the older, documented form). Every field must be a finite
/// number; the two separators cannot be mixed.
pub fn parse(arg: &str, flag: &str) -> Result<Range, CliError> {
    let expected = || {
        CliError::Usage(format!(
            "{flag} {arg:?}: expected START:END:STEP in nm, e.g. 360:830:1"
        ))
    };
    let separator = match (arg.contains(':'), arg.contains(',')) {
        (true, true) => {
            return Err(CliError::Usage(format!(
                "{flag} {arg:?}: mixes ':' and ','; write START:END:STEP, e.g. 360:830:1"
            )));
        }
        (false, true) => ',',
        _ => ':',
    };
    let fields: Vec<&str> = arg.split(separator).map(str::trim).collect();
    let numbers = fields
        .iter()
        .map(|f| {
            f.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    CliError::Usage(format!("{flag} {arg:?}: {f:?} is not a finite number"))
                })
        })
        .collect::<Result<Vec<f64>, CliError>>()?;
    match numbers[..] {
        [start, end] => Ok(Range {
            start,
            end,
            step: None,
        }),
        [start, end, step] => Ok(Range {
            start,
            end,
            step: Some(step),
        }),
        _ => Err(expected()),
    }
}

/// A wavelength grid `START:END:STEP` (nm; `START,END,STEP` too), checked
/// by the library.
pub fn shape(arg: &str, flag: &str) -> Result<SpectralShape, CliError> {
    let r = parse(arg, flag)?;
    if r.step.is_some() && arg.contains(',') {
        // The older form, read as releases did.
        return crate::input::shape(arg, flag);
    }
    let Some(step) = r.step else {
        return Err(CliError::Usage(format!(
            "{flag} {arg:?}: expected START:END:STEP in nm, e.g. 360:830:1 (the STEP is missing)"
        )));
    };
    SpectralShape::new(r.start, r.end, step)
        .map_err(|e| CliError::Usage(format!("{flag} {arg:?}: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colons_and_the_documented_commas_give_the_same_range() {
        let a = parse("360:830:1", "--range").unwrap();
        let b = parse("360,830,1", "--range").unwrap();
        assert_eq!(a, b);
        assert_eq!(a.step, Some(1.0));
        assert_eq!(parse("360:830", "--range").unwrap().step, None);
        assert_eq!(parse(" 380 : 780 : 5 ", "--range").unwrap().start, 380.0);
    }

    #[test]
    fn malformed_ranges_name_the_flag_and_the_value() {
        for bad in [
            "360",
            "360:830:1:2",
            "360,830:1",
            "a:830:1",
            "360:inf:1",
            "",
        ] {
            let e = parse(bad, "--range").unwrap_err().to_string();
            assert!(
                e.contains("--range") && e.contains(&format!("{bad:?}")),
                "{e}"
            );
        }
        let e = shape("360:830", "--range").unwrap_err().to_string();
        assert!(e.contains("STEP is missing"), "{e}");
        assert!(shape("830:360:1", "--range").is_err());
    }
}
