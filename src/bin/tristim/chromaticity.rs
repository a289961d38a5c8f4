//! `tristim dominant-wavelength` and `tristim cct`: stdin lines `x,y`, one
//! answer line per input line, in order.

use std::io::{BufRead, Write};

use clap::Args;
use tristimulus::chromaticity::SpectralLocus;
use tristimulus::colorimetry::Observer;
use tristimulus::models::ucs::Uv1960;
use tristimulus::spectrum::io::format_f64;
use tristimulus::temperature::{
    PlanckianLocus, cie_d, hernandez1999, kang2002, krystek1985, mccamy1992, ohno2013,
    robertson1968,
};
use tristimulus::xyz::Xy;

use crate::CliError;
use crate::convert::{parse_fields, white_from};
use crate::input::{At, for_each_record};

/// The largest magnitude of a chromaticity coordinate the `x,y` stdin
/// commands take (`dominant-wavelength`, `cct`, `gamut clip`): 1e150. The
/// geometry of the xy plane multiplies coordinates (ray–edge crossings,
/// squared distances), and the products overflow f64 beyond about 1.3e154,
/// where the answer would be an error blaming something else. Real colours
/// lie in [0, 1]; an imaginary one this far out has the direction, and so
/// the answer, of a nearer point on the same ray from the white.
pub const MAX_CHROMATICITY: f64 = 1e150;

/// The chromaticity `x,y` of one line's fields; errors name the line and
/// the field.
pub fn chromaticity(fields: &[&str], at: At) -> Result<Xy, CliError> {
    let v = parse_fields(fields, false, 2, at)?;
    for (i, (name, value)) in [("x", v[0]), ("y", v[1])].into_iter().enumerate() {
        if value.abs() > MAX_CHROMATICITY {
            return Err(at.field_error(
                i + 1,
                format!(
                    "{name} = {} is beyond ±{}, the range of chromaticity coordinates \
                     taken (real colours have 0 ≤ x, y ≤ 1)",
                    format_f64(value),
                    format_f64(MAX_CHROMATICITY)
                ),
            ));
        }
    }
    Ok(Xy::new(v[0], v[1]))
}

/// `(x, y)` for messages, in shortest round-trip form.
pub fn point(xy: Xy) -> String {
    format!("({}, {})", format_f64(xy.x), format_f64(xy.y))
}

/// `tristim dominant-wavelength` arguments.
#[derive(Debug, Args)]
pub struct DominantArgs {
    /// The white: an illuminant name (D65, C, E, ...) or x,y.
    #[arg(long, default_value = "D65")]
    white: String,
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
}

/// Runs `tristim dominant-wavelength`: `wavelength,x,y` per line, the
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
    let w = white_from("--white", &a.white, &a.observer)?;
    let against = locus
        .against(w)
        .map_err(|e| CliError::Usage(format!("--white {:?}: {e}", a.white)))?;
    for_each_record(input, false, |at, fields| {
        let xy = chromaticity(fields, at)?;
        // The white is checked above: what fails now is the line's colour.
        let d = if a.complementary {
            against.complementary(xy)
        } else {
            against.dominant(xy)
        }
        .map_err(|e| at.error(format!("{}: {e}", point(xy))))?;
        let wl = if a.snapped { d.snapped } else { d.wavelength };
        writeln!(out, "{wl},{},{}", d.locus_point.x, d.locus_point.y)?;
        Ok(())
    })
}

/// `tristim cct` arguments.
#[derive(Debug, Args)]
pub struct CctArgs {
    /// ohno2013 (the true CCT: the nearest point of the Planckian locus,
    /// CIE 1931 2°, 360–780 nm, c2 = 1.4388e-2 m·K), ohno2013-table
    /// (colour-science's table solution), robertson1968, mccamy1992,
    /// hernandez1999, kang2002, krystek1985, cie-d.
    #[arg(long, default_value = "ohno2013")]
    method: String,
}

/// Runs `tristim cct`: `CCT,Duv` per stdin line `x,y`. Methods that give
/// only a CCT (McCamy, Hernández-Andrés, Kang, Krystek, CIE D) print the
/// Duv of the point from the true Planckian locus.
pub fn run_cct(a: CctArgs, input: impl BufRead, out: &mut impl Write) -> Result<(), CliError> {
    let methods = [
        "ohno2013",
        "ohno2013-table",
        "robertson1968",
        "mccamy1992",
        "hernandez1999",
        "kang2002",
        "krystek1985",
        "cie-d",
    ];
    let method = a.method.trim().to_ascii_lowercase();
    if !methods.contains(&method.as_str()) {
        return Err(CliError::Usage(format!(
            "unknown CCT method {:?}; the methods are {}",
            a.method,
            methods.join(", ")
        )));
    }
    let locus = PlanckianLocus::cie1931_ohno();
    let table = (method == "ohno2013-table").then(|| ohno2013::table(&locus));
    for_each_record(input, false, |at, fields| {
        let xy = chromaticity(fields, at)?;
        let uv1960 = Uv1960::from_xy(xy);
        let uv = [uv1960.u, uv1960.v];
        let true_duv = || locus.nearest(uv).map(|(_, d)| d);
        let result = match method.as_str() {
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
        writeln!(out, "{t},{d}")?;
        Ok(())
    })
}
