//! `tristim radiometry`: closed-form solid angles and irradiances, and
//! photometric values of spectra. Each prints one number in the unit its
//! help names.

use std::io::Write;

use clap::Subcommand;
use nalgebra::Vector3;
use tristimulus::colorimetry::photometry::Vision;
use tristimulus::radiometry::solid_angle;
use tristimulus::radiometry::spectral::{
    Radiometric, Spectral, SpectralFlux, SpectralIntensity, SpectralIrradiance, SpectralRadiance,
    monochromatic,
};
use tristimulus::radiometry::units::{LuminousIntensity, Radiance, RadiantFlux};
use tristimulus::spectrum::io::format_f64;

use crate::spectrum::{Loaded, Stdin};
use crate::table::CsvOptions;
use crate::{CliError, input};

#[derive(Debug, Subcommand)]
pub enum RadiometryCommand {
    /// Illuminance (lx) from a point source of luminous intensity (cd):
    /// E = I cos θ / d². The same numbers hold for W/sr → W/m².
    #[command(after_help = "Examples:
  tristim radiometry illuminance --intensity 100 --distance 2
  tristim radiometry illuminance --intensity 100 --distance 2 --incidence-deg 60")]
    Illuminance {
        /// Luminous intensity, cd.
        #[arg(long, allow_negative_numbers = true)]
        intensity: f64,
        /// Distance, m.
        #[arg(long, allow_negative_numbers = true)]
        distance: f64,
        /// Angle between the surface normal and the line to the source, degrees.
        #[arg(
            long = "incidence-deg",
            default_value_t = 0.0,
            allow_hyphen_values = true
        )]
        incidence_deg: f64,
    },
    /// Solid angle, sr, of a cone of half-angle --half-angle-deg, a
    /// rectangle W × H seen on-axis from distance D, or a triangle.
    #[command(after_help = "Examples:
  tristim radiometry solid-angle cone --half-angle-deg 30
  tristim radiometry solid-angle rectangle --width 1 --height 0.5 --distance 2
  tristim radiometry solid-angle triangle --vertices '1,0,1;0,1,1;0,0,1'")]
    SolidAngle {
        /// cone, rectangle or triangle.
        shape: String,
        /// Cone half-angle, degrees (0–180).
        #[arg(long = "half-angle-deg", allow_negative_numbers = true)]
        half_angle_deg: Option<f64>,
        /// Rectangle width, m.
        #[arg(long, allow_negative_numbers = true)]
        width: Option<f64>,
        /// Rectangle height, m.
        #[arg(long, allow_negative_numbers = true)]
        height: Option<f64>,
        /// Rectangle's distance from the eye, m.
        #[arg(long, allow_negative_numbers = true)]
        distance: Option<f64>,
        /// Triangle vertices seen from the origin: `x,y,z;x,y,z;x,y,z`.
        #[arg(long, allow_hyphen_values = true)]
        vertices: Option<String>,
    },
    /// Irradiance on the axis of a uniform Lambertian disk, E = πL r²/(r² + d²):
    /// W/m² from W/(m²·sr), or lx from cd/m².
    #[command(after_help = "Examples:
  tristim radiometry disk --radiance 1000 --radius 0.1 --distance 1
  tristim radiometry disk --radiance 1 --radius 1 --distance 0")]
    Disk {
        /// Radiance of the disk.
        #[arg(long, allow_negative_numbers = true)]
        radiance: f64,
        /// Radius, m.
        #[arg(long, allow_negative_numbers = true)]
        radius: f64,
        /// Distance along the axis, m.
        #[arg(long, allow_negative_numbers = true)]
        distance: f64,
    },
    /// Irradiance from a uniform Lambertian sphere, E = πL (r/d)², d from
    /// its centre: W/m² from W/(m²·sr), or lx from cd/m².
    #[command(after_help = "Examples:
  tristim radiometry sphere --radiance 1000 --radius 0.5 --distance 2
  tristim radiometry sphere --radiance 2e7 --radius 6.96e8 --distance 1.496e11")]
    Sphere {
        /// Radiance of the sphere.
        #[arg(long, allow_negative_numbers = true)]
        radiance: f64,
        /// Radius, m.
        #[arg(long, allow_negative_numbers = true)]
        radius: f64,
        /// Distance of the centre, m (≥ radius).
        #[arg(long, allow_negative_numbers = true)]
        distance: f64,
    },
    /// Exitance of a Lambertian emitter, M = πL: W/m² from W/(m²·sr), or
    /// lm/m² from cd/m².
    #[command(after_help = "Examples:
  tristim radiometry exitance --radiance 100
  tristim radiometry exitance --radiance 1")]
    Exitance {
        /// Radiance.
        #[arg(long, allow_negative_numbers = true)]
        radiance: f64,
    },
    /// The photometric value of a spectrum (dataset or CSV file; every
    /// column), K_m ∫ V Q_λ dλ: lm from W/nm (flux), lx from W/(m²·nm)
    /// (irradiance), cd from W/(sr·nm) (intensity), cd/m² from
    /// W/(m²·sr·nm) (radiance). Prints `label,value`.
    #[command(after_help = "Examples:
  tristim radiometry luminous --quantity flux A
  tristim radiometry luminous --quantity irradiance --vision scotopic D65")]
    Luminous {
        /// flux, irradiance, intensity or radiance.
        #[arg(long, default_value = "flux")]
        quantity: String,
        /// photopic (K_m = 683 lm/W) or scotopic (1700 lm/W).
        #[arg(long, default_value = "photopic")]
        vision: String,
        /// A dataset name, a CSV file, or - for stdin.
        source: String,
        #[command(flatten)]
        csv: CsvOptions,
    },
    /// The photometric value of monochromatic radiation: K_m V(λ) × power
    /// (lm from W; likewise lx from W/m², cd from W/sr, cd/m² from W/(m²·sr)).
    #[command(after_help = "Examples:
  tristim radiometry monochromatic --power 1 --wavelength 555
  tristim radiometry monochromatic --power 1 --wavelength 507 --vision scotopic")]
    Monochromatic {
        /// Radiometric value, in W (or W/m², W/sr, W/(m²·sr)).
        #[arg(long, allow_negative_numbers = true)]
        power: f64,
        /// Wavelength, nm.
        #[arg(long, allow_negative_numbers = true)]
        wavelength: f64,
        /// photopic or scotopic.
        #[arg(long, default_value = "photopic")]
        vision: String,
    },
}

fn vision(name: &str) -> Result<Vision, CliError> {
    match name {
        "photopic" => Ok(Vision::Photopic),
        "scotopic" => Ok(Vision::Scotopic),
        other => Err(CliError::Usage(format!(
            "--vision {other:?}: expected photopic or scotopic"
        ))),
    }
}

fn finite(what: &str, v: f64) -> Result<f64, CliError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(CliError::Usage(format!("{what} {v}: not a finite number")))
    }
}

/// `v` if finite and non-negative (a radiance, an intensity, a power).
fn non_negative(what: &str, v: f64) -> Result<f64, CliError> {
    if finite(what, v)? >= 0.0 {
        Ok(v)
    } else {
        Err(CliError::Usage(format!(
            "{what} {}: must be non-negative (no physical source emits negative power)",
            format_f64(v)
        )))
    }
}

/// `v` (degrees) if it lies in [0, `max`] degrees.
fn degrees(what: &str, v: f64, max: f64) -> Result<f64, CliError> {
    if (0.0..=max).contains(&finite(what, v)?) {
        Ok(v)
    } else {
        Err(CliError::Usage(format!(
            "{what} {}: must be in [0, {max}] degrees",
            format_f64(v)
        )))
    }
}

/// `v` if positive and finite (a length).
fn positive(what: &str, v: f64) -> Result<f64, CliError> {
    if finite(what, v)? > 0.0 {
        Ok(v)
    } else {
        Err(CliError::Usage(format!(
            "{what} {}: must be positive",
            format_f64(v)
        )))
    }
}

fn need(what: &str, shape: &str, v: Option<f64>) -> Result<f64, CliError> {
    finite(
        what,
        v.ok_or_else(|| CliError::Usage(format!("solid-angle {shape} needs {what}")))?,
    )
}

fn luminous(
    quantity: &str,
    vision: Vision,
    loaded: Loaded,
    csv: CsvOptions,
    out: &mut impl Write,
) -> Result<(), CliError> {
    fn value<Q: Radiometric>(s: Spectral<Q>, vision: Vision) -> tristimulus::Result<f64> {
        Ok(Q::photometric_value(s.luminous(vision)?))
    }
    let column = match quantity {
        "flux" => "luminous_flux_lm",
        "irradiance" => "illuminance_lx",
        "intensity" => "luminous_intensity_cd",
        "radiance" => "luminance_cd_per_m2",
        other => {
            return Err(CliError::Usage(format!(
                "--quantity {other:?}: expected flux, irradiance, intensity or radiance"
            )));
        }
    };
    let spectra = &loaded.spectra;
    // Every spectrum is checked (by the library's one validation of a
    // photometric spectrum) before anything is printed.
    let mut values = Vec::new();
    for (j, (s, label)) in spectra
        .to_spectra()
        .into_iter()
        .zip(spectra.labels())
        .enumerate()
    {
        let v = match quantity {
            "flux" => value(SpectralFlux::new(s), vision),
            "irradiance" => value(SpectralIrradiance::new(s), vision),
            "intensity" => value(SpectralIntensity::new(s), vision),
            _ => value(SpectralRadiance::new(s), vision),
        }
        .map_err(|e| crate::spectrum::in_spectrum(&loaded.name, j, label, e))?;
        values.push(v);
    }
    csv.write_header(out, &["spectrum", column])?;
    for (v, label) in values.iter().zip(spectra.labels()) {
        csv.write_row(out, Some(label), &[*v])?;
    }
    Ok(())
}

/// A library error from the checks the flags above do not repeat (an
/// answer that overflows or underflows), named for the `flags` it comes
/// from.
fn overflow(e: tristimulus::Error, flags: &str) -> CliError {
    CliError::Usage(format!("{flags}: {e}"))
}

pub fn run(
    command: RadiometryCommand,
    stdin: impl std::io::Read,
    out: &mut impl Write,
) -> Result<(), CliError> {
    let value = match command {
        RadiometryCommand::Illuminance {
            intensity,
            distance,
            incidence_deg,
        } => solid_angle::point_source_illuminance(
            LuminousIntensity::new(non_negative("--intensity", intensity)?),
            positive("--distance", distance)?,
            degrees("--incidence-deg", incidence_deg, 180.0)?.to_radians(),
        )
        .map_err(|e| overflow(e, "--intensity and --distance"))?
        .value(),
        RadiometryCommand::SolidAngle {
            shape,
            half_angle_deg,
            width,
            height,
            distance,
            vertices,
        } => {
            let given = [
                ("--half-angle-deg", half_angle_deg.is_some(), "cone"),
                ("--width", width.is_some(), "rectangle"),
                ("--height", height.is_some(), "rectangle"),
                ("--distance", distance.is_some(), "rectangle"),
                ("--vertices", vertices.is_some(), "triangle"),
            ];
            for (name, set, owner) in given {
                if set && owner != shape {
                    return Err(CliError::Usage(format!(
                        "{name} does not apply to solid-angle {shape}"
                    )));
                }
            }
            match shape.as_str() {
                "cone" => {
                    let a = need("--half-angle-deg", "cone", half_angle_deg)?;
                    solid_angle::cone(degrees("--half-angle-deg", a, 180.0)?.to_radians())?.value()
                }
                "rectangle" => solid_angle::rectangle(
                    positive("--width", need("--width", "rectangle", width)?)?,
                    positive("--height", need("--height", "rectangle", height)?)?,
                    positive("--distance", need("--distance", "rectangle", distance)?)?,
                )
                .map_err(|e| overflow(e, "--width, --height and --distance"))?
                .value(),
                "triangle" => {
                    let text = vertices.ok_or_else(|| {
                        CliError::Usage("solid-angle triangle needs --vertices".into())
                    })?;
                    let points: Vec<Vector3<f64>> = text
                        .split(';')
                        .map(|p| match input::numbers(p, "--vertices")?[..] {
                            [x, y, z] => Ok(Vector3::new(x, y, z)),
                            _ => Err(CliError::Usage(format!(
                                "--vertices {text:?}: {p:?} is not x,y,z"
                            ))),
                        })
                        .collect::<Result<_, _>>()?;
                    let [a, b, c] = points[..] else {
                        return Err(CliError::Usage(format!(
                            "--vertices {text:?}: expected three points x,y,z;x,y,z;x,y,z"
                        )));
                    };
                    solid_angle::triangle(a, b, c)?.value()
                }
                other => {
                    return Err(CliError::Usage(format!(
                        "solid-angle {other:?}: expected cone, rectangle or triangle"
                    )));
                }
            }
        }
        RadiometryCommand::Disk {
            radiance,
            radius,
            distance,
        } => solid_angle::disk_irradiance(
            Radiance::new(non_negative("--radiance", radiance)?),
            positive("--radius", radius)?,
            non_negative("--distance", distance)?,
        )
        .map_err(|e| overflow(e, "--radiance, --radius and --distance"))?
        .value(),
        RadiometryCommand::Sphere {
            radiance,
            radius,
            distance,
        } => {
            let (r, d) = (
                positive("--radius", radius)?,
                positive("--distance", distance)?,
            );
            if d < r {
                return Err(CliError::Usage(format!(
                    "--distance {} is less than --radius {}: the distance is to the \
                     sphere's centre, outside it",
                    format_f64(d),
                    format_f64(r)
                )));
            }
            solid_angle::sphere_irradiance(
                Radiance::new(non_negative("--radiance", radiance)?),
                r,
                d,
            )
            .map_err(|e| overflow(e, "--radiance, --radius and --distance"))?
            .value()
        }
        RadiometryCommand::Exitance { radiance } => {
            let l = non_negative("--radiance", radiance)?;
            let m = solid_angle::lambertian_exitance(Radiance::new(l)).value();
            if !m.is_finite() {
                return Err(CliError::Usage(format!(
                    "--radiance {}: πL overflows a double (above 1.8e308)",
                    format_f64(l)
                )));
            }
            m
        }
        RadiometryCommand::Luminous {
            quantity,
            vision: v,
            source,
            csv,
        } => {
            let loaded = crate::spectrum::load(&source, &mut Stdin::new(stdin))?;
            return luminous(&quantity, vision(&v)?, loaded, csv, out);
        }
        RadiometryCommand::Monochromatic {
            power,
            wavelength,
            vision: v,
        } => monochromatic(
            RadiantFlux::new(non_negative("--power", power)?),
            finite("--wavelength", wavelength)?,
            vision(&v)?,
        )
        .map_err(|e| overflow(e, "--power"))?
        .value(),
    };
    // Every library function above refuses a non-finite answer; this holds
    // the promise of no exit 0 with one for any that may be added.
    if !value.is_finite() {
        return Err(CliError::Usage(format!(
            "the result {value} is not finite; the flags' values are beyond what a double holds"
        )));
    }
    writeln!(out, "{}", format_f64(value))?;
    Ok(())
}
