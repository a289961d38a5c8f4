//! `tristim convert` and `tristim delta-e`: one colour from the arguments,
//! or one per CSV line on stdin to one per line on stdout, in order.

use std::io::{BufRead, Write};

use clap::Args;
use tristimulus::adaptation::Cat;
use tristimulus::datasets;
use tristimulus::difference::{self, Method};
use tristimulus::models::convert::{Converter, Options, SPACES, Space};
use tristimulus::models::hex;
use tristimulus::models::lab::Lab;
use tristimulus::models::ycbcr::{LumaWeights, Range, rgb_to_ycbcr};
use tristimulus::models::yiq::YiqMatrix;
use tristimulus::xyz::Xy;

use crate::CliError;
use crate::input::{At, for_each_record, numbers};

/// `tristim convert` arguments.
#[derive(Debug, Args)]
#[command(after_help = convert_help())]
pub struct ConvertArgs {
    /// Source space (see the list below).
    #[arg(long)]
    from: String,
    /// Destination space.
    #[arg(long)]
    to: String,
    /// The working white: Lab/Luv/u'v' reference white and the target of RGB
    /// spaces' adaptation. An illuminant name (D65, D50, A, ...) or x,y.
    #[arg(long, default_value = "D65")]
    illuminant: String,
    /// The observer whose illuminant chromaticities --illuminant names.
    #[arg(long, default_value = "cie1931-2")]
    observer: String,
    /// Chromatic adaptation between an RGB space's white and the working
    /// white: cat02 (default, as colour-science), cat16, bradford,
    /// von-kries, xyz-scaling, ..., or none.
    #[arg(long, default_value = "cat02")]
    adaptation: String,
    /// The RGB signal under cmy, cmyk, hsv, hsl, yiq and ycbcr: an RGB space
    /// name of the list (encoded unless it is linear-srgb, acescg or
    /// aces2065-1).
    #[arg(long, default_value = "srgb")]
    rgb: String,
    /// YIQ matrix: fcc1953 (Python's colorsys) or ntsc (0.596/0.211 textbook).
    #[arg(long, default_value = "fcc1953")]
    yiq: String,
    /// Y'CbCr luma weights: bt601, bt709, bt2020, smpte240m.
    #[arg(long, default_value = "bt709")]
    ycbcr_weights: String,
    /// Y'CbCr range: full, or legal-8, legal-10, legal-12 (normalised code
    /// values, as colour-science's defaults: legal 8-bit).
    #[arg(long, default_value = "legal-8")]
    ycbcr_range: String,
    /// One colour: three numbers (four for cmyk), or '#rrggbb' for hex. With
    /// none, colours are read from stdin, one CSV line each.
    #[arg(allow_hyphen_values = true)]
    values: Vec<String>,
}

fn convert_help() -> String {
    format!(
        "Spaces: {} hex\n\nHue (lch, lchuv, hsv, hsl) is in degrees. XYZ has Y = 1 for the \
         working white; Lab/Luv L* is 0-100; RGB 0-1.",
        SPACES.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(" ")
    )
}

/// A space argument of `flag`: a library space, or hex (encoded sRGB as a
/// string).
fn space(name: &str, flag: &str) -> Result<(Space, bool), CliError> {
    if name.trim().eq_ignore_ascii_case("hex") {
        return Ok((Space::Srgb, true));
    }
    Space::named(name)
        .map(|s| (s, false))
        .map_err(|e| CliError::Usage(format!("{flag}: {e} hex")))
}

/// The working white from a name or `x,y` (for `--illuminant`).
pub fn white(illuminant: &str, observer: &str) -> Result<Xy, CliError> {
    white_from("--illuminant", illuminant, observer)
}

/// A white from a name or `x,y`, naming the option `flag` in errors.
pub fn white_from(flag: &str, text: &str, observer: &str) -> Result<Xy, CliError> {
    if text.contains(',') {
        let v = numbers(text, flag)?;
        let [x, y] = v[..] else {
            return Err(CliError::Usage(format!(
                "{flag} {text:?}: expected x,y, or a name such as D65"
            )));
        };
        // A white has positive X, Y and Z: x > 0, y > 0, x + y < 1. (Lab,
        // Luv and adaptation divide by each; the spectral locus, which holds
        // every real white, lies inside that triangle.)
        if !(x > 0.0 && y > 0.0 && x + y < 1.0) {
            let fault = if x <= 0.0 {
                format!("x = {x} is not positive")
            } else if y <= 0.0 {
                format!("y = {y} is not positive")
            } else {
                format!("x + y = {} is not below 1", x + y)
            };
            return Err(CliError::Usage(format!(
                "{flag} {text:?}: {fault}; a white needs x > 0, y > 0 and x + y < 1 \
                 (positive X, Y and Z), e.g. 0.3127,0.329 (D65)"
            )));
        }
        return Ok(Xy::new(x, y));
    }
    datasets::illuminant_xy(text, observer)
        .map_err(|e| CliError::Usage(format!("{flag} {text:?}: {e}")))
}

fn options(a: &ConvertArgs) -> Result<Options, CliError> {
    let cat = if a.adaptation.trim().eq_ignore_ascii_case("none") {
        None
    } else {
        Some(
            Cat::from_name(&a.adaptation)
                .map_err(|e| CliError::Usage(format!("--adaptation {:?}: {e}", a.adaptation)))?,
        )
    };
    let (rgb_space, _) = space(&a.rgb, "--rgb")?;
    let rgb = rgb_space
        .rgb_space()
        .ok_or_else(|| CliError::Usage(format!("--rgb {:?}: not an RGB space", a.rgb)))?;
    let yiq = match a.yiq.trim().to_ascii_lowercase().as_str() {
        "fcc1953" | "fcc" => YiqMatrix::Fcc1953,
        "ntsc" => YiqMatrix::Ntsc,
        other => {
            return Err(CliError::Usage(format!(
                "--yiq {other:?}: expected fcc1953 or ntsc"
            )));
        }
    };
    let range = match a.ycbcr_range.trim().to_ascii_lowercase().as_str() {
        "full" => Range::Full,
        r => match r.strip_prefix("legal-").map(str::parse::<u32>) {
            Some(Ok(bits)) => {
                let range = Range::Legal { bits };
                // Checked here to name the flag (the converter checks too).
                rgb_to_ycbcr([0.0; 3], LumaWeights::BT709, range)
                    .map_err(|e| CliError::Usage(format!("--ycbcr-range {r:?}: {e}")))?;
                range
            }
            _ => {
                return Err(CliError::Usage(format!(
                    "--ycbcr-range {r:?}: expected full or legal-BITS (legal-8, legal-10)"
                )));
            }
        },
    };
    Ok(Options {
        white: white(&a.illuminant, &a.observer)?,
        cat,
        rgb,
        yiq,
        ycbcr_weights: LumaWeights::named(&a.ycbcr_weights)
            .map_err(|e| CliError::Usage(format!("--ycbcr-weights {:?}: {e}", a.ycbcr_weights)))?,
        ycbcr_range: range,
    })
}

/// Writes `values` as one CSV line in shortest round-trip form.
fn write_values(out: &mut impl Write, values: &[f64]) -> std::io::Result<()> {
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            out.write_all(b",")?;
        }
        write!(out, "{v}")?;
    }
    out.write_all(b"\n")
}

/// The fields of values given as arguments: each argument split at commas
/// (`1 0 0` and `1,0,0` alike), empty pieces dropped.
fn argument_fields(values: &[String]) -> Vec<&str> {
    values
        .iter()
        .flat_map(|v| v.split(','))
        .filter(|v| !v.trim().is_empty())
        .collect()
}

/// `text`, or its first 40 characters and an ellipsis, for error messages.
fn shortened(text: &str) -> String {
    match text.char_indices().nth(40) {
        Some((i, _)) => format!("{}…", &text[..i]),
        None => text.to_string(),
    }
}

/// Parses the fields of one colour: numbers, or one hex string; errors
/// name `at` (and the field).
pub fn parse_fields(
    fields: &[&str],
    hex_input: bool,
    n: usize,
    at: At,
) -> Result<Vec<f64>, CliError> {
    if hex_input {
        return match fields {
            [h] => Ok(hex::parse(h).map_err(|e| at.error(e))?.to_vec()),
            _ => Err(at.error(format!(
                "hex takes one '#rrggbb' field, got {}",
                fields.len()
            ))),
        };
    }
    if fields.len() != n {
        let hint = match fields {
            [f] if f.trim().starts_with('#') && hex::parse(f).is_ok() => {
                " (a hex colour: `tristim convert --from hex` reads those)"
            }
            _ => "",
        };
        return Err(at.error(format!("expected {n} values, got {}{hint}", fields.len())));
    }
    fields
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let t = f.trim();
            t.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    at.field_error(i + 1, format!("{:?} is not a finite number", shortened(t)))
                })
        })
        .collect()
}

fn emit(
    out: &mut impl Write,
    converter: &Converter,
    values: &[f64],
    hex_output: bool,
    at: At,
) -> Result<(), CliError> {
    let result = converter.convert(values).map_err(|e| at.error(e))?;
    if hex_output {
        let h = hex::format([result[0], result[1], result[2]]).map_err(|e| at.error(e))?;
        writeln!(out, "{h}")?;
    } else {
        if let Some(bad) = result.iter().find(|v| !v.is_finite()) {
            return Err(at.error(format!(
                "the result has a non-finite value ({bad}) in {}; the values are too large \
                 for the conversion",
                converter.to().name()
            )));
        }
        write_values(out, &result)?;
    }
    Ok(())
}

/// Runs `tristim convert`.
pub fn run_convert(
    a: ConvertArgs,
    input: impl BufRead,
    out: &mut impl Write,
) -> Result<(), CliError> {
    let (from, hex_input) = space(&a.from, "--from")?;
    let (to, hex_output) = space(&a.to, "--to")?;
    let options = options(&a)?;
    let converter = Converter::new(from, to, &options).map_err(|e| match e {
        // The working white is --illuminant's (it is checked to have
        // positive XYZ there; the library may refuse more).
        tristimulus::Error::InvalidArgument {
            what: "white" | "working white",
            ..
        } => CliError::Usage(format!("--illuminant {:?}: {e}", a.illuminant)),
        e => CliError::Library(e),
    })?;
    let n = from.components();
    if !a.values.is_empty() {
        let fields = argument_fields(&a.values);
        let values = parse_fields(&fields, hex_input, n, At::Arguments)?;
        return emit(out, &converter, &values, hex_output, At::Arguments);
    }
    for_each_record(input, hex_input, |at, fields| {
        let values = parse_fields(fields, hex_input, n, at)?;
        emit(out, &converter, &values, hex_output, at)
    })
}

/// `tristim delta-e` arguments.
#[derive(Debug, Args)]
pub struct DeltaEArgs {
    /// cie1976, cie1994, cie1994-textiles, cmc (2:1), cmc-1:1, ciede2000.
    #[arg(long, default_value = "ciede2000")]
    method: String,
    /// The method's weights: kL,kC,kH for ciede2000 (default 1,1,1), l,c for
    /// cmc (default 2,1); the other methods take none.
    #[arg(long)]
    k: Option<String>,
    /// One pair: L1 a1 b1 L2 a2 b2 (the first is the reference for 1994 and
    /// CMC). With none, pairs are read from stdin, six values a line.
    #[arg(allow_hyphen_values = true)]
    values: Vec<String>,
}

/// Runs `tristim delta-e`.
pub fn run_delta_e(
    a: DeltaEArgs,
    input: impl BufRead,
    out: &mut impl Write,
) -> Result<(), CliError> {
    let mut method = Method::named(&a.method).map_err(crate::input::flag("--method", &a.method))?;
    if let Some(text) = &a.k {
        let k = numbers(text, "--k")?;
        if k.iter().any(|&v| v <= 0.0) {
            return Err(CliError::Usage(format!(
                "--k {text:?}: weights must be positive"
            )));
        }
        method = match (method, &k[..]) {
            (Method::Ciede2000 { .. }, &[k_l, k_c, k_h]) => Method::Ciede2000 { k_l, k_c, k_h },
            (Method::Cmc { .. }, &[l, c]) => Method::Cmc { l, c },
            (Method::Ciede2000 { .. }, _) => {
                return Err(CliError::Usage(format!(
                    "--k {text:?}: ciede2000 takes kL,kC,kH"
                )));
            }
            (Method::Cmc { .. }, _) => {
                return Err(CliError::Usage(format!("--k {text:?}: cmc takes l,c")));
            }
            _ => {
                return Err(CliError::Usage(format!(
                    "--k: {} takes no weights (ciede2000 and cmc do)",
                    a.method
                )));
            }
        };
    }
    let one = |out: &mut dyn Write, v: &[f64], at: At| -> Result<(), CliError> {
        let d = difference::delta_e(
            Lab::new(v[0], v[1], v[2]),
            Lab::new(v[3], v[4], v[5]),
            method,
        );
        if !d.is_finite() {
            return Err(at.error(format!(
                "the colour difference is not finite ({d}); the Lab values are too large \
                 for the formula"
            )));
        }
        writeln!(out, "{d}")?;
        Ok(())
    };
    if !a.values.is_empty() {
        let fields = argument_fields(&a.values);
        let v = parse_fields(&fields, false, 6, At::Arguments)?;
        return one(out, &v, At::Arguments);
    }
    for_each_record(input, false, |at, fields| {
        let v = parse_fields(fields, false, 6, at)?;
        one(out, &v, at)
    })
}
