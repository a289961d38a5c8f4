//! Colour models under colour-science's names: CIE XYZ, xyY, CIELAB, CIELUV,
//! the RGB colourspaces, HSV/HSL, CMY, Y'CbCr, CCTFs, chromatic adaptation
//! and colour difference.

use pyo3::prelude::*;
use tristimulus::models::bulk::XyzToLab;
use tristimulus::models::lab;
use tristimulus::xyz::{Xy, Xyz};

use crate::arrays::{self, Vectors};
use crate::errors::OrValueError;

/// colour-science's default white for Lab and Luv: CIE 1931 2° D65.
pub const D65_XY: [f64; 2] = [0.3127, 0.3290];

/// An `illuminant` argument (xy, `(..., 2)`), defaulting to D65.
pub fn illuminant<'py>(py: Python<'py>, obj: Option<&Bound<'py, PyAny>>) -> PyResult<Vectors<'py>> {
    match obj {
        Some(o) => arrays::vectors(o, 2, "illuminant"),
        None => arrays::vectors(
            &pyo3::types::PyList::new(py, D65_XY)?.into_any(),
            2,
            "illuminant",
        ),
    }
}

fn white_of(xy: &[f64]) -> Xyz {
    Xy::new(xy[0], xy[1]).to_xyz()
}

/// Converts CIE XYZ tristimulus values to CIE L*a*b*.
///
/// Same signature and scales as ``colour.XYZ_to_Lab``: ``XYZ`` in [0, 1]
/// (``(..., 3)``), ``illuminant`` the reference white's xy (``(..., 2)``,
/// default CIE 1931 2° D65, (0.3127, 0.3290)), broadcast against ``XYZ``;
/// returns L* in [0, 100], a* and b* (``(..., 3)``, float64).
///
/// Reference: CIE 015:2018 Colorimetry, 4th ed., §8.2.1.
#[pyfunction]
#[pyo3(signature = (XYZ, illuminant=None))]
#[allow(non_snake_case)]
pub fn XYZ_to_Lab<'py>(
    py: Python<'py>,
    XYZ: &Bound<'py, PyAny>,
    illuminant: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    const NAME: &str = "XYZ_to_Lab";
    let xyz = arrays::vectors(XYZ, 3, "XYZ")?;
    let il = self::illuminant(py, illuminant)?;
    if let Some(w) = il.single() {
        if xyz.count() > 64 {
            // One white for all: the library's slice kernel.
            let k = XyzToLab::new(white_of(w));
            let src = xyz.as_slice();
            return arrays::new_array(py, &xyz.lead, Some(3), |out| {
                k.f64_to_f64(arrays::as_triples(src), arrays::as_triples_mut(out))
                    .or_value_error(NAME)
            });
        }
    }
    arrays::map_n(
        py,
        NAME,
        &[(&xyz, "XYZ"), (&il, "illuminant")],
        Some(3),
        |a, o| {
            let l = lab::xyz_to_lab(Xyz::new(a[0][0], a[0][1], a[0][2]), white_of(a[1]));
            o.copy_from_slice(&[l.l, l.a, l.b]);
            Ok(())
        },
    )
}

/// Registers this module's functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(XYZ_to_Lab, m)?)?;
    Ok(())
}
