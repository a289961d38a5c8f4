//! Spectral recovery: the Jakob–Hanika 2019 fit and evaluation (submodule `recovery`).
//!
//! `Fitter` fits sigmoid polynomials R(λ) = s(c₀λ² + c₁λ + c₂),
//! s(x) = ½ + x/(2√(1 + x²)), to colours under one observer and illuminant
//! (the library's Newton solver, to ΔE*ab 1e-9); `SigmoidPolynomial`
//! evaluates one. Reference: Jakob, W. & Hanika, J. (2019), A low-dimensional
//! function space for efficient spectral upsampling, Computer Graphics Forum
//! 38(2), 147–155, doi:10.1111/cgf.13626.

use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyString, PyTuple, PyType};
use rayon::prelude::*;
use tristimulus::models::rgb::RgbSpace;
use tristimulus::recovery::jakob2019::{DELTA_E_TOLERANCE, Fit, Fitter, SigmoidPolynomial};
use tristimulus::spectrum::SpectralShape;
use tristimulus::xyz::Xyz;

use crate::arrays;
use crate::errors::{self, OrValueError};
use crate::spectra::{self, PySpectrum};

/// A spectral shape argument: `(start, end, interval)` in nm, or an object
/// with `.start`, `.end`, `.interval` (colour's `SpectralShape`).
fn shape_arg(obj: &Bound<'_, PyAny>, function: &str) -> PyResult<SpectralShape> {
    let (start, end, interval): (f64, f64, f64) = if let Ok(t) = obj.extract::<(f64, f64, f64)>() {
        t
    } else if let (Ok(s), Ok(e), Ok(i)) = (
        obj.getattr("start"),
        obj.getattr("end"),
        obj.getattr("interval"),
    ) {
        let get = |v: Bound<'_, PyAny>| {
            v.extract::<f64>().map_err(|_| {
                errors::invalid(function, "shape: start, end and interval must be numbers")
            })
        };
        (get(s)?, get(e)?, get(i)?)
    } else {
        return Err(errors::invalid(
            function,
            "shape: expected (start, end, interval) in nm or colour's SpectralShape",
        ));
    };
    SpectralShape::new(start, end, interval).or_value_error(function)
}

/// An RGB colourspace by colour's name (`"sRGB"`, `"ITU-R BT.2020"`) or an
/// object with `.name`.
fn space_arg(obj: &Bound<'_, PyAny>, function: &str) -> PyResult<RgbSpace> {
    let name: String = if let Ok(s) = obj.cast::<PyString>() {
        s.to_cow()?.into_owned()
    } else {
        obj.getattr("name").and_then(|n| n.extract()).map_err(|_| {
            errors::invalid(
                function,
                "colourspace: expected a name or an object with .name",
            )
        })?
    };
    RgbSpace::named(&name).or_value_error(function)
}

/// Fits of every element, in parallel with the GIL released: `(coefficients
/// (..., 3), delta_e (...))`.
fn fits<'py>(
    py: Python<'py>,
    function: &str,
    lead: &[usize],
    inputs: &[f64],
    fit: impl Fn([f64; 3]) -> tristimulus::Result<Fit> + Sync,
) -> PyResult<Bound<'py, PyTuple>> {
    let results: Vec<tristimulus::Result<Fit>> = py.detach(|| {
        inputs
            .par_chunks_exact(3)
            .map(|v| fit([v[0], v[1], v[2]]))
            .collect()
    });
    let mut c = Vec::with_capacity(inputs.len());
    let mut de = Vec::with_capacity(results.len());
    for (i, r) in results.into_iter().enumerate() {
        let f = r.map_err(|e| crate::arrays::at_element(function, lead, i, &e))?;
        let p = f.coefficients;
        c.extend_from_slice(&[p.c0, p.c1, p.c2]);
        de.push(f.delta_e);
    }
    let mut shape = lead.to_vec();
    shape.push(3);
    let delta_e = if lead.is_empty() {
        PyFloat::new(py, de.first().copied().unwrap_or(f64::NAN)).into_any()
    } else {
        arrays::from_vec(py, de, lead)?
    };
    PyTuple::new(py, [arrays::from_vec(py, c, &shape)?, delta_e])
}

/// Fits Jakob–Hanika sigmoid polynomials to colours seen by one observer
/// under one illuminant on one wavelength grid (rectangle rule, colour's
/// "Integration" method).
///
/// ``Fitter(observer=None, illuminant=None, shape=None)``: ``observer`` a
/// name (``"CIE 1931 2 Degree Standard Observer"``) or CMFs, ``illuminant``
/// a spectrum (name, ``Spectrum``, colour's ``SpectralDistribution``) and
/// ``shape`` ``(start, end, interval)`` nm or colour's ``SpectralShape``; the
/// defaults (all None) are colour's for ``find_coefficients_Jakob2019``: CIE
/// 1931 2°, D65, 360–780 nm at 5 nm (``Fitter.cie1931_d65()``).
///
/// Reference: Jakob & Hanika (2019), doi:10.1111/cgf.13626.
/// `Fitter`'s (observer, illuminant, shape) as given.
type FitterArgs = (Option<Py<PyAny>>, Option<Py<PyAny>>, Option<Py<PyAny>>);

#[pyclass(name = "Fitter", module = "tristimulus._tristimulus.recovery", frozen)]
pub struct PyFitter {
    inner: Fitter,
    shape: SpectralShape,
    /// The arguments as given, for pickling.
    args: FitterArgs,
}

#[pymethods]
impl PyFitter {
    #[new]
    #[pyo3(signature = (observer=None, illuminant=None, shape=None))]
    fn py_new(
        observer: Option<&Bound<'_, PyAny>>,
        illuminant: Option<&Bound<'_, PyAny>>,
        shape: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const NAME: &str = "Fitter";
        let args = (
            observer.map(|o| o.clone().unbind()),
            illuminant.map(|o| o.clone().unbind()),
            shape.map(|o| o.clone().unbind()),
        );
        let s = match shape {
            Some(s) => shape_arg(s, NAME)?,
            None => SpectralShape::new(360.0, 780.0, 5.0).or_value_error(NAME)?,
        };
        if observer.is_none() && illuminant.is_none() && shape.is_none() {
            return Ok(PyFitter {
                inner: Fitter::cie1931_d65().or_value_error(NAME)?,
                shape: s,
                args,
            });
        }
        let obs = match observer {
            Some(o) => spectra::observer_arg(o, NAME)?,
            None => tristimulus::colorimetry::Observer::cie1931_2(),
        };
        let ill = match illuminant {
            Some(i) => spectra::spectrum_arg(i, "illuminant", NAME)?,
            None => tristimulus::spectrum::Spectrum::named("D65").or_value_error(NAME)?,
        };
        Ok(PyFitter {
            inner: Fitter::new(&obs, &ill, s).or_value_error(NAME)?,
            shape: s,
            args,
        })
    }

    /// CIE 1931 2° under D65 on 360–780 nm at 5 nm: colour-science's defaults
    /// for ``find_coefficients_Jakob2019`` (the library's ``Fitter::cie1931_d65``).
    #[classmethod]
    fn cie1931_d65(_cls: &Bound<'_, PyType>) -> PyResult<Self> {
        const NAME: &str = "Fitter.cie1931_d65";
        Ok(PyFitter {
            inner: Fitter::cie1931_d65().or_value_error(NAME)?,
            shape: SpectralShape::new(360.0, 780.0, 5.0).or_value_error(NAME)?,
            args: (None, None, None),
        })
    }

    /// The sigmoid polynomials whose reflectances have the colours ``XYZ``
    /// (``(..., 3)``, Y of the perfect diffuser 1, colour's scale 'reference'
    /// for ``find_coefficients_Jakob2019``).
    ///
    /// Returns ``(coefficients, delta_e)``: c₀, c₁, c₂ for λ in nm ``(..., 3)``
    /// and the ΔE*ab reached ``(...)`` (≤ 1e-9; colours that need a
    /// reflectance of exactly 0 or 1 over part of the spectrum stop at ≤ 1e-4,
    /// which finite coefficients only approach). Black gives the constant 0
    /// (c₂ = −inf). Colours no reflectance in [0, 1] has (a negative
    /// component, brighter than the white at that chromaticity, outside the
    /// object-colour solid) raise ValueError with the index and the ΔE*ab left.
    /// Fits run in parallel with the GIL released.
    #[allow(non_snake_case)]
    fn fit<'py>(&self, py: Python<'py>, XYZ: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        let xyz = arrays::vectors(XYZ, 3, "XYZ")?;
        let f = &self.inner;
        fits(py, "Fitter.fit", &xyz.lead, xyz.as_slice(), |v| {
            f.fit(Xyz::new(v[0], v[1], v[2]))
        })
    }

    /// The fits of linear RGB colours ``RGB`` (``(..., 3)``, each component
    /// in [0, 1]) of ``colourspace`` (colour's name or an object with
    /// ``.name``, default ``"sRGB"``), read with the space's primaries and the
    /// fitter's own white, so that (1, 1, 1) is exactly the reflectance 1 and
    /// every grey (r, r, r) the constant r.
    ///
    /// Returns ``(coefficients, delta_e)`` as ``fit``. A component outside
    /// [0, 1] (an RGB that is out of the cube, which is how an out-of-gamut
    /// colour arrives) is a ValueError with its index; nothing is clamped.
    #[pyo3(signature = (RGB, colourspace=None))]
    #[allow(non_snake_case)]
    fn fit_rgb<'py>(
        &self,
        py: Python<'py>,
        RGB: &Bound<'py, PyAny>,
        colourspace: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        const NAME: &str = "Fitter.fit_rgb";
        let space = match colourspace {
            Some(c) => space_arg(c, NAME)?,
            None => RgbSpace::srgb(),
        };
        let rgb = arrays::vectors(RGB, 3, "RGB")?;
        let f = &self.inner;
        fits(py, NAME, &rgb.lead, rgb.as_slice(), |v| {
            f.fit_rgb(v, &space)
        })
    }

    /// The white: the XYZ of the reflectance R ≡ 1 (Y = 1), ``(3,)``.
    fn white<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let w = self.inner.white();
        arrays::from_vec(py, vec![w.x, w.y, w.z], &[3])
    }

    /// The XYZ (Y of the white 1) of the reflectances of ``coefficients``
    /// ``(..., 3)`` (c₀, c₁, c₂ for λ in nm) on the fitter's grid.
    fn xyz_of<'py>(
        &self,
        py: Python<'py>,
        coefficients: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let c = arrays::vectors(coefficients, 3, "coefficients")?;
        let f = &self.inner;
        arrays::map1(py, "Fitter.xyz_of", &c, Some(3), |a, o| {
            let x = f.xyz_of(&SigmoidPolynomial {
                c0: a[0],
                c1: a[1],
                c2: a[2],
            });
            o.copy_from_slice(&[x.x, x.y, x.z]);
            Ok(())
        })
    }

    /// The wavelength grid ``(start, end, interval)`` in nm.
    #[getter]
    fn shape(&self) -> (f64, f64, f64) {
        (self.shape.start(), self.shape.end(), self.shape.interval())
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let (o, i, s) = &slf.get().args;
        let args = (
            o.as_ref().map(|v| v.clone_ref(py)),
            i.as_ref().map(|v| v.clone_ref(py)),
            s.as_ref().map(|v| v.clone_ref(py)),
        )
            .into_pyobject(py)?;
        Ok((slf.get_type(), args))
    }
}

/// A sigmoid-polynomial reflectance R(λ) = s(c₀λ² + c₁λ + c₂),
/// s(x) = ½ + x/(2√(1 + x²)), λ in nm: bounded in [0, 1] for any coefficients.
///
/// ``SigmoidPolynomial(c0, c1, c2)`` (c₂ = ±inf with c₀ = c₁ = 0 is the
/// constant 1 or 0), or ``SigmoidPolynomial.constant(r)``. The same function
/// as colour-science's ``sd_Jakob2019`` (which writes c₀λ² + c₁λ + c₂; this
/// evaluates it in Horner form). Reference: Jakob & Hanika (2019), eq. 3.
#[pyclass(
    name = "SigmoidPolynomial",
    module = "tristimulus._tristimulus.recovery",
    frozen
)]
pub struct PySigmoidPolynomial {
    inner: SigmoidPolynomial,
}

#[pymethods]
impl PySigmoidPolynomial {
    #[new]
    fn py_new(c0: f64, c1: f64, c2: f64) -> PyResult<Self> {
        if c0.is_nan() || c1.is_nan() || c2.is_nan() {
            return Err(errors::invalid(
                "SigmoidPolynomial",
                format!("coefficients ({c0}, {c1}, {c2}) contain NaN"),
            ));
        }
        Ok(PySigmoidPolynomial {
            inner: SigmoidPolynomial { c0, c1, c2 },
        })
    }

    /// The constant reflectance ``r`` in [0, 1] (0 and 1 take c₂ = ∓inf).
    #[classmethod]
    fn constant(_cls: &Bound<'_, PyType>, r: f64) -> PyResult<Self> {
        Ok(PySigmoidPolynomial {
            inner: SigmoidPolynomial::constant(r).or_value_error("SigmoidPolynomial.constant")?,
        })
    }

    /// R(λ) at ``wavelengths`` in nm (any shape).
    fn eval<'py>(
        &self,
        py: Python<'py>,
        wavelengths: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let p = self.inner;
        let w = arrays::scalars(wavelengths, "wavelengths")?;
        arrays::map1(py, "SigmoidPolynomial.eval", &w, None, |a, o| {
            o[0] = p.eval(a[0]);
            Ok(())
        })
    }

    /// The largest value over [``lo``, ``hi``] nm.
    fn max_value(&self, lo: f64, hi: f64) -> f64 {
        self.inner.max_value(lo, hi)
    }

    /// The reflectance sampled on ``shape`` (``(start, end, interval)`` nm or
    /// colour's ``SpectralShape``), as a ``Spectrum``.
    fn to_spectrum(&self, shape: &Bound<'_, PyAny>) -> PyResult<PySpectrum> {
        const NAME: &str = "SigmoidPolynomial.to_spectrum";
        let s = shape_arg(shape, NAME)?;
        Ok(PySpectrum {
            inner: self.inner.to_spectrum(s).or_value_error(NAME)?,
        })
    }

    /// (c₀, c₁, c₂).
    #[getter]
    fn coefficients(&self) -> (f64, f64, f64) {
        (self.inner.c0, self.inner.c1, self.inner.c2)
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyType>, (f64, f64, f64))> {
        let p = slf.get().inner;
        Ok((slf.get_type(), (p.c0, p.c1, p.c2)))
    }

    fn __repr__(&self) -> String {
        let p = self.inner;
        format!("SigmoidPolynomial({}, {}, {})", p.c0, p.c1, p.c2)
    }
}

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let sub = crate::submodule(m, "recovery")?;
    sub.add_class::<PyFitter>()?;
    sub.add_class::<PySigmoidPolynomial>()?;
    sub.add("DELTA_E_TOLERANCE", DELTA_E_TOLERANCE)?;
    Ok(())
}
