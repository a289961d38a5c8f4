//! Spectrum → XYZ (sd_to_XYZ, msds_to_XYZ), Planck's law and the CIE D series, photometry, datasets, the CIE RGB CMFs, quadrature.
//!
//! Top level: colour-science's names with its signatures, defaults and
//! scales (``sd_to_XYZ`` gives Y = 100 for the perfect diffuser, or absolute
//! values with ``k``). The ``spectrum`` submodule: what colour-science
//! lacks, under the library's names (datasets, CSV, Gauss–Legendre rules,
//! the Wyman 2013 fit, the CIE RGB functions, blackbody helpers, wavelength
//! densities).

use std::cell::{Cell, RefCell};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};
use tristimulus::colorimetry::astm_e308::{self, Options};
use tristimulus::colorimetry::integration::{self, Weights};
use tristimulus::colorimetry::photometry::{self, Vision};
use tristimulus::colorimetry::{self as lib_colorimetry, Method, Normalisation, Observer};
use tristimulus::colorimetry::{cie_rgb, gauss_legendre, wyman2013};
use tristimulus::datasets;
use tristimulus::spectrum::blackbody::{self, PlanckConstants};
use tristimulus::spectrum::daylight;
use tristimulus::spectrum::dense::{Blackbody, DenselySampled, SpectralFunction};
use tristimulus::spectrum::io;
use tristimulus::spectrum::sampling::WavelengthDensity;
use tristimulus::spectrum::{Interpolator, SpectralShape, Spectrum};
use tristimulus::xyz::Xy;

use crate::arrays::{self, Vectors};
use crate::errors::{OrValueError, invalid};
use crate::spectra::{
    self, PyMultiSpectrum, PySpectrum, multi_arg, observer_arg, shape_arg, spectrum_arg,
};

/// Gauss–Legendre nodes when ``sd_to_XYZ(method="Gauss-Legendre")`` is not
/// given ``n``: 256 nodes over 360–830 nm are one per 1.8 nm, finer than the
/// 5 nm data most spectra come as.
const GAUSS_LEGENDRE_NODES: usize = 256;

/// colour-science's default observer for ``sd_to_XYZ``: the CIE 1931 2°
/// functions reshaped to ``SPECTRAL_SHAPE_DEFAULT`` (360–780 nm at 1 nm).
fn default_observer(function: &str) -> PyResult<Observer> {
    let full = Observer::named("cie1931-2").or_value_error(function)?;
    let cmfs = full
        .cmfs()
        .trim(SpectralShape::ASTM_E308_PRACTICE)
        .or_value_error(function)?;
    Observer::from_cmfs(full.name(), cmfs).or_value_error(function)
}

fn cmfs_arg(cmfs: Option<&Bound<'_, PyAny>>, function: &str) -> PyResult<Observer> {
    match cmfs {
        Some(c) if !c.is_none() => observer_arg(c, function),
        _ => default_observer(function),
    }
}

fn illuminant_arg(
    illuminant: Option<&Bound<'_, PyAny>>,
    function: &str,
) -> PyResult<Option<Spectrum>> {
    match illuminant {
        Some(i) if !i.is_none() => Ok(Some(spectrum_arg(i, "illuminant", function)?)),
        _ => Ok(None),
    }
}

/// colour-science's scale: Y = 100 for the perfect diffuser, or absolute with `k`.
fn normalisation(k: Option<f64>, function: &str) -> PyResult<(Normalisation, f64)> {
    match k {
        None => Ok((Normalisation::PerfectDiffuser, 100.0)),
        Some(k) if k.is_finite() => Ok((Normalisation::Absolute(k), 1.0)),
        Some(k) => Err(invalid(function, format!("k = {k} is not finite"))),
    }
}

/// The integration methods ``sd_to_XYZ`` and ``msds_to_XYZ`` take.
#[derive(Clone, Copy, PartialEq)]
enum SdMethod {
    Integration,
    Astm(Options),
    GaussLegendre(usize),
}

fn kw_bool(kwargs: &Bound<'_, PyDict>, key: &str, default: bool) -> PyResult<bool> {
    match kwargs.get_item(key)? {
        Some(v) => v.extract(),
        None => Ok(default),
    }
}

/// The method and its keyword options; unknown keywords are refused (not
/// silently dropped as colour-science's ``filter_kwargs`` does).
fn method_arg(
    method: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
    function: &str,
) -> PyResult<(SdMethod, Option<SpectralShape>)> {
    let key = method.to_ascii_lowercase().replace(['_', ' '], "-");
    let (m, allowed): (SdMethod, &[&str]) = if key == "gauss-legendre" {
        (SdMethod::GaussLegendre(GAUSS_LEGENDRE_NODES), &["n"])
    } else {
        match Method::from_name(method).or_value_error(function)? {
            Method::Integration => (SdMethod::Integration, &["shape"]),
            Method::AstmE308 => (
                SdMethod::Astm(Options::default()),
                &[
                    "use_practice_range",
                    "mi_5nm_omission_method",
                    "mi_20nm_interpolation_method",
                ],
            ),
        }
    };
    let Some(kwargs) = kwargs else {
        return Ok((m, None));
    };
    for k in kwargs.keys() {
        let k: String = k.extract()?;
        if !allowed.contains(&k.as_str()) {
            return Err(invalid(
                function,
                format!(
                    "method {method:?} takes no keyword {k:?} (it takes {})",
                    allowed.join(", ")
                ),
            ));
        }
    }
    let mut shape = None;
    let m = match m {
        SdMethod::Integration => {
            if let Some(s) = kwargs.get_item("shape")? {
                if !s.is_none() {
                    shape = Some(shape_arg(&s, function)?);
                }
            }
            m
        }
        SdMethod::Astm(d) => SdMethod::Astm(Options {
            use_practice_range: kw_bool(kwargs, "use_practice_range", d.use_practice_range)?,
            mi_5nm_omission_method: kw_bool(
                kwargs,
                "mi_5nm_omission_method",
                d.mi_5nm_omission_method,
            )?,
            mi_20nm_interpolation_method: kw_bool(
                kwargs,
                "mi_20nm_interpolation_method",
                d.mi_20nm_interpolation_method,
            )?,
        }),
        SdMethod::GaussLegendre(n) => SdMethod::GaussLegendre(match kwargs.get_item("n")? {
            Some(v) => v.extract()?,
            None => n,
        }),
    };
    Ok((m, shape))
}

/// The observer on `shape` as colour-science's `reshape_msds` (align) leaves it.
fn observer_on(observer: Observer, shape: SpectralShape, function: &str) -> PyResult<Observer> {
    if observer.shape() == shape {
        return Ok(observer);
    }
    let cmfs = observer
        .cmfs()
        .align(shape, None, None)
        .or_value_error(function)?;
    Observer::from_cmfs(observer.name(), cmfs).or_value_error(function)
}

fn xyz_array<'py>(py: Python<'py>, v: [f64; 3]) -> PyResult<Bound<'py, PyAny>> {
    arrays::from_vec(py, v.to_vec(), &[3])
}

fn one_xyz(
    sample: &Spectrum,
    observer: &Observer,
    illuminant: Option<&Spectrum>,
    method: SdMethod,
    norm: Normalisation,
) -> tristimulus::Result<tristimulus::xyz::Xyz> {
    match method {
        SdMethod::Integration => {
            lib_colorimetry::sd_to_xyz(sample, observer, illuminant, Method::Integration, norm)
        }
        SdMethod::Astm(o) if o == Options::default() => {
            lib_colorimetry::sd_to_xyz(sample, observer, illuminant, Method::AstmE308, norm)
        }
        SdMethod::Astm(o) => astm_e308::sd_to_xyz_astm_e308(sample, observer, illuminant, norm, o),
        SdMethod::GaussLegendre(n) => {
            gauss_legendre::sd_to_xyz_gauss_legendre(sample, observer, illuminant, n, norm)
        }
    }
}

/// Is `obj` an array of spectra (colour's ndarray form), not a spectrum object or pair?
fn is_plain_array(obj: &Bound<'_, PyAny>) -> bool {
    !(obj.is_instance_of::<PyTuple>()
        || obj.is_instance_of::<PyString>()
        || obj.cast::<PySpectrum>().is_ok()
        || obj.cast::<PyMultiSpectrum>().is_ok()
        || obj.hasattr("wavelengths").unwrap_or(false))
}

fn is_multi(obj: &Bound<'_, PyAny>) -> bool {
    if obj.cast::<PyMultiSpectrum>().is_ok() {
        return true;
    }
    obj.getattr("values")
        .and_then(|v| v.getattr("ndim"))
        .and_then(|n| n.extract::<usize>())
        .is_ok_and(|n| n == 2)
}

/// Converts a spectral distribution to CIE XYZ tristimulus values.
///
/// Same signature, defaults and scales as ``colour.sd_to_XYZ``: ``sd`` a
/// ``Spectrum``, colour's ``SpectralDistribution`` (its interpolator and
/// extrapolator honoured when it is aligned to the observer), a
/// ``(wavelengths, values)`` pair or a dataset name; ``cmfs`` the observer
/// (colour's ``MultiSpectralDistributions``, a ``MultiSpectrum`` or a name:
/// ``"CIE 1931 2 Degree Standard Observer"``, ``"cie1964-10"``), default
/// CIE 1931 2° on 360–780 nm as colour-science reshapes it; ``illuminant``
/// a spectrum (default E, equal energy); ``k`` None for Y = 100 of the
/// perfect diffuser under the illuminant, else ``XYZ = k Σ R S x̄ Δλ``
/// (k = 683 for absolute photometric values of a light source). Returns
/// ``(3,)`` float64; a multi-spectral ``sd`` gives ``(n, 3)`` by
/// integration, as colour-science.
///
/// ``method``: ``"ASTM E308"`` (default; keywords ``use_practice_range``,
/// ``mi_5nm_omission_method``, ``mi_20nm_interpolation_method``),
/// ``"Integration"`` (keyword ``shape``), or ``"Gauss-Legendre"`` — ours,
/// not colour-science's: R·S·x̄ evaluated through each factor's own
/// interpolator at ``n`` Gauss–Legendre nodes over the observer's range
/// (keyword ``n``, default 256, 1 to 4096).
///
/// Raises ValueError for negative values in the spectrum or illuminant as
/// given (colour-science computes with them), no overlap with the
/// observer, ASTM E308 on data not at 1, 5, 10 or 20 nm, an illuminant
/// without luminance, an unknown method or keyword.
///
/// References: CIE 015:2018 §7; ASTM E308-22 and E2022-16; Golub & Welsch
/// (1969) for the quadrature.
#[pyfunction]
#[pyo3(signature = (sd, cmfs=None, illuminant=None, k=None, method="ASTM E308", **kwargs))]
pub fn sd_to_XYZ<'py>(
    py: Python<'py>,
    sd: &Bound<'py, PyAny>,
    cmfs: Option<&Bound<'py, PyAny>>,
    illuminant: Option<&Bound<'py, PyAny>>,
    k: Option<f64>,
    method: &str,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    const F: &str = "sd_to_XYZ";
    if is_multi(sd) || is_plain_array(sd) {
        // colour-science enforces integration for multi-spectral input.
        let (_, shape) = method_arg(
            "Integration",
            kwargs.filter(|k| k.get_item("shape").ok().flatten().is_some()),
            F,
        )?;
        return msds_xyz(py, sd, cmfs, illuminant, k, SdMethod::Integration, shape, F);
    }
    let (m, shape) = method_arg(method, kwargs, F)?;
    let sample = spectrum_arg(sd, "sd", F)?;
    let mut observer = cmfs_arg(cmfs, F)?;
    if let Some(s) = shape {
        observer = observer_on(observer, s, F)?;
    }
    let il = illuminant_arg(illuminant, F)?;
    let (norm, scale) = normalisation(k, F)?;
    let xyz = py
        .detach(|| one_xyz(&sample, &observer, il.as_ref(), m, norm))
        .or_value_error(F)?;
    xyz_array(py, [xyz.x * scale, xyz.y * scale, xyz.z * scale])
}

#[allow(clippy::too_many_arguments)]
fn msds_xyz<'py>(
    py: Python<'py>,
    msds: &Bound<'py, PyAny>,
    cmfs: Option<&Bound<'py, PyAny>>,
    illuminant: Option<&Bound<'py, PyAny>>,
    k: Option<f64>,
    method: SdMethod,
    shape: Option<SpectralShape>,
    function: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let observer = cmfs_arg(cmfs, function)?;
    let il = illuminant_arg(illuminant, function)?;
    let (norm, scale) = normalisation(k, function)?;
    if is_plain_array(msds) {
        // colour-science's ndarray form: (..., n_wavelengths) on `shape`.
        let Some(shape) = shape else {
            return Err(invalid(
                function,
                "a spectral shape must be passed with an array of spectra (shape=SpectralShape(...))",
            ));
        };
        if method != SdMethod::Integration {
            return Err(invalid(
                function,
                "ASTM E308 does not take an array of spectra (as colour-science); pass method=\"Integration\"",
            ));
        }
        let values = arrays::scalars(msds, "msds")?;
        let n = shape.len();
        let (lead, last) = match values.lead.split_last() {
            Some((last, lead)) => (lead.to_vec(), *last),
            None => (vec![], 0),
        };
        if last != n {
            return Err(invalid(
                function,
                format!("msds: {last} values per spectrum for the {n} wavelengths of the shape"),
            ));
        }
        let observer = observer_on(observer, shape, function)?;
        let weights = Weights::new(&observer, il.as_ref(), norm).or_value_error(function)?;
        let data = values.as_slice();
        return arrays::new_array(py, &lead, Some(3), |out| {
            let rows: Vec<&[f64]> = if n == 0 {
                vec![]
            } else {
                data.chunks_exact(n).collect()
            };
            let xyz = integration::rows_to_xyz(&weights, &rows).or_value_error(function)?;
            for (o, c) in arrays::as_triples_mut(out).iter_mut().zip(xyz) {
                *o = [c.x * scale, c.y * scale, c.z * scale];
            }
            Ok(())
        });
    }
    let m = multi_arg(msds, "msds", function)?;
    let observer = match shape {
        Some(s) => observer_on(observer, s, function)?,
        None => observer,
    };
    let cols = m.n_columns();
    arrays::new_array(py, &[cols], Some(3), |out| {
        let xyz = match method {
            SdMethod::Integration => {
                integration::msds_to_xyz_integration(&m, &observer, il.as_ref(), norm)
            }
            _ => m
                .to_spectra()
                .iter()
                .map(|s| one_xyz(s, &observer, il.as_ref(), method, norm))
                .collect(),
        }
        .or_value_error(function)?;
        for (o, c) in arrays::as_triples_mut(out).iter_mut().zip(xyz) {
            *o = [c.x * scale, c.y * scale, c.z * scale];
        }
        Ok(())
    })
}

/// Converts multi-spectral distributions to CIE XYZ tristimulus values.
///
/// Same signature, defaults and scales as ``colour.msds_to_XYZ``: ``msds``
/// colour's ``MultiSpectralDistributions`` (or a ``MultiSpectrum``, a
/// ``(wavelengths, values)`` pair, a dataset name) → ``(n, 3)``; or
/// colour's ndarray form, an array ``(..., n_wavelengths)`` with the keyword
/// ``shape`` (a ``SpectralShape`` or ``(start, end, interval)``) and
/// ``method="Integration"`` → ``(..., 3)``. The observer is reshaped to
/// ``shape`` as colour-science does; the weights k·S·x̄·Δλ are computed
/// once and every spectrum costs three dot products (both cores for large
/// batches, the GIL released), reading float64 input in place.
///
/// ``method``: ``"ASTM E308"`` (default; MultiSpectralDistributions only,
/// as colour-science), ``"Integration"``, or ``"Gauss-Legendre"`` (ours;
/// see ``sd_to_XYZ``). Raises ValueError for NaN or negative values (naming
/// the row), a row length that is not the shape's, a missing ``shape``
/// with an array.
///
/// References: CIE 015:2018 §7; ASTM E308-22.
#[pyfunction]
#[pyo3(signature = (msds, cmfs=None, illuminant=None, k=None, method="ASTM E308", **kwargs))]
pub fn msds_to_XYZ<'py>(
    py: Python<'py>,
    msds: &Bound<'py, PyAny>,
    cmfs: Option<&Bound<'py, PyAny>>,
    illuminant: Option<&Bound<'py, PyAny>>,
    k: Option<f64>,
    method: &str,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    const F: &str = "msds_to_XYZ";
    // `shape` is the ndarray form's; the method's own keywords otherwise.
    let shape = match kwargs.and_then(|k| k.get_item("shape").ok().flatten()) {
        Some(s) if !s.is_none() => Some(shape_arg(&s, F)?),
        _ => None,
    };
    let rest = match kwargs {
        Some(k) => {
            let d = k.copy()?;
            if d.contains("shape")? {
                d.del_item("shape")?;
            }
            Some(d)
        }
        None => None,
    };
    let (m, _) = method_arg(method, rest.as_ref(), F)?;
    msds_xyz(py, msds, cmfs, illuminant, k, m, shape, F)
}

/// The CIE XYZ of monochromatic light of unit power at ``wavelength`` (nm).
///
/// colour-science's ``wavelength_to_XYZ(wavelength, cmfs=None)``: the
/// colour-matching functions interpolated (Sprague, as CIE 167) at any
/// shape of wavelengths → ``(..., 3)``; ``cmfs`` default CIE 1931 2° on
/// 360–780 nm. Raises ValueError outside the functions' range.
///
/// Reference: CIE 015:2018 §7.
#[pyfunction]
#[pyo3(signature = (wavelength, cmfs=None))]
pub fn wavelength_to_XYZ<'py>(
    py: Python<'py>,
    wavelength: &Bound<'py, PyAny>,
    cmfs: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    const F: &str = "wavelength_to_XYZ";
    let observer = cmfs_arg(cmfs, F)?;
    let w = arrays::scalars(wavelength, "wavelength")?;
    arrays::map_n(py, F, &[(&w, "wavelength")], Some(3), |a, o| {
        let c = observer.wavelength_to_xyz(a[0][0])?;
        o.copy_from_slice(&[c.x, c.y, c.z]);
        Ok(())
    })
}

fn constants(c1: f64, c2: f64, n: f64) -> PlanckConstants {
    PlanckConstants { c1, c2, n }
}

/// Planck's law: the spectral radiance of a blackbody, W·sr⁻¹·m⁻³.
///
/// colour-science's ``planck_law(wavelength, temperature, c1, c2, n)``:
/// ``wavelength`` in metres, ``temperature`` in kelvin, every wavelength
/// against every temperature (shape ``(len(wavelength), len(temperature))``
/// squeezed; a float for two scalars); ``c1 = 3.741771e-16`` W·m²,
/// ``c2 = 1.4388e-2`` m·K, ``n = 1`` (CIE 015:2018's constants, colour's).
/// Raises ValueError for a wavelength or temperature that is not positive
/// and finite (colour-science raises for λ ≤ 0).
///
/// Reference: CIE 015:2018 §Annex E; Planck (1901).
#[pyfunction]
#[pyo3(signature = (wavelength, temperature, c1=3.741771e-16, c2=1.4388e-2, n=1.0))]
pub fn planck_law<'py>(
    py: Python<'py>,
    wavelength: &Bound<'py, PyAny>,
    temperature: &Bound<'py, PyAny>,
    c1: f64,
    c2: f64,
    n: f64,
) -> PyResult<Bound<'py, PyAny>> {
    const F: &str = "planck_law";
    let l = arrays::scalars(wavelength, "wavelength")?;
    let t = arrays::scalars(temperature, "temperature")?;
    let c = constants(c1, c2, n);
    let (nl, nt) = (l.count(), t.count());
    let (ls, ts) = (l.as_slice(), t.as_slice());
    let mut out = Vec::with_capacity(nl * nt);
    for &lv in ls {
        for &tv in ts {
            out.push(blackbody::planck_law(lv, tv, &c).or_value_error(F)?);
        }
    }
    let shape: Vec<usize> = [nl, nt].into_iter().filter(|&d| d != 1).collect();
    spectra::shaped(py, out, &shape)
}

/// The spectral radiance of a blackbody on ``shape``, W·sr⁻¹·m⁻²·nm⁻¹.
///
/// colour-science's ``sd_blackbody(temperature, shape=SpectralShape(360,
/// 780, 1), c1, c2, n)``: ``planck_law(λ·1e-9, T)·1e-9`` at each wavelength
/// of ``shape``; returns a ``Spectrum``. Raises ValueError for a temperature
/// that is not positive and finite.
///
/// Reference: CIE 015:2018; Planck (1901).
#[pyfunction]
#[pyo3(signature = (temperature, shape=None, c1=3.741771e-16, c2=1.4388e-2, n=1.0))]
pub fn sd_blackbody(
    temperature: f64,
    shape: Option<&Bound<'_, PyAny>>,
    c1: f64,
    c2: f64,
    n: f64,
) -> PyResult<PySpectrum> {
    const F: &str = "sd_blackbody";
    let shape = match shape {
        Some(s) if !s.is_none() => shape_arg(s, F)?,
        _ => SpectralShape::ASTM_E308_PRACTICE,
    };
    let c = constants(c1, c2, n);
    let inner = if c == PlanckConstants::CIE_015 {
        Spectrum::blackbody(temperature, shape)
    } else {
        blackbody::blackbody(temperature, shape, &c)
    }
    .or_value_error(F)?;
    Ok(PySpectrum { inner })
}

/// The CIE daylight (D series) illuminant of chromaticity ``xy``.
///
/// colour-science's ``sd_CIE_illuminant_D_series(xy, M1_M2_rounding=True,
/// shape=None)``: S0 + M1 S1 + M2 S2 with M1, M2 rounded to three decimals
/// (as CIE 015) unless ``M1_M2_rounding`` is False, on the basis
/// functions' 300–830 nm at 10 nm or, with ``shape``, the basis aligned
/// there first; returns a ``Spectrum`` (linear interpolator). Raises
/// ValueError outside the daylight locus's 4000–25000 K, for a non-finite
/// xy, or where the combination is negative (colour-science returns it).
///
/// Reference: CIE 015:2018 §4.1.2, Table 6.
#[pyfunction]
#[pyo3(signature = (xy, M1_M2_rounding=true, shape=None))]
#[allow(non_snake_case)]
pub fn sd_CIE_illuminant_D_series(
    xy: &Bound<'_, PyAny>,
    M1_M2_rounding: bool,
    shape: Option<&Bound<'_, PyAny>>,
) -> PyResult<PySpectrum> {
    const F: &str = "sd_CIE_illuminant_D_series";
    let v = arrays::vectors(xy, 2, "xy")?;
    let [x, y] = <[f64; 2]>::try_from(
        v.single()
            .ok_or_else(|| invalid(F, "xy: expected one chromaticity (2,)"))?,
    )
    .map_err(|_| invalid(F, "xy: expected one chromaticity (2,)"))?;
    let shape = match shape {
        Some(s) if !s.is_none() => Some(shape_arg(s, F)?),
        _ => None,
    };
    let inner = if M1_M2_rounding && shape.is_none() {
        Spectrum::cie_daylight(Xy::new(x, y))
    } else {
        daylight::d_series_from_xy(Xy::new(x, y), M1_M2_rounding, shape)
    }
    .or_value_error(F)?;
    Ok(PySpectrum { inner })
}

/// A luminous efficiency function argument: None (CIE 1924 photopic), a
/// name, or colour's ``SDS_LEFS_PHOTOPIC[...]`` / ``SDS_LEFS_SCOTOPIC[...]``
/// tables (recognised by name or by their values).
fn lef_arg(lef: Option<&Bound<'_, PyAny>>, function: &str) -> PyResult<Vision> {
    let Some(lef) = lef.filter(|l| !l.is_none()) else {
        return Ok(Vision::Photopic);
    };
    let by_name = |name: &str| -> Option<Vision> {
        match datasets::find(name).ok()?.name() {
            "cie1924-photopic" => Some(Vision::Photopic),
            "cie1951-scotopic" => Some(Vision::Scotopic),
            _ => None,
        }
    };
    if let Ok(s) = lef.cast::<PyString>() {
        let name = s.to_cow()?;
        return by_name(&name).ok_or_else(|| {
            invalid(
                function,
                format!(
                    "lef {name:?}: expected the CIE 1924 photopic or the CIE 1951 scotopic function"
                ),
            )
        });
    }
    if let Some(v) = lef
        .getattr("name")
        .ok()
        .and_then(|n| n.extract::<String>().ok())
        .and_then(|n| by_name(&n))
    {
        return Ok(v);
    }
    let given = spectrum_arg(lef, "lef", function)?;
    for v in [Vision::Photopic, Vision::Scotopic] {
        let table = v.efficiency_function();
        if table.wavelengths() == given.wavelengths() && table.values() == given.values() {
            return Ok(v);
        }
    }
    Err(invalid(
        function,
        "lef: only the CIE 1924 photopic and CIE 1951 scotopic luminous efficiency functions are supported",
    ))
}

/// The luminous flux of a spectral power distribution, lm.
///
/// colour-science's ``luminous_flux(sd, lef=CIE 1924 photopic, K_m=683)``:
/// ``K_m ∫ V(λ) Φ(λ) dλ`` by the trapezoidal rule over the spectrum's own
/// wavelengths, V evaluated there (zero beyond its table). ``lef`` may be
/// colour's CIE 1951 scotopic table (with ``K_m=1700``). Raises ValueError
/// for negative values, a non-finite ``K_m``, another ``lef``.
///
/// Reference: CIE 015:2018 §6; CIE S 010/E:2004.
#[pyfunction]
#[pyo3(signature = (sd, lef=None, K_m=683.0))]
#[allow(non_snake_case)]
pub fn luminous_flux(
    sd: &Bound<'_, PyAny>,
    lef: Option<&Bound<'_, PyAny>>,
    K_m: f64,
) -> PyResult<f64> {
    const F: &str = "luminous_flux";
    let s = spectrum_arg(sd, "sd", F)?;
    photometry::luminous_flux(&s, lef_arg(lef, F)?, K_m).or_value_error(F)
}

/// The luminous efficiency of a spectral power distribution, 0–1.
///
/// colour-science's ``luminous_efficiency(sd, lef=CIE 1924 photopic)``:
/// ``∫ V Φ dλ / ∫ Φ dλ`` (trapezoids). Raises ValueError when ∫ Φ dλ = 0.
///
/// Reference: CIE 015:2018 §6.
#[pyfunction]
#[pyo3(signature = (sd, lef=None))]
pub fn luminous_efficiency(sd: &Bound<'_, PyAny>, lef: Option<&Bound<'_, PyAny>>) -> PyResult<f64> {
    const F: &str = "luminous_efficiency";
    let s = spectrum_arg(sd, "sd", F)?;
    photometry::luminous_efficiency(&s, lef_arg(lef, F)?).or_value_error(F)
}

/// The luminous efficacy of radiation, lm/W.
///
/// colour-science's ``luminous_efficacy(sd, lef=CIE 1924 photopic)``: 683
/// lm/W × the luminous efficiency, for the scotopic function too (as
/// colour-science, which does not switch to 1700).
///
/// Reference: CIE 015:2018 §6.
#[pyfunction]
#[pyo3(signature = (sd, lef=None))]
pub fn luminous_efficacy(sd: &Bound<'_, PyAny>, lef: Option<&Bound<'_, PyAny>>) -> PyResult<f64> {
    const F: &str = "luminous_efficacy";
    let s = spectrum_arg(sd, "sd", F)?;
    photometry::luminous_efficacy(&s, lef_arg(lef, F)?).or_value_error(F)
}

/// The CIE 1931 XYZ colour-matching functions from the Wright & Guild RGB data.
///
/// colour-science's ``RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs(wavelength)``
/// (in ``colour.colorimetry``): the 1931 RGB functions at ``wavelength`` (nm,
/// any shape) transformed as CIE 015 Annex prescribes → ``(..., 3)``.
/// Raises ValueError outside 380–780 nm.
///
/// Reference: CIE 015:2018; Broadbent (2009) recomputation of Wright & Guild.
#[pyfunction]
pub fn RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs<'py>(
    py: Python<'py>,
    wavelength: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    const F: &str = "RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs";
    let w = arrays::scalars(wavelength, "wavelength")?;
    arrays::map_n(py, F, &[(&w, "wavelength")], Some(3), |a, o| {
        let c = cie_rgb::rgb_cmfs_to_xyz_cmfs(a[0][0])?;
        o.copy_from_slice(&[c.x, c.y, c.z]);
        Ok(())
    })
}

// ---------------------------------------------------------------------------
// tristimulus.spectrum: what colour-science lacks.

fn dataset_dict<'py>(
    py: Python<'py>,
    d: &datasets::Dataset,
    full: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("name", d.name())?;
    out.set_item("aliases", d.aliases().to_vec())?;
    out.set_item("kind", d.kind().name())?;
    out.set_item("title", d.title())?;
    if full {
        out.set_item("publication", d.publication())?;
        out.set_item("source", d.source())?;
        out.set_item("labels", d.columns().to_vec())?;
        out.set_item("interpolator", d.interpolator().name())?;
        let w = d.wavelengths();
        out.set_item("wavelengths", arrays::from_vec(py, w.to_vec(), &[w.len()])?)?;
        let cols = d.columns().len();
        let mut values = Vec::with_capacity(w.len() * cols);
        let columns: Vec<&[f64]> = (0..cols).filter_map(|j| d.values(j)).collect();
        for i in 0..w.len() {
            for c in &columns {
                values.push(c.get(i).copied().unwrap_or(f64::NAN));
            }
        }
        out.set_item("values", arrays::from_vec(py, values, &[w.len(), cols])?)?;
    }
    Ok(out)
}

/// A built-in dataset by name (the library's ``"cie1931-2"``, ``"D65"``,
/// ``"colorchecker-ohta/dark skin"`` or colour-science's keys).
///
/// Returns a dict: ``name``, ``aliases``, ``kind``, ``title``,
/// ``publication``, ``source``, ``labels``, ``interpolator`` (the one
/// colour-science gives it), ``wavelengths`` ``(n,)`` and ``values``
/// ``(n, len(labels))``, the same binary64 numbers as colour-science's
/// tables. Raises ValueError for an unknown name (suggesting near ones).
#[pyfunction]
fn dataset<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyDict>> {
    dataset_dict(py, datasets::find(name).or_value_error("dataset")?, true)
}

/// Every built-in dataset: a list of dicts with ``name``, ``aliases``,
/// ``kind`` and ``title``.
#[pyfunction]
#[pyo3(name = "datasets")]
fn datasets_list<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
    let items = datasets::all()
        .iter()
        .map(|d| dataset_dict(py, d, false))
        .collect::<PyResult<Vec<_>>>()?;
    PyList::new(py, items)
}

/// Reads a CSV file of spectra: wavelength (nm) then one column per
/// spectrum, an optional header of labels, ``#`` comments. Returns a
/// ``MultiSpectrum``. Raises ValueError naming the file and line of a
/// malformed number, unsorted wavelengths or an unreadable file.
#[pyfunction]
fn read_csv(path: std::path::PathBuf) -> PyResult<PyMultiSpectrum> {
    Ok(PyMultiSpectrum {
        inner: io::read_csv(path).or_value_error("read_csv")?,
    })
}

/// Parses CSV text of spectra as ``read_csv`` reads a file; ``source_name``
/// names it in error messages.
#[pyfunction]
#[pyo3(signature = (text, source_name="<string>"))]
fn parse_csv(text: &str, source_name: &str) -> PyResult<PyMultiSpectrum> {
    Ok(PyMultiSpectrum {
        inner: io::parse_csv(text, source_name).or_value_error("parse_csv")?,
    })
}

/// The ``n``-point Gauss–Legendre rule on [−1, 1]: ``(nodes, weights)``,
/// two ``(n,)`` arrays, nodes ascending. Nodes by Newton's method on the
/// Legendre recurrence (Press et al., Numerical Recipes 3rd ed. §4.6);
/// exact for polynomials of degree 2n − 1. Raises ValueError unless
/// 1 ≤ n ≤ 4096.
#[pyfunction]
#[pyo3(name = "gauss_legendre")]
fn gauss_legendre_rule<'py>(
    py: Python<'py>,
    n: i64,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let max = gauss_legendre::MAX_NODES as i64;
    if !(1..=max).contains(&n) {
        return Err(invalid(
            "gauss_legendre",
            format!("n = {n}: expected a whole number of nodes, 1 to {max}"),
        ));
    }
    let n = n as usize;
    let rule = py.detach(|| tristimulus::quadrature::gauss_legendre(n));
    let (x, w): (Vec<f64>, Vec<f64>) = rule.into_iter().unzip();
    Ok((
        arrays::from_vec(py, x, &[n])?,
        arrays::from_vec(py, w, &[n])?,
    ))
}

/// x̄, ȳ, z̄ of Wyman, Sloan & Shirley's (2013) multi-lobe fit to the CIE
/// 1931 2° functions at ``wavelength`` (nm, any shape) → ``(..., 3)``.
///
/// Reference: Wyman, Sloan & Shirley, JCGT 2(2), 2013, Eq. 2.
#[pyfunction]
fn wyman2013_cmfs<'py>(
    py: Python<'py>,
    wavelength: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let w = arrays::scalars(wavelength, "wavelength")?;
    arrays::map_n(
        py,
        "wyman2013_cmfs",
        &[(&w, "wavelength")],
        Some(3),
        |a, o| {
            let c = wyman2013::cmfs_1931(a[0][0]);
            o.copy_from_slice(&[c.x, c.y, c.z]);
            Ok(())
        },
    )
}

/// The Wyman 2013 fit tabulated on ``shape`` as an observer: a
/// ``MultiSpectrum`` of x̄, ȳ, z̄ that ``sd_to_XYZ(sd, cmfs=...)`` takes.
#[pyfunction]
fn wyman2013_observer(shape: &Bound<'_, PyAny>) -> PyResult<PyMultiSpectrum> {
    const F: &str = "wyman2013_observer";
    let o = wyman2013::observer(shape_arg(shape, F)?).or_value_error(F)?;
    Ok(PyMultiSpectrum {
        inner: o.cmfs().clone(),
    })
}

fn matrix<'py>(
    py: Python<'py>,
    m: impl std::ops::Index<(usize, usize), Output = f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut v = Vec::with_capacity(9);
    for i in 0..3 {
        for j in 0..3 {
            v.push(m[(i, j)]);
        }
    }
    arrays::from_vec(py, v, &[3, 3])
}

/// The chromaticities, in ``cmfs`` (an observer name or CMFs), of the CIE
/// 1931 RGB primaries 700, 546.1 and 435.8 nm → ``(3, 2)``.
#[pyfunction]
fn cie_rgb_primaries<'py>(
    py: Python<'py>,
    cmfs: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    const F: &str = "cie_rgb_primaries";
    let p = cie_rgb::cie_rgb_primaries(&observer_arg(cmfs, F)?).or_value_error(F)?;
    arrays::from_vec(py, p.iter().flat_map(|c| [c.x, c.y]).collect(), &[3, 2])
}

/// The normalised primary matrix (XYZ from RGB, white E) of the CIE RGB
/// primaries in ``cmfs`` → ``(3, 3)`` (SMPTE RP 177's construction).
#[pyfunction]
fn xyz_from_cie_rgb_primaries<'py>(
    py: Python<'py>,
    cmfs: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    const F: &str = "xyz_from_cie_rgb_primaries";
    let p = cie_rgb::cie_rgb_primaries(&observer_arg(cmfs, F)?).or_value_error(F)?;
    let m = tristimulus::models::rgb::xyz_from_rgb_primaries(p, Xy::new(1.0 / 3.0, 1.0 / 3.0))
        .or_value_error(F)?;
    matrix(py, m)
}

/// CIE 015's 1931 matrix from CIE RGB to XYZ → ``(3, 3)``.
#[pyfunction]
fn xyz_from_cie_rgb_1931(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    matrix(py, cie_rgb::xyz_from_cie_rgb_1931())
}

/// The inverse of ``xyz_from_cie_rgb_1931`` → ``(3, 3)``.
#[pyfunction]
fn cie_rgb_from_xyz_1931(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    matrix(py, cie_rgb::cie_rgb_from_xyz_1931())
}

/// CIE RGB of a spectrum with RGB colour-matching functions
/// (``"wright-guild1931-2"``, ``"stiles-burch1955-2"``,
/// ``"stiles-burch1959-10"`` or colour's keys), by integration as for XYZ,
/// G = 1 for the perfect diffuser under ``illuminant`` (default E) → ``(3,)``.
/// (The library's scale, 0–1, not colour's 100.)
#[pyfunction]
#[pyo3(signature = (sd, cmfs="wright-guild1931-2", illuminant=None))]
fn sd_to_cie_rgb<'py>(
    py: Python<'py>,
    sd: &Bound<'py, PyAny>,
    cmfs: &str,
    illuminant: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    const F: &str = "sd_to_cie_rgb";
    let s = spectrum_arg(sd, "sd", F)?;
    let il = illuminant_arg(illuminant, F)?;
    let rgb = cie_rgb::sd_to_cie_rgb(&s, cmfs, il.as_ref()).or_value_error(F)?;
    xyz_array(py, rgb)
}

/// The spectral locus of ``cmfs`` (observer name or CMFs): ``(n, 4)`` rows
/// of wavelength (nm), X, Y, Z of unit-power monochromatic light at each
/// tabulated wavelength.
#[pyfunction]
fn spectral_locus<'py>(py: Python<'py>, cmfs: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let o = observer_arg(cmfs, "spectral_locus")?;
    let l = o.spectral_locus();
    let n = l.len();
    arrays::from_vec(
        py,
        l.into_iter()
            .flat_map(|(w, c)| [w, c.x, c.y, c.z])
            .collect(),
        &[n, 4],
    )
}

/// Blackbody spectral radiance per nm, W·sr⁻¹·m⁻²·nm⁻¹, at
/// ``wavelength`` (nm, any shape) and ``temperature`` (K, broadcast), CIE
/// 015 constants in vacuum. Raises ValueError for λ or T not positive.
#[pyfunction]
fn spectral_radiance<'py>(
    py: Python<'py>,
    wavelength: &Bound<'py, PyAny>,
    temperature: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let w = arrays::scalars(wavelength, "wavelength")?;
    let t = arrays::scalars(temperature, "temperature")?;
    arrays::map_n(
        py,
        "spectral_radiance",
        &[(&w, "wavelength"), (&t, "temperature")],
        None,
        |a, o| {
            o[0] = blackbody::spectral_radiance(a[0][0], a[1][0])?;
            Ok(())
        },
    )
}

/// The wavelength of a blackbody's peak radiance per unit wavelength, nm
/// (Wien's displacement law ``c2 / (x n T)``, x = 4.965114…), for
/// ``temperature`` of any shape. Raises ValueError for T not positive.
#[pyfunction]
#[pyo3(signature = (temperature, c2=1.4388e-2, n=1.0))]
fn wien_peak_nm<'py>(
    py: Python<'py>,
    temperature: &Bound<'py, PyAny>,
    c2: f64,
    n: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let t = arrays::scalars(temperature, "temperature")?;
    let c = constants(PlanckConstants::CIE_015.c1, c2, n);
    arrays::map_n(py, "wien_peak_nm", &[(&t, "temperature")], None, |a, o| {
        o[0] = blackbody::wien_peak_nm(a[0][0], &c)?;
        Ok(())
    })
}

fn blackbody_of(
    temperature: f64,
    normalised: bool,
    c1: f64,
    c2: f64,
    n: f64,
    function: &str,
) -> PyResult<Blackbody> {
    let b = Blackbody::new(temperature, constants(c1, c2, n)).or_value_error(function)?;
    Ok(if normalised { b.normalised() } else { b })
}

/// The renderer's blackbody emitter at ``wavelength`` (nm, any shape):
/// absolute radiance per nm, or with ``normalised`` divided by its value
/// at Wien's peak (so its maximum is 1). 0 at non-positive wavelengths.
#[pyfunction]
#[pyo3(signature = (temperature, wavelength, normalised=false, c1=3.741771e-16, c2=1.4388e-2, n=1.0))]
fn blackbody_evaluate<'py>(
    py: Python<'py>,
    temperature: f64,
    wavelength: &Bound<'py, PyAny>,
    normalised: bool,
    c1: f64,
    c2: f64,
    n: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let b = blackbody_of(temperature, normalised, c1, c2, n, "blackbody_evaluate")?;
    let w = arrays::scalars(wavelength, "wavelength")?;
    arrays::map_n(
        py,
        "blackbody_evaluate",
        &[(&w, "wavelength")],
        None,
        |a, o| {
            o[0] = b.evaluate(a[0][0]);
            Ok(())
        },
    )
}

/// The renderer's blackbody emitter's maximum over wavelength (its value at
/// Wien's peak; 1 when ``normalised``).
#[pyfunction]
#[pyo3(signature = (temperature, normalised=false, c1=3.741771e-16, c2=1.4388e-2, n=1.0))]
fn blackbody_max_value(
    temperature: f64,
    normalised: bool,
    c1: f64,
    c2: f64,
    n: f64,
) -> PyResult<f64> {
    Ok(blackbody_of(temperature, normalised, c1, c2, n, "blackbody_max_value")?.max_value())
}

/// The renderer's densely sampled table of ``sd``: the spectrum sampled on
/// ``shape`` (its own interpolator and extrapolator), then looked up by
/// linear interpolation at ``wavelength`` (nm, any shape; the table's end
/// values extended by the spectrum's extrapolator beyond it).
#[pyfunction]
fn densely_sampled<'py>(
    py: Python<'py>,
    sd: &Bound<'py, PyAny>,
    shape: &Bound<'py, PyAny>,
    wavelength: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    const F: &str = "densely_sampled";
    let s = spectrum_arg(sd, "sd", F)?;
    let table = DenselySampled::new(&s, shape_arg(shape, F)?).or_value_error(F)?;
    let w = arrays::scalars(wavelength, "wavelength")?;
    arrays::map_n(py, F, &[(&w, "wavelength")], None, |a, o| {
        o[0] = table.evaluate(a[0][0]);
        Ok(())
    })
}

/// The CIE daylight locus: the chromaticity of the D-series illuminant of
/// correlated colour temperature ``CCT`` (K, any shape) → ``(..., 2)``
/// (colour-science's ``CCT_to_xy_CIE_D``). Raises ValueError outside
/// 4000–25000 K, where CIE 015 defines it (colour-science only warns).
///
/// Reference: CIE 015:2018 §4.1.2, Eq. 4.7–4.8.
#[pyfunction]
#[allow(non_snake_case)]
fn daylight_xy_from_cct<'py>(
    py: Python<'py>,
    CCT: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let t = arrays::scalars(CCT, "CCT")?;
    arrays::map_n(
        py,
        "daylight_xy_from_cct",
        &[(&t, "CCT")],
        Some(2),
        |a, o| {
            let xy = daylight::daylight_xy_from_cct(a[0][0])?;
            o.copy_from_slice(&[xy.x, xy.y]);
            Ok(())
        },
    )
}

/// The CIE D-series illuminant of correlated colour temperature ``CCT`` (K)
/// → ``Spectrum``; with ``nominal`` the CCT is a nominal one (D65's 6500 K),
/// multiplied by 1.4388/1.4380 first as CIE 015 does. ``M1_M2_rounding``
/// and ``shape`` as ``sd_CIE_illuminant_D_series``.
#[pyfunction]
#[pyo3(signature = (CCT, M1_M2_rounding=true, shape=None, nominal=false))]
#[allow(non_snake_case)]
fn d_series_from_cct(
    CCT: f64,
    M1_M2_rounding: bool,
    shape: Option<&Bound<'_, PyAny>>,
    nominal: bool,
) -> PyResult<PySpectrum> {
    const F: &str = "d_series_from_cct";
    let shape = match shape {
        Some(s) if !s.is_none() => Some(shape_arg(s, F)?),
        _ => None,
    };
    let inner = if nominal {
        daylight::d_series_from_nominal_cct(CCT, M1_M2_rounding, shape)
    } else {
        daylight::d_series_from_cct(CCT, M1_M2_rounding, shape)
    }
    .or_value_error(F)?;
    Ok(PySpectrum { inner })
}

/// True when every difference between neighbouring ``wavelengths`` is
/// bit-for-bit the same (colour-science's ``colour.utilities.is_uniform``).
#[pyfunction]
fn is_uniform(wavelengths: &Bound<'_, PyAny>) -> PyResult<bool> {
    Ok(tristimulus::spectrum::is_uniform(
        arrays::scalars(wavelengths, "wavelengths")?.as_slice(),
    ))
}

/// The interpolator CIE 167's rule picks for ``wavelengths``:
/// ``"sprague"`` for 6 or more regular samples, ``"cubic"`` for 4 or more,
/// else ``"linear"``.
#[pyfunction]
fn cie167_interpolator(wavelengths: &Bound<'_, PyAny>) -> PyResult<&'static str> {
    Ok(Interpolator::Cie167
        .resolve(arrays::scalars(wavelengths, "wavelengths")?.as_slice())
        .name())
}

/// How a density was built, so that it pickles: the arguments of its
/// constructor, and for tabulated ones the function's values in the order
/// the library asked for them.
#[derive(Clone)]
enum Recipe {
    Uniform(f64, f64),
    Visible,
    Tabulated(f64, f64, usize, Vec<f64>),
}

/// A probability density over wavelength (nm⁻¹) with sampling by its
/// inverse CDF: the renderer's wavelength sampling (Wilkie et al. 2014's
/// hero wavelengths are drawn from it).
///
/// ``WavelengthDensity.uniform(lo, hi)``; ``WavelengthDensity.visible()``
/// (pbrt-v4's ``0.0039398042 / cosh²(0.0072 (λ − 538))`` on 360–830 nm);
/// ``WavelengthDensity.tabulated(lo, hi, cells, f)`` ∝ ``f`` (a callable of
/// one wavelength, or a spectrum) piecewise constant on ``cells`` cells.
/// ``pdf``, ``cdf`` and ``sample`` take arrays of any shape.
///
/// Reference: Pharr, Jakob & Humphreys, Physically Based Rendering 4th ed.
/// §4.6.5; Wilkie et al. (2014), doi:10.1111/cgf.12419.
#[pyclass(
    name = "WavelengthDensity",
    module = "tristimulus._tristimulus.spectrum",
    frozen
)]
pub struct PyWavelengthDensity {
    inner: WavelengthDensity,
    recipe: Recipe,
}

fn tabulate(
    lo: f64,
    hi: f64,
    cells: usize,
    f: impl Fn(f64) -> PyResult<f64>,
    function: &str,
) -> PyResult<PyWavelengthDensity> {
    let seen = RefCell::new(Vec::new());
    let failed: RefCell<Option<PyErr>> = RefCell::new(None);
    let result = WavelengthDensity::tabulated(lo, hi, cells, |l| {
        if failed.borrow().is_some() {
            return 0.0;
        }
        match f(l) {
            Ok(v) => {
                seen.borrow_mut().push(v);
                v
            }
            Err(e) => {
                *failed.borrow_mut() = Some(e);
                0.0
            }
        }
    });
    if let Some(e) = failed.into_inner() {
        return Err(e);
    }
    Ok(PyWavelengthDensity {
        inner: result.or_value_error(function)?,
        recipe: Recipe::Tabulated(lo, hi, cells, seen.into_inner()),
    })
}

/// Replays recorded values in the order the library asks for them.
fn replay(lo: f64, hi: f64, cells: usize, values: &[f64]) -> PyResult<PyWavelengthDensity> {
    let i = Cell::new(0usize);
    tabulate(
        lo,
        hi,
        cells,
        |_| {
            let k = i.get();
            i.set(k + 1);
            values.get(k).copied().ok_or_else(|| {
                PyValueError::new_err("WavelengthDensity: recorded values run short")
            })
        },
        "WavelengthDensity",
    )
}

#[pymethods]
impl PyWavelengthDensity {
    /// The uniform density on [lo, hi] nm. Raises ValueError unless 0 < lo < hi, finite.
    #[staticmethod]
    fn uniform(lo: f64, hi: f64) -> PyResult<Self> {
        Ok(PyWavelengthDensity {
            inner: WavelengthDensity::uniform(lo, hi)
                .or_value_error("WavelengthDensity.uniform")?,
            recipe: Recipe::Uniform(lo, hi),
        })
    }

    /// pbrt-v4's fixed density for visible light on 360–830 nm.
    #[staticmethod]
    fn visible() -> Self {
        PyWavelengthDensity {
            inner: WavelengthDensity::visible(),
            recipe: Recipe::Visible,
        }
    }

    /// The density ∝ ``f`` on [lo, hi] nm, piecewise constant on ``cells``
    /// equal cells (f taken at each cell's quarter, half and three-quarter
    /// points). ``f``: a callable of one wavelength (nm) returning a float,
    /// or a spectrum (evaluated with its own interpolator and extrapolator).
    /// Raises ValueError where f is negative or not finite, or zero everywhere.
    #[staticmethod]
    fn tabulated(lo: f64, hi: f64, cells: usize, f: &Bound<'_, PyAny>) -> PyResult<Self> {
        const F: &str = "WavelengthDensity.tabulated";
        if f.is_callable() && f.cast::<PySpectrum>().is_err() {
            tabulate(lo, hi, cells, |l| f.call1((l,))?.extract::<f64>(), F)
        } else {
            let s = spectrum_arg(f, "f", F)?;
            let e = s.evaluator().or_value_error(F)?;
            tabulate(lo, hi, cells, |l| Ok(e.value(l)), F)
        }
    }

    /// The mixture (1 − w)·self + w·other tabulated on ``cells`` cells over
    /// self's range (a defensive mixture, Hesterberg 1995).
    fn mixed_with(&self, other: &Self, w: f64, cells: usize) -> PyResult<Self> {
        const F: &str = "WavelengthDensity.mixed_with";
        if !(0.0..=1.0).contains(&w) {
            return Err(invalid(F, format!("w = {w}; expected 0 to 1")));
        }
        let (lo, hi) = self.inner.range();
        tabulate(
            lo,
            hi,
            cells,
            |l| Ok((1.0 - w) * self.inner.pdf(l) + w * other.inner.pdf(l)),
            F,
        )
    }

    /// The range (lo, hi), nm.
    fn range(&self) -> (f64, f64) {
        self.inner.range()
    }

    /// p(λ), nm⁻¹, at ``wavelength`` (any shape); 0 outside the range.
    fn pdf<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let w = arrays::scalars(wavelength, "wavelength")?;
        elementwise(py, &w, |l| self.inner.pdf(l))
    }

    /// P(λ) = ∫ p from the range's start (0 below, 1 above), any shape.
    fn cdf<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let w = arrays::scalars(wavelength, "wavelength")?;
        elementwise(py, &w, |l| self.inner.cdf(l))
    }

    /// The wavelength (nm) at CDF value ``u`` ∈ [0, 1) (inverse-CDF
    /// sampling), any shape; ``u`` is clamped to [0, 1].
    fn sample<'py>(&self, py: Python<'py>, u: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let v = arrays::scalars(u, "u")?;
        elementwise(py, &v, |x| self.inner.sample(x))
    }

    fn __repr__(&self) -> String {
        let (lo, hi) = self.inner.range();
        let kind = match &self.recipe {
            Recipe::Uniform(..) => "uniform".to_string(),
            Recipe::Visible => "visible".to_string(),
            Recipe::Tabulated(_, _, cells, _) => format!("tabulated on {cells} cells"),
        };
        format!("WavelengthDensity({kind}, {lo}–{hi} nm)")
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let module = py.import("tristimulus._tristimulus.spectrum")?;
        let t = match &self.recipe {
            Recipe::Uniform(lo, hi) => (
                module.getattr("_density_uniform")?,
                (*lo, *hi).into_pyobject(py)?.into_any(),
            ),
            Recipe::Visible => (
                module.getattr("_density_visible")?,
                PyTuple::empty(py).into_any(),
            ),
            Recipe::Tabulated(lo, hi, cells, values) => (
                module.getattr("_density_replay")?,
                (*lo, *hi, *cells, values.clone())
                    .into_pyobject(py)?
                    .into_any(),
            ),
        };
        t.into_pyobject(py).map(|t| t.into_any())
    }
}

fn elementwise<'py>(
    py: Python<'py>,
    v: &Vectors<'py>,
    f: impl Fn(f64) -> f64 + Sync,
) -> PyResult<Bound<'py, PyAny>> {
    arrays::map_n(
        py,
        "WavelengthDensity",
        &[(v, "wavelength")],
        None,
        |a, o| {
            o[0] = f(a[0][0]);
            Ok(())
        },
    )
}

/// Rebuilds a pickled uniform density (``WavelengthDensity.__reduce__``).
#[pyfunction]
fn _density_uniform(lo: f64, hi: f64) -> PyResult<PyWavelengthDensity> {
    PyWavelengthDensity::uniform(lo, hi)
}

/// Rebuilds a pickled visible density.
#[pyfunction]
fn _density_visible() -> PyWavelengthDensity {
    PyWavelengthDensity::visible()
}

/// Rebuilds a pickled tabulated density from the function values recorded
/// when it was built, replayed in the same order.
#[pyfunction]
fn _density_replay(
    lo: f64,
    hi: f64,
    cells: usize,
    values: Vec<f64>,
) -> PyResult<PyWavelengthDensity> {
    replay(lo, hi, cells, &values)
}

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(sd_to_XYZ, m)?)?;
    m.add_function(wrap_pyfunction!(msds_to_XYZ, m)?)?;
    m.add_function(wrap_pyfunction!(wavelength_to_XYZ, m)?)?;
    m.add_function(wrap_pyfunction!(planck_law, m)?)?;
    m.add_function(wrap_pyfunction!(sd_blackbody, m)?)?;
    m.add_function(wrap_pyfunction!(sd_CIE_illuminant_D_series, m)?)?;
    m.add_function(wrap_pyfunction!(luminous_flux, m)?)?;
    m.add_function(wrap_pyfunction!(luminous_efficiency, m)?)?;
    m.add_function(wrap_pyfunction!(luminous_efficacy, m)?)?;
    m.add_function(wrap_pyfunction!(RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs, m)?)?;
    // What colour-science lacks: datasets, CSV, quadrature, wavelength densities.
    let sub = crate::submodule(m, "spectrum")?;
    sub.add_function(wrap_pyfunction!(dataset, &sub)?)?;
    sub.add_function(wrap_pyfunction!(datasets_list, &sub)?)?;
    sub.add_function(wrap_pyfunction!(read_csv, &sub)?)?;
    sub.add_function(wrap_pyfunction!(parse_csv, &sub)?)?;
    sub.add_function(wrap_pyfunction!(gauss_legendre_rule, &sub)?)?;
    for f in [
        wrap_pyfunction!(wyman2013_cmfs, &sub)?,
        wrap_pyfunction!(wyman2013_observer, &sub)?,
        wrap_pyfunction!(cie_rgb_primaries, &sub)?,
        wrap_pyfunction!(xyz_from_cie_rgb_primaries, &sub)?,
        wrap_pyfunction!(xyz_from_cie_rgb_1931, &sub)?,
        wrap_pyfunction!(cie_rgb_from_xyz_1931, &sub)?,
        wrap_pyfunction!(sd_to_cie_rgb, &sub)?,
        wrap_pyfunction!(spectral_locus, &sub)?,
        wrap_pyfunction!(spectral_radiance, &sub)?,
        wrap_pyfunction!(wien_peak_nm, &sub)?,
        wrap_pyfunction!(blackbody_evaluate, &sub)?,
        wrap_pyfunction!(blackbody_max_value, &sub)?,
        wrap_pyfunction!(densely_sampled, &sub)?,
        wrap_pyfunction!(daylight_xy_from_cct, &sub)?,
        wrap_pyfunction!(d_series_from_cct, &sub)?,
        wrap_pyfunction!(is_uniform, &sub)?,
        wrap_pyfunction!(cie167_interpolator, &sub)?,
        wrap_pyfunction!(_density_uniform, &sub)?,
        wrap_pyfunction!(_density_visible, &sub)?,
        wrap_pyfunction!(_density_replay, &sub)?,
    ] {
        sub.add_function(f)?;
    }
    sub.add_class::<PyWavelengthDensity>()?;
    Ok(())
}
