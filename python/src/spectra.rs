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
use tristimulus::spectrum::{Extrapolator, Interpolator, MultiSpectrum, SpectralShape, Spectrum};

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

/// A spectral shape argument: colour-science's `SpectralShape` (read
/// duck-typed through `.start`, `.end`, `.interval`), the package's
/// `SpectralShape`, or a `(start, end, interval)` tuple or list.
pub fn shape_arg(obj: &Bound<'_, PyAny>, function: &str) -> PyResult<SpectralShape> {
    if let Ok(s) = obj.cast::<PySpectralShape>() {
        return Ok(s.get().inner);
    }
    let parts: Option<[f64; 3]> = if let (Ok(a), Ok(b), Ok(c)) = (
        obj.getattr("start"),
        obj.getattr("end"),
        obj.getattr("interval"),
    ) {
        match (a.extract::<f64>(), b.extract::<f64>(), c.extract::<f64>()) {
            (Ok(a), Ok(b), Ok(c)) => Some([a, b, c]),
            _ => None,
        }
    } else {
        obj.extract::<Vec<f64>>()
            .ok()
            .and_then(|v| <[f64; 3]>::try_from(v).ok())
    };
    let [start, end, interval] = parts.ok_or_else(|| {
        crate::errors::invalid(
            function,
            "shape: expected a SpectralShape (.start, .end, .interval) or a (start, end, interval) tuple",
        )
    })?;
    SpectralShape::new(start, end, interval).or_value_error(function)
}

/// An optional interpolator argument (`None` → the spectrum's own rule).
fn opt_interpolator(
    obj: Option<&Bound<'_, PyAny>>,
    function: &str,
) -> PyResult<Option<Interpolator>> {
    match obj {
        Some(o) if !o.is_none() => Ok(Some(interpolator_arg(o, function)?)),
        _ => Ok(None),
    }
}

/// colour-science's `interpolator_kwargs`: the interpolators tristimulus has
/// take none, so only `None` or an empty dict is accepted.
fn no_kwargs(obj: Option<&Bound<'_, PyAny>>, what: &str, function: &str) -> PyResult<()> {
    match obj {
        None => Ok(()),
        Some(o) if o.is_none() => Ok(()),
        Some(o) => match o.cast::<PyDict>() {
            Ok(d) if d.is_empty() => Ok(()),
            _ => Err(crate::errors::invalid(
                function,
                format!("{what} is not supported (the interpolators here take no options)"),
            )),
        },
    }
}

/// colour-science's `(extrapolator, extrapolator_kwargs)` pair: a name
/// (`"constant"`, `"linear"`, `"zero"`) or colour's `Extrapolator` class,
/// with its `{"method", "left", "right"}` options.
fn opt_extrapolator(
    extrapolator: Option<&Bound<'_, PyAny>>,
    kwargs: Option<&Bound<'_, PyAny>>,
    function: &str,
) -> PyResult<Option<Extrapolator>> {
    if let Some(k) = kwargs.filter(|k| !k.is_none()) {
        return Ok(Some(extrapolator_arg(k, function)?));
    }
    match extrapolator {
        Some(e) if !e.is_none() => {
            if e.is_instance_of::<PyString>() {
                Ok(Some(extrapolator_arg(e, function)?))
            } else {
                // colour's Extrapolator class without options: its default.
                let name: String = e
                    .getattr("__name__")
                    .and_then(|n| n.extract())
                    .unwrap_or_default();
                if name == "Extrapolator" {
                    Ok(Some(Extrapolator::Constant))
                } else {
                    Err(crate::errors::invalid(
                        function,
                        "extrapolator: expected a name or colour's Extrapolator",
                    ))
                }
            }
        }
        _ => Ok(None),
    }
}

/// An extrapolator as `Spectrum(..., extrapolator=...)` takes it back
/// (for pickling): a name or colour's `extrapolator_kwargs`.
fn extrapolator_spec<'py>(py: Python<'py>, e: Extrapolator) -> PyResult<Bound<'py, PyAny>> {
    Ok(match e {
        Extrapolator::Constant => PyString::new(py, "constant").into_any(),
        Extrapolator::Linear => PyString::new(py, "linear").into_any(),
        Extrapolator::Fill { left, right } => {
            let d = PyDict::new(py);
            d.set_item("method", "Constant")?;
            d.set_item("left", left)?;
            d.set_item("right", right)?;
            d.into_any()
        }
    })
}

fn extrapolator_name(e: Extrapolator) -> String {
    match e {
        Extrapolator::Constant => "constant".into(),
        Extrapolator::Linear => "linear".into(),
        Extrapolator::Fill { left, right } => format!("fill({left}, {right})"),
    }
}

/// Values as a Python float for a scalar input, else an array of the input's shape.
pub fn shaped<'py>(
    py: Python<'py>,
    values: Vec<f64>,
    lead: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    if lead.is_empty() {
        let v = values.first().copied().unwrap_or(f64::NAN);
        return Ok(pyo3::types::PyFloat::new(py, v).into_any());
    }
    arrays::from_vec(py, values, lead)
}

/// A grid of regularly spaced wavelengths, colour-science's `SpectralShape`.
///
/// ``SpectralShape(start, end, interval)`` in nm; ``wavelengths`` gives
/// ``start, start + interval, …`` up to ``end`` (numpy.linspace over the
/// count, as colour-science). Raises ValueError for a non-positive or
/// non-finite bound or interval, or ``end < start``.
#[pyclass(name = "SpectralShape", module = "tristimulus._tristimulus", frozen)]
#[derive(Clone)]
pub struct PySpectralShape {
    /// The library's shape.
    pub inner: SpectralShape,
}

#[pymethods]
impl PySpectralShape {
    #[new]
    fn py_new(start: f64, end: f64, interval: f64) -> PyResult<Self> {
        Ok(PySpectralShape {
            inner: SpectralShape::new(start, end, interval).or_value_error("SpectralShape")?,
        })
    }

    /// The first wavelength, nm.
    #[getter]
    fn start(&self) -> f64 {
        self.inner.start()
    }

    /// The last wavelength, nm.
    #[getter]
    fn end(&self) -> f64 {
        self.inner.end()
    }

    /// The interval, nm.
    #[getter]
    fn interval(&self) -> f64 {
        self.inner.interval()
    }

    /// The wavelengths, nm (float64 array).
    #[getter]
    fn wavelengths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let w = self.inner.wavelengths();
        let n = w.len();
        arrays::from_vec(py, w, &[n])
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }

    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        PyTuple::new(
            py,
            [self.inner.start(), self.inner.end(), self.inner.interval()],
        )?
        .as_any()
        .try_iter()
        .map(|i| i.into_any())
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        shape_arg(other, "SpectralShape").is_ok_and(|o| o == self.inner)
    }

    fn __hash__(&self) -> u64 {
        let mut h = 0xcbf29ce484222325u64;
        for v in [self.inner.start(), self.inner.end(), self.inner.interval()] {
            h = (h ^ v.to_bits()).wrapping_mul(0x100000001b3);
        }
        h
    }

    fn __repr__(&self) -> String {
        format!(
            "SpectralShape({}, {}, {})",
            self.inner.start(),
            self.inner.end(),
            self.inner.interval()
        )
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let s = slf.get().inner;
        PyTuple::new(
            py,
            [
                slf.get_type().into_any(),
                PyTuple::new(py, [s.start(), s.end(), s.interval()])?.into_any(),
            ],
        )
        .map(|t| t.into_any())
    }
}

fn shape_object(
    py: Python<'_>,
    shape: Option<SpectralShape>,
) -> PyResult<Option<Py<PySpectralShape>>> {
    shape
        .map(|inner| Py::new(py, PySpectralShape { inner }))
        .transpose()
}

/// The other operand of spectrum arithmetic.
enum Operand {
    Scalar(f64),
    Values(Vec<f64>),
    Spectrum(Spectrum),
}

fn operand(a: &Bound<'_, PyAny>, n: usize, function: &str) -> PyResult<Operand> {
    if let Ok(v) = a.extract::<f64>() {
        return Ok(Operand::Scalar(v));
    }
    if a.cast::<PySpectrum>().is_ok() || a.hasattr("wavelengths")? || a.is_instance_of::<PyString>()
    {
        return Ok(Operand::Spectrum(spectrum_arg(a, "a", function)?));
    }
    if let Ok(t) = a.cast::<PyTuple>() {
        if t.len() == 2 && n != 2 {
            return Ok(Operand::Spectrum(spectrum_arg(a, "a", function)?));
        }
    }
    let v = float_vec(a, "a")?;
    if v.len() != n {
        return Err(crate::errors::invalid(
            function,
            format!("a: {} values for a spectrum of {n}", v.len()),
        ));
    }
    Ok(Operand::Values(v))
}

fn operation(op: &str, function: &str) -> PyResult<fn(f64, f64) -> f64> {
    Ok(match op {
        "+" => |a, b| a + b,
        "-" => |a, b| a - b,
        "*" => |a, b| a * b,
        "/" => |a, b| a / b,
        "**" => f64::powf,
        other => {
            return Err(crate::errors::invalid(
                function,
                format!("operation {other:?}: expected \"+\", \"-\", \"*\", \"/\" or \"**\""),
            ));
        }
    })
}

impl PySpectrum {
    fn apply(
        &self,
        a: &Bound<'_, PyAny>,
        op: &str,
        reflected: bool,
        function: &str,
    ) -> PyResult<PySpectrum> {
        let f = operation(op, function)?;
        let s = &self.inner;
        let inner = match operand(a, s.len(), function)? {
            Operand::Scalar(k) if op == "*" => s.scaled(k).or_value_error(function)?,
            Operand::Scalar(k) if reflected => s.map(|v| f(k, v)).or_value_error(function)?,
            Operand::Scalar(k) => s.map(|v| f(v, k)).or_value_error(function)?,
            Operand::Values(v) => {
                let values: Vec<f64> = s
                    .values()
                    .iter()
                    .zip(&v)
                    .map(|(&x, &y)| if reflected { f(y, x) } else { f(x, y) })
                    .collect();
                Spectrum::new(s.wavelengths().to_vec(), values)
                    .or_value_error(function)?
                    .with_interpolator(s.interpolator())
                    .with_extrapolator(s.extrapolator())
            }
            Operand::Spectrum(other) if reflected => {
                let r = other.zip_with(s, f).or_value_error(function)?;
                r.with_interpolator(s.interpolator())
                    .with_extrapolator(s.extrapolator())
            }
            Operand::Spectrum(other) => match op {
                "+" => s.try_add(&other),
                "-" => s.try_sub(&other),
                "*" => s.try_mul(&other),
                "/" => s.try_div(&other),
                _ => s.zip_with(&other, f),
            }
            .or_value_error(function)?,
        };
        Ok(PySpectrum { inner })
    }

    fn values_at<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
        function: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let at = arrays::scalars(wavelength, "wavelength")?;
        let values = self.inner.sample(at.as_slice()).or_value_error(function)?;
        shaped(py, values, &at.lead)
    }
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
        if let Some(i) = opt_interpolator(interpolator, F)? {
            inner = inner.with_interpolator(i);
        }
        if let Some(e) = extrapolator.filter(|e| !e.is_none()) {
            inner = inner.with_extrapolator(extrapolator_arg(e, F)?);
        }
        Ok(PySpectrum { inner })
    }

    /// The built-in dataset of this name (``"D65"``, ``"A"``, ``"FL11"``,
    /// ``"cie1924-photopic"``, ``"colorchecker-ohta/dark skin"``, or
    /// colour-science's keys), with the interpolator colour-science gives it
    /// (linear for illuminants). Raises ValueError for an unknown name or a
    /// dataset of several columns (see ``MultiSpectrum.named``).
    #[staticmethod]
    fn named(name: &str) -> PyResult<Self> {
        Ok(PySpectrum {
            inner: Spectrum::named(name).or_value_error("Spectrum.named")?,
        })
    }

    /// The one spectrum of a CSV file (wavelength, value; an optional
    /// header). Raises ValueError for a file of several value columns, an
    /// unreadable file or malformed numbers (naming the line).
    #[staticmethod]
    fn from_csv(path: std::path::PathBuf) -> PyResult<Self> {
        Ok(PySpectrum {
            inner: Spectrum::from_csv(path).or_value_error("Spectrum.from_csv")?,
        })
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

    /// The interpolator's name (``"cie167"``, ``"linear"``, ``"sprague"``, ``"cubic"``).
    #[getter]
    fn interpolator(&self) -> &'static str {
        self.inner.interpolator().name()
    }

    /// The extrapolator: ``"constant"``, ``"linear"`` or ``"fill(left, right)"``.
    #[getter]
    fn extrapolator(&self) -> String {
        extrapolator_name(self.inner.extrapolator())
    }

    /// colour-science's ``sd.shape``: first and last wavelengths with the
    /// least interval (for irregular data too); None for a single sample.
    #[getter]
    fn shape(&self, py: Python<'_>) -> PyResult<Option<Py<PySpectralShape>>> {
        shape_object(py, self.inner.bounding_shape())
    }

    /// The least interval between neighbouring wavelengths, nm.
    #[getter]
    fn interval(&self) -> f64 {
        self.inner.interval()
    }

    /// The regular grid the samples lie on, or None when they are irregular.
    fn regular_shape(&self, py: Python<'_>) -> PyResult<Option<Py<PySpectralShape>>> {
        shape_object(py, self.inner.shape())
    }

    /// True when every interval is bit-for-bit the same (colour-science's
    /// ``sd.is_uniform()``).
    fn is_uniform(&self) -> bool {
        self.inner.is_regular()
    }

    /// The wavelength (nm) and value of the largest sample (the first of equals).
    fn peak(&self) -> (f64, f64) {
        self.inner.peak()
    }

    /// The value at one wavelength (nm), interpolated or extrapolated with
    /// the spectrum's own methods. Raises ValueError for a non-finite
    /// wavelength or an interpolator that cannot serve the data.
    fn value_at(&self, wavelength: f64) -> PyResult<f64> {
        self.inner
            .value_at(wavelength)
            .or_value_error("Spectrum.value_at")
    }

    /// The values at ``wavelength`` (nm, any shape; a float for a scalar),
    /// the interpolant built once: colour-science's ``sd[wavelength]``.
    fn sample<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.values_at(py, wavelength, "Spectrum.sample")
    }

    /// The same values through the library's reusable evaluator (any order
    /// of wavelengths; never fails once built): ``sd(wavelength)``.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let at = arrays::scalars(wavelength, "wavelength")?;
        let e = self.inner.evaluator().or_value_error("Spectrum.evaluate")?;
        let mut out = vec![0.0; at.count()];
        e.values(at.as_slice(), &mut out);
        shaped(py, out, &at.lead)
    }

    fn __call__<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.evaluate(py, wavelength)
    }

    fn __getitem__<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.values_at(py, wavelength, "Spectrum.__getitem__")
    }

    /// Resampled onto ``shape`` within the data's range (colour-science's
    /// ``sd.interpolate(shape, interpolator=None)``): ``interpolator`` a name
    /// or colour's class; None keeps a linear spectrum linear and otherwise
    /// takes CIE 167's choice (Sprague on regular data, else the cubic spline).
    /// Raises ValueError when the interpolator cannot serve the data (Sprague
    /// on irregular data, too few samples) or the shape misses the data.
    #[pyo3(signature = (shape, interpolator=None, interpolator_kwargs=None))]
    fn interpolate(
        &self,
        shape: &Bound<'_, PyAny>,
        interpolator: Option<&Bound<'_, PyAny>>,
        interpolator_kwargs: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const F: &str = "Spectrum.interpolate";
        no_kwargs(interpolator_kwargs, "interpolator_kwargs", F)?;
        let inner = self
            .inner
            .interpolate(shape_arg(shape, F)?, opt_interpolator(interpolator, F)?)
            .or_value_error(F)?;
        Ok(PySpectrum { inner })
    }

    /// Extended beyond the data towards ``shape``'s bounds by the data's
    /// least interval (colour-science's ``sd.extrapolate``): ``extrapolator``
    /// a name (``"constant"``, ``"linear"``, ``"zero"``) or colour's class,
    /// ``extrapolator_kwargs`` colour's ``{"method", "left", "right"}``.
    #[pyo3(signature = (shape, extrapolator=None, extrapolator_kwargs=None))]
    fn extrapolate(
        &self,
        shape: &Bound<'_, PyAny>,
        extrapolator: Option<&Bound<'_, PyAny>>,
        extrapolator_kwargs: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const F: &str = "Spectrum.extrapolate";
        let e = opt_extrapolator(extrapolator, extrapolator_kwargs, F)?;
        let inner = self
            .inner
            .extrapolate(shape_arg(shape, F)?, e)
            .or_value_error(F)?;
        Ok(PySpectrum { inner })
    }

    /// Interpolated onto ``shape`` then extrapolated to its bounds
    /// (colour-science's ``sd.align``).
    #[pyo3(signature = (shape, interpolator=None, interpolator_kwargs=None, extrapolator=None, extrapolator_kwargs=None))]
    fn align(
        &self,
        shape: &Bound<'_, PyAny>,
        interpolator: Option<&Bound<'_, PyAny>>,
        interpolator_kwargs: Option<&Bound<'_, PyAny>>,
        extrapolator: Option<&Bound<'_, PyAny>>,
        extrapolator_kwargs: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const F: &str = "Spectrum.align";
        no_kwargs(interpolator_kwargs, "interpolator_kwargs", F)?;
        let i = opt_interpolator(interpolator, F)?;
        let e = opt_extrapolator(extrapolator, extrapolator_kwargs, F)?;
        let inner = self
            .inner
            .align(shape_arg(shape, F)?, i, e)
            .or_value_error(F)?;
        Ok(PySpectrum { inner })
    }

    /// The samples within ``shape``'s bounds, not resampled (colour-science's ``sd.trim``).
    fn trim(&self, shape: &Bound<'_, PyAny>) -> PyResult<Self> {
        const F: &str = "Spectrum.trim";
        Ok(PySpectrum {
            inner: self.inner.trim(shape_arg(shape, F)?).or_value_error(F)?,
        })
    }

    /// Scaled so that its largest value is ``factor`` (colour-science's
    /// ``sd.normalise``). Raises ValueError when the largest value is 0.
    #[pyo3(signature = (factor=1.0))]
    fn normalise(&self, factor: f64) -> PyResult<Self> {
        Ok(PySpectrum {
            inner: self
                .inner
                .normalise(factor)
                .or_value_error("Spectrum.normalise")?,
        })
    }

    /// ``self <operation> a`` (colour-science's ``arithmetical_operation``),
    /// ``operation`` one of ``"+"``, ``"-"``, ``"*"``, ``"/"``, ``"**"``;
    /// ``a`` a number, an array of one value per sample, or another spectrum.
    ///
    /// Differs from colour-science on purpose with another spectrum: the
    /// result keeps this spectrum's wavelengths within ``a``'s range, ``a``
    /// interpolated there (colour-science extrapolates ``a`` over the union
    /// of the domains and leaves NaN where the two do not share
    /// wavelengths). Raises ValueError when the ranges do not overlap or a
    /// result is not finite (division by zero).
    fn arithmetical_operation(&self, a: &Bound<'_, PyAny>, operation: &str) -> PyResult<Self> {
        self.apply(a, operation, false, "Spectrum.arithmetical_operation")
    }

    fn __add__(&self, a: &Bound<'_, PyAny>) -> PyResult<Self> {
        self.apply(a, "+", false, "Spectrum.__add__")
    }
    fn __radd__(&self, a: &Bound<'_, PyAny>) -> PyResult<Self> {
        self.apply(a, "+", true, "Spectrum.__radd__")
    }
    fn __sub__(&self, a: &Bound<'_, PyAny>) -> PyResult<Self> {
        self.apply(a, "-", false, "Spectrum.__sub__")
    }
    fn __rsub__(&self, a: &Bound<'_, PyAny>) -> PyResult<Self> {
        self.apply(a, "-", true, "Spectrum.__rsub__")
    }
    fn __mul__(&self, a: &Bound<'_, PyAny>) -> PyResult<Self> {
        self.apply(a, "*", false, "Spectrum.__mul__")
    }
    fn __rmul__(&self, a: &Bound<'_, PyAny>) -> PyResult<Self> {
        self.apply(a, "*", true, "Spectrum.__rmul__")
    }
    fn __truediv__(&self, a: &Bound<'_, PyAny>) -> PyResult<Self> {
        self.apply(a, "/", false, "Spectrum.__truediv__")
    }
    fn __rtruediv__(&self, a: &Bound<'_, PyAny>) -> PyResult<Self> {
        self.apply(a, "/", true, "Spectrum.__rtruediv__")
    }
    fn __pow__(&self, a: &Bound<'_, PyAny>, _modulo: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        self.apply(a, "**", false, "Spectrum.__pow__")
    }
    fn __neg__(&self) -> PyResult<Self> {
        Ok(PySpectrum {
            inner: self.inner.scaled(-1.0).or_value_error("Spectrum.__neg__")?,
        })
    }

    /// A copy (spectra are immutable; colour-science's ``sd.copy()``).
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PySpectrum>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }

    fn __repr__(&self) -> String {
        let (a, b) = self.inner.range();
        format!(
            "Spectrum({} values, {a}–{b} nm, interpolator {:?}, extrapolator {:?})",
            self.inner.len(),
            self.inner.interpolator().name(),
            extrapolator_name(self.inner.extrapolator())
        )
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let s = &slf.get().inner;
        let args = PyTuple::new(
            py,
            [
                arrays::from_vec(py, s.values().to_vec(), &[s.len()])?,
                arrays::from_vec(py, s.wavelengths().to_vec(), &[s.len()])?,
                PyString::new(py, s.interpolator().name()).into_any(),
                extrapolator_spec(py, s.extrapolator())?,
            ],
        )?;
        PyTuple::new(py, [slf.get_type().into_any(), args.into_any()]).map(|t| t.into_any())
    }
}

impl PyMultiSpectrum {
    fn columns(&self) -> Vec<Vec<f64>> {
        (0..self.inner.n_columns())
            .map(|j| self.inner.values(j).unwrap_or(&[]).to_vec())
            .collect()
    }
}

#[pymethods]
impl PyMultiSpectrum {
    #[new]
    #[pyo3(signature = (values, wavelengths, labels=None, interpolator=None, extrapolator=None))]
    fn py_new(
        values: &Bound<'_, PyAny>,
        wavelengths: &Bound<'_, PyAny>,
        labels: Option<Vec<String>>,
        interpolator: Option<&Bound<'_, PyAny>>,
        extrapolator: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const F: &str = "MultiSpectrum";
        let pair = PyTuple::new(values.py(), [wavelengths, values])?;
        let mut inner = multi_arg(pair.as_any(), "values", F)?;
        if let Some(labels) = labels {
            let columns: Vec<Vec<f64>> = (0..inner.n_columns())
                .map(|j| inner.values(j).unwrap_or(&[]).to_vec())
                .collect();
            inner = MultiSpectrum::new(inner.wavelengths().to_vec(), columns, labels)
                .or_value_error(F)?;
        }
        if let Some(i) = opt_interpolator(interpolator, F)? {
            inner = inner.with_interpolator(i);
        }
        if let Some(e) = extrapolator.filter(|e| !e.is_none()) {
            inner = inner.with_extrapolator(extrapolator_arg(e, F)?);
        }
        Ok(PyMultiSpectrum { inner })
    }

    /// The built-in dataset of this name, all its columns (``"cie1931-2"``,
    /// ``"colorchecker-ohta"``, ``"CIE 1931 2 Degree Standard Observer"``…),
    /// with colour-science's interpolator for it. Raises ValueError for an
    /// unknown name.
    #[staticmethod]
    fn named(name: &str) -> PyResult<Self> {
        Ok(PyMultiSpectrum {
            inner: MultiSpectrum::named(name).or_value_error("MultiSpectrum.named")?,
        })
    }

    /// Spectra that share their wavelengths, as one; ``labels`` default
    /// ``"0"``, ``"1"``…. Raises ValueError when the wavelengths differ.
    #[staticmethod]
    #[pyo3(signature = (spectra, labels=None))]
    fn from_spectra(spectra: Vec<Bound<'_, PyAny>>, labels: Option<Vec<String>>) -> PyResult<Self> {
        const F: &str = "MultiSpectrum.from_spectra";
        let s: Vec<Spectrum> = spectra
            .iter()
            .enumerate()
            .map(|(i, o)| spectrum_arg(o, &format!("spectra[{i}]"), F))
            .collect::<PyResult<_>>()?;
        let labels = labels.unwrap_or_else(|| (0..s.len()).map(|j| j.to_string()).collect());
        Ok(PyMultiSpectrum {
            inner: MultiSpectrum::from_spectra(&s, labels).or_value_error(F)?,
        })
    }

    /// Every column as a ``Spectrum`` (colour-science's ``msds.to_sds()``).
    fn to_spectra(&self) -> Vec<PySpectrum> {
        self.inner
            .to_spectra()
            .into_iter()
            .map(|inner| PySpectrum { inner })
            .collect()
    }

    /// Column ``j`` (an index or a label) as a ``Spectrum``.
    fn column(&self, j: &Bound<'_, PyAny>) -> PyResult<PySpectrum> {
        const F: &str = "MultiSpectrum.column";
        let inner = if let Ok(label) = j.extract::<String>() {
            self.inner.column_by_label(&label)
        } else {
            let i: usize = j
                .extract()
                .map_err(|_| crate::errors::invalid(F, "j: expected an index or a label"))?;
            self.inner.column(i)
        }
        .or_value_error(F)?;
        Ok(PySpectrum { inner })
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

    /// The values, shape ``(len(wavelengths), n)``.
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let rows = self.inner.wavelengths().len();
        let cols = self.inner.n_columns();
        let columns = self.columns();
        let mut out = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            for c in &columns {
                out.push(c.get(i).copied().unwrap_or(f64::NAN));
            }
        }
        arrays::from_vec(py, out, &[rows, cols])
    }

    /// The labels of the columns.
    #[getter]
    fn labels(&self) -> Vec<String> {
        self.inner.labels().to_vec()
    }

    /// The interpolator's name.
    #[getter]
    fn interpolator(&self) -> &'static str {
        self.inner.interpolator().name()
    }

    /// The extrapolator: ``"constant"``, ``"linear"`` or ``"fill(left, right)"``.
    #[getter]
    fn extrapolator(&self) -> String {
        extrapolator_name(self.inner.extrapolator())
    }

    /// colour-science's ``msds.shape`` (first, last wavelength, least interval).
    #[getter]
    fn shape(&self, py: Python<'_>) -> PyResult<Option<Py<PySpectralShape>>> {
        shape_object(py, self.inner.bounding_shape())
    }

    /// The values of every column at ``wavelength`` (nm, any shape):
    /// shape ``wavelength.shape + (n,)``, as colour-science's ``msds[wavelength]``.
    fn sample<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        const F: &str = "MultiSpectrum.sample";
        let at = arrays::scalars(wavelength, "wavelength")?;
        let spectra = self.inner.to_spectra();
        let cols: Vec<Vec<f64>> = spectra
            .iter()
            .map(|s| s.sample(at.as_slice()))
            .collect::<tristimulus::Result<_>>()
            .or_value_error(F)?;
        let n = at.count();
        let mut out = Vec::with_capacity(n * cols.len());
        for i in 0..n {
            for c in &cols {
                out.push(c[i]);
            }
        }
        let mut shape = at.lead.clone();
        shape.push(cols.len());
        arrays::from_vec(py, out, &shape)
    }

    fn __getitem__<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.sample(py, wavelength)
    }

    fn __call__<'py>(
        &self,
        py: Python<'py>,
        wavelength: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.sample(py, wavelength)
    }

    /// Every column resampled onto ``shape`` (see ``Spectrum.interpolate``).
    #[pyo3(signature = (shape, interpolator=None, interpolator_kwargs=None))]
    fn interpolate(
        &self,
        shape: &Bound<'_, PyAny>,
        interpolator: Option<&Bound<'_, PyAny>>,
        interpolator_kwargs: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const F: &str = "MultiSpectrum.interpolate";
        no_kwargs(interpolator_kwargs, "interpolator_kwargs", F)?;
        let inner = self
            .inner
            .interpolate(shape_arg(shape, F)?, opt_interpolator(interpolator, F)?)
            .or_value_error(F)?;
        Ok(PyMultiSpectrum { inner })
    }

    /// Every column extended towards ``shape``'s bounds (see ``Spectrum.extrapolate``).
    #[pyo3(signature = (shape, extrapolator=None, extrapolator_kwargs=None))]
    fn extrapolate(
        &self,
        shape: &Bound<'_, PyAny>,
        extrapolator: Option<&Bound<'_, PyAny>>,
        extrapolator_kwargs: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const F: &str = "MultiSpectrum.extrapolate";
        let e = opt_extrapolator(extrapolator, extrapolator_kwargs, F)?;
        Ok(PyMultiSpectrum {
            inner: self
                .inner
                .extrapolate(shape_arg(shape, F)?, e)
                .or_value_error(F)?,
        })
    }

    /// Every column interpolated then extrapolated onto ``shape`` (colour-science's ``msds.align``).
    #[pyo3(signature = (shape, interpolator=None, interpolator_kwargs=None, extrapolator=None, extrapolator_kwargs=None))]
    fn align(
        &self,
        shape: &Bound<'_, PyAny>,
        interpolator: Option<&Bound<'_, PyAny>>,
        interpolator_kwargs: Option<&Bound<'_, PyAny>>,
        extrapolator: Option<&Bound<'_, PyAny>>,
        extrapolator_kwargs: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        const F: &str = "MultiSpectrum.align";
        no_kwargs(interpolator_kwargs, "interpolator_kwargs", F)?;
        let i = opt_interpolator(interpolator, F)?;
        let e = opt_extrapolator(extrapolator, extrapolator_kwargs, F)?;
        Ok(PyMultiSpectrum {
            inner: self
                .inner
                .align(shape_arg(shape, F)?, i, e)
                .or_value_error(F)?,
        })
    }

    /// The samples within ``shape``'s bounds (colour-science's ``msds.trim``).
    fn trim(&self, shape: &Bound<'_, PyAny>) -> PyResult<Self> {
        const F: &str = "MultiSpectrum.trim";
        Ok(PyMultiSpectrum {
            inner: self.inner.trim(shape_arg(shape, F)?).or_value_error(F)?,
        })
    }

    /// Scaled so that the largest value of all columns is ``factor``
    /// (colour-science's ``msds.normalise``).
    #[pyo3(signature = (factor=1.0))]
    fn normalise(&self, factor: f64) -> PyResult<Self> {
        Ok(PyMultiSpectrum {
            inner: self
                .inner
                .normalise(factor)
                .or_value_error("MultiSpectrum.normalise")?,
        })
    }

    /// A copy (colour-science's ``msds.copy()``).
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyMultiSpectrum>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __len__(&self) -> usize {
        self.inner.wavelengths().len()
    }

    fn __repr__(&self) -> String {
        format!(
            "MultiSpectrum({} × {} values, labels {:?})",
            self.inner.wavelengths().len(),
            self.inner.n_columns(),
            self.inner.labels()
        )
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let me = slf.get();
        let m = &me.inner;
        let args = PyTuple::new(
            py,
            [
                me.values(py)?,
                me.wavelengths(py)?,
                m.labels().to_vec().into_pyobject(py)?.into_any(),
                PyString::new(py, m.interpolator().name()).into_any(),
                extrapolator_spec(py, m.extrapolator())?,
            ],
        )?;
        PyTuple::new(py, [slf.get_type().into_any(), args.into_any()]).map(|t| t.into_any())
    }
}

/// Registers the classes.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySpectrum>()?;
    m.add_class::<PyMultiSpectrum>()?;
    m.add_class::<PySpectralShape>()?;
    Ok(())
}
