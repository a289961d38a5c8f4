//! Correlated colour temperature under colour-science's names: `uv_to_CCT`,
//! `CCT_to_uv`, `xy_to_CCT`, `CCT_to_xy`, with the methods the library has
//! (colour-science 0.4.7's method names and aliases, matched as its
//! `CanonicalMapping` does: case, spaces and hyphens aside).
//!
//! Every method answers only inside its stated domain (CIE 015:2018 §9.5:
//! CCT means something within |Duv| ≤ 0.05 of the Planckian locus; each
//! formula's own temperature range); beyond it the library's error becomes
//! a `ValueError` naming the input, the method and the domain, where
//! colour-science clamps or extrapolates.

use std::sync::OnceLock;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use tristimulus::spectrum::blackbody::PlanckConstants;
use tristimulus::temperature::{
    PlanckianLocus, cie_d, hernandez1999, kang2002, krystek1985, mccamy1992, ohno2013,
    robertson1968,
};
use tristimulus::xyz::Xy;

use crate::arrays;
use crate::errors::{self, OrValueError};

/// A method name as colour-science's `CanonicalMapping` compares it:
/// lower case, letters and digits only.
fn canonical(name: &str) -> String {
    name.chars()
        .filter(|c| c.is_alphanumeric())
        .flat_map(|c| c.to_lowercase())
        .collect()
}

/// The method of `names` (canonical name or alias → value) that `method`
/// names, or a `ValueError` listing them.
fn pick<T: Copy>(function: &str, method: &str, names: &[(&str, T)], listed: &str) -> PyResult<T> {
    let want = canonical(method);
    names
        .iter()
        .find(|(n, _)| canonical(n) == want)
        .map(|&(_, t)| t)
        .ok_or_else(|| {
            errors::invalid(
                function,
                format!("unknown method {method:?}; expected one of {listed}"),
            )
        })
}

#[derive(Clone, Copy, PartialEq)]
enum UvMethod {
    Ohno,
    Robertson,
    Krystek,
    Planck,
}

const UV_METHODS: &[(&str, UvMethod)] = &[
    ("Ohno 2013", UvMethod::Ohno),
    ("Robertson 1968", UvMethod::Robertson),
    ("Krystek 1985", UvMethod::Krystek),
    ("Planck 1900", UvMethod::Planck),
];
const UV_LISTED: &str = "'Krystek 1985', 'Ohno 2013', 'Planck 1900', 'Robertson 1968'";

#[derive(Clone, Copy, PartialEq)]
enum XyMethod {
    Daylight,
    Hernandez,
    Kang,
    McCamy,
}

const XY_METHODS: &[(&str, XyMethod)] = &[
    ("CIE Illuminant D Series", XyMethod::Daylight),
    ("daylight", XyMethod::Daylight),
    ("Hernandez 1999", XyMethod::Hernandez),
    ("Kang 2002", XyMethod::Kang),
    ("McCamy 1992", XyMethod::McCamy),
];
const XY_LISTED: &str =
    "'CIE Illuminant D Series' ('daylight'), 'Hernandez 1999', 'Kang 2002', 'McCamy 1992'";

/// The keyword arguments colour-science's `uv_to_CCT` and `CCT_to_uv`
/// forward to their methods (each method takes those it knows, as
/// colour-science's `filter_kwargs` does).
const KNOWN_KWARGS: &[&str] = &["cmfs", "start", "end", "spacing", "optimisation_kwargs"];

/// The Ohno 2013 table on the default locus (CIE 1931 2°, 360–780 nm at
/// 1 nm, colour-science's default for Ohno 2013), built once: an immutable
/// constant, the same in every thread.
fn default_table() -> &'static [[f64; 3]] {
    static TABLE: OnceLock<Vec<[f64; 3]>> = OnceLock::new();
    TABLE.get_or_init(|| ohno2013::table(&PlanckianLocus::cie1931_ohno()))
}

/// The default locus, built once (see [`default_table`]).
fn default_locus() -> &'static PlanckianLocus {
    static LOCUS: OnceLock<PlanckianLocus> = OnceLock::new();
    LOCUS.get_or_init(PlanckianLocus::cie1931_ohno)
}

/// The keyword arguments, checked: unknown names are errors; `start`,
/// `end` and `spacing` must be colour-science's defaults (the library's
/// Ohno 2013 table is that table). Returns the `cmfs` argument, if any.
fn read_kwargs<'py>(
    function: &str,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let Some(kwargs) = kwargs else {
        return Ok(None);
    };
    let mut cmfs = None;
    for (key, value) in kwargs.iter() {
        let key: String = key.extract()?;
        if !KNOWN_KWARGS.contains(&key.as_str()) {
            return Err(errors::invalid(
                function,
                format!(
                    "unexpected keyword argument {key:?}; the methods take {}",
                    KNOWN_KWARGS.join(", ")
                ),
            ));
        }
        if value.is_none() {
            continue;
        }
        let default = match key.as_str() {
            "start" => Some(ohno2013::TABLE_START_K),
            "end" => Some(ohno2013::TABLE_END_K),
            "spacing" => Some(ohno2013::TABLE_SPACING),
            _ => None,
        };
        if let Some(d) = default {
            let v: f64 = value
                .extract()
                .map_err(|_| errors::invalid(function, format!("{key}: expected a number")))?;
            if v != d {
                return Err(errors::invalid(
                    function,
                    format!(
                        "{key} = {v}: the library's Ohno 2013 table is colour-science's default, \
                         {}–{} K at spacing {}; other tables are not supported",
                        ohno2013::TABLE_START_K,
                        ohno2013::TABLE_END_K,
                        ohno2013::TABLE_SPACING
                    ),
                ));
            }
        }
        if key == "cmfs" {
            cmfs = Some(value);
        }
        // optimisation_kwargs: accepted and unused (the library minimises
        // by golden-section search to 1e-12, not by Nelder–Mead).
    }
    Ok(cmfs)
}

/// The Planckian locus of `cmfs` (over its own wavelengths, CIE 015's
/// c2 = 1.4388e-2 m·K, as colour-science's `CCT_to_uv_Planck1900`).
fn locus_of(cmfs: &Bound<'_, PyAny>, function: &str) -> PyResult<PlanckianLocus> {
    let observer = crate::spectra::observer_arg(cmfs, function)?;
    PlanckianLocus::new(&observer, observer.shape(), PlanckConstants::CIE_015)
        .or_value_error(function)
}

/// `Err` unless the locus point at `t` is finite (Planck's law at a
/// non-positive or extreme temperature).
fn planck_uv(locus: &PlanckianLocus, t: f64) -> tristimulus::Result<[f64; 2]> {
    if !(t > 0.0 && t.is_finite()) {
        return Err(tristimulus::Error::InvalidArgument {
            what: "CCT",
            message: format!("{t} K; Planck's law needs a positive, finite temperature"),
        });
    }
    let uv = locus.exact(t);
    if !(uv[0].is_finite() && uv[1].is_finite()) {
        return Err(tristimulus::Error::InvalidArgument {
            what: "CCT",
            message: format!(
                "{t} K: the Planckian locus there is not finite in double precision ({uv:?})"
            ),
        });
    }
    Ok(uv)
}

/// Computes the correlated colour temperature and Δuv of CIE 1960 UCS uv.
///
/// Same signature as ``colour.uv_to_CCT``: ``uv`` (``(..., 2)``), ``method``
/// one of ``"Ohno 2013"`` (default), ``"Robertson 1968"``,
/// ``"Krystek 1985"``, ``"Planck 1900"`` (colour-science's names and
/// aliases, case-insensitive). Returns ``(..., 2)`` [CCT in K, Δuv] for
/// Ohno 2013 and Robertson 1968, and CCT alone (``(...)``, a float for one
/// colour) for Krystek 1985 and Planck 1900, as colour-science does.
///
/// Keyword arguments as colour-science forwards them: ``cmfs`` (Ohno 2013,
/// Planck 1900: the observer, a name or CMFs; default CIE 1931 2° over
/// 360–780 nm, colour's default shape), ``start``, ``end``, ``spacing``
/// (Ohno 2013's table; only colour's defaults, 1000, 100000 and 1.001, are
/// supported), ``optimisation_kwargs`` (accepted, unused: the library
/// minimises by golden-section search to 1e-12 relative, where colour uses
/// Nelder–Mead). Planck 1900 is the true CCT, the nearest point of the
/// Planckian locus (colour minimises the same distance numerically).
///
/// Raises ``ValueError`` for an unknown method or keyword, a last axis
/// other than 2, and a point outside the method's domain (|Δuv| > 0.05;
/// Ohno 2013 1,000–100,000 K, Robertson 1968 1,666.7–100,000 K, Krystek
/// 1985 1,000–15,000 K, Planck 1900 500–1,000,000 K and |Δuv| ≤ 0.1), where
/// colour-science extrapolates, with the message naming the point's index.
///
/// References: Ohno, Y. (2014), LEUKOS 10(1), 47–55; Robertson, A. R.
/// (1968), JOSA 58(11), 1528–1535; Krystek, M. (1985), Color Res. Appl.
/// 10(1), 38–40; CIE 015:2018 §9.5.
#[pyfunction]
#[pyo3(signature = (uv, method="Ohno 2013", **kwargs))]
pub fn uv_to_CCT<'py>(
    py: Python<'py>,
    uv: &Bound<'py, PyAny>,
    method: &str,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    const NAME: &str = "uv_to_CCT";
    let m = pick(NAME, method, UV_METHODS, UV_LISTED)?;
    let cmfs = read_kwargs(NAME, kwargs)?;
    let uv = arrays::vectors(uv, 2, "uv")?;
    match m {
        UvMethod::Ohno => {
            let custom;
            let table: &[[f64; 3]] = match &cmfs {
                Some(c) => {
                    custom = ohno2013::table(&locus_of(c, NAME)?);
                    &custom
                }
                None => default_table(),
            };
            arrays::map1(py, NAME, &uv, Some(2), |p, o| {
                let (t, d) = ohno2013::cct_duv([p[0], p[1]], table)?;
                o.copy_from_slice(&[t, d]);
                Ok(())
            })
        }
        UvMethod::Robertson => arrays::map1(py, NAME, &uv, Some(2), |p, o| {
            let (t, d) = robertson1968::cct_duv([p[0], p[1]])?;
            o.copy_from_slice(&[t, d]);
            Ok(())
        }),
        UvMethod::Krystek => arrays::map1(py, NAME, &uv, None, |p, o| {
            o[0] = krystek1985::cct([p[0], p[1]])?;
            Ok(())
        }),
        UvMethod::Planck => {
            let custom;
            let locus = match &cmfs {
                Some(c) => {
                    custom = locus_of(c, NAME)?;
                    &custom
                }
                None => default_locus(),
            };
            arrays::map1(py, NAME, &uv, None, |p, o| {
                o[0] = ohno2013::cct_duv_refined([p[0], p[1]], locus)?.0;
                Ok(())
            })
        }
    }
}

/// Computes CIE 1960 UCS uv from a correlated colour temperature (and Δuv).
///
/// Same signature as ``colour.CCT_to_uv``: ``CCT_D_uv`` is ``(..., 2)``
/// [CCT in K, Δuv] for ``"Ohno 2013"`` (default) and ``"Robertson 1968"``,
/// and the CCT alone (any shape) for ``"Krystek 1985"`` and
/// ``"Planck 1900"``, as colour-science reads it; returns uv ``(..., 2)``.
/// ``cmfs`` (Ohno 2013, Planck 1900) as for :func:`uv_to_CCT`.
///
/// Ohno 2013 offsets the locus point along the locus's exact normal;
/// colour-science takes the normal from the chord to CCT + 0.01 K, which
/// differs by up to about 7e-8 in uv at |Δuv| = 0.05. Planck 1900 is the
/// locus itself (colour's ``CCT_to_uv_Planck1900``).
///
/// Raises ``ValueError`` outside each method's domain (Ohno 2013
/// 1,000–100,000 K and |Δuv| ≤ 0.05; Robertson 1968 CCT ≥ 1,666.7 K and
/// |Δuv| ≤ 0.05; Krystek 1985 1,000–15,000 K; Planck 1900 a positive finite
/// CCT), where colour-science extrapolates.
///
/// References: Ohno, Y. (2014), LEUKOS 10(1), 47–55; Robertson, A. R.
/// (1968), JOSA 58(11); Krystek, M. (1985), Color Res. Appl. 10(1); Planck's
/// law with CIE 015:2018's c2 = 1.4388e-2 m·K.
#[pyfunction]
#[pyo3(signature = (CCT_D_uv, method="Ohno 2013", **kwargs))]
pub fn CCT_to_uv<'py>(
    py: Python<'py>,
    CCT_D_uv: &Bound<'py, PyAny>,
    method: &str,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    const NAME: &str = "CCT_to_uv";
    let m = pick(NAME, method, UV_METHODS, UV_LISTED)?;
    let cmfs = read_kwargs(NAME, kwargs)?;
    let custom;
    let locus = match &cmfs {
        Some(c) if matches!(m, UvMethod::Ohno | UvMethod::Planck) => {
            custom = locus_of(c, NAME)?;
            &custom
        }
        _ => default_locus(),
    };
    match m {
        UvMethod::Ohno | UvMethod::Robertson => {
            let v = arrays::vectors(CCT_D_uv, 2, "CCT_D_uv")?;
            arrays::map1(py, NAME, &v, Some(2), |p, o| {
                let uv = if m == UvMethod::Ohno {
                    ohno2013::uv_from_cct_duv(p[0], p[1], locus)?
                } else {
                    robertson1968::uv_from_cct_duv(p[0], p[1])?
                };
                o.copy_from_slice(&uv);
                Ok(())
            })
        }
        UvMethod::Krystek | UvMethod::Planck => {
            let t = arrays::scalars(CCT_D_uv, "CCT")?;
            arrays::map1(py, NAME, &t, Some(2), |p, o| {
                let uv = if m == UvMethod::Krystek {
                    krystek1985::uv(p[0])?
                } else {
                    planck_uv(locus, p[0])?
                };
                o.copy_from_slice(&uv);
                Ok(())
            })
        }
    }
}

/// Computes the correlated colour temperature of CIE xy chromaticities.
///
/// Same signature as ``colour.xy_to_CCT``: ``xy`` (``(..., 2)``),
/// ``method`` one of ``"CIE Illuminant D Series"`` (default, alias
/// ``"daylight"``), ``"Hernandez 1999"``, ``"Kang 2002"``,
/// ``"McCamy 1992"``. Returns the CCT in K (``(...)``, a float for one
/// colour). The daylight and Kang inverses minimise the xy distance to the
/// method's curve over its domain (golden-section search to 1e-12; colour
/// uses Nelder–Mead from 6,500 K).
///
/// Raises ``ValueError`` for an unknown method, a last axis other than 2,
/// and a point outside the method's domain (within |Δuv| ≤ 0.05 of the
/// Planckian locus; daylight 4,000–25,000 K, Kang 2002 1,667–25,000 K,
/// McCamy 1992 2,000–12,500 K, Hernández-Andrés 1999 3,000–800,000 K of true
/// CCT), where colour-science answers with the formula regardless.
///
/// References: CIE 015:2018 §4.1.2; Hernández-Andrés, Lee & Romero (1999),
/// Appl. Opt. 38(27), 5703–5709; Kang et al. (2002), J. Korean Phys. Soc.
/// 41(6), 865–871; McCamy, C. S. (1992), Color Res. Appl. 17(2), 142–144.
#[pyfunction]
#[pyo3(signature = (xy, method="CIE Illuminant D Series"))]
pub fn xy_to_CCT<'py>(
    py: Python<'py>,
    xy: &Bound<'py, PyAny>,
    method: &str,
) -> PyResult<Bound<'py, PyAny>> {
    const NAME: &str = "xy_to_CCT";
    let m = pick(NAME, method, XY_METHODS, XY_LISTED)?;
    let xy = arrays::vectors(xy, 2, "xy")?;
    arrays::map1(py, NAME, &xy, None, |p, o| {
        let p = Xy::new(p[0], p[1]);
        o[0] = match m {
            XyMethod::Daylight => cie_d::cct(p)?,
            XyMethod::Hernandez => hernandez1999::cct(p)?,
            XyMethod::Kang => kang2002::cct(p)?,
            XyMethod::McCamy => mccamy1992::cct(p)?,
        };
        Ok(())
    })
}

/// Computes CIE xy chromaticities from a correlated colour temperature.
///
/// Same signature as ``colour.CCT_to_xy``: ``CCT`` in K (any shape),
/// ``method`` ``"CIE Illuminant D Series"`` (default, alias
/// ``"daylight"``; 4,000–25,000 K) or ``"Kang 2002"`` (1,667–25,000 K);
/// returns xy ``(..., 2)``. ``"McCamy 1992"`` and ``"Hernandez 1999"`` are
/// CCT-from-xy formulas with no inverse in the library (colour-science
/// inverts them numerically): they raise ``ValueError``.
///
/// Raises ``ValueError`` for a CCT outside the method's domain (colour warns
/// and extrapolates there) and for an unknown method.
///
/// References: CIE 015:2018 §4.1.2; Kang et al. (2002), J. Korean Phys.
/// Soc. 41(6), 865–871.
#[pyfunction]
#[pyo3(signature = (CCT, method="CIE Illuminant D Series"))]
pub fn CCT_to_xy<'py>(
    py: Python<'py>,
    CCT: &Bound<'py, PyAny>,
    method: &str,
) -> PyResult<Bound<'py, PyAny>> {
    const NAME: &str = "CCT_to_xy";
    let m = pick(NAME, method, XY_METHODS, XY_LISTED)?;
    if matches!(m, XyMethod::McCamy | XyMethod::Hernandez) {
        return Err(errors::invalid(
            NAME,
            format!(
                "method {method:?} is a formula for CCT from xy with no inverse in the library; \
                 CCT_to_xy has 'CIE Illuminant D Series' and 'Kang 2002'"
            ),
        ));
    }
    let t = arrays::scalars(CCT, "CCT")?;
    arrays::map1(py, NAME, &t, Some(2), |p, o| {
        let xy = if m == XyMethod::Daylight {
            cie_d::xy(p[0])?
        } else {
            kang2002::xy(p[0])?
        };
        o.copy_from_slice(&[xy.x, xy.y]);
        Ok(())
    })
}

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(uv_to_CCT, m)?)?;
    m.add_function(wrap_pyfunction!(CCT_to_uv, m)?)?;
    m.add_function(wrap_pyfunction!(xy_to_CCT, m)?)?;
    m.add_function(wrap_pyfunction!(CCT_to_xy, m)?)?;
    Ok(())
}
