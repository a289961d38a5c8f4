//! Radiometric quantities: solid angles, irradiance (submodule `radiometry`).
//!
//! Plain floats and float64 arrays in SI units (the unit of each argument
//! and result is in its docstring), broadcast numpy-style; the library's
//! typed quantities (`Radiance`, `Irradiance`, …) stay on the Rust side.
//! The hemisphere integrators take a numpy-vectorised Python integrand.

use std::cell::{Cell, RefCell};

use nalgebra::Vector3;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use tristimulus::colorimetry::photometry::Vision;
use tristimulus::radiometry::hemisphere::{self, Estimate};
use tristimulus::radiometry::solid_angle as sa;
use tristimulus::radiometry::spectral::{
    self, Radiometric, Spectral, SpectralFlux, SpectralIntensity, SpectralIrradiance,
    SpectralRadiance,
};
use tristimulus::radiometry::units::{LuminousIntensity, Radiance, RadiantFlux, RadiantIntensity};
use tristimulus::spectrum::Spectrum;

use crate::arrays::{self, Vectors};
use crate::errors::{self, OrValueError};

/// A scalar argument of any shape.
fn s<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Vectors<'py>> {
    arrays::scalars(obj, name)
}

fn v3(p: &[f64]) -> Vector3<f64> {
    Vector3::new(p[0], p[1], p[2])
}

/// The solid angle of a cone (spherical cap) of half-angle ``theta``.
///
/// ``theta`` in radians, 0 to π (any shape); returns steradians,
/// 2π(1 − cos θ) computed as 4π sin²(θ/2) so tiny angles keep their digits.
/// Raises ``ValueError`` outside [0, π] or for NaN.
///
/// Reference: Pharr, Jakob & Humphreys (2023), PBRT 4th ed., §4.2.
#[pyfunction]
pub fn cone<'py>(py: Python<'py>, theta: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let t = s(theta, "theta")?;
    arrays::map_n(py, "radiometry.cone", &[(&t, "theta")], None, |a, o| {
        o[0] = sa::cone(a[0][0])?.value();
        Ok(())
    })
}

/// The solid angle a triangle subtends at the origin.
///
/// ``a``, ``b``, ``c``: vertices ``(..., 3)`` in any length unit,
/// broadcast together; returns steradians (``(...)``) by Van Oosterom and
/// Strackee's formula on the unit vectors (accurate for tiny and
/// near-hemispherical triangles, scale-invariant up to 1e308). Raises
/// ``ValueError`` for a vertex at the origin or a non-finite coordinate.
///
/// Reference: Van Oosterom, A. & Strackee, J. (1983), IEEE Trans. Biomed.
/// Eng. BME-30(2), 125–126.
#[pyfunction]
pub fn triangle<'py>(
    py: Python<'py>,
    a: &Bound<'py, PyAny>,
    b: &Bound<'py, PyAny>,
    c: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let (a, b, c) = (
        arrays::vectors(a, 3, "a")?,
        arrays::vectors(b, 3, "b")?,
        arrays::vectors(c, 3, "c")?,
    );
    arrays::map_n(
        py,
        "radiometry.triangle",
        &[(&a, "a"), (&b, "b"), (&c, "c")],
        None,
        |v, o| {
            o[0] = sa::triangle(v3(v[0]), v3(v[1]), v3(v[2]))?.value();
            Ok(())
        },
    )
}

/// The solid angle a planar convex polygon subtends at the origin.
///
/// ``vertices``: ``(n, 3)``, n ≥ 3, in order; returns steradians (a float),
/// the sum of the fan of triangles from the first vertex (see
/// :func:`triangle`). Raises ``ValueError`` for fewer than 3 vertices, a
/// vertex at the origin or a non-finite coordinate.
///
/// Reference: Van Oosterom & Strackee (1983); PBRT 4th ed., §4.2.
#[pyfunction]
pub fn polygon(vertices: &Bound<'_, PyAny>) -> PyResult<f64> {
    const NAME: &str = "radiometry.polygon";
    let v = arrays::vectors(vertices, 3, "vertices")?;
    if v.lead.len() != 1 {
        return Err(errors::invalid(NAME, "vertices: expected shape (n, 3)"));
    }
    let points: Vec<Vector3<f64>> = v.as_slice().chunks_exact(3).map(v3).collect();
    Ok(sa::polygon(&points).or_value_error(NAME)?.value())
}

/// The solid angle of a ``w`` × ``h`` rectangle seen on its axis from distance ``d``.
///
/// ``w``, ``h``, ``d`` in one length unit (any shapes, broadcast); returns
/// steradians, 4 arcsin(w h / √((w² + 4d²)(h² + 4d²))) in an atan2 form
/// that stays accurate up to the hemisphere and where the squares would
/// overflow. Raises ``ValueError`` for lengths that are not positive and
/// finite, and where the angle underflows to 0.
///
/// Reference: PBRT 4th ed., §4.2 (solid angles).
#[pyfunction]
pub fn rectangle<'py>(
    py: Python<'py>,
    w: &Bound<'py, PyAny>,
    h: &Bound<'py, PyAny>,
    d: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let (w, h, d) = (s(w, "w")?, s(h, "h")?, s(d, "d")?);
    arrays::map_n(
        py,
        "radiometry.rectangle",
        &[(&w, "w"), (&h, "h"), (&d, "d")],
        None,
        |a, o| {
            o[0] = sa::rectangle(a[0][0], a[1][0], a[2][0])?.value();
            Ok(())
        },
    )
}

/// Irradiance from a point source: E = I cos θ / d².
///
/// ``I`` radiant intensity in W/sr, ``d`` distance in m, ``theta`` the
/// surface's tilt from the line of sight in radians (0 to π; 0 beyond π/2,
/// the source behind the surface); any shapes, broadcast. Returns W/m².
/// Raises ``ValueError`` for a negative or non-finite intensity, a distance
/// that is not positive and finite, an angle outside [0, π], and an
/// irradiance that overflows.
///
/// Reference: the inverse-square and cosine laws (PBRT 4th ed., §4.1).
#[pyfunction]
#[pyo3(signature = (I, d, theta=None))]
pub fn point_source_irradiance<'py>(
    py: Python<'py>,
    I: &Bound<'py, PyAny>,
    d: &Bound<'py, PyAny>,
    theta: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    point_source(py, "radiometry.point_source_irradiance", I, d, theta, false)
}

/// Illuminance from a point source: E_v = I_v cos θ / d².
///
/// ``I`` luminous intensity in cd, ``d`` in m, ``theta`` in radians (as
/// :func:`point_source_irradiance`); returns lux (lm/m²). Raises as
/// :func:`point_source_irradiance`.
///
/// Reference: CIE S 017 (illuminance, luminous intensity); the
/// inverse-square and cosine laws.
#[pyfunction]
#[pyo3(signature = (I, d, theta=None))]
pub fn point_source_illuminance<'py>(
    py: Python<'py>,
    I: &Bound<'py, PyAny>,
    d: &Bound<'py, PyAny>,
    theta: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    point_source(py, "radiometry.point_source_illuminance", I, d, theta, true)
}

fn point_source<'py>(
    py: Python<'py>,
    name: &str,
    i: &Bound<'py, PyAny>,
    d: &Bound<'py, PyAny>,
    theta: Option<&Bound<'py, PyAny>>,
    luminous: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let i = s(i, "I")?;
    let d = s(d, "d")?;
    let zero = 0.0f64.into_pyobject(py)?.into_any();
    let t = s(theta.unwrap_or(&zero), "theta")?;
    arrays::map_n(
        py,
        name,
        &[(&i, "I"), (&d, "d"), (&t, "theta")],
        None,
        |a, o| {
            o[0] = if luminous {
                sa::point_source_illuminance(LuminousIntensity::new(a[0][0]), a[1][0], a[2][0])?
                    .value()
            } else {
                sa::point_source_irradiance(RadiantIntensity::new(a[0][0]), a[1][0], a[2][0])?
                    .value()
            };
            Ok(())
        },
    )
}

/// Irradiance on the axis of a uniform Lambertian disk: E = π L r² / (r² + d²).
///
/// ``L`` radiance in W/(m²·sr), ``r`` the disk's radius and ``d`` the
/// distance in m (any shapes, broadcast; d = 0 allowed); returns W/m²
/// on a surface facing the disk. Raises ``ValueError`` for a negative or
/// non-finite radiance, a radius that is not positive and finite, a
/// negative or non-finite distance, and an irradiance that overflows.
///
/// Reference: PBRT 4th ed., §4.1 (irradiance from area lights).
#[pyfunction]
pub fn disk_irradiance<'py>(
    py: Python<'py>,
    L: &Bound<'py, PyAny>,
    r: &Bound<'py, PyAny>,
    d: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let (l, r, d) = (s(L, "L")?, s(r, "r")?, s(d, "d")?);
    arrays::map_n(
        py,
        "radiometry.disk_irradiance",
        &[(&l, "L"), (&r, "r"), (&d, "d")],
        None,
        |a, o| {
            o[0] = sa::disk_irradiance(Radiance::new(a[0][0]), a[1][0], a[2][0])?.value();
            Ok(())
        },
    )
}

/// Irradiance from a uniform Lambertian sphere: E = π L (r/d)².
///
/// ``L`` radiance in W/(m²·sr), ``r`` the sphere's radius and ``d`` the
/// distance to its centre in m, 0 < r ≤ d (any shapes, broadcast); returns
/// W/m² on a surface facing it. Raises ``ValueError`` for a negative or
/// non-finite radiance, r and d outside 0 < r ≤ d < ∞, and overflow.
///
/// Reference: PBRT 4th ed., §4.1.
#[pyfunction]
pub fn sphere_irradiance<'py>(
    py: Python<'py>,
    L: &Bound<'py, PyAny>,
    r: &Bound<'py, PyAny>,
    d: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let (l, r, d) = (s(L, "L")?, s(r, "r")?, s(d, "d")?);
    arrays::map_n(
        py,
        "radiometry.sphere_irradiance",
        &[(&l, "L"), (&r, "r"), (&d, "d")],
        None,
        |a, o| {
            o[0] = sa::sphere_irradiance(Radiance::new(a[0][0]), a[1][0], a[2][0])?.value();
            Ok(())
        },
    )
}

/// Radiant exitance of a Lambertian emitter: M = π L.
///
/// ``L`` radiance in W/(m²·sr) (any shape); returns W/m². Raises
/// ``ValueError`` where the result is not finite (|L| above 5.7e307 or
/// NaN; the library leaves that unchecked).
///
/// Reference: PBRT 4th ed., §4.1.
#[pyfunction]
pub fn lambertian_exitance<'py>(
    py: Python<'py>,
    L: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let l = s(L, "L")?;
    arrays::map_n(
        py,
        "radiometry.lambertian_exitance",
        &[(&l, "L")],
        None,
        |a, o| {
            let m = sa::lambertian_exitance(Radiance::new(a[0][0])).value();
            if !m.is_finite() {
                return Err(tristimulus::Error::InvalidArgument {
                    what: "radiance",
                    message: format!("{} W/(m²·sr): π L is not finite", a[0][0]),
                });
            }
            o[0] = m;
            Ok(())
        },
    )
}

fn vision_arg(vision: &str, function: &str) -> PyResult<Vision> {
    match vision.to_ascii_lowercase().as_str() {
        "photopic" => Ok(Vision::Photopic),
        "scotopic" => Ok(Vision::Scotopic),
        _ => Err(errors::invalid(
            function,
            format!("vision: unknown {vision:?}; expected 'photopic' or 'scotopic'"),
        )),
    }
}

/// The photometric value of monochromatic radiation: K_m V(λ) × power.
///
/// ``power`` in the radiometric unit (W, W/m², W/sr or W/(m²·sr)),
/// ``wavelength`` in nm (any shapes, broadcast), ``vision``
/// ``"photopic"`` (CIE 1924 V(λ), K_m = 683 lm/W) or ``"scotopic"``
/// (CIE 1951 V′(λ), 1700 lm/W). Returns the photometric counterpart (lm,
/// lx, cd or cd/m²). Raises ``ValueError`` outside V(λ)'s table, for a
/// negative or non-finite power, and where the product overflows.
///
/// Reference: CIE 015:2018 §6 (photometry); the SI's definition of the
/// candela (683 lm/W at 540 THz).
#[pyfunction]
#[pyo3(signature = (power, wavelength, vision="photopic"))]
pub fn monochromatic<'py>(
    py: Python<'py>,
    power: &Bound<'py, PyAny>,
    wavelength: &Bound<'py, PyAny>,
    vision: &str,
) -> PyResult<Bound<'py, PyAny>> {
    const NAME: &str = "radiometry.monochromatic";
    let vision = vision_arg(vision, NAME)?;
    let (p, w) = (s(power, "power")?, s(wavelength, "wavelength")?);
    arrays::map_n(
        py,
        NAME,
        &[(&p, "power"), (&w, "wavelength")],
        None,
        |a, o| {
            o[0] = spectral::monochromatic(RadiantFlux::new(a[0][0]), a[1][0], vision)?.value();
            Ok(())
        },
    )
}

/// A spectral quantity's kind by name, with the library's type behind it.
#[derive(Clone, Copy)]
enum Quantity {
    Flux,
    Irradiance,
    Intensity,
    Radiance,
}

fn quantity_arg(name: &str, function: &str) -> PyResult<Quantity> {
    match name {
        "flux" => Ok(Quantity::Flux),
        "irradiance" => Ok(Quantity::Irradiance),
        "intensity" => Ok(Quantity::Intensity),
        "radiance" => Ok(Quantity::Radiance),
        other => Err(crate::errors::invalid(
            function,
            format!("unknown quantity {other:?}; expected flux, irradiance, intensity or radiance"),
        )),
    }
}

/// (photometric value, radiometric total, luminous efficacy) of `sd` as a
/// spectral quantity of kind `q`, through the library's typed `Spectral<Q>`.
fn photometry_of(
    sd: Spectrum,
    q: Quantity,
    vision: Vision,
    efficacy: bool,
) -> tristimulus::Result<(f64, f64, f64)> {
    fn values<Q: Radiometric>(
        q: Spectral<Q>,
        vision: Vision,
        efficacy: bool,
    ) -> tristimulus::Result<(f64, f64, f64)> {
        let luminous = Q::photometric_value(q.luminous(vision)?);
        let total = q.total().si();
        let eff = if efficacy {
            q.luminous_efficacy(vision)?
        } else {
            f64::NAN
        };
        Ok((luminous, total, eff))
    }
    match q {
        Quantity::Flux => values(SpectralFlux::new(sd), vision, efficacy),
        Quantity::Irradiance => values(SpectralIrradiance::new(sd), vision, efficacy),
        Quantity::Intensity => values(SpectralIntensity::new(sd), vision, efficacy),
        Quantity::Radiance => values(SpectralRadiance::new(sd), vision, efficacy),
    }
}

/// The total of a spectral quantity: ∫ Q_λ dλ by the trapezoidal rule.
///
/// ``sd``: a spectrum of a quantity per nm (a ``Spectrum``, colour's
/// ``SpectralDistribution``, a ``(wavelengths, values)`` pair or a dataset
/// name), integrated over its own wavelengths; ``quantity`` ``"flux"``
/// (W/nm → W, the default), ``"irradiance"`` (W/(m²·nm) → W/m²),
/// ``"intensity"`` (W/(sr·nm) → W/sr) or ``"radiance"`` (W/(m²·sr·nm) →
/// W/(m²·sr)).
///
/// Reference: the trapezoidal rule, as colour-science's ``luminous_flux``.
#[pyfunction]
#[pyo3(signature = (sd, quantity="flux"))]
pub fn spectral_total(sd: &Bound<'_, PyAny>, quantity: &str) -> PyResult<f64> {
    const NAME: &str = "radiometry.spectral_total";
    let q = quantity_arg(quantity, NAME)?;
    let sd = crate::spectra::spectrum_arg(sd, "sd", NAME)?;
    Ok(photometry_of(sd, q, Vision::Photopic, false)
        .or_value_error(NAME)?
        .1)
}

/// The photometric value of a spectral quantity: K_m ∫ V(λ) Q_λ dλ.
///
/// ``sd`` and ``quantity`` as :func:`spectral_total`; ``vision``
/// ``"photopic"`` (683 lm/W) or ``"scotopic"`` (1700 lm/W). Returns lm from
/// flux, lx from irradiance, cd from intensity, cd/m² from radiance
/// (trapezoidal rule over the spectrum's wavelengths, as colour-science's
/// ``luminous_flux``).
///
/// Reference: CIE 015:2018 §6.
#[pyfunction]
#[pyo3(signature = (sd, vision="photopic", quantity="flux"))]
pub fn spectral_luminous(sd: &Bound<'_, PyAny>, vision: &str, quantity: &str) -> PyResult<f64> {
    const NAME: &str = "radiometry.spectral_luminous";
    let vision = vision_arg(vision, NAME)?;
    let q = quantity_arg(quantity, NAME)?;
    let sd = crate::spectra::spectrum_arg(sd, "sd", NAME)?;
    Ok(photometry_of(sd, q, vision, false).or_value_error(NAME)?.0)
}

/// The luminous efficacy of radiation, lm/W: photometric over radiometric total.
///
/// ``sd``, ``vision`` and ``quantity`` as :func:`spectral_luminous` (the
/// ratio is the same for every kind of quantity). Raises ``ValueError`` when
/// the radiometric total is 0.
///
/// Reference: CIE 015:2018 §6.
#[pyfunction]
#[pyo3(signature = (sd, vision="photopic", quantity="flux"))]
pub fn spectral_luminous_efficacy(
    sd: &Bound<'_, PyAny>,
    vision: &str,
    quantity: &str,
) -> PyResult<f64> {
    const NAME: &str = "radiometry.spectral_luminous_efficacy";
    let vision = vision_arg(vision, NAME)?;
    let q = quantity_arg(quantity, NAME)?;
    let sd = crate::spectra::spectrum_arg(sd, "sd", NAME)?;
    Ok(photometry_of(sd, q, vision, true).or_value_error(NAME)?.2)
}

// -- directions and hemisphere integrals --------------------------------------

/// The unit direction of polar angle ``theta`` and azimuth ``phi``.
///
/// Radians (any shapes, broadcast); returns ``(..., 3)``,
/// (sin θ cos φ, sin θ sin φ, cos θ), the surface normal along +z.
#[pyfunction]
pub fn direction<'py>(
    py: Python<'py>,
    theta: &Bound<'py, PyAny>,
    phi: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let (t, p) = (s(theta, "theta")?, s(phi, "phi")?);
    arrays::map_n(
        py,
        "radiometry.direction",
        &[(&t, "theta"), (&p, "phi")],
        Some(3),
        |a, o| {
            let d = hemisphere::direction(a[0][0], a[1][0]);
            o.copy_from_slice(&[d.x, d.y, d.z]);
            Ok(())
        },
    )
}

fn sampler<'py>(
    py: Python<'py>,
    name: &str,
    u: &Bound<'py, PyAny>,
    f: fn([f64; 2]) -> Vector3<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let u = arrays::vectors(u, 2, "u")?;
    arrays::map_n(py, name, &[(&u, "u")], Some(3), |a, o| {
        let (x, y) = (a[0][0], a[0][1]);
        if !((0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y)) {
            return Err(tristimulus::Error::InvalidArgument {
                what: "u",
                message: format!("({x}, {y}); uniform numbers must be in [0, 1]"),
            });
        }
        let d = f([x, y]);
        o.copy_from_slice(&[d.x, d.y, d.z]);
        Ok(())
    })
}

/// A cosine-distributed direction (pdf cos θ / π) from two uniform numbers.
///
/// ``u``: ``(..., 2)`` in [0, 1]; returns unit directions ``(..., 3)`` on
/// the upper hemisphere (Malley's method: a uniform disk point lifted).
/// Raises ``ValueError`` for numbers outside [0, 1] or NaN.
///
/// Reference: PBRT 4th ed., §A.5.
#[pyfunction]
pub fn sample_cosine<'py>(py: Python<'py>, u: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    sampler(py, "radiometry.sample_cosine", u, hemisphere::sample_cosine)
}

/// A direction uniform over the whole sphere (pdf 1/4π) from two uniform numbers.
///
/// ``u``: ``(..., 2)`` in [0, 1]; returns unit directions ``(..., 3)``
/// (z = 1 − 2u₀, azimuth 2πu₁: Archimedes' hat-box theorem). Raises
/// ``ValueError`` for numbers outside [0, 1] or NaN.
///
/// Reference: PBRT 4th ed., §A.5.
#[pyfunction]
pub fn sample_uniform_sphere<'py>(
    py: Python<'py>,
    u: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    sampler(
        py,
        "radiometry.sample_uniform_sphere",
        u,
        hemisphere::sample_uniform_sphere,
    )
}

/// The most integrand evaluations an integral with a Python integrand may
/// ask for: the directions are gathered in memory (24 bytes each) and
/// handed to the integrand in one call.
const MAX_EVALUATIONS: usize = 1 << 24;

fn check_evaluations(function: &str, n: Option<usize>) -> PyResult<()> {
    match n {
        Some(n) if n <= MAX_EVALUATIONS => Ok(()),
        _ => Err(errors::invalid(
            function,
            format!(
                "more than {MAX_EVALUATIONS} integrand evaluations asked for; a Python integrand \
                 receives every direction at once"
            ),
        )),
    }
}

/// Calls the vectorised Python function `f` on `points` (`k` rows of
/// `width`), checking it returns `k` finite-or-not numbers.
fn call_vectorised(
    py: Python<'_>,
    function: &str,
    f: &Bound<'_, PyAny>,
    what: &str,
    points: Vec<f64>,
    width: usize,
) -> PyResult<Vec<f64>> {
    let k = points.len() / width;
    let array = arrays::from_vec(py, points, &[k, width])?;
    let result = f
        .call1((array,))
        .map_err(|e| errors::invalid(function, format!("{what} raised: {e}")))?;
    let values = arrays::scalars(&result, what)?;
    if values.count() != k {
        return Err(errors::invalid(
            function,
            format!(
                "{what} returned {} values for {k} directions",
                values.count()
            ),
        ));
    }
    let _ = py;
    Ok(values.as_slice().to_vec())
}

/// Runs the deterministic integrator `run` twice: once gathering the
/// directions it asks `f` about, then (after one vectorised call of `f`)
/// again with the answers in the same order.
fn integrate(
    py: Python<'_>,
    function: &str,
    f: &Bound<'_, PyAny>,
    run: impl Fn(&dyn Fn(Vector3<f64>) -> f64) -> tristimulus::Result<Estimate>,
) -> PyResult<(f64, f64, usize)> {
    let asked = RefCell::new(Vec::new());
    run(&|w| {
        asked.borrow_mut().extend_from_slice(&[w.x, w.y, w.z]);
        0.0
    })
    .or_value_error(function)?;
    let values = call_vectorised(py, function, f, "f", asked.into_inner(), 3)?;
    let next = Cell::new(0usize);
    let e = run(&|_| {
        let i = next.get();
        next.set(i + 1);
        values.get(i).copied().unwrap_or(f64::NAN)
    })
    .or_value_error(function)?;
    Ok((e.value, e.error, e.evaluations))
}

/// ∫ f(ω) dω over the upper hemisphere by a product Gauss–Legendre rule.
///
/// ``f`` is called once with every direction as an ``(n, 3)`` array of unit
/// vectors (normal +z) and must return ``n`` values (numpy-vectorised);
/// ``n_theta`` × ``n_phi`` nodes in θ ∈ [0, π/2] and φ ∈ [0, 2π), each 2 to
/// 4096. Returns ``(value, error, evaluations)``: the error estimate is the
/// difference from the rule with half the nodes each way. Raises
/// ``ValueError`` for node counts out of range and an integrand that raises
/// or returns the wrong number of values.
///
/// Reference: PBRT 4th ed., §2.1–2.3; Gauss–Legendre quadrature.
#[pyfunction]
pub fn gauss_legendre_product(
    py: Python<'_>,
    f: &Bound<'_, PyAny>,
    n_theta: usize,
    n_phi: usize,
) -> PyResult<(f64, f64, usize)> {
    const NAME: &str = "radiometry.gauss_legendre_product";
    let fine = n_theta.checked_mul(n_phi);
    let coarse = n_theta.div_ceil(2).checked_mul(n_phi.div_ceil(2));
    check_evaluations(NAME, fine.zip(coarse).and_then(|(a, b)| a.checked_add(b)))?;
    integrate(py, NAME, f, |g| {
        hemisphere::gauss_legendre_product(g, n_theta, n_phi)
    })
}

/// ∫ f(ω) dω over the upper hemisphere by stratified Monte Carlo.
///
/// ``f`` as :func:`gauss_legendre_product`; ``k`` × ``k`` strata of
/// (cos θ, φ), two samples each, drawn from SplitMix64 seeded by ``seed``.
/// Returns ``(value, error, evaluations)``, the error the standard error
/// from the per-stratum variances. Raises ``ValueError`` for k² outside
/// 2 to 2^30.
///
/// Reference: PBRT 4th ed., §2.2 (stratified sampling).
#[pyfunction]
#[pyo3(signature = (f, k, seed=0))]
pub fn stratified(
    py: Python<'_>,
    f: &Bound<'_, PyAny>,
    k: usize,
    seed: u64,
) -> PyResult<(f64, f64, usize)> {
    const NAME: &str = "radiometry.stratified";
    check_evaluations(NAME, k.checked_mul(k).and_then(|n| n.checked_mul(2)))?;
    integrate(py, NAME, f, |g| hemisphere::stratified(g, k, seed))
}

/// ∫ f(ω) dω over the upper hemisphere by randomised Halton points.
///
/// ``f`` as :func:`gauss_legendre_product`; ``n`` points of the Halton
/// sequence in bases 2 and 3, under 8 Cranley–Patterson shifts from
/// ``seed``. Returns ``(value, error, evaluations)``, the error the
/// standard error of the 8 shifted estimates. Raises ``ValueError`` for n
/// outside 2 to 2^30.
///
/// Reference: PBRT 4th ed., §8.6; Cranley & Patterson (1976), SIAM J.
/// Numer. Anal. 13(6), 904–914.
#[pyfunction]
#[pyo3(signature = (f, n, seed=0))]
pub fn halton(
    py: Python<'_>,
    f: &Bound<'_, PyAny>,
    n: usize,
    seed: u64,
) -> PyResult<(f64, f64, usize)> {
    const NAME: &str = "radiometry.halton";
    check_evaluations(NAME, n.checked_mul(8))?;
    integrate(py, NAME, f, |g| hemisphere::halton(g, n, seed))
}

/// ∫ f(ω) dω over the upper hemisphere by cosine-weighted importance sampling.
///
/// ``f`` as :func:`gauss_legendre_product`; ``n`` directions of pdf
/// cos θ / π (Malley's method) from ``seed``. Returns ``(value, error,
/// evaluations)``, the error the sample standard error. Raises
/// ``ValueError`` for n outside 2 to 2^30.
///
/// Reference: PBRT 4th ed., §A.5.
#[pyfunction]
#[pyo3(signature = (f, n, seed=0))]
pub fn cosine_weighted(
    py: Python<'_>,
    f: &Bound<'_, PyAny>,
    n: usize,
    seed: u64,
) -> PyResult<(f64, f64, usize)> {
    const NAME: &str = "radiometry.cosine_weighted";
    check_evaluations(NAME, Some(n))?;
    integrate(py, NAME, f, |g| hemisphere::cosine_weighted(g, n, seed))
}

/// ∫ f(ω) dω over the upper hemisphere by importance sampling with any sampler.
///
/// ``sample`` is called once with all ``n`` uniform pairs as an ``(n, 2)``
/// array and returns ``(directions (n, 3), pdf (n,))`` (pdf per
/// steradian; a non-finite row is a draw outside the hemisphere, counted
/// as zero, as are rows with pdf ≤ 0 or z ≤ 0); ``f`` is then called once
/// with the directions drawn as :func:`gauss_legendre_product`. Returns
/// ``(value, error, evaluations)``, the error the sample standard error;
/// unbiased when the pdf is the true density of the draws. Raises
/// ``ValueError`` for n outside 2 to 2^30 and callables that raise or
/// return the wrong shapes.
///
/// Reference: PBRT 4th ed., §2.2 (importance sampling).
#[pyfunction]
#[pyo3(signature = (f, sample, n, seed=0))]
pub fn importance_sampled(
    py: Python<'_>,
    f: &Bound<'_, PyAny>,
    sample: &Bound<'_, PyAny>,
    n: usize,
    seed: u64,
) -> PyResult<(f64, f64, usize)> {
    const NAME: &str = "radiometry.importance_sampled";
    check_evaluations(NAME, Some(n))?;
    // 1: the uniform numbers the integrator draws.
    let drawn = RefCell::new(Vec::new());
    hemisphere::importance_sampled(
        |_| 0.0,
        |u| {
            drawn.borrow_mut().extend_from_slice(&u);
            None
        },
        n,
        seed,
    )
    .or_value_error(NAME)?;
    let drawn = drawn.into_inner();
    let k = drawn.len() / 2;
    let array = arrays::from_vec(py, drawn, &[k, 2])?;
    let result = sample
        .call1((array,))
        .map_err(|e| errors::invalid(NAME, format!("sample raised: {e}")))?;
    let pair = result
        .cast::<PyTuple>()
        .ok()
        .filter(|t| t.len() == 2)
        .ok_or_else(|| errors::invalid(NAME, "sample must return a (directions, pdf) pair"))?;
    let dirs = arrays::vectors(&pair.get_item(0)?, 3, "sample's directions")?;
    let pdf = arrays::scalars(&pair.get_item(1)?, "sample's pdf")?;
    if dirs.count() != k || pdf.count() != k {
        return Err(errors::invalid(
            NAME,
            format!(
                "sample returned {} directions and {} pdfs for {k} draws",
                dirs.count(),
                pdf.count()
            ),
        ));
    }
    let (dirs, pdf) = (dirs.as_slice().to_vec(), pdf.as_slice().to_vec());
    let replay = |next: &Cell<usize>| {
        let i = next.get();
        next.set(i + 1);
        let (d, p) = (dirs.get(3 * i..3 * i + 3)?, *pdf.get(i)?);
        (d.iter().all(|c| c.is_finite()) && p.is_finite()).then(|| (v3(d), p))
    };
    // 2: the directions it asks f about.
    let asked = RefCell::new(Vec::new());
    let next = Cell::new(0usize);
    hemisphere::importance_sampled(
        |w| {
            asked.borrow_mut().extend_from_slice(&[w.x, w.y, w.z]);
            0.0
        },
        |_| replay(&next),
        n,
        seed,
    )
    .or_value_error(NAME)?;
    let values = call_vectorised(py, NAME, f, "f", asked.into_inner(), 3)?;
    // 3: the estimate with both answers replayed.
    let (next, at) = (Cell::new(0usize), Cell::new(0usize));
    let e = hemisphere::importance_sampled(
        |_| {
            let i = at.get();
            at.set(i + 1);
            values.get(i).copied().unwrap_or(f64::NAN)
        },
        |_| replay(&next),
        n,
        seed,
    )
    .or_value_error(NAME)?;
    Ok((e.value, e.error, e.evaluations))
}

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let sub = crate::submodule(m, "radiometry")?;
    sub.add_function(wrap_pyfunction!(cone, &sub)?)?;
    sub.add_function(wrap_pyfunction!(triangle, &sub)?)?;
    sub.add_function(wrap_pyfunction!(polygon, &sub)?)?;
    sub.add_function(wrap_pyfunction!(rectangle, &sub)?)?;
    sub.add_function(wrap_pyfunction!(point_source_irradiance, &sub)?)?;
    sub.add_function(wrap_pyfunction!(point_source_illuminance, &sub)?)?;
    sub.add_function(wrap_pyfunction!(disk_irradiance, &sub)?)?;
    sub.add_function(wrap_pyfunction!(sphere_irradiance, &sub)?)?;
    sub.add_function(wrap_pyfunction!(lambertian_exitance, &sub)?)?;
    sub.add_function(wrap_pyfunction!(monochromatic, &sub)?)?;
    sub.add_function(wrap_pyfunction!(spectral_total, &sub)?)?;
    sub.add_function(wrap_pyfunction!(spectral_luminous, &sub)?)?;
    sub.add_function(wrap_pyfunction!(spectral_luminous_efficacy, &sub)?)?;
    sub.add_function(wrap_pyfunction!(direction, &sub)?)?;
    sub.add_function(wrap_pyfunction!(sample_cosine, &sub)?)?;
    sub.add_function(wrap_pyfunction!(sample_uniform_sphere, &sub)?)?;
    sub.add_function(wrap_pyfunction!(gauss_legendre_product, &sub)?)?;
    sub.add_function(wrap_pyfunction!(stratified, &sub)?)?;
    sub.add_function(wrap_pyfunction!(halton, &sub)?)?;
    sub.add_function(wrap_pyfunction!(cosine_weighted, &sub)?)?;
    sub.add_function(wrap_pyfunction!(importance_sampled, &sub)?)?;
    Ok(())
}
