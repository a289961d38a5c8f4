//! Chromaticity geometry: dominant and complementary wavelength and purity (top level, colour's names); gamuts, the spectral locus and clipping (submodule `chromaticity`).
//!
//! CIE 015:2018 §9.1–9.2. The dominant wavelength here is exact: where the
//! ray from the white through the colour meets the locus polyline, the
//! wavelength interpolated along the segment it meets. colour-science
//! snaps it to the nearest CMF sample; `SpectralLocus.dominant` in the
//! submodule returns both.

use std::sync::OnceLock;

use pyo3::prelude::*;
use pyo3::types::{PyFloat, PySlice, PyTuple};
use tristimulus::chromaticity::{
    self as chroma, AgainstWhite, Containment, Polygon, SpectralLocus,
};
use tristimulus::colorimetry::Observer;
use tristimulus::spectrum::SpectralShape;
use tristimulus::xyz::Xy;

use crate::arrays::{self, Vectors};
use crate::errors::{self, OrValueError};

/// Containment codes returned by `contains`.
const INSIDE: i64 = 1;
const BOUNDARY: i64 = 0;
const OUTSIDE: i64 = -1;

fn code(c: Containment) -> i64 {
    match c {
        Containment::Inside => INSIDE,
        Containment::OnBoundary => BOUNDARY,
        Containment::Outside => OUTSIDE,
    }
}

/// colour-science's default locus for `dominant_wavelength` and the purity
/// functions: CIE 1931 2° on its default shape, 360–780 nm at 1 nm
/// (`handle_spectral_arguments`), built once (an immutable constant).
fn default_locus() -> &'static SpectralLocus {
    static LOCUS: OnceLock<Option<SpectralLocus>> = OnceLock::new();
    LOCUS
        .get_or_init(|| {
            let observer = Observer::cie1931_2();
            let shape = SpectralShape::new(360.0, 780.0, 1.0).ok()?;
            let cmfs = observer.cmfs().trim(shape).ok()?;
            SpectralLocus::new(&Observer::from_cmfs(observer.name(), cmfs).ok()?).ok()
        })
        .as_ref()
        .unwrap_or_else(|| SpectralLocus::cie1931_2())
}

/// The locus of a `cmfs` argument (None: colour's default, see
/// [`default_locus`]).
enum Locus {
    Default,
    Own(SpectralLocus),
}

impl Locus {
    fn of(cmfs: Option<&Bound<'_, PyAny>>, function: &str) -> PyResult<Locus> {
        match cmfs {
            Some(c) if !c.is_none() => {
                let observer = crate::spectra::observer_arg(c, function)?;
                Ok(Locus::Own(
                    SpectralLocus::new(&observer).or_value_error(function)?,
                ))
            }
            _ => Ok(Locus::Default),
        }
    }

    fn get(&self) -> &SpectralLocus {
        match self {
            Locus::Default => default_locus(),
            Locus::Own(l) => l,
        }
    }
}

/// What a per-colour kernel computes against one white.
#[derive(Clone, Copy)]
enum Ask {
    Dominant,
    Complementary,
    Excitation,
    Colorimetric,
}

fn xy_of(p: &[f64]) -> Xy {
    Xy::new(p[0], p[1])
}

/// Writes the answer of `ask` for `xy` against `a` into `o` (5 values for
/// the wavelengths: wavelength, point, locus point, snapped; 1 for purity).
fn answer(a: &AgainstWhite<'_>, ask: Ask, xy: Xy, o: &mut [f64], snapped: bool) -> arrays::Kernel {
    match ask {
        Ask::Dominant | Ask::Complementary => {
            let d = if matches!(ask, Ask::Dominant) {
                a.dominant(xy)?
            } else {
                a.complementary(xy)?
            };
            o[0] = d.wavelength;
            o[1] = d.point.x;
            o[2] = d.point.y;
            o[3] = d.locus_point.x;
            o[4] = d.locus_point.y;
            if snapped {
                o[5] = d.snapped;
            }
        }
        Ask::Excitation => o[0] = a.excitation_purity(xy)?,
        Ask::Colorimetric => o[0] = a.colorimetric_purity(xy)?,
    }
    Ok(())
}

/// Runs `ask` over `xy` broadcast against `white`, `m` values per colour.
#[allow(clippy::too_many_arguments)]
fn against_many<'py>(
    py: Python<'py>,
    function: &str,
    locus: &SpectralLocus,
    xy: &Vectors<'py>,
    white: &Vectors<'py>,
    (xy_name, white_name): (&str, &str),
    ask: Ask,
    m: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let snapped = m == Some(6);
    if let (Some(w), true) = (white.single(), white.lead.len() <= xy.lead.len()) {
        // One white for all: checked once.
        let a = locus.against(xy_of(w)).or_value_error(function)?;
        return arrays::map_n(py, function, &[(xy, xy_name)], m, |args, o| {
            answer(&a, ask, xy_of(args[0]), o, snapped)
        });
    }
    arrays::map_n(
        py,
        function,
        &[(xy, xy_name), (white, white_name)],
        m,
        |args, o| {
            let a = locus.against(xy_of(args[1]))?;
            answer(&a, ask, xy_of(args[0]), o, snapped)
        },
    )
}

/// `array[..., start:stop]` (or `array[..., start]` when `stop` is None).
fn last_axis<'py>(
    array: &Bound<'py, PyAny>,
    start: isize,
    stop: Option<isize>,
) -> PyResult<Bound<'py, PyAny>> {
    let py = array.py();
    let index = match stop {
        Some(stop) => PyTuple::new(
            py,
            [
                py.Ellipsis(),
                PySlice::new(py, start, stop, 1).into_any().unbind(),
            ],
        )?,
        None => PyTuple::new(
            py,
            [py.Ellipsis(), start.into_pyobject(py)?.into_any().unbind()],
        )?,
    };
    array.get_item(index)
}

/// The wavelength (a float for one colour) and the two points.
fn split_wavelengths<'py>(
    out: Bound<'py, PyAny>,
    single: bool,
    snapped: bool,
) -> PyResult<Bound<'py, PyTuple>> {
    let py = out.py();
    let scalar = |column: isize| -> PyResult<Bound<'py, PyAny>> {
        let w = last_axis(&out, column, None)?;
        if single {
            Ok(PyFloat::new(py, w.call_method0("item")?.extract()?).into_any())
        } else {
            Ok(w)
        }
    };
    let mut items = vec![
        scalar(0)?,
        last_axis(&out, 1, Some(3))?,
        last_axis(&out, 3, Some(5))?,
    ];
    if snapped {
        items.push(scalar(5)?);
    }
    PyTuple::new(py, items)
}

fn wavelength_function<'py>(
    py: Python<'py>,
    function: &str,
    xy: &Bound<'py, PyAny>,
    xy_n: &Bound<'py, PyAny>,
    cmfs: Option<&Bound<'py, PyAny>>,
    ask: Ask,
) -> PyResult<Bound<'py, PyTuple>> {
    let locus = Locus::of(cmfs, function)?;
    let xy = arrays::vectors(xy, 2, "xy")?;
    let white = arrays::vectors(xy_n, 2, "xy_n")?;
    let single = xy.lead.is_empty() && white.lead.is_empty();
    let out = against_many(
        py,
        function,
        locus.get(),
        &xy,
        &white,
        ("xy", "xy_n"),
        ask,
        Some(5),
    )?;
    split_wavelengths(out, single, false)
}

/// Computes the dominant wavelength of CIE xy chromaticities against an achromatic stimulus.
///
/// Same signature as ``colour.dominant_wavelength``: ``xy`` (``(..., 2)``),
/// ``xy_n`` the white's xy (``(..., 2)``, broadcast against ``xy``),
/// ``cmfs`` the observer (a name, colour's ``MultiSpectralDistributions``
/// or a ``MultiSpectrum``; default CIE 1931 2° over 360–780 nm, colour's
/// default shape), ``inverse`` (True: the complementary wavelength).
/// Returns colour's tuple ``(wavelength, xy_wl, xy_cwl)``: the wavelength in
/// nm (``(...)``, a float for one colour; negative for purples: minus the
/// complementary wavelength), the point where the ray from the white through
/// the colour meets the locus or the line of purples (``(..., 2)``), and the
/// point of the answer's wavelength on the locus (``(..., 2)``).
///
/// Deliberate difference: the wavelength is exact, interpolated along the
/// locus segment the ray meets; colour-science snaps it to the nearest CMF
/// sample (up to 0.5 nm off at 1 nm sampling, tens of nm past 700 nm where
/// the CIE 1931 locus folds back). ``tristimulus.chromaticity.SpectralLocus
/// .dominant`` returns the snapped value too. On the locus the answer is the
/// point itself (colour finds no crossing there).
///
/// Raises ``ValueError`` for a colour at the white itself (no direction;
/// colour returns 360 nm and NaN), a NaN coordinate, a white not strictly
/// inside the locus, and a last axis other than 2.
///
/// Reference: CIE 015:2018 Colorimetry, 4th ed., §9.1.
#[pyfunction]
#[pyo3(signature = (xy, xy_n, cmfs=None, inverse=false))]
pub fn dominant_wavelength<'py>(
    py: Python<'py>,
    xy: &Bound<'py, PyAny>,
    xy_n: &Bound<'py, PyAny>,
    cmfs: Option<&Bound<'py, PyAny>>,
    inverse: bool,
) -> PyResult<Bound<'py, PyTuple>> {
    let ask = if inverse {
        Ask::Complementary
    } else {
        Ask::Dominant
    };
    wavelength_function(py, "dominant_wavelength", xy, xy_n, cmfs, ask)
}

/// Computes the complementary wavelength of CIE xy chromaticities against an achromatic stimulus.
///
/// Same signature as ``colour.complementary_wavelength``: as
/// :func:`dominant_wavelength` with ``inverse=True``: the wavelength where
/// the ray from the colour through the white meets the locus (negative:
/// minus the dominant wavelength, when that ray meets the line of purples),
/// exact along the locus segment (colour snaps to the nearest sample).
///
/// Raises ``ValueError`` as :func:`dominant_wavelength`.
///
/// Reference: CIE 015:2018 Colorimetry, 4th ed., §9.1.
#[pyfunction]
#[pyo3(signature = (xy, xy_n, cmfs=None))]
pub fn complementary_wavelength<'py>(
    py: Python<'py>,
    xy: &Bound<'py, PyAny>,
    xy_n: &Bound<'py, PyAny>,
    cmfs: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyTuple>> {
    wavelength_function(
        py,
        "complementary_wavelength",
        xy,
        xy_n,
        cmfs,
        Ask::Complementary,
    )
}

/// Computes the excitation purity of CIE xy chromaticities against an achromatic stimulus.
///
/// Same signature as ``colour.excitation_purity``: ``xy``, ``xy_n``
/// (``(..., 2)``, broadcast), ``cmfs`` as :func:`dominant_wavelength`.
/// Returns |W − P| / |W − B| (``(...)``, a float for one colour), B the
/// boundary point in P's direction (on the line of purples for purples):
/// 1 on the locus, above 1 outside it.
///
/// Raises ``ValueError`` as :func:`dominant_wavelength`.
///
/// Reference: CIE 015:2018 Colorimetry, 4th ed., §9.2.
#[pyfunction]
#[pyo3(signature = (xy, xy_n, cmfs=None))]
pub fn excitation_purity<'py>(
    py: Python<'py>,
    xy: &Bound<'py, PyAny>,
    xy_n: &Bound<'py, PyAny>,
    cmfs: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    const NAME: &str = "excitation_purity";
    let locus = Locus::of(cmfs, NAME)?;
    let xy = arrays::vectors(xy, 2, "xy")?;
    let white = arrays::vectors(xy_n, 2, "xy_n")?;
    against_many(
        py,
        NAME,
        locus.get(),
        &xy,
        &white,
        ("xy", "xy_n"),
        Ask::Excitation,
        None,
    )
}

/// Computes the colorimetric purity of CIE xy chromaticities against an achromatic stimulus.
///
/// Same signature as ``colour.colorimetric_purity``: ``xy``, ``xy_n``
/// (``(..., 2)``, broadcast), ``cmfs`` as :func:`dominant_wavelength`.
/// Returns p_e · y_B / y (``(...)``, a float for one colour).
///
/// Raises ``ValueError`` as :func:`dominant_wavelength`, and for y = 0
/// (colour-science divides by it and returns inf or NaN).
///
/// Reference: CIE 015:2018 Colorimetry, 4th ed., §9.2.
#[pyfunction]
#[pyo3(signature = (xy, xy_n, cmfs=None))]
pub fn colorimetric_purity<'py>(
    py: Python<'py>,
    xy: &Bound<'py, PyAny>,
    xy_n: &Bound<'py, PyAny>,
    cmfs: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    const NAME: &str = "colorimetric_purity";
    let locus = Locus::of(cmfs, NAME)?;
    let xy = arrays::vectors(xy, 2, "xy")?;
    let white = arrays::vectors(xy_n, 2, "xy_n")?;
    against_many(
        py,
        NAME,
        locus.get(),
        &xy,
        &white,
        ("xy", "xy_n"),
        Ask::Colorimetric,
        None,
    )
}

// -- the submodule ---------------------------------------------------------

/// The vertices of a polygon argument: a `Polygon` or an `(n, 2)` array.
fn polygon_arg(obj: &Bound<'_, PyAny>, name: &str, function: &str) -> PyResult<Polygon> {
    if let Ok(p) = obj.cast::<PyPolygon>() {
        return Ok(p.get().inner.clone());
    }
    let v = arrays::vectors(obj, 2, name)?;
    if v.lead.len() != 1 {
        return Err(errors::invalid(
            function,
            format!(
                "{name}: expected vertices of shape (n, 2), got {} leading axes",
                v.lead.len()
            ),
        ));
    }
    let points = v.as_slice().chunks_exact(2).map(xy_of).collect();
    Polygon::new(points).ok_or_else(|| {
        errors::invalid(
            function,
            format!("{name}: a polygon needs 3 or more vertices, all finite"),
        )
    })
}

fn points_array<'py>(py: Python<'py>, points: &[Xy]) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = points.iter().flat_map(|p| [p.x, p.y]).collect();
    arrays::from_vec(py, flat, &[points.len(), 2])
}

/// Containment codes for every point of `xy`: an int for one point.
fn contains_many<'py>(
    py: Python<'py>,
    xy: &Bound<'py, PyAny>,
    test: impl Fn(Xy) -> Containment + Sync,
) -> PyResult<Bound<'py, PyAny>> {
    let v = arrays::vectors(xy, 2, "xy")?;
    let data = v.as_slice();
    let codes: Vec<i64> =
        py.detach(|| data.chunks_exact(2).map(|p| code(test(xy_of(p)))).collect());
    if v.lead.is_empty() {
        return Ok(codes
            .first()
            .copied()
            .unwrap_or(OUTSIDE)
            .into_pyobject(py)?
            .into_any());
    }
    arrays::from_vec(py, codes, &v.lead)
}

/// A simple polygon in a chromaticity plane (xy or u′v′): a gamut.
///
/// ``Polygon(vertices)``: vertices ``(n, 2)`` in order (either orientation),
/// n ≥ 3, finite, not repeated at the end. Area by the shoelace formula,
/// containment by the crossing number (a point within 1e-12 of the
/// polygon's diameter from an edge is on it), Sutherland–Hodgman clipping
/// to a convex polygon.
#[pyclass(
    name = "Polygon",
    module = "tristimulus._tristimulus.chromaticity",
    frozen
)]
#[derive(Clone)]
pub struct PyPolygon {
    inner: Polygon,
}

#[pymethods]
impl PyPolygon {
    #[new]
    fn py_new(vertices: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(PyPolygon {
            inner: polygon_arg(vertices, "vertices", "Polygon")?,
        })
    }

    /// The vertices, ``(n, 2)``.
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        points_array(py, self.inner.vertices())
    }

    /// The area (absolute), in the plane's units (xy or u′v′).
    fn area(&self) -> f64 {
        self.inner.area()
    }

    /// The signed area by the shoelace formula: positive counter-clockwise.
    fn signed_area(&self) -> f64 {
        self.inner.signed_area()
    }

    /// Whether the polygon is convex (one turn, all the same way).
    fn is_convex(&self) -> bool {
        self.inner.is_convex()
    }

    /// Where each point of ``xy`` (``(..., 2)``) is: ``1`` inside, ``0`` on
    /// the boundary (within 1e-12 of the diameter), ``-1`` outside (NaN
    /// coordinates too); an int array ``(...)``, an int for one point.
    fn contains<'py>(
        &self,
        py: Python<'py>,
        xy: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        contains_many(py, xy, |p| self.inner.contains(p))
    }

    /// The part of this polygon inside the convex polygon ``clip`` (a
    /// ``Polygon`` or vertices), or None when nothing is left. Raises
    /// ``ValueError`` when ``clip`` is not convex.
    fn clip_to_convex(&self, clip: &Bound<'_, PyAny>) -> PyResult<Option<PyPolygon>> {
        const NAME: &str = "Polygon.clip_to_convex";
        let clip = polygon_arg(clip, "clip", NAME)?;
        if !clip.is_convex() {
            return Err(errors::invalid(
                NAME,
                "clip: the clipping polygon must be convex",
            ));
        }
        Ok(self
            .inner
            .clip_to_convex(&clip)
            .map(|inner| PyPolygon { inner }))
    }

    /// The area common to this polygon and ``other`` (at least one of them
    /// convex; the other may be any simple polygon, such as the spectral
    /// locus). Raises ``ValueError`` when neither is convex.
    fn intersection_area(&self, other: &Bound<'_, PyAny>) -> PyResult<f64> {
        const NAME: &str = "Polygon.intersection_area";
        let other = polygon_arg(other, "other", NAME)?;
        self.inner
            .intersection_area(&other)
            .ok_or_else(|| errors::invalid(NAME, "neither polygon is convex"))
    }

    /// The fraction (0 to 1) of this polygon's area that ``other`` covers,
    /// e.g. of Display P3 by ITU-R BT.2020, or of a gamut by the spectral
    /// locus. Raises ``ValueError`` when neither is convex or this polygon
    /// has no area.
    fn coverage_by(&self, other: &Bound<'_, PyAny>) -> PyResult<f64> {
        const NAME: &str = "Polygon.coverage_by";
        let other = polygon_arg(other, "other", NAME)?;
        self.inner.coverage_by(&other).ok_or_else(|| {
            errors::invalid(
                NAME,
                if self.inner.area() == 0.0 {
                    "the polygon has no area"
                } else {
                    "neither polygon is convex"
                },
            )
        })
    }

    fn __len__(&self) -> usize {
        self.inner.vertices().len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Polygon({} vertices, area {})",
            self.inner.vertices().len(),
            self.inner.area()
        )
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyAny>,))> {
        let py = slf.py();
        Ok((
            slf.get_type().into_any(),
            (points_array(py, slf.get().inner.vertices())?,),
        ))
    }
}

/// The spectral locus of an observer: the chromaticity of each CMF sample,
/// and the polygon it makes with the line of purples.
///
/// ``SpectralLocus(cmfs="CIE 1931 2 Degree Standard Observer")``: an
/// observer name (colour's or the CLI's short ones), colour's
/// ``MultiSpectralDistributions`` or a ``MultiSpectrum``, on its own
/// wavelengths (the CIE 1931 2° table is 360–830 nm; samples with
/// x̄ + ȳ + z̄ = 0 are skipped). Reference: CIE 015:2018 §9.1.
#[pyclass(
    name = "SpectralLocus",
    module = "tristimulus._tristimulus.chromaticity",
    frozen
)]
pub struct PySpectralLocus {
    inner: SpectralLocus,
    observer: Observer,
}

impl PySpectralLocus {
    fn ask<'py>(
        &self,
        py: Python<'py>,
        function: &str,
        xy: &Bound<'py, PyAny>,
        white: &Bound<'py, PyAny>,
        ask: Ask,
    ) -> PyResult<Bound<'py, PyAny>> {
        let xy = arrays::vectors(xy, 2, "xy")?;
        let w = arrays::vectors(white, 2, "white")?;
        let m = match ask {
            Ask::Dominant | Ask::Complementary => Some(6),
            _ => None,
        };
        let single = xy.lead.is_empty() && w.lead.is_empty();
        let out = against_many(py, function, &self.inner, &xy, &w, ("xy", "white"), ask, m)?;
        match m {
            Some(_) => Ok(split_wavelengths(out, single, true)?.into_any()),
            None => Ok(out),
        }
    }
}

#[pymethods]
impl PySpectralLocus {
    #[new]
    #[pyo3(signature = (cmfs=None))]
    fn py_new(cmfs: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        const NAME: &str = "SpectralLocus";
        let observer = match cmfs {
            Some(c) if !c.is_none() => crate::spectra::observer_arg(c, NAME)?,
            _ => Observer::cie1931_2(),
        };
        let inner = SpectralLocus::new(&observer).or_value_error(NAME)?;
        Ok(PySpectralLocus { inner, observer })
    }

    /// The sampled wavelengths, nm, ``(n,)``.
    fn wavelengths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let w = self.inner.wavelengths().to_vec();
        let n = w.len();
        arrays::from_vec(py, w, &[n])
    }

    /// The xy of each sample, ``(n, 2)`` (colour's ``XYZ_to_xy(cmfs.values)``).
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        points_array(py, self.inner.points())
    }

    /// The locus closed by the line of purples, as a ``Polygon``.
    fn polygon(&self) -> PyPolygon {
        PyPolygon {
            inner: self.inner.polygon().clone(),
        }
    }

    /// The two ends of the line of purples (first and last samples), ``(2, 2)``.
    fn line_of_purples<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let (a, b) = self.inner.line_of_purples();
        points_array(py, &[a, b])
    }

    /// Where each point of ``xy`` (``(..., 2)``) is against the visible
    /// gamut: ``1`` inside, ``0`` on the locus or the line of purples,
    /// ``-1`` outside (not a real colour); an int for one point.
    fn contains<'py>(
        &self,
        py: Python<'py>,
        xy: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        contains_many(py, xy, |p| self.inner.contains(p))
    }

    /// ``white`` (xy, ``(2,)``) if it is finite and strictly inside the
    /// locus, as a white point must be (a real colour); otherwise raises
    /// ``ValueError`` naming it as ``what``.
    #[pyo3(signature = (white, what="white"))]
    fn check_white<'py>(
        &self,
        py: Python<'py>,
        white: &Bound<'py, PyAny>,
        what: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        const NAME: &str = "SpectralLocus.check_white";
        let w = arrays::vectors(white, 2, "white")?;
        let Some(p) = w.single() else {
            return Err(errors::invalid(
                NAME,
                "white: expected one xy pair, shape (2,)",
            ));
        };
        // The library names the white by a static string; the caller's name
        // goes in front.
        let checked = self
            .inner
            .check_white("white", xy_of(p))
            .map_err(|e| errors::invalid(NAME, format!("{what}: {e}")))?;
        points_array(py, &[checked])?.call_method1("reshape", (2,))
    }

    /// Dominant wavelength of ``xy`` against ``white`` (``(..., 2)``,
    /// broadcast): ``(wavelength, point, locus_point, snapped)``: the exact
    /// wavelength (nm, along the locus segment; negative for purples), the
    /// ray's crossing of the locus or the line of purples, the point of the
    /// wavelength on the locus, and the wavelength snapped to the nearest
    /// sample as colour-science's ``dominant_wavelength`` gives it. Raises
    /// ``ValueError`` at the white itself, for NaN, and for a white not
    /// strictly inside the locus. Reference: CIE 015:2018 §9.1.
    fn dominant<'py>(
        &self,
        py: Python<'py>,
        xy: &Bound<'py, PyAny>,
        white: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.ask(py, "SpectralLocus.dominant", xy, white, Ask::Dominant)
    }

    /// Complementary wavelength of ``xy`` against ``white``: as
    /// :meth:`dominant`, along the ray from the colour through the white.
    fn complementary<'py>(
        &self,
        py: Python<'py>,
        xy: &Bound<'py, PyAny>,
        white: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.ask(
            py,
            "SpectralLocus.complementary",
            xy,
            white,
            Ask::Complementary,
        )
    }

    /// Excitation purity of ``xy`` against ``white`` (CIE 015:2018 §9.2).
    fn excitation_purity<'py>(
        &self,
        py: Python<'py>,
        xy: &Bound<'py, PyAny>,
        white: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.ask(
            py,
            "SpectralLocus.excitation_purity",
            xy,
            white,
            Ask::Excitation,
        )
    }

    /// Colorimetric purity of ``xy`` against ``white`` (CIE 015:2018 §9.2);
    /// raises ``ValueError`` for y = 0.
    fn colorimetric_purity<'py>(
        &self,
        py: Python<'py>,
        xy: &Bound<'py, PyAny>,
        white: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.ask(
            py,
            "SpectralLocus.colorimetric_purity",
            xy,
            white,
            Ask::Colorimetric,
        )
    }

    fn __len__(&self) -> usize {
        self.inner.points().len()
    }

    fn __repr__(&self) -> String {
        let w = self.inner.wavelengths();
        format!(
            "SpectralLocus({:?}, {} samples, {}–{} nm)",
            self.observer.name(),
            w.len(),
            w.first().copied().unwrap_or(f64::NAN),
            w.last().copied().unwrap_or(f64::NAN)
        )
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyAny>,))> {
        // The observer as a (wavelengths, values (n, 3)) pair, which
        // `observer_arg` reads back.
        let py = slf.py();
        let cmfs = slf.get().observer.cmfs();
        let w = cmfs.wavelengths().to_vec();
        let n = w.len();
        let mut values = Vec::with_capacity(3 * n);
        for i in 0..n {
            for j in 0..3 {
                values.push(
                    cmfs.values(j)
                        .and_then(|c| c.get(i))
                        .copied()
                        .unwrap_or(f64::NAN),
                );
            }
        }
        let pair = PyTuple::new(
            py,
            [
                arrays::from_vec(py, w, &[n])?,
                arrays::from_vec(py, values, &[n, 3])?,
            ],
        )?;
        Ok((slf.get_type().into_any(), (pair.into_any(),)))
    }
}

/// Clips chromaticities to a gamut towards a white: each point of ``xy``
/// (``(..., 2)``) outside ``gamut`` (a ``Polygon`` or its vertices
/// ``(n, 2)``) moves along the line to ``white`` (xy, ``(..., 2)``,
/// broadcast) onto the gamut's edge, keeping its hue against that white;
/// points inside or on the edge are returned as they are. Returns
/// ``(..., 2)``.
///
/// Raises ``ValueError`` for a white not strictly inside the gamut and for
/// a non-finite coordinate (naming the index).
#[pyfunction]
pub fn clip_to_gamut<'py>(
    py: Python<'py>,
    xy: &Bound<'py, PyAny>,
    white: &Bound<'py, PyAny>,
    gamut: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    const NAME: &str = "chromaticity.clip_to_gamut";
    let gamut = polygon_arg(gamut, "gamut", NAME)?;
    let xy = arrays::vectors(xy, 2, "xy")?;
    let w = arrays::vectors(white, 2, "white")?;
    arrays::map_n(py, NAME, &[(&xy, "xy"), (&w, "white")], Some(2), |a, o| {
        let c = chroma::clip_to_gamut(xy_of(a[0]), xy_of(a[1]), &gamut)?;
        o.copy_from_slice(&[c.x, c.y]);
        Ok(())
    })
}

/// Registers this family.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(dominant_wavelength, m)?)?;
    m.add_function(wrap_pyfunction!(complementary_wavelength, m)?)?;
    m.add_function(wrap_pyfunction!(excitation_purity, m)?)?;
    m.add_function(wrap_pyfunction!(colorimetric_purity, m)?)?;
    let sub = crate::submodule(m, "chromaticity")?;
    sub.add_class::<PyPolygon>()?;
    sub.add_class::<PySpectralLocus>()?;
    sub.add_function(wrap_pyfunction!(clip_to_gamut, &sub)?)?;
    sub.add("INSIDE", INSIDE)?;
    sub.add("BOUNDARY", BOUNDARY)?;
    sub.add("OUTSIDE", OUTSIDE)?;
    Ok(())
}
