//! Spectral arguments: the package's own `Spectrum` and `MultiSpectrum`,
//! colour-science's `SpectralDistribution` and `MultiSpectralDistributions`
//! (read through `.wavelengths`, `.values`, `.interpolator`,
//! `.extrapolator_kwargs`, without importing colour), a
//! `(wavelengths, values)` pair, or a dataset name; observers and
//! illuminants by colour-science's names and the CLI's short ones.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use tristimulus::colorimetry::Observer;
use tristimulus::spectrum::{Extrapolator, Interpolator, MultiSpectrum, Spectrum};

use crate::arrays;
use crate::errors::OrValueError;

/// A spectral power distribution: values at increasing wavelengths (nm),
/// with the interpolator and extrapolator it is resampled by.
///
/// ``Spectrum(values, wavelengths, interpolator=None, extrapolator=None)``
/// mirrors ``colour.SpectralDistribution(data, domain)``: ``interpolator`` is
/// ``"sprague"``, ``"cubic"``, ``"linear"`` or ``None`` (CIE 167:2005's
/// choice: Sprague on regular data, else the cubic spline); ``extrapolator``
/// is ``"constant"`` (the default, CIE 015:2018), ``"linear"`` or ``"zero"``.
#[pyclass(name = "Spectrum", module = "tristimulus._tristimulus", frozen)]
#[derive(Clone)]
pub struct PySpectrum {
    /// The library's spectrum.
    pub inner: Spectrum,
}

/// Several spectra on one set of wavelengths (colour-matching functions,
/// a batch of reflectances), with labels.
///
/// ``MultiSpectrum(values, wavelengths, labels=None)``: ``values`` of shape
/// ``(len(wavelengths), n)``, as ``colour.MultiSpectralDistributions``.
#[pyclass(name = "MultiSpectrum", module = "tristimulus._tristimulus", frozen)]
#[derive(Clone)]
pub struct PyMultiSpectrum {
    /// The library's spectra.
    pub inner: MultiSpectrum,
}

/// An interpolator given by name (``"sprague"``, ``"cubic"``, ``"linear"``,
/// ``"cie167"``) or as colour-science's class (read by its ``__name__``).
pub fn interpolator_arg(obj: &Bound<'_, PyAny>, function: &str) -> PyResult<Interpolator> {
    let name: String = if let Ok(s) = obj.cast::<PyString>() {
        s.to_cow()?.into_owned()
    } else {
        obj.getattr("__name__")
            .and_then(|n| n.extract())
            .map_err(|_| {
                crate::errors::invalid(
                    function,
                    "interpolator: expected a name or colour's interpolator class",
                )
            })?
    };
    let known = match name.as_str() {
        "SpragueInterpolator" => "sprague",
        "CubicSplineInterpolator" => "cubic",
        "LinearInterpolator" => "linear",
        other if other.ends_with("Interpolator") => {
            return Err(crate::errors::invalid(
                function,
                format!(
                    "interpolator {other} is not supported; tristimulus has SpragueInterpolator, \
                     CubicSplineInterpolator and LinearInterpolator"
                ),
            ));
        }
        other => other,
    };
    Interpolator::from_name(known).or_value_error(function)
}

/// An extrapolator by name, or from colour-science's `extrapolator_kwargs`
/// (`{"method": "Constant" | "Linear", "left": ..., "right": ...}`).
pub fn extrapolator_arg(obj: &Bound<'_, PyAny>, function: &str) -> PyResult<Extrapolator> {
    if let Ok(s) = obj.cast::<PyString>() {
        return Extrapolator::from_name(&s.to_cow()?).or_value_error(function);
    }
    let kwargs = obj.cast::<PyDict>().map_err(|_| {
        crate::errors::invalid(
            function,
            "extrapolator: expected a name or colour's extrapolator_kwargs",
        )
    })?;
    let method: String = match kwargs.get_item("method")? {
        Some(m) => m.extract()?,
        None => "Constant".into(),
    };
    let side = |key: &str| -> PyResult<Option<f64>> {
        match kwargs.get_item(key)? {
            Some(v) if !v.is_none() => Ok(Some(v.extract()?)),
            _ => Ok(None),
        }
    };
    match (side("left")?, side("right")?) {
        (None, None) => {
            Extrapolator::from_name(&method.to_ascii_lowercase()).or_value_error(function)
        }
        (Some(left), Some(right)) => Ok(Extrapolator::Fill { left, right }),
        _ => Err(crate::errors::invalid(
            function,
            "extrapolator: left and right must both be given or both be None",
        )),
    }
}

/// The interpolator and extrapolator a colour-science signal carries, if any.
fn colour_methods(
    obj: &Bound<'_, PyAny>,
    function: &str,
) -> PyResult<(Option<Interpolator>, Option<Extrapolator>)> {
    let interpolator = match obj.getattr("interpolator") {
        Ok(i) if !i.is_none() && !i.is_instance_of::<PyString>() => {
            Some(interpolator_arg(&i, function)?)
        }
        _ => None,
    };
    let extrapolator = match obj.getattr("extrapolator_kwargs") {
        Ok(k) if k.is_instance_of::<PyDict>() => Some(extrapolator_arg(&k, function)?),
        _ => None,
    };
    Ok((interpolator, extrapolator))
}

fn float_vec(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    Ok(arrays::scalars(obj, name)?.as_slice().to_vec())
}

/// A spectrum argument: `Spectrum`, an object with `.wavelengths` and
/// `.values` (colour's `SpectralDistribution`, honouring its interpolator
/// and extrapolator), a `(wavelengths, values)` pair, or a dataset name.
pub fn spectrum_arg(obj: &Bound<'_, PyAny>, name: &str, function: &str) -> PyResult<Spectrum> {
    if let Ok(s) = obj.cast::<PySpectrum>() {
        return Ok(s.get().inner.clone());
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Spectrum::named(&s.to_cow()?).or_value_error(function);
    }
    if let (Ok(w), Ok(v)) = (obj.getattr("wavelengths"), obj.getattr("values")) {
        let spectrum = Spectrum::new(float_vec(&w, name)?, float_vec(&v, name)?)
            .map_err(|e| crate::errors::invalid(function, format!("{name}: {e}")))?;
        let (i, e) = colour_methods(obj, function)?;
        let spectrum = match i {
            Some(i) => spectrum.with_interpolator(i),
            None => spectrum,
        };
        return Ok(match e {
            Some(e) => spectrum.with_extrapolator(e),
            None => spectrum,
        });
    }
    if let Ok(t) = obj.cast::<PyTuple>() {
        if t.len() == 2 {
            return Spectrum::new(
                float_vec(&t.get_item(0)?, name)?,
                float_vec(&t.get_item(1)?, name)?,
            )
            .map_err(|e| crate::errors::invalid(function, format!("{name}: {e}")));
        }
    }
    Err(PyValueError::new_err(format!(
        "{function}: {name}: expected a Spectrum, a colour SpectralDistribution, a \
         (wavelengths, values) pair or a dataset name"
    )))
}

/// Several spectra: `MultiSpectrum`, colour's `MultiSpectralDistributions`
/// (`.wavelengths`, `.values` of shape `(n_wavelengths, n)`, `.labels`), a
/// `(wavelengths, values)` pair with values `(n_wavelengths, n)`, or a
/// dataset name.
pub fn multi_arg(obj: &Bound<'_, PyAny>, name: &str, function: &str) -> PyResult<MultiSpectrum> {
    if let Ok(s) = obj.cast::<PyMultiSpectrum>() {
        return Ok(s.get().inner.clone());
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return MultiSpectrum::named(&s.to_cow()?).or_value_error(function);
    }
    let (w, v, labels, methods) = if let (Ok(w), Ok(v)) =
        (obj.getattr("wavelengths"), obj.getattr("values"))
    {
        let labels: Option<Vec<String>> = obj.getattr("labels").ok().and_then(|l| l.extract().ok());
        (w, v, labels, Some(colour_methods(obj, function)?))
    } else if let Ok(t) = obj.cast::<PyTuple>() {
        if t.len() != 2 {
            return Err(crate::errors::invalid(
                function,
                format!("{name}: expected a (wavelengths, values) pair"),
            ));
        }
        (t.get_item(0)?, t.get_item(1)?, None, None)
    } else {
        return Err(PyValueError::new_err(format!(
            "{function}: {name}: expected a MultiSpectrum, a colour MultiSpectralDistributions, a \
             (wavelengths, values) pair or a dataset name"
        )));
    };
    let wavelengths = float_vec(&w, name)?;
    let values = arrays::scalars(&v, name)?;
    let (rows, cols) = match values.lead.as_slice() {
        [r, c] => (*r, *c),
        [r] => (*r, 1),
        other => {
            return Err(crate::errors::invalid(
                function,
                format!(
                    "{name}: values must be (wavelengths, n), got {} axes",
                    other.len()
                ),
            ));
        }
    };
    if rows != wavelengths.len() {
        return Err(crate::errors::invalid(
            function,
            format!(
                "{name}: {rows} rows of values for {} wavelengths",
                wavelengths.len()
            ),
        ));
    }
    let data = values.as_slice();
    let columns: Vec<Vec<f64>> = (0..cols)
        .map(|j| (0..rows).map(|i| data[i * cols + j]).collect())
        .collect();
    let labels = labels
        .filter(|l| l.len() == cols)
        .unwrap_or_else(|| (0..cols).map(|j| j.to_string()).collect());
    let multi = MultiSpectrum::new(wavelengths, columns, labels)
        .map_err(|e| crate::errors::invalid(function, format!("{name}: {e}")))?;
    Ok(match methods {
        Some((i, e)) => {
            let multi = match i {
                Some(i) => multi.with_interpolator(i),
                None => multi,
            };
            match e {
                Some(e) => multi.with_extrapolator(e),
                None => multi,
            }
        }
        None => multi,
    })
}

/// An observer: a name (`"CIE 1931 2 Degree Standard Observer"`,
/// `"cie1931-2"`), or three colour-matching functions in any form
/// [`multi_arg`] reads.
pub fn observer_arg(obj: &Bound<'_, PyAny>, function: &str) -> PyResult<Observer> {
    if let Ok(s) = obj.cast::<PyString>() {
        return Observer::named(&s.to_cow()?).or_value_error(function);
    }
    let cmfs = multi_arg(obj, "cmfs", function)?;
    let name = obj
        .getattr("name")
        .and_then(|n| n.extract::<String>())
        .unwrap_or_else(|_| "cmfs".to_string());
    Observer::from_cmfs(&name, cmfs).or_value_error(function)
}

#[pymethods]
impl PySpectrum {
    #[new]
    #[pyo3(signature = (values, wavelengths, interpolator=None, extrapolator=None))]
    fn py_new(
        values: &Bound<'_, PyAny>,
        wavelengths: &Bound<'_, PyAny>,
        interpolator: Option<&Bound<'_, PyAny>>,
        extrapolator: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const F: &str = "Spectrum";
        let mut inner = Spectrum::new(
            float_vec(wavelengths, "wavelengths")?,
            float_vec(values, "values")?,
        )
        .or_value_error(F)?;
        if let Some(i) = interpolator {
            inner = inner.with_interpolator(interpolator_arg(i, F)?);
        }
        if let Some(e) = extrapolator {
            inner = inner.with_extrapolator(extrapolator_arg(e, F)?);
        }
        Ok(PySpectrum { inner })
    }

    /// The wavelengths, nm (a new float64 array).
    #[getter]
    fn wavelengths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        arrays::from_vec(py, self.inner.wavelengths().to_vec(), &[self.inner.len()])
    }

    /// The values (a new float64 array).
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        arrays::from_vec(py, self.inner.values().to_vec(), &[self.inner.len()])
    }

    /// The interpolator's name.
    #[getter]
    fn interpolator(&self) -> &'static str {
        self.inner.interpolator().name()
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }

    fn __repr__(&self) -> String {
        let (a, b) = self.inner.range();
        format!(
            "Spectrum({} values, {a}–{b} nm, interpolator {:?})",
            self.inner.len(),
            self.inner.interpolator().name()
        )
    }
}

#[pymethods]
impl PyMultiSpectrum {
    #[new]
    #[pyo3(signature = (values, wavelengths, labels=None))]
    fn py_new(
        values: &Bound<'_, PyAny>,
        wavelengths: &Bound<'_, PyAny>,
        labels: Option<Vec<String>>,
    ) -> PyResult<Self> {
        let pair = PyTuple::new(values.py(), [wavelengths, values])?;
        let mut inner = multi_arg(pair.as_any(), "values", "MultiSpectrum")?;
        if let Some(labels) = labels {
            let columns: Vec<Vec<f64>> = (0..inner.n_columns())
                .map(|j| inner.values(j).unwrap_or(&[]).to_vec())
                .collect();
            inner = MultiSpectrum::new(inner.wavelengths().to_vec(), columns, labels)
                .or_value_error("MultiSpectrum")?;
        }
        Ok(PyMultiSpectrum { inner })
    }

    /// The wavelengths, nm.
    #[getter]
    fn wavelengths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        arrays::from_vec(
            py,
            self.inner.wavelengths().to_vec(),
            &[self.inner.wavelengths().len()],
        )
    }

    /// The values, shape `(len(wavelengths), n)`.
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let rows = self.inner.wavelengths().len();
        let cols = self.inner.n_columns();
        let mut out = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            for j in 0..cols {
                out.push(self.inner.values(j).map_or(f64::NAN, |c| c[i]));
            }
        }
        arrays::from_vec(py, out, &[rows, cols])
    }

    /// The labels of the columns.
    #[getter]
    fn labels(&self) -> Vec<String> {
        self.inner.labels().to_vec()
    }

    fn __repr__(&self) -> String {
        format!(
            "MultiSpectrum({} × {} values, labels {:?})",
            self.inner.wavelengths().len(),
            self.inner.n_columns(),
            self.inner.labels()
        )
    }
}

/// Registers the classes.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySpectrum>()?;
    m.add_class::<PyMultiSpectrum>()?;
    Ok(())
}
