//! The CIE 1931 RGB system: RGB tristimulus values from the RGB
//! colour-matching functions, and the transformation to XYZ.
//!
//! CIE 1931 defined XYZ as a linear transformation of the RGB system whose
//! primaries are monochromatic at 700, 546.1 and 435.8 nm, with equal-energy
//! white E at R = G = B:
//!
//! ```text
//! ⎡X⎤   ⎡0.49000 0.31000 0.20000⎤ ⎡R⎤
//! ⎢Y⎥ = ⎢0.17697 0.81240 0.01063⎥ ⎢G⎥   (then divided by 0.17697 so that Y = V(λ))
//! ⎣Z⎦   ⎣0.00000 0.01000 0.99000⎦ ⎣B⎦
//! ```
//!
//! The same matrix follows from the primaries' chromaticities and the white
//! point by the usual normalised-primary-matrix construction
//! ([`xyz_from_rgb_primaries`]); done with the primaries read off the CIE 1931
//! XYZ table it reproduces the published matrix to about 2e-4 (the table
//! and the matrix were both rounded when published).
//!
//! # References
//! - CIE 015:2018 *Colorimetry*, §3 and Annex; Wyszecki, G. & Stiles, W. S.
//!   (1982). *Color Science*, 2nd ed., Wiley, §3.3.3.
//! - Fairman, H. S., Brill, M. H. & Hemmendinger, H. (1997). How the CIE 1931
//!   color-matching functions were derived from Wright–Guild data. *Color
//!   Research & Application* 22(1), 11–23.
//!   doi:10.1002/(SICI)1520-6378(199702)22:1<11::AID-COL4>3.0.CO;2-7

use nalgebra::{Matrix3, Vector3};

use super::{Normalisation, Observer, integration::Weights, on_grid};
use crate::error::{Error, Result};
use crate::spectrum::{MultiSpectrum, Spectrum};
use crate::xyz::{Xy, Xyz};

/// The CIE 1931 matrix from RGB to XYZ, un-normalised (rows sum to 1, so E
/// maps to X = Y = Z); XYZ = `XYZ_FROM_CIE_RGB_1931 · RGB / 0.17697` gives
/// Y = V(λ) for the RGB colour-matching functions.
pub const XYZ_FROM_CIE_RGB_1931: [[f64; 3]; 3] = [
    [0.49000, 0.31000, 0.20000],
    [0.17697, 0.81240, 0.01063],
    [0.00000, 0.01000, 0.99000],
];

/// The CIE 1931 matrix as a nalgebra matrix.
pub fn xyz_from_cie_rgb_1931() -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| XYZ_FROM_CIE_RGB_1931[i][j])
}

/// The inverse of [`XYZ_FROM_CIE_RGB_1931`].
pub fn cie_rgb_from_xyz_1931() -> Matrix3<f64> {
    xyz_from_cie_rgb_1931()
        .try_inverse()
        .expect("the CIE 1931 matrix is invertible")
}

pub use crate::models::rgb::xyz_from_rgb_primaries;

/// The chromaticities, in `observer`, of the CIE 1931 RGB primaries 700,
/// 546.1 and 435.8 nm.
pub fn cie_rgb_primaries(observer: &Observer) -> Result<[Xy; 3]> {
    let xy = |w: f64| -> Result<Xy> {
        observer
            .wavelength_to_xyz(w)?
            .try_xy()
            .ok_or_else(|| Error::invalid("observer", format!("no colour at {w} nm")))
    };
    Ok([xy(700.0)?, xy(546.1)?, xy(435.8)?])
}

/// The CIE 1931 2° XYZ colour-matching functions at `lambda_nm` computed
/// from the Wright & Guild RGB colour-matching functions, as colour-science's
/// `RGB_2_degree_cmfs_to_XYZ_2_degree_cmfs`: r̄ḡb̄ → rgb chromaticity →
/// xyz chromaticity by the CIE 1931 matrix → scaled so that ȳ = V(λ).
///
/// Errors outside the Wright & Guild table (380–780 nm). Where the table is
/// zero in all three (780 nm) the red primary's chromaticity is used.
pub fn rgb_cmfs_to_xyz_cmfs(lambda_nm: f64) -> Result<Xyz> {
    let rgb = MultiSpectrum::named("wright-guild1931-2")?;
    let w = rgb.wavelengths();
    if !(w[0]..=w[w.len() - 1]).contains(&lambda_nm) {
        return Err(Error::OutOfDomain {
            what: "wavelength (nm)",
            value: lambda_nm,
            min: w[0],
            max: w[w.len() - 1],
            method: "the Wright & Guild 1931 RGB colour-matching functions",
        });
    }
    let bar: Vec<f64> = (0..3)
        .map(|j| rgb.column(j).and_then(|c| c.value_at(lambda_nm)))
        .collect::<Result<_>>()?;
    let sum = bar[0] + bar[1] + bar[2];
    // Where the table holds r̄ = ḡ = b̄ = 0 (780 nm) the chromaticity is
    // undefined; the locus ends at the red primary there, which is also what
    // colour-science gets from the rounding noise of its Sprague evaluation.
    let rgb = if sum == 0.0 {
        Vector3::new(1.0, 0.0, 0.0)
    } else {
        Vector3::new(bar[0] / sum, bar[1] / sum, bar[2] / sum)
    };
    let m1 = xyz_from_cie_rgb_1931();
    let xyz = m1 * rgb;
    let m2 = Vector3::new(0.66697, 1.13240, 1.20063);
    let d = m2.dot(&rgb);
    let (x, y, z) = (xyz.x / d, xyz.y / d, xyz.z / d);
    // V(λ) on the RGB table's grid, then at λ (colour-science reshapes V first).
    let v = Spectrum::named("cie1924-photopic")?
        .align(rgb_shape()?, None, None)?
        .value_at(lambda_nm)?;
    Ok(Xyz::new(x / y * v, v, z / y * v))
}

fn rgb_shape() -> Result<crate::spectrum::SpectralShape> {
    MultiSpectrum::named("wright-guild1931-2")?
        .bounding_shape()
        .ok_or_else(|| Error::invalid("dataset", "wright-guild1931-2 has one sample"))
}

/// CIE RGB tristimulus values of `sample` under `illuminant` (E when `None`)
/// with the RGB colour-matching functions `rgb_cmfs` (`wright-guild1931-2`,
/// `stiles-burch1955-2`, `stiles-burch1959-10`), by integration as for XYZ,
/// normalised so that G = 1 for the perfect diffuser (ḡ takes ȳ's place).
pub fn sd_to_cie_rgb(
    sample: &Spectrum,
    rgb_cmfs: &str,
    illuminant: Option<&Spectrum>,
) -> Result<[f64; 3]> {
    let dataset = crate::datasets::find(rgb_cmfs)?;
    if dataset.kind() != crate::datasets::DatasetKind::CmfsRgb {
        return Err(Error::DatasetShape {
            name: dataset.name().to_string(),
            columns: dataset.columns().len(),
            message: "not RGB colour-matching functions; use wright-guild1931-2, stiles-burch1955-2 or stiles-burch1959-10".into(),
        });
    }
    super::check_non_negative("sample", sample.wavelengths(), sample.values())?;
    let observer = Observer::from_cmfs(dataset.name(), MultiSpectrum::named(rgb_cmfs)?)?;
    let weights = Weights::new(&observer, illuminant, Normalisation::PerfectDiffuser)?;
    let r = on_grid(sample, observer.shape(), observer.wavelengths())?;
    let v = super::finite_xyz(weights.apply(r.values()))?;
    Ok([v.x, v.y, v.z])
}
