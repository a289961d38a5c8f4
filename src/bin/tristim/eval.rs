//! `tristim eval`: a JSON-lines endpoint over the library's public functions.
//!
//! Each stdin line is one request, `{"id": ..., "fn": "<name>", ...args}`;
//! each stdout line the answer, `{"id": ..., "ok": <result>}` or
//! `{"id": ..., "error": "<message>"}`, in order. A malformed line gets an
//! error answer and the stream goes on; a line longer than
//! [`MAX_REQUEST_BYTES`] ends it with an error (exit 1). Numbers travel as JSON numbers in
//! shortest round-trip form, so nothing is lost either way.
//!
//! Spectra travel as `{"wavelengths": [...], "values": [...]}` and shapes as
//! `[start, end, interval]`. `interpolator` is `cie167 | linear | sprague |
//! cubic`, `extrapolator` is `constant | linear | zero`.

use std::io::{BufRead, Write};

use serde_json::{Value, json};
use tristimulus::colorimetry::integration::{self, Weights};
use tristimulus::colorimetry::photometry::{self, Vision};
use tristimulus::colorimetry::{self, Method, Normalisation, Observer};
use tristimulus::colorimetry::{cie_rgb, gauss_legendre, wyman2013};
use tristimulus::datasets;
use tristimulus::models::lab::{Lab, xyz_to_lab};
use tristimulus::spectrum::blackbody::{self, PlanckConstants};
use tristimulus::spectrum::daylight;
use tristimulus::spectrum::dense::{Blackbody, DenselySampled, SpectralFunction};
use tristimulus::spectrum::io::parse_csv;
use tristimulus::spectrum::{Extrapolator, Interpolator, MultiSpectrum, SpectralShape, Spectrum};
use tristimulus::xyz::{Xy, Xyz};

use crate::CliError;
use crate::input::{Lines, not_utf8};

/// The longest request line, in bytes: 16 MiB. A request carries a few
/// spectra or tables of some thousand samples (a CMF table at 1 nm is about
/// 30 KB as JSON); the limit bounds the memory one line can take, and a
/// longer line ends the stream with an error naming it (it cannot be
/// answered, and skipping to its end could take without end).
pub const MAX_REQUEST_BYTES: usize = 16 * 1024 * 1024;

#[path = "eval_models.rs"]
mod models;

#[path = "eval_chromaticity.rs"]
mod chromaticity;

#[path = "eval_brdf.rs"]
mod brdf;

/// The functions this endpoint serves, with the library items each reaches.
/// The harness reads this list (`{"fn": "functions"}`) for its coverage line.
pub const FUNCTIONS: &[(&str, &[&str])] = &[
    (
        "dataset",
        &[
            "datasets::find",
            "datasets::all",
            "Spectrum::named",
            "MultiSpectrum::named",
        ],
    ),
    (
        "shape_wavelengths",
        &[
            "SpectralShape::new",
            "SpectralShape::wavelengths",
            "SpectralShape::len",
        ],
    ),
    (
        "sample",
        &["Spectrum::new", "Spectrum::sample", "Spectrum::value_at"],
    ),
    ("interpolate", &["Spectrum::interpolate"]),
    ("extrapolate", &["Spectrum::extrapolate"]),
    ("align", &["Spectrum::align"]),
    ("trim", &["Spectrum::trim"]),
    ("normalise", &["Spectrum::normalise"]),
    (
        "arithmetic",
        &[
            "Spectrum::try_add",
            "Spectrum::try_sub",
            "Spectrum::try_mul",
            "Spectrum::try_div",
            "Spectrum::zip_with",
            "Spectrum::scaled",
            "Spectrum::map",
        ],
    ),
    (
        "describe",
        &[
            "Spectrum::peak",
            "Spectrum::is_regular",
            "Spectrum::shape",
            "Spectrum::bounding_shape",
            "Spectrum::interval",
            "interpolation::is_uniform",
            "Interpolator::resolve",
        ],
    ),
    ("spectral_radiance", &["blackbody::spectral_radiance"]),
    ("wien_peak_nm", &["blackbody::wien_peak_nm"]),
    ("read_csv", &["io::read_csv", "Spectrum::from_csv"]),
    (
        "sd_to_xyz",
        &[
            "colorimetry::sd_to_xyz",
            "integration::sd_to_xyz_integration",
            "astm_e308::sd_to_xyz_astm_e308",
            "Observer::named",
            "Weights::new",
            "Weights::apply",
        ],
    ),
    (
        "msds_to_xyz",
        &[
            "integration::msds_to_xyz_integration",
            "integration::rows_to_xyz",
        ],
    ),
    (
        "photometry",
        &[
            "photometry::luminous_flux",
            "photometry::luminous_efficiency",
            "photometry::luminous_efficacy",
        ],
    ),
    (
        "spectral_locus",
        &["Observer::spectral_locus", "Observer::wavelength_to_xyz"],
    ),
    (
        "xyy",
        &[
            "Xyz::to_xyy",
            "Xyz::to_xyy_or",
            "Xyz::try_xy",
            "Xyz::xy_or",
            "XyY::to_xyz",
        ],
    ),
    (
        "dense",
        &["DenselySampled::new", "DenselySampled::evaluate"],
    ),
    (
        "blackbody_function",
        &[
            "Blackbody::new",
            "Blackbody::normalised",
            "Blackbody::evaluate",
            "Blackbody::max_value",
        ],
    ),
    ("planck_law", &["blackbody::planck_law"]),
    (
        "blackbody",
        &["blackbody::blackbody", "Spectrum::blackbody"],
    ),
    (
        "daylight_xy_from_cct",
        &[
            "daylight::daylight_xy_from_cct",
            "daylight::daylight_locus_y",
        ],
    ),
    (
        "d_series_from_xy",
        &["daylight::d_series_from_xy", "Spectrum::cie_daylight"],
    ),
    (
        "d_series_from_cct",
        &[
            "daylight::d_series_from_cct",
            "daylight::d_series_from_nominal_cct",
        ],
    ),
    ("parse_csv", &["io::parse_csv"]),
    (
        "multi",
        &[
            "MultiSpectrum::new",
            "MultiSpectrum::interpolate",
            "MultiSpectrum::extrapolate",
            "MultiSpectrum::align",
            "MultiSpectrum::trim",
            "MultiSpectrum::normalise",
            "MultiSpectrum::from_spectra",
            "MultiSpectrum::to_spectra",
        ],
    ),
];

pub fn run(input: impl BufRead, out: &mut impl Write) -> Result<(), CliError> {
    let mut lines = Lines::new(input, MAX_REQUEST_BYTES);
    while let Some((line_no, bytes)) = lines.next_bytes()? {
        // A line that is not UTF-8 is answered, like any malformed line.
        let answer = match std::str::from_utf8(bytes) {
            Err(e) => {
                json!({"id": null, "error": format!("line {line_no}: {}", not_utf8(bytes, &e))})
            }
            Ok(line) if line.trim().is_empty() => continue,
            Ok(line) => match serde_json::from_str::<Value>(line) {
                Ok(request) => {
                    let id = request.get("id").cloned().unwrap_or(Value::Null);
                    match dispatch(&request) {
                        Ok(result) => json!({"id": id, "ok": result}),
                        Err(message) => json!({"id": id, "error": message}),
                    }
                }
                Err(e) => {
                    json!({"id": null, "error": format!("line {line_no}: invalid JSON request: {e}")})
                }
            },
        };
        writeln!(out, "{answer}")?;
    }
    Ok(())
}

type Answer = Result<Value, String>;

fn field<'a>(request: &'a Value, key: &str) -> Result<&'a Value, String> {
    request
        .get(key)
        .ok_or_else(|| format!("missing argument {key:?}"))
}

fn number(request: &Value, key: &str) -> Result<f64, String> {
    field(request, key)?
        .as_f64()
        .ok_or_else(|| format!("argument {key:?} must be a number"))
}

fn numbers(request: &Value, key: &str) -> Result<Vec<f64>, String> {
    field(request, key)?
        .as_array()
        .ok_or_else(|| format!("argument {key:?} must be an array of numbers"))?
        .iter()
        .map(|v| {
            v.as_f64()
                .ok_or_else(|| format!("argument {key:?} holds a non-number {v}"))
        })
        .collect()
}

fn optional_number(request: &Value, key: &str, default: f64) -> Result<f64, String> {
    match request.get(key) {
        None | Some(Value::Null) => Ok(default),
        Some(_) => number(request, key),
    }
}

fn text<'a>(request: &'a Value, key: &str) -> Result<&'a str, String> {
    field(request, key)?
        .as_str()
        .ok_or_else(|| format!("argument {key:?} must be a string"))
}

fn shape(request: &Value) -> Result<SpectralShape, String> {
    match numbers(request, "shape")?[..] {
        [s, e, i] => SpectralShape::new(s, e, i).map_err(|e| e.to_string()),
        _ => Err("argument \"shape\" must be [start, end, interval]".into()),
    }
}

fn interpolator(request: &Value) -> Result<Option<Interpolator>, String> {
    request
        .get("interpolator")
        .and_then(Value::as_str)
        .map(|s| Interpolator::from_name(s).map_err(|e| e.to_string()))
        .transpose()
}

fn extrapolator(request: &Value) -> Result<Option<Extrapolator>, String> {
    request
        .get("extrapolator")
        .and_then(Value::as_str)
        .map(|s| Extrapolator::from_name(s).map_err(|e| e.to_string()))
        .transpose()
}

/// The request's spectrum, with its `own_interpolator` if given.
fn spectrum(request: &Value) -> Result<Spectrum, String> {
    let s = Spectrum::new(
        numbers(request, "wavelengths")?,
        numbers(request, "values")?,
    )
    .map_err(|e| e.to_string())?;
    let s = match request.get("own_interpolator").and_then(Value::as_str) {
        Some(name) => {
            s.with_interpolator(Interpolator::from_name(name).map_err(|e| e.to_string())?)
        }
        None => s,
    };
    Ok(match extrapolator(request)? {
        Some(e) => s.with_extrapolator(e),
        None => s,
    })
}

/// The request's `illuminant`: a dataset name, a spectrum object, or absent (E).
fn illuminant(request: &Value) -> Result<Option<Spectrum>, String> {
    match request.get("illuminant") {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(name)) => Ok(Some(lib(Spectrum::named(name))?)),
        Some(object) => {
            let s = Spectrum::new(numbers(object, "wavelengths")?, numbers(object, "values")?)
                .map_err(|e| e.to_string())?;
            Ok(Some(
                match object.get("interpolator").and_then(Value::as_str) {
                    Some(name) => s.with_interpolator(
                        Interpolator::from_name(name).map_err(|e| e.to_string())?,
                    ),
                    None => s,
                },
            ))
        }
    }
}

/// Absolute with the request's `k` if it has one, else the perfect diffuser.
fn normalisation(request: &Value) -> Normalisation {
    match request.get("k").and_then(Value::as_f64) {
        Some(k) => Normalisation::Absolute(k),
        None => Normalisation::PerfectDiffuser,
    }
}

/// The request's `columns`: an array of arrays of numbers.
fn columns(request: &Value) -> Result<Vec<Vec<f64>>, String> {
    field(request, "columns")?
        .as_array()
        .ok_or("argument \"columns\" must be an array of arrays")?
        .iter()
        .map(|c| {
            c.as_array()
                .ok_or("a column must be an array of numbers".to_string())?
                .iter()
                .map(|v| v.as_f64().ok_or("a column holds a non-number".to_string()))
                .collect::<Result<Vec<f64>, String>>()
        })
        .collect()
}

fn spectrum_json(s: &Spectrum) -> Value {
    json!({"wavelengths": s.wavelengths(), "values": s.values()})
}

fn lib<T>(r: tristimulus::Result<T>) -> Result<T, String> {
    r.map_err(|e| e.to_string())
}

fn constants(request: &Value) -> Result<PlanckConstants, String> {
    let d = PlanckConstants::CIE_015;
    Ok(PlanckConstants {
        c1: optional_number(request, "c1", d.c1)?,
        c2: optional_number(request, "c2", d.c2)?,
        n: optional_number(request, "n", d.n)?,
    })
}

fn dispatch(request: &Value) -> Answer {
    let name = text(request, "fn")?;
    match name {
        "functions" => Ok(json!(
            FUNCTIONS
                .iter()
                .chain(models::FUNCTIONS)
                .chain(chromaticity::FUNCTIONS)
                .chain(brdf::FUNCTIONS)
                .map(|(f, items)| json!({"fn": f, "covers": items}))
                .collect::<Vec<_>>()
        )),
        "dataset" => {
            let name = text(request, "name")?;
            let d = lib(datasets::find(name))?;
            let columns: Vec<&[f64]> = (0..d.columns().len()).filter_map(|j| d.values(j)).collect();
            // The same data as the spectrum types load them.
            let multi = lib(MultiSpectrum::named(name))?;
            let multi_columns: Vec<&[f64]> = (0..multi.n_columns())
                .filter_map(|j| multi.values(j))
                .collect();
            let single = if d.columns().len() == 1 {
                let s = lib(Spectrum::named(name))?;
                json!({"wavelengths": s.wavelengths(), "values": s.values()})
            } else {
                Value::Null
            };
            Ok(json!({
                "name": d.name(),
                "kind": d.kind().name(),
                "labels": d.columns(),
                "wavelengths": d.wavelengths(),
                "columns": columns,
                "interpolator": d.interpolator().name(),
                "multi": {"wavelengths": multi.wavelengths(), "columns": multi_columns},
                "single": single,
            }))
        }
        "datasets" => Ok(json!(
            datasets::all()
                .iter()
                .map(|d| json!({"name": d.name(), "aliases": d.aliases(), "kind": d.kind().name()}))
                .collect::<Vec<_>>()
        )),
        "shape_wavelengths" => Ok(json!(shape(request)?.wavelengths())),
        "sample" => {
            let s = spectrum(request)?;
            let s = match interpolator(request)? {
                Some(i) => s.with_interpolator(i),
                None => s,
            };
            let at = numbers(request, "at")?;
            if request.get("evaluator").and_then(Value::as_bool) == Some(true) {
                let e = lib(s.evaluator())?;
                return Ok(json!(at.iter().map(|&w| e.value(w)).collect::<Vec<f64>>()));
            }
            if request.get("pointwise").and_then(Value::as_bool) == Some(true) {
                let values = at
                    .iter()
                    .map(|&w| lib(s.value_at(w)))
                    .collect::<Result<Vec<f64>, String>>()?;
                return Ok(json!(values));
            }
            Ok(json!(lib(s.sample(&at))?))
        }
        "interpolate" => {
            let s = lib(spectrum(request)?.interpolate(shape(request)?, interpolator(request)?))?;
            Ok(spectrum_json(&s))
        }
        "extrapolate" => {
            let s = lib(spectrum(request)?.extrapolate(shape(request)?, extrapolator(request)?))?;
            Ok(spectrum_json(&s))
        }
        "align" => {
            let s = lib(spectrum(request)?.align(
                shape(request)?,
                interpolator(request)?,
                extrapolator(request)?,
            ))?;
            Ok(spectrum_json(&s))
        }
        "trim" => Ok(spectrum_json(&lib(
            spectrum(request)?.trim(shape(request)?)
        )?)),
        "normalise" => {
            let factor = optional_number(request, "factor", 1.0)?;
            Ok(spectrum_json(&lib(spectrum(request)?.normalise(factor))?))
        }
        "arithmetic" => {
            let a = spectrum(request)?;
            let result = match text(request, "op")? {
                "scale" => a.scaled(number(request, "factor")?),
                op => {
                    let mut b = Spectrum::new(
                        numbers(request, "other_wavelengths")?,
                        numbers(request, "other_values")?,
                    )
                    .map_err(|e| e.to_string())?;
                    if let Some(name) = request.get("other_interpolator").and_then(Value::as_str) {
                        b = b.with_interpolator(
                            Interpolator::from_name(name).map_err(|e| e.to_string())?,
                        );
                    }
                    match op {
                        "add" => a.try_add(&b),
                        "sub" => a.try_sub(&b),
                        "mul" => a.try_mul(&b),
                        "div" => a.try_div(&b),
                        other => return Err(format!("unknown arithmetic op {other:?}")),
                    }
                }
            };
            Ok(spectrum_json(&lib(result)?))
        }
        "describe" => {
            let s = spectrum(request)?;
            let (peak_nm, peak) = s.peak();
            let shape = s
                .shape()
                .map(|sh| json!([sh.start(), sh.end(), sh.interval()]));
            let bounding = s
                .bounding_shape()
                .map(|sh| json!([sh.start(), sh.end(), sh.interval()]));
            Ok(json!({
                "peak": [peak_nm, peak],
                "regular": s.is_regular(),
                "interval": s.interval(),
                "shape": shape,
                "bounding_shape": bounding,
                "cie167_resolves_to": Interpolator::Cie167.resolve(s.wavelengths()).name(),
            }))
        }
        "spectral_radiance" => {
            let t = number(request, "temperature")?;
            let values = numbers(request, "wavelength_nm")?
                .iter()
                .map(|&l| lib(blackbody::spectral_radiance(l, t)))
                .collect::<Result<Vec<f64>, String>>()?;
            Ok(json!(values))
        }
        "wien_peak_nm" => Ok(json!(lib(blackbody::wien_peak_nm(
            number(request, "temperature")?,
            &constants(request)?
        ))?)),
        "dense" => {
            let s = spectrum(request)?;
            let s = match request.get("own_interpolator").and_then(Value::as_str) {
                Some(_) => s,
                None => s.with_interpolator(interpolator(request)?.unwrap_or_default()),
            };
            let table = lib(DenselySampled::new(&s, shape(request)?))?;
            let at = numbers(request, "at")?;
            Ok(json!(
                at.iter().map(|&w| table.evaluate(w)).collect::<Vec<f64>>()
            ))
        }
        "blackbody_function" => {
            let mut b = lib(Blackbody::new(
                number(request, "temperature")?,
                constants(request)?,
            ))?;
            if request.get("normalised").and_then(Value::as_bool) == Some(true) {
                b = b.normalised();
            }
            let at = numbers(request, "at")?;
            let values: Vec<f64> = at.iter().map(|&w| b.evaluate(w)).collect();
            Ok(json!({"values": values, "max": b.max_value()}))
        }
        "sd_to_xyz" => {
            let sample = spectrum(request)?;
            let observer = lib(Observer::named(text(request, "observer")?))?;
            let illuminant = illuminant(request)?;
            let method = match request.get("method").and_then(Value::as_str) {
                Some(m) => lib(Method::from_name(m))?,
                None => Method::default(),
            };
            let normalisation = normalisation(request);
            let xyz = lib(colorimetry::sd_to_xyz(
                &sample,
                &observer,
                illuminant.as_ref(),
                method,
                normalisation,
            ))?;
            Ok(json!([xyz.x, xyz.y, xyz.z]))
        }
        "msds_to_xyz" => {
            let observer = lib(Observer::named(text(request, "observer")?))?;
            let illuminant = illuminant(request)?;
            let wavelengths = numbers(request, "wavelengths")?;
            let columns = columns(request)?;
            let normalisation = normalisation(request);
            let xyz = if wavelengths == observer.wavelengths() {
                // Rows straight onto the weights.
                let weights = lib(Weights::new(&observer, illuminant.as_ref(), normalisation))?;
                let rows: Vec<&[f64]> = columns.iter().map(Vec::as_slice).collect();
                lib(integration::rows_to_xyz(&weights, &rows))?
            } else {
                let labels = (1..=columns.len()).map(|j| format!("s{j}")).collect();
                let m = lib(MultiSpectrum::new(wavelengths, columns, labels))?;
                lib(integration::msds_to_xyz_integration(
                    &m,
                    &observer,
                    illuminant.as_ref(),
                    normalisation,
                ))?
            };
            Ok(json!(
                xyz.iter().map(|c| [c.x, c.y, c.z]).collect::<Vec<_>>()
            ))
        }
        "photometry" => {
            let s = spectrum(request)?;
            let vision = match request.get("vision").and_then(Value::as_str) {
                Some("scotopic") => Vision::Scotopic,
                _ => Vision::Photopic,
            };
            Ok(json!({
                "flux": lib(photometry::luminous_flux(&s, vision, vision.k_m()))?,
                "efficiency": lib(photometry::luminous_efficiency(&s, vision))?,
                "efficacy": lib(photometry::luminous_efficacy(&s, vision))?,
            }))
        }
        "spectral_locus" => {
            let observer = lib(Observer::named(text(request, "observer")?))?;
            if request.get("at").is_some() {
                let values = numbers(request, "at")?
                    .iter()
                    .map(|&w| lib(observer.wavelength_to_xyz(w)).map(|c| [c.x, c.y, c.z]))
                    .collect::<Result<Vec<_>, String>>()?;
                return Ok(json!(values));
            }
            let locus: Vec<[f64; 4]> = observer
                .spectral_locus()
                .iter()
                .map(|(w, c)| [*w, c.x, c.y, c.z])
                .collect();
            Ok(json!(locus))
        }
        "cie_rgb" => match text(request, "op")? {
            "derived_matrix" => {
                let observer = lib(Observer::named(text(request, "observer")?))?;
                let primaries = lib(cie_rgb::cie_rgb_primaries(&observer))?;
                let m = lib(cie_rgb::xyz_from_rgb_primaries(
                    primaries,
                    Xy::new(1.0 / 3.0, 1.0 / 3.0),
                ))?;
                let rows: Vec<[f64; 3]> =
                    (0..3).map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]]).collect();
                Ok(json!(rows))
            }
            "inverse_1931" => {
                let m = cie_rgb::cie_rgb_from_xyz_1931() * cie_rgb::xyz_from_cie_rgb_1931();
                let rows: Vec<[f64; 3]> =
                    (0..3).map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]]).collect();
                Ok(json!(rows))
            }
            "xyz_cmfs" => {
                let values = numbers(request, "at")?
                    .iter()
                    .map(|&w| lib(cie_rgb::rgb_cmfs_to_xyz_cmfs(w)).map(|c| [c.x, c.y, c.z]))
                    .collect::<Result<Vec<_>, String>>()?;
                Ok(json!(values))
            }
            "sd_to_rgb" => {
                let sample = spectrum(request)?;
                let illuminant = illuminant(request)?;
                Ok(json!(lib(cie_rgb::sd_to_cie_rgb(
                    &sample,
                    text(request, "cmfs")?,
                    illuminant.as_ref()
                ))?))
            }
            other => Err(format!("unknown cie_rgb op {other:?}")),
        },
        "delta_e_2000" => {
            let pairs = field(request, "pairs")?
                .as_array()
                .ok_or("argument \"pairs\" must be an array of [L1,a1,b1,L2,a2,b2]")?;
            let k = match request.get("k") {
                None => vec![1.0, 1.0, 1.0],
                Some(_) => numbers(request, "k")?,
            };
            let [k_l, k_c, k_h] = k[..] else {
                return Err("argument \"k\" must be [kL, kC, kH]".into());
            };
            let weights = tristimulus::difference::ciede2000::Weights { k_l, k_c, k_h };
            let mut out = Vec::with_capacity(pairs.len());
            for p in pairs {
                let v: Vec<f64> = p
                    .as_array()
                    .ok_or("a pair must be six numbers")?
                    .iter()
                    .map(|x| x.as_f64().ok_or("a pair must be six numbers"))
                    .collect::<Result<_, _>>()?;
                let [l1, a1, b1, l2, a2, b2] = v[..] else {
                    return Err("a pair must be six numbers".into());
                };
                out.push(tristimulus::difference::ciede2000::delta_e_2000_weighted(
                    Lab {
                        l: l1,
                        a: a1,
                        b: b1,
                    },
                    Lab {
                        l: l2,
                        a: a2,
                        b: b2,
                    },
                    weights,
                ));
            }
            Ok(json!(out))
        }
        "xyz_to_lab" => {
            let v = numbers(request, "xyz")?;
            let w = numbers(request, "white")?;
            let (Ok([x, y, z]), Ok([wx, wy, wz])) =
                (<[f64; 3]>::try_from(v), <[f64; 3]>::try_from(w))
            else {
                return Err("\"xyz\" and \"white\" must be [X, Y, Z]".into());
            };
            let lab = xyz_to_lab(Xyz::new(x, y, z), Xyz::new(wx, wy, wz));
            Ok(json!([lab.l, lab.a, lab.b]))
        }
        "wyman2013" => {
            let values: Vec<[f64; 3]> = numbers(request, "at")?
                .iter()
                .map(|&w| {
                    let c = wyman2013::cmfs_1931(w);
                    [c.x, c.y, c.z]
                })
                .collect();
            Ok(json!(values))
        }
        "gauss_legendre" => {
            let n = number(request, "n")?;
            if !((1.0..=4096.0).contains(&n) && n.fract() == 0.0) {
                return Err(format!(
                    "argument \"n\" = {n}: expected a whole number of nodes, 1 to 4096"
                ));
            }
            let n = n as usize;
            if request.get("wavelengths").is_some() {
                let sample = spectrum(request)?;
                let observer = lib(Observer::named(text(request, "observer")?))?;
                let illuminant = illuminant(request)?;
                let xyz = lib(gauss_legendre::sd_to_xyz_gauss_legendre(
                    &sample,
                    &observer,
                    illuminant.as_ref(),
                    n,
                    Normalisation::PerfectDiffuser,
                ))?;
                return Ok(json!([xyz.x, xyz.y, xyz.z]));
            }
            let rule = gauss_legendre::nodes_and_weights(n);
            Ok(json!({
                "nodes": rule.iter().map(|r| r.0).collect::<Vec<f64>>(),
                "weights": rule.iter().map(|r| r.1).collect::<Vec<f64>>(),
            }))
        }
        "xyy" => {
            let v = numbers(request, "xyz")?;
            let [x, y, z] = v[..] else {
                return Err("argument \"xyz\" must be [X, Y, Z]".into());
            };
            let xyy = Xyz::new(x, y, z).to_xyy();
            let back = xyy.to_xyz();
            Ok(json!({"xyY": [xyy.x, xyy.y, xyy.big_y], "back": [back.x, back.y, back.z]}))
        }
        "read_csv" => {
            let path = text(request, "path")?;
            if request.get("single").and_then(Value::as_bool) == Some(true) {
                return Ok(spectrum_json(&lib(Spectrum::from_csv(path))?));
            }
            let m = lib(tristimulus::spectrum::io::read_csv(path))?;
            let columns: Vec<&[f64]> = (0..m.n_columns()).filter_map(|j| m.values(j)).collect();
            Ok(json!({"labels": m.labels(), "wavelengths": m.wavelengths(), "columns": columns}))
        }
        "planck_law" => {
            let c = constants(request)?;
            let t = number(request, "temperature")?;
            let values = numbers(request, "wavelength_m")?
                .iter()
                .map(|&l| lib(blackbody::planck_law(l, t, &c)))
                .collect::<Result<Vec<f64>, String>>()?;
            Ok(json!(values))
        }
        "blackbody" => {
            let t = number(request, "temperature")?;
            let own_constants = ["c1", "c2", "n"].iter().any(|k| request.get(*k).is_some());
            let s = if own_constants {
                lib(blackbody::blackbody(
                    t,
                    shape(request)?,
                    &constants(request)?,
                ))?
            } else {
                lib(Spectrum::blackbody(t, shape(request)?))?
            };
            Ok(spectrum_json(&s))
        }
        "daylight_xy_from_cct" => {
            let xy = lib(daylight::daylight_xy_from_cct(number(request, "cct")?))?;
            Ok(json!([xy.x, xy.y]))
        }
        "d_series_from_xy" => {
            let xy = numbers(request, "xy")?;
            let [x, y] = xy[..] else {
                return Err("argument \"xy\" must be [x, y]".into());
            };
            let round = request
                .get("round")
                .and_then(Value::as_bool)
                .unwrap_or(true);
            let shape = request.get("shape").map(|_| shape(request)).transpose()?;
            let s = if request.get("round").is_none() && shape.is_none() {
                Spectrum::cie_daylight(Xy::new(x, y))
            } else {
                daylight::d_series_from_xy(Xy::new(x, y), round, shape)
            };
            Ok(spectrum_json(&lib(s)?))
        }
        "d_series_from_cct" => {
            let round = request
                .get("round")
                .and_then(Value::as_bool)
                .unwrap_or(true);
            let shape = request.get("shape").map(|_| shape(request)).transpose()?;
            let s = match request.get("nominal").and_then(Value::as_bool) {
                Some(true) => {
                    daylight::d_series_from_nominal_cct(number(request, "cct")?, round, shape)
                }
                _ => daylight::d_series_from_cct(number(request, "cct")?, round, shape),
            };
            Ok(spectrum_json(&lib(s)?))
        }
        "parse_csv" => {
            let m = lib(parse_csv(text(request, "text")?, "<eval>"))?;
            let columns: Vec<&[f64]> = (0..m.n_columns()).filter_map(|j| m.values(j)).collect();
            Ok(json!({"labels": m.labels(), "wavelengths": m.wavelengths(), "columns": columns}))
        }
        "multi" => {
            let wavelengths = numbers(request, "wavelengths")?;
            let columns = columns(request)?;
            let labels = (1..=columns.len()).map(|j| format!("s{j}")).collect();
            let mut m = lib(MultiSpectrum::new(wavelengths, columns, labels))?;
            if let Some(name) = request.get("own_interpolator").and_then(Value::as_str) {
                m = m.with_interpolator(Interpolator::from_name(name).map_err(|e| e.to_string())?);
            }
            let m = match text(request, "op")? {
                "interpolate" => lib(m.interpolate(shape(request)?, interpolator(request)?))?,
                "extrapolate" => lib(m.extrapolate(shape(request)?, extrapolator(request)?))?,
                "align" => lib(m.align(
                    shape(request)?,
                    interpolator(request)?,
                    extrapolator(request)?,
                ))?,
                "trim" => lib(m.trim(shape(request)?))?,
                "normalise" => lib(m.normalise(optional_number(request, "factor", 1.0)?))?,
                other => return Err(format!("unknown multi op {other:?}")),
            };
            let columns: Vec<&[f64]> = (0..m.n_columns()).filter_map(|j| m.values(j)).collect();
            Ok(json!({"wavelengths": m.wavelengths(), "columns": columns}))
        }
        other => models::dispatch(other, request)
            .or_else(|| chromaticity::dispatch(other, request))
            .or_else(|| brdf::dispatch(other, request))
            .unwrap_or_else(|| {
                Err(format!(
                    "unknown function {other:?}; {{\"fn\": \"functions\"}} lists them"
                ))
            }),
    }
}
