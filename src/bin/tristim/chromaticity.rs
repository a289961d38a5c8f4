//! `tristim dominant-wavelength` and `tristim cct`: one colour from the
//! arguments, or stdin lines (`x,y`, or as `--input` says), one answer line
//! per input line, in order.

use std::io::{BufRead, Write};

use clap::Args;
use tristimulus::chromaticity::SpectralLocus;
use tristimulus::colorimetry::Observer;
use tristimulus::models::ucs::{Uv1960, Uv1976};
use tristimulus::spectrum::io::format_f64;
use tristimulus::temperature::{
    PlanckianLocus, cie_d, hernandez1999, kang2002, krystek1985, mccamy1992, ohno2013,
    robertson1968,
};
use tristimulus::xyz::{Xy, Xyz};

use crate::CliError;
use crate::convert::{WhiteArgs, argument_fields, parse_fields};
use crate::input::{
    At, InputArgs, OutputArgs, Records, for_each_record, nan_fields, stdin_not_a_terminal,
};

/// The largest magnitude of a chromaticity coordinate the `x,y` stdin
/// commands take (`dominant-wavelength`, `cct`, `gamut clip`): 1e150. The
/// geometry of the xy plane multiplies coordinates (ray–edge crossings,
/// squared distances), and the products overflow f64 beyond about 1.3e154,
/// where the answer would be an error blaming something else. Real colours
/// lie in [0, 1]; an imaginary one this far out has the direction, and so
/// the answer, of a nearer point on the same ray from the white.
pub const MAX_CHROMATICITY: f64 = 1e150;

/// What the values of a chromaticity command are (`--input`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PointInput {
    /// Chromaticity x, y.
    Xy,
    /// CIE 1976 u′, v′ (`uv` is another name for it, as in `convert`).
    #[value(alias = "uv")]
    Uv1976,
    /// CIE 1960 u, v (the plane of CCT and Duv).
    Uv1960,
    /// Tristimulus X, Y, Z (any scale).
    Xyz,
}

impl PointInput {
    fn count(self) -> usize {
        if self == PointInput::Xyz { 3 } else { 2 }
    }

    fn names(self) -> &'static str {
        match self {
            PointInput::Xy => "x,y",
            PointInput::Uv1976 => "u',v'",
            PointInput::Uv1960 => "u,v",
            PointInput::Xyz => "X,Y,Z",
        }
    }
}

/// The `--input` option of the chromaticity commands.
#[derive(Debug, Clone, clap::Args)]
pub struct PointArgs {
    /// What the values are: xy (x,y), uv1976 (u',v'; uv is another name for
    /// it), uv1960 (u,v) or xyz (X,Y,Z).
    #[arg(
        long,
        value_enum,
        default_value = "xy",
        value_name = "xy|uv1976|uv1960|xyz",
        hide_possible_values = true
    )]
    pub input: PointInput,
}

/// A point read from the values: its xy, and its CIE 1960 uv when the
/// values gave it (so CCT methods in that plane take it as it is).
pub struct Point {
    pub xy: Xy,
    pub uv1960: Option<Uv1960>,
}

/// The point of one line's (or the arguments') fields as `--input` says;
/// errors name the line and the field.
pub fn read_point(fields: &[&str], input: PointInput, at: At) -> Result<Point, CliError> {
    let v = parse_fields(fields, false, input.count(), at)?;
    let (xy, uv1960) = match input {
        PointInput::Xy => (Xy::new(v[0], v[1]), None),
        PointInput::Uv1960 => {
            let uv = Uv1960 { u: v[0], v: v[1] };
            (uv.to_xy(), Some(uv))
        }
        PointInput::Uv1976 => (Uv1976 { u: v[0], v: v[1] }.to_xy(), None),
        PointInput::Xyz => {
            let xy = Xyz::new(v[0], v[1], v[2]).try_xy().ok_or_else(|| {
                at.error(format!(
                    "X + Y + Z = {} has no chromaticity (black, or too large)",
                    format_f64(v[0] + v[1] + v[2])
                ))
            })?;
            (xy, None)
        }
    };
    for (i, (name, value)) in [("x", xy.x), ("y", xy.y)].into_iter().enumerate() {
        if !value.is_finite() || value.abs() > MAX_CHROMATICITY {
            let message = format!(
                "{name} = {} is beyond ±{}, the range of chromaticity coordinates taken \
                 (real colours have 0 ≤ x, y ≤ 1)",
                format_f64(value),
                format_f64(MAX_CHROMATICITY)
            );
            return Err(if input == PointInput::Xy {
                at.field_error(i + 1, message)
            } else {
                at.error(format!("{} {}: {message}", input.names(), v_text(&v)))
            });
        }
    }
    Ok(Point { xy, uv1960 })
}

fn v_text(v: &[f64]) -> String {
    format!(
        "({})",
        v.iter()
            .map(|x| format_f64(*x))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// `(x, y)` for messages, in shortest round-trip form.
pub fn point(xy: Xy) -> String {
    format!("({}, {})", format_f64(xy.x), format_f64(xy.y))
}

/// Runs `f` on the point of the arguments, or of each stdin line: the loop
/// of every chromaticity command. `nan` is the number of fields `--on-error
/// nan` prints for a bad line.
pub fn for_each_point<W: Write>(
    values: &[String],
    input: PointInput,
    on_error: crate::input::OnError,
    nan: usize,
    stdin: impl BufRead,
    out: &mut W,
    mut f: impl FnMut(Point, At, &mut W) -> Result<(), CliError>,
) -> Result<(), CliError> {
    if !values.is_empty() {
        let fields = argument_fields(values);
        let p = read_point(&fields, input, At::Arguments)?;
        return f(p, At::Arguments, out);
    }
    let nan_line = nan_fields(nan);
    let records = Records {
        hex_input: false,
        on_error,
        nan_line: &nan_line,
    };
    for_each_record(stdin, &records, out, |at, fields, out| {
        let p = read_point(fields, input, at)?;
        f(p, at, out)
    })
}

/// The usage error of a command given no values on a terminal.
pub fn not_on_a_terminal<A: clap::Args>(command: &str, values: &[String]) -> Result<(), CliError> {
    if values.is_empty() {
        stdin_not_a_terminal::<A>(command)?;
    }
    Ok(())
}

/// `tristim dominant-wavelength` arguments.
#[derive(Debug, Args)]
#[command(
    after_help = "Prints wavelength_nm,x,y: the wavelength, negative for a complementary \
one (a purple), and the locus point of that wavelength.\n\n\
Examples:\n  \
tristim dominant-wavelength 0.5 0.3\n  \
tristim dominant-wavelength --white D50 --input uv1976 --header 0.3 0.5\n  \
printf 'x,y\\n0.2,0.6\\n0.4,0.2\\n' | tristim dominant-wavelength --complementary"
)]
pub struct DominantArgs {
    #[command(flatten)]
    white: WhiteArgs,
    /// The observer whose spectral locus is used (and whose illuminant
    /// chromaticities --white names).
    #[arg(long, default_value = "cie1931-2")]
    observer: String,
    /// Print colour-science's answer, the wavelength of the locus sample
    /// nearest the intersection, instead of the exact wavelength along the
    /// locus segment.
    #[arg(long)]
    snapped: bool,
    /// The complementary wavelength instead (negative: the dominant one,
    /// for colours whose complement is a purple).
    #[arg(long)]
    complementary: bool,
    #[command(flatten)]
    point: PointArgs,
    #[command(flatten)]
    input: InputArgs,
    #[command(flatten)]
    output: OutputArgs,
    /// One colour (x y, or as --input says); negative numbers are values (write `--` before a first value such as -2,5,3).
    /// With none, colours are read from stdin, one CSV line each.
    #[arg(allow_negative_numbers = true)]
    values: Vec<String>,
}

/// Runs `tristim dominant-wavelength`: `wavelength,x,y` per colour, the
/// wavelength negative (complementary) for purples and x,y the locus point
/// of that wavelength.
pub fn run_dominant(
    a: DominantArgs,
    input: impl BufRead,
    out: &mut impl Write,
) -> Result<(), CliError> {
    let observer =
        Observer::named(&a.observer).map_err(crate::input::flag("--observer", &a.observer))?;
    let locus = SpectralLocus::new(&observer)?;
    let w = a.white.xy(&a.observer)?;
    let (flag, text) = a.white.given();
    let against = locus
        .against(w)
        .map_err(|e| CliError::Usage(format!("{flag} {text:?}: {e}")))?;
    not_on_a_terminal::<DominantArgs>("dominant-wavelength", &a.values)?;
    a.output.write_header(out, &["wavelength_nm", "x", "y"])?;
    let output = &a.output;
    for_each_point(
        &a.values,
        a.point.input,
        a.input.on_error,
        3,
        input,
        out,
        |p, at, out| {
            // The white is checked above: what fails now is the colour.
            let d = if a.complementary {
                against.complementary(p.xy)
            } else {
                against.dominant(p.xy)
            }
            .map_err(|e| at.error(format!("{}: {e}", point(p.xy))))?;
            let wl = if a.snapped { d.snapped } else { d.wavelength };
            output.write_row(out, &[wl, d.locus_point.x, d.locus_point.y])?;
            Ok(())
        },
    )
}

/// The CCT methods, by their CLI names, with colour-science's names as
/// aliases (compared without case, spaces, `-` and `_`).
const CCT_METHODS: &[(&str, &[&str])] = &[
    ("ohno2013", &["Ohno 2013"]),
    ("ohno2013-table", &[]),
    ("robertson1968", &["Robertson 1968"]),
    ("mccamy1992", &["McCamy 1992"]),
    ("hernandez1999", &["Hernandez 1999"]),
    ("kang2002", &["Kang 2002"]),
    ("krystek1985", &["Krystek 1985"]),
    ("cie-d", &["CIE Illuminant D Series", "daylight"]),
];

fn cct_method(name: &str) -> Result<&'static str, CliError> {
    let key = |s: &str| {
        s.chars()
            .filter(|c| !matches!(c, ' ' | '-' | '_'))
            .flat_map(char::to_lowercase)
            .collect::<String>()
    };
    let wanted = key(name);
    CCT_METHODS
        .iter()
        .find(|(n, aliases)| key(n) == wanted || aliases.iter().any(|a| key(a) == wanted))
        .map(|(n, _)| *n)
        .ok_or_else(|| {
            CliError::Usage(format!(
                "--method {name:?}: unknown CCT method; the methods are {} (and \
                 colour-science's names, such as \"Ohno 2013\" and \"McCamy 1992\")",
                CCT_METHODS
                    .iter()
                    .map(|(n, _)| *n)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })
}

/// `tristim cct` arguments.
#[derive(Debug, Args)]
#[command(
    after_help = "Prints CCT,Duv (K, and the signed distance from the Planckian locus in \
CIE 1960 uv). Methods that give only a CCT print the Duv of the true locus.\n\n\
Examples:\n  \
tristim cct 0.3127 0.329\n  \
tristim cct --method mccamy1992 --header 0.4476 0.4074\n  \
printf 'u,v\\n0.1978,0.3122\\n' | tristim cct --input uv1960 --digits 6"
)]
pub struct CctArgs {
    /// ohno2013 (the true CCT: the nearest point of the Planckian locus,
    /// CIE 1931 2°, 360–780 nm, c2 = 1.4388e-2 m·K), ohno2013-table
    /// (colour-science's table solution), robertson1968, mccamy1992,
    /// hernandez1999, kang2002, krystek1985, cie-d; colour-science's names
    /// ("Ohno 2013", "McCamy 1992", "CIE Illuminant D Series", ...) too.
    #[arg(long, default_value = "ohno2013")]
    method: String,
    #[command(flatten)]
    point: PointArgs,
    #[command(flatten)]
    input: InputArgs,
    #[command(flatten)]
    output: OutputArgs,
    /// One colour (x y, or as --input says); negative numbers are values (write `--` before a first value such as -2,5,3).
    /// With none, colours are read from stdin, one CSV line each.
    #[arg(allow_negative_numbers = true)]
    values: Vec<String>,
}

/// Runs `tristim cct`: `CCT,Duv` per colour. Methods that give only a CCT
/// (McCamy, Hernández-Andrés, Kang, Krystek, CIE D) print the Duv of the
/// point from the true Planckian locus.
pub fn run_cct(a: CctArgs, input: impl BufRead, out: &mut impl Write) -> Result<(), CliError> {
    let method = cct_method(&a.method)?;
    let locus = PlanckianLocus::cie1931_ohno();
    let table = (method == "ohno2013-table").then(|| ohno2013::table(&locus));
    not_on_a_terminal::<CctArgs>("cct", &a.values)?;
    a.output.write_header(out, &["CCT", "Duv"])?;
    let output = &a.output;
    for_each_point(
        &a.values,
        a.point.input,
        a.input.on_error,
        2,
        input,
        out,
        |p, at, out| {
            let xy = p.xy;
            let uv1960 = p.uv1960.unwrap_or_else(|| Uv1960::from_xy(xy));
            let uv = [uv1960.u, uv1960.v];
            let true_duv = || locus.nearest(uv).map(|(_, d)| d);
            let result = match method {
                "ohno2013" => locus.nearest(uv),
                "ohno2013-table" => ohno2013::cct_duv(uv, table.as_deref().unwrap_or(&[])),
                "robertson1968" => robertson1968::cct_duv(uv),
                "mccamy1992" => mccamy1992::cct(xy).and_then(|t| Ok((t, true_duv()?))),
                "hernandez1999" => hernandez1999::cct(xy).and_then(|t| Ok((t, true_duv()?))),
                "kang2002" => kang2002::cct(xy).and_then(|t| Ok((t, true_duv()?))),
                "krystek1985" => krystek1985::cct(uv).and_then(|t| Ok((t, true_duv()?))),
                _ => cie_d::cct(xy).and_then(|t| Ok((t, true_duv()?))),
            };
            let (t, d) = result.map_err(|e| at.error(format!("{}: {e}", point(xy))))?;
            output.write_row(out, &[t, d])?;
            Ok(())
        },
    )
}
