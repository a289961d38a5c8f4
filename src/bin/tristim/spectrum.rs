//! `tristim spectrum ...`: list, show, resample, blackbody, daylight.

use std::io::Write;

use clap::Subcommand;
use tristimulus::colorimetry::photometry::{
    Vision, luminous_efficacy, luminous_efficiency, luminous_flux,
};
use tristimulus::colorimetry::{K_M, Method, Normalisation, Observer, sd_to_xyz};
use tristimulus::datasets;
use tristimulus::models::lab::xyz_to_lab;
use tristimulus::spectrum::blackbody::{PlanckConstants, blackbody, planck_law};
use tristimulus::spectrum::daylight::{
    d_series_from_cct, d_series_from_nominal_cct, d_series_from_xy,
};
use tristimulus::spectrum::io::{format_f64, write_csv};
use tristimulus::spectrum::{Extrapolator, Interpolator, MultiSpectrum, Spectrum};
use tristimulus::xyz::Xy;

use crate::{CliError, input};

#[derive(Debug, Subcommand)]
pub enum SpectrumCommand {
    /// List the built-in datasets: name, kind, wavelength range, title.
    List {
        /// Only datasets of this kind (cmfs-xyz, cmfs-rgb, lef, illuminant, basis, reflectance).
        #[arg(long)]
        kind: Option<String>,
    },
    /// Describe a dataset or CSV file: shape, range, peak, provenance.
    Show {
        /// A dataset name (D65, cie1931-2, F11, ...) or a CSV file.
        source: String,
    },
    /// Resample a dataset or CSV file to a regular interval; CSV on stdout.
    Resample {
        /// The new interval, nm.
        #[arg(long)]
        interval: f64,
        /// Interpolator: cie167 (Sprague if regular, else cubic), linear, sprague or cubic.
        /// Default: the data's own (linear for the CIE illuminant tables).
        #[arg(long)]
        method: Option<String>,
        /// Extend to START,END (nm) beyond the data with the extrapolator;
        /// without it the data's own range is kept.
        #[arg(long, value_name = "START,END")]
        range: Option<String>,
        /// Extrapolator used with --range: constant (CIE 015), linear or zero.
        #[arg(long, default_value = "constant")]
        extrapolator: String,
        /// A dataset name or a CSV file.
        source: String,
    },
    /// Spectral radiance of a blackbody (Planck's law), W·sr⁻¹·m⁻²·nm⁻¹;
    /// lines `wavelength,value`.
    Blackbody {
        /// Temperature, K.
        #[arg(long)]
        temperature: f64,
        /// Wavelengths START,END,STEP in nm.
        #[arg(long, default_value = "360,830,1", value_name = "START,END,STEP")]
        range: String,
        /// Radiation constants: cie015 (c2 = 1.4388e-2 m·K) or codata2018.
        #[arg(long, default_value = "cie015")]
        constants: String,
        /// Refractive index of the medium (1 = vacuum; air is about 1.00028).
        #[arg(long, default_value_t = 1.0)]
        n: f64,
    },
    /// Tristimulus values of each spectrum in a CSV file: one `X,Y,Z` line
    /// per spectrum column (or `x,y,Y`, or `L,a,b` with --output).
    Xyz {
        /// Illuminant the samples are seen under (a dataset name); E is
        /// colour-science's default when none is given, D65 is this tool's.
        #[arg(long, default_value = "D65")]
        illuminant: String,
        /// Observer: cie1931-2 or cie1964-10 (also cie2015-2, cie2015-10).
        #[arg(long, default_value = "cie1931-2")]
        observer: String,
        /// integration, or astm-e308 (1, 5, 10 or 20 nm data only).
        #[arg(long, default_value = "astm-e308")]
        method: String,
        /// 1 (Y = 1 for the perfect diffuser) or 100 (CIE's 0–100).
        #[arg(long, default_value_t = 1.0)]
        scale: f64,
        /// The spectra are light sources: no illuminant, absolute values
        /// with K_m = 683 lm/W (Y in cd/m² for radiance in W·sr⁻¹·m⁻²·nm⁻¹).
        #[arg(long)]
        emissive: bool,
        /// xyz, xyy, or lab (L*a*b* relative to the perfect diffuser under
        /// the illuminant; not with --emissive).
        #[arg(long, default_value = "xyz")]
        output: String,
        /// A CSV file: wavelength in nm, then one column per spectrum.
        file: String,
    },
    /// Luminous flux, efficiency and efficacy of each spectrum in a CSV file
    /// (a dataset name works too); a header line, then one line per spectrum.
    /// Flux uses K_m = 683 lm/W (photopic) or 1700 lm/W (scotopic); the
    /// efficacy column is 683 lm/W × efficiency for both, as colour-science
    /// defines it.
    Photometry {
        /// photopic (CIE 1924 V, K_m = 683 lm/W) or scotopic (CIE 1951 V′, 1700 lm/W).
        #[arg(long, default_value = "photopic")]
        vision: String,
        /// A CSV file or a dataset name.
        source: String,
    },
    /// The CIE D-series daylight illuminant (300–830 nm at 5 nm unless
    /// --range); lines `wavelength,value`.
    Daylight {
        /// Correlated colour temperature, K (ITS-90 scale; D65 ≈ 6504 K).
        #[arg(long, conflicts_with_all = ["nominal", "xy"])]
        cct: Option<f64>,
        /// Nominal temperature as in the illuminant names (D65: 6500), K;
        /// scaled by 1.4388/1.4380.
        #[arg(long, conflicts_with = "xy")]
        nominal: Option<f64>,
        /// Chromaticity x,y.
        #[arg(long, value_name = "X,Y")]
        xy: Option<String>,
        /// Keep M1 and M2 unrounded (CIE 015 rounds them to 3 decimals).
        #[arg(long)]
        no_rounding: bool,
        /// Build on START,END,STEP in nm: the basis functions S0, S1, S2 are
        /// aligned there first (Sprague, then constant), as colour-science does.
        #[arg(long, value_name = "START,END,STEP")]
        range: Option<String>,
    },
}

pub fn run(command: SpectrumCommand, out: &mut impl Write) -> Result<(), CliError> {
    match command {
        SpectrumCommand::List { kind } => list(kind.as_deref(), out),
        SpectrumCommand::Show { source } => show(&source, out),
        SpectrumCommand::Resample {
            interval,
            method,
            range,
            extrapolator,
            source,
        } => resample(
            interval,
            method.as_deref(),
            range.as_deref(),
            &extrapolator,
            &source,
            out,
        ),
        SpectrumCommand::Blackbody {
            temperature,
            range,
            constants,
            n,
        } => {
            let shape = input::shape(&range, "--range")?;
            let mut constants = match constants.as_str() {
                "cie015" => PlanckConstants::CIE_015,
                "codata2018" => PlanckConstants::CODATA_2018,
                other => {
                    return Err(CliError::Usage(format!(
                        "unknown --constants {other:?}; expected cie015 or codata2018"
                    )));
                }
            };
            constants.n = n;
            let sd = blackbody(temperature, shape, &constants)
                .map_err(|e| blackbody_error(e, temperature, shape, &constants))?;
            pairs(&sd, out)
        }
        SpectrumCommand::Xyz {
            illuminant,
            observer,
            method,
            scale,
            emissive,
            output,
            file,
        } => xyz(
            &illuminant,
            &observer,
            &method,
            scale,
            emissive,
            &output,
            &file,
            out,
        ),
        SpectrumCommand::Photometry { vision, source } => photometry(&vision, &source, out),
        SpectrumCommand::Daylight {
            cct,
            nominal,
            xy,
            no_rounding,
            range,
        } => {
            let round = !no_rounding;
            let shape = range.map(|r| input::shape(&r, "--range")).transpose()?;
            let sd = match (cct, nominal, xy) {
                (Some(t), None, None) => {
                    d_series_from_cct(t, round, shape).map_err(input::flag("--cct", t))?
                }
                (None, Some(t), None) => d_series_from_nominal_cct(t, round, shape)
                    .map_err(input::flag("--nominal", t))?,
                (None, None, Some(xy)) => match input::numbers(&xy, "--xy")?[..] {
                    [x, y] => d_series_from_xy(Xy::new(x, y), round, shape)
                        .map_err(input::flag("--xy", &xy))?,
                    _ => return Err(CliError::Usage(format!("--xy {xy:?}: expected X,Y"))),
                },
                _ => {
                    return Err(CliError::Usage(
                        "give one of --cct, --nominal or --xy".into(),
                    ));
                }
            };
            pairs(&sd, out)
        }
    }
}

fn list(kind: Option<&str>, out: &mut impl Write) -> Result<(), CliError> {
    if let Some(k) = kind {
        if !datasets::all().iter().any(|d| d.kind().name() == k) {
            return Err(CliError::Usage(format!(
                "unknown --kind {k:?}; expected cmfs-xyz, cmfs-rgb, lef, illuminant, basis or reflectance"
            )));
        }
    }
    writeln!(
        out,
        "{:<32} {:<11} {:<18} title",
        "name", "kind", "wavelengths"
    )?;
    for d in datasets::all() {
        if kind.is_some_and(|k| d.kind().name() != k) {
            continue;
        }
        let w = d.wavelengths();
        let range = format!(
            "{}–{} nm /{}",
            w[0],
            w[w.len() - 1],
            if w.len() > 1 { w[1] - w[0] } else { 0.0 }
        );
        let columns = if d.columns().len() > 1 {
            format!(" [{} columns]", d.columns().len())
        } else {
            String::new()
        };
        writeln!(
            out,
            "{:<32} {:<11} {:<18} {}{columns}",
            d.name(),
            d.kind().name(),
            range,
            d.title()
        )?;
    }
    Ok(())
}

fn show(source: &str, out: &mut impl Write) -> Result<(), CliError> {
    let (name, spectra) = input::spectra(source)?;
    let w = spectra.wavelengths();
    writeln!(out, "source:       {name}")?;
    let is_file = input::is_file_argument(source);
    if let Some(d) = datasets::find(source).ok().filter(|_| !is_file) {
        writeln!(out, "dataset:      {} ({})", d.name(), d.kind().name())?;
        writeln!(out, "title:        {}", d.title())?;
        writeln!(out, "publication:  {}", d.publication())?;
        writeln!(out, "from:         {} (data/{})", d.source(), d.file())?;
    }
    let first = spectra.column(0)?;
    let sampling = match first.shape() {
        Some(s) => format!("regular, every {} nm", s.interval()),
        None => format!("irregular, least interval {} nm", first.interval()),
    };
    writeln!(
        out,
        "wavelengths:  {}–{} nm, {} samples, {sampling}",
        w[0],
        w[w.len() - 1],
        w.len()
    )?;
    writeln!(
        out,
        "interpolator: {} (resolves to {} here); extrapolator: {:?}",
        spectra.interpolator().name(),
        spectra.interpolator().resolve(w).name(),
        spectra.extrapolator()
    )?;
    writeln!(out, "columns:      {}", spectra.n_columns())?;
    for s in spectra.to_spectra().iter().zip(spectra.labels()) {
        summary(s.0, s.1, out)?;
    }
    Ok(())
}

fn summary(s: &Spectrum, label: &str, out: &mut impl Write) -> Result<(), CliError> {
    let (peak_nm, peak) = s.peak();
    let min = s.values().iter().copied().fold(f64::INFINITY, f64::min);
    // Trapezoidal area over the samples, in value·nm.
    let area: f64 = s
        .wavelengths()
        .windows(2)
        .zip(s.values().windows(2))
        .map(|(w, v)| (w[1] - w[0]) * (v[0] + v[1]) / 2.0)
        .sum();
    let area = if area.is_finite() {
        format_f64(area)
    } else {
        // Values near the largest f64 whose sum is beyond it.
        format!("beyond {} (overflows f64)", format_f64(f64::MAX))
    };
    writeln!(
        out,
        "  {label}: peak {} at {peak_nm} nm, min {}, area {area} (trapezoidal, value·nm)",
        format_f64(peak),
        format_f64(min),
    )?;
    Ok(())
}

fn resample(
    interval: f64,
    method: Option<&str>,
    range: Option<&str>,
    extrapolator: &str,
    source: &str,
    out: &mut impl Write,
) -> Result<(), CliError> {
    let (_, spectra) = input::spectra(source)?;
    let method = method
        .map(|m| Interpolator::from_name(m).map_err(input::flag("--method", m)))
        .transpose()?;
    let extrapolator = Extrapolator::from_name(extrapolator)
        .map_err(input::flag("--extrapolator", extrapolator))?;
    let w = spectra.wavelengths();
    let (start, end) = match range {
        Some(r) => match input::numbers(r, "--range")?[..] {
            [start, end] => (start, end),
            _ => {
                return Err(CliError::Usage(format!(
                    "--range {r:?}: expected START,END in nm"
                )));
            }
        },
        None => (w[0], w[w.len() - 1]),
    };
    let shape = tristimulus::spectrum::SpectralShape::new(start, end, interval).map_err(|e| {
        if range.is_none() && input::is_file_argument(source) {
            // The data's own range at this step: the file's wavelengths
            // are the likelier fault (in metres, or beyond any spectrum).
            CliError::Data(format!(
                "{source}: its wavelengths {}–{} nm at --interval {}: {e}",
                format_f64(start),
                format_f64(end),
                format_f64(interval)
            ))
        } else {
            input::flag("--interval", interval)(e)
        }
    })?;
    let resampled: MultiSpectrum = spectra
        .align(shape, method, Some(extrapolator))
        .map_err(input::from_source(source))?;
    let w = resampled.wavelengths();
    let (first, last) = (w[0], w[w.len() - 1]);
    let uneven = w
        .windows(2)
        .any(|p| ((p[1] - p[0]) - interval).abs() > 1e-9 * interval);
    if uneven || first != start || last != end {
        eprintln!(
            "tristim: warning: the output has {} samples over {first}–{last} nm{}: the data's own \
             range is interpolated on a grid that fits it, then extended by whole steps, as \
             colour-science's align does",
            w.len(),
            if uneven {
                ", not all evenly spaced"
            } else {
                ""
            }
        );
    }
    write_csv(out, &resampled)?;
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn xyz(
    illuminant: &str,
    observer: &str,
    method: &str,
    scale: f64,
    emissive: bool,
    output: &str,
    file: &str,
    out: &mut impl Write,
) -> Result<(), CliError> {
    let observer = Observer::named(observer).map_err(input::flag("--observer", observer))?;
    let method = Method::from_name(method).map_err(input::flag("--method", method))?;
    if scale != 1.0 && scale != 100.0 {
        return Err(CliError::Usage(format!(
            "--scale {scale}: expected 1 or 100"
        )));
    }
    if !["xyz", "xyy", "lab"].contains(&output) {
        return Err(CliError::Usage(format!(
            "--output {output:?}: expected xyz, xyy or lab"
        )));
    }
    if emissive && (scale != 1.0 || output == "lab") {
        return Err(CliError::Usage(
            "--emissive gives absolute values: --scale and --output lab do not apply".into(),
        ));
    }
    let (_, spectra) = input::spectra(file)?;
    let (illuminant, normalisation) = if emissive {
        (None, Normalisation::Absolute(K_M))
    } else {
        (
            Some(Spectrum::named(illuminant).map_err(input::flag("--illuminant", illuminant))?),
            Normalisation::PerfectDiffuser,
        )
    };
    // The perfect diffuser's XYZ under the illuminant, Lab's white: ones on
    // the samples' own wavelengths, through the same method, so that a
    // perfect white sample comes out as L* = 100, a* = b* = 0.
    let white = match output {
        "lab" => {
            let ones = Spectrum::new(
                spectra.wavelengths().to_vec(),
                vec![1.0; spectra.wavelengths().len()],
            )
            .map_err(input::from_source(file))?;
            Some(
                sd_to_xyz(&ones, &observer, illuminant.as_ref(), method, normalisation)
                    .map_err(input::from_source(file))?,
            )
        }
        _ => None,
    };
    for (j, sample) in spectra.to_spectra().iter().enumerate() {
        let xyz = sd_to_xyz(
            sample,
            &observer,
            illuminant.as_ref(),
            method,
            normalisation,
        )
        .map_err(|e| {
            let text = format!("{file}, spectrum {} ({}): {e}", j + 1, spectra.labels()[j]);
            // A file's spectrum is data; a dataset's is sound, and fails
            // only with the options chosen.
            if input::is_file_argument(file) {
                CliError::Data(text)
            } else {
                CliError::Usage(text)
            }
        })?;
        let line = match (output, white) {
            ("lab", Some(white)) => {
                let lab = xyz_to_lab(xyz, white);
                [lab.l, lab.a, lab.b]
            }
            ("xyy", _) => {
                let xyy = xyz.to_xyy();
                [xyy.x, xyy.y, xyy.big_y * scale]
            }
            _ => [xyz.x * scale, xyz.y * scale, xyz.z * scale],
        };
        writeln!(
            out,
            "{},{},{}",
            format_f64(line[0]),
            format_f64(line[1]),
            format_f64(line[2])
        )?;
    }
    Ok(())
}

fn photometry(vision: &str, source: &str, out: &mut impl Write) -> Result<(), CliError> {
    let vision = match vision {
        "photopic" => Vision::Photopic,
        "scotopic" => Vision::Scotopic,
        other => {
            return Err(CliError::Usage(format!(
                "--vision {other:?}: expected photopic or scotopic"
            )));
        }
    };
    let (_, spectra) = input::spectra(source)?;
    // Every spectrum is checked (by the library's one validation of a
    // photometric spectrum) before anything is printed.
    let mut lines = Vec::new();
    for (j, (s, label)) in spectra
        .to_spectra()
        .iter()
        .zip(spectra.labels())
        .enumerate()
    {
        let at = |e| in_spectrum(source, j, label, e);
        lines.push(format!(
            "{label},{},{},{}",
            format_f64(luminous_flux(s, vision, vision.k_m()).map_err(at)?),
            format_f64(luminous_efficiency(s, vision).map_err(at)?),
            format_f64(luminous_efficacy(s, vision).map_err(at)?)
        ));
    }
    writeln!(
        out,
        "spectrum,luminous_flux,luminous_efficiency,luminous_efficacy_683_lm_per_w"
    )?;
    for line in lines {
        writeln!(out, "{line}")?;
    }
    Ok(())
}

/// A failed `spectrum blackbody` attributed to its flag: the temperature or
/// `--n` out of their domain, or a temperature so high that the radiance
/// overflows f64 (named with the first wavelength where it does).
fn blackbody_error(
    e: tristimulus::Error,
    t: f64,
    shape: tristimulus::spectrum::SpectralShape,
    constants: &PlanckConstants,
) -> CliError {
    match e {
        tristimulus::Error::InvalidArgument {
            what: "Planck constants",
            ..
        } => CliError::Usage(format!("--n {}: {e}", constants.n)),
        tristimulus::Error::InvalidArgument {
            what: "temperature",
            ..
        } => CliError::Usage(format!("--temperature {}: {e}", format_f64(t))),
        e => {
            let overflow = shape.wavelengths().into_iter().find(|&w| {
                !planck_law(w * 1e-9, t, constants).is_ok_and(|l| (l * 1e-9).is_finite())
            });
            match overflow {
                Some(w) => CliError::Usage(format!(
                    "--temperature {}: the spectral radiance overflows at {} nm (it exceeds \
                     the largest f64, {} W·sr⁻¹·m⁻²·nm⁻¹); give a lower temperature",
                    format_f64(t),
                    format_f64(w),
                    format_f64(f64::MAX)
                )),
                None => CliError::Usage(format!("--temperature {}: {e}", format_f64(t))),
            }
        }
    }
}

/// A library error about spectrum `j` (0-based) of `source`, named as
/// `source, spectrum N (label)`: bad data (exit 1).
pub(crate) fn in_spectrum(source: &str, j: usize, label: &str, e: tristimulus::Error) -> CliError {
    CliError::Data(format!("{source}, spectrum {} ({label}): {e}", j + 1))
}

/// Writes `wavelength,value` lines, no header.
fn pairs(s: &Spectrum, out: &mut impl Write) -> Result<(), CliError> {
    for (w, v) in s.wavelengths().iter().zip(s.values()) {
        writeln!(out, "{},{}", format_f64(*w), format_f64(*v))?;
    }
    Ok(())
}
