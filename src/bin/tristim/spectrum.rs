//! `tristim spectrum ...`: list, show, resample, blackbody, daylight.

use std::io::Write;

use clap::Subcommand;
use tristimulus::datasets;
use tristimulus::spectrum::blackbody::{PlanckConstants, blackbody};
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
            pairs(&blackbody(temperature, shape, &constants)?, out)
        }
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
                (Some(t), None, None) => d_series_from_cct(t, round, shape)?,
                (None, Some(t), None) => d_series_from_nominal_cct(t, round, shape)?,
                (None, None, Some(xy)) => match input::numbers(&xy, "--xy")?[..] {
                    [x, y] => d_series_from_xy(Xy::new(x, y), round, shape)?,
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
    let is_file = std::path::Path::new(source).is_file();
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
    writeln!(
        out,
        "  {label}: peak {} at {peak_nm} nm, min {}, area {} (trapezoidal, value·nm)",
        format_f64(peak),
        format_f64(min),
        format_f64(area)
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
    let method = method.map(Interpolator::from_name).transpose()?;
    let extrapolator = Extrapolator::from_name(extrapolator)?;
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
    let shape = tristimulus::spectrum::SpectralShape::new(start, end, interval)?;
    let resampled: MultiSpectrum = spectra.align(shape, method, Some(extrapolator))?;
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

/// Writes `wavelength,value` lines, no header.
fn pairs(s: &Spectrum, out: &mut impl Write) -> Result<(), CliError> {
    for (w, v) in s.wavelengths().iter().zip(s.values()) {
        writeln!(out, "{},{}", format_f64(*w), format_f64(*v))?;
    }
    Ok(())
}
