//! From spectra to tristimulus values: colour-matching functions (observers),
//! spectrum → XYZ by direct integration and by ASTM E308, batches of spectra,
//! the spectral locus, and photometry.
//!
//! Scale: XYZ is relative with Y = 1 for the perfect reflecting diffuser
//! under the illuminant ([`Normalisation::PerfectDiffuser`]); colour-science's
//! `sd_to_XYZ` gives the same numbers times 100. For a light source,
//! [`Normalisation::Absolute`] with k = K_m = 683 lm/W gives Y in the
//! photometric unit matching the radiometric one (cd/m² from
//! W·sr⁻¹·m⁻²·nm⁻¹).
//!
//! Shapes: a spectrum whose wavelengths are not the observer's is aligned to
//! the observer's shape first (CIE 167 interpolation, constant extension),
//! and so is the illuminant, as colour-science's `sd_to_XYZ` does.
//!
//! # References
//! - CIE 015:2018 *Colorimetry*, 4th ed., §7 (tristimulus values, the
//!   normalising constant k). doi:10.25039/TR.015.2018
//! - ASTM E308-22, *Standard Practice for Computing the Colors of Objects by
//!   Using the CIE System*, ASTM International; and ASTM E2022-16, *Standard
//!   Practice for Calculation of Weighting Factors for Tristimulus
//!   Integration*.

pub mod astm_e308;
pub mod cie_rgb;
pub mod gauss_legendre;
pub mod integration;
pub mod photometry;
pub mod wyman2013;

use crate::error::{Error, Result};
use crate::spectrum::{MultiSpectrum, SpectralShape, Spectrum};
use crate::xyz::Xyz;

/// The constant relating radiometric to photometric units for photopic
/// vision, K_m = 683 lm/W (CIE 015:2018; the SI definition of the candela
/// fixes 683 lm/W at 540 THz).
pub const K_M: f64 = 683.0;

/// The scotopic counterpart of [`K_M`], K′_m = 1700 lm/W (CIE 015:2018).
pub const K_M_SCOTOPIC: f64 = 1700.0;

/// A standard observer: the three colour-matching functions x̄, ȳ, z̄ on
/// one set of wavelengths.
#[derive(Debug, Clone, PartialEq)]
pub struct Observer {
    name: String,
    cmfs: MultiSpectrum,
}

impl Observer {
    /// The built-in observer of this name: `cie1931-2` (CIE 1931 2°),
    /// `cie1964-10`, `cie2015-2`, `cie2015-10`, each on its full table (360
    /// or 390 to 830 nm at 1 nm, as colour-science's `MSDS_CMFS` holds them).
    pub fn named(name: &str) -> Result<Self> {
        let dataset = crate::datasets::find(name)?;
        if dataset.kind() != crate::datasets::DatasetKind::CmfsXyz {
            return Err(Error::DatasetShape {
                name: dataset.name().to_string(),
                columns: dataset.columns().len(),
                message: "not XYZ colour-matching functions; use cie1931-2, cie1964-10, cie2015-2 or cie2015-10".into(),
            });
        }
        Ok(Observer {
            name: dataset.name().to_string(),
            cmfs: MultiSpectrum::named(name)?,
        })
    }

    /// The CIE 1931 2° standard observer, 360–830 nm at 1 nm.
    pub fn cie1931_2() -> Self {
        Observer::named("cie1931-2").expect("built-in dataset cie1931-2")
    }

    /// The CIE 1964 10° standard observer, 360–830 nm at 1 nm.
    pub fn cie1964_10() -> Self {
        Observer::named("cie1964-10").expect("built-in dataset cie1964-10")
    }

    /// An observer from three colour-matching functions (x̄, ȳ, z̄ in that
    /// order), on regularly spaced wavelengths.
    pub fn from_cmfs(name: &str, cmfs: MultiSpectrum) -> Result<Self> {
        if cmfs.n_columns() != 3 {
            return Err(Error::invalid(
                "observer",
                format!("{} columns; expected x̄, ȳ, z̄", cmfs.n_columns()),
            ));
        }
        if cmfs.bounding_shape().is_none() || !crate::spectrum::is_uniform(cmfs.wavelengths()) {
            return Err(Error::invalid(
                "observer",
                "colour-matching functions must be sampled regularly at two wavelengths or more",
            ));
        }
        Ok(Observer {
            name: name.to_string(),
            cmfs,
        })
    }

    /// The observer's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The colour-matching functions x̄, ȳ, z̄.
    pub fn cmfs(&self) -> &MultiSpectrum {
        &self.cmfs
    }

    /// The wavelengths, nm.
    pub fn wavelengths(&self) -> &[f64] {
        self.cmfs.wavelengths()
    }

    /// The regular grid of the tables.
    pub fn shape(&self) -> SpectralShape {
        self.cmfs
            .bounding_shape()
            .expect("an observer holds regular samples at two wavelengths or more")
    }

    /// x̄, ȳ or z̄ (`j` = 0, 1, 2).
    pub(crate) fn column(&self, j: usize) -> &[f64] {
        self.cmfs.values(j).expect("an observer has three columns")
    }

    /// The same observer on another grid: colour-science's `reshape_msds`
    /// with `method` `Trim` or `Interpolate`.
    pub(crate) fn reshaped(&self, shape: SpectralShape, how: Reshape) -> Result<Observer> {
        let cmfs = match how {
            Reshape::Trim => self.cmfs.trim(shape)?,
            Reshape::Interpolate => self.cmfs.interpolate(shape, None)?,
        };
        Observer::from_cmfs(&self.name, cmfs)
    }

    /// The XYZ of monochromatic light of unit power at each of the
    /// observer's wavelengths: the spectral locus, `(λ, x̄, ȳ, z̄)`
    /// (colour-science's `wavelength_to_XYZ` at the tabulated wavelengths).
    pub fn spectral_locus(&self) -> Vec<(f64, Xyz)> {
        let (x, y, z) = (self.column(0), self.column(1), self.column(2));
        self.wavelengths()
            .iter()
            .enumerate()
            .map(|(i, &w)| (w, Xyz::new(x[i], y[i], z[i])))
            .collect()
    }

    /// The XYZ of monochromatic light of unit power at `lambda_nm`,
    /// interpolated in the tables (CIE 167: Sprague) as colour-science's
    /// `wavelength_to_XYZ`; errors outside the tables' range.
    pub fn wavelength_to_xyz(&self, lambda_nm: f64) -> Result<Xyz> {
        let w = self.wavelengths();
        let (first, last) = (w[0], w[w.len() - 1]);
        if !(first..=last).contains(&lambda_nm) {
            return Err(Error::OutOfDomain {
                what: "wavelength (nm)",
                value: lambda_nm,
                min: first,
                max: last,
                method: "the observer's colour-matching functions",
            });
        }
        let v: Vec<f64> = (0..3)
            .map(|j| self.cmfs.column(j).and_then(|c| c.value_at(lambda_nm)))
            .collect::<Result<_>>()?;
        Ok(Xyz::new(v[0], v[1], v[2]))
    }
}

/// How an observer is brought onto another grid (colour-science's
/// `reshape_msds` methods).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Reshape {
    Trim,
    Interpolate,
}

/// How tristimulus values are scaled.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Normalisation {
    /// k = 1 / Σ ȳ S Δλ: Y = 1 for the perfect reflecting diffuser under the
    /// illuminant (CIE 015:2018 §7.1); colour-science's default, divided by 100.
    #[default]
    PerfectDiffuser,
    /// XYZ = k Σ R S x̄ Δλ with the given k; k = [`K_M`] = 683 lm/W for
    /// absolute photometric values of a light source (R the source's
    /// spectral concentration, S = 1). The same numbers as colour-science's
    /// `sd_to_XYZ(..., k=k)` (no factor of 100 either way).
    Absolute(f64),
}

/// How the integral over wavelength is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Sum over the observer's wavelengths of R·S·x̄·Δλ, the spectrum and the
    /// illuminant aligned to the observer's shape; colour-science's
    /// `'Integration'`.
    Integration,
    /// ASTM E308: integration at 1 and 5 nm (5 nm by omitting the 1 nm
    /// samples in between), tristimulus weighting factors from the ASTM E2022
    /// Lagrange coefficients at 10 and 20 nm (20 nm data first interpolated to
    /// 10 nm as E308 prescribes), over the practice range 360–780 nm;
    /// colour-science's `'ASTM E308'` (its default).
    #[default]
    AstmE308,
}

impl Method {
    /// Parses `integration` or `astm-e308`.
    pub fn from_name(name: &str) -> Result<Self> {
        match name.to_ascii_lowercase().replace(['_', ' '], "-").as_str() {
            "integration" => Ok(Method::Integration),
            "astm-e308" | "astme308" | "astm2015" => Ok(Method::AstmE308),
            other => Err(Error::invalid(
                "method",
                format!("unknown method {other:?}; expected integration or astm-e308"),
            )),
        }
    }
}

/// The tristimulus values of `sample` under `illuminant` (equal energy,
/// S = 1, when `None`) for `observer`.
///
/// For a reflectance or transmittance `sample` (0–1), with
/// [`Normalisation::PerfectDiffuser`], Y = 1 for a sample of 1 everywhere.
/// For a light source pass its spectrum as `sample`, no illuminant, and
/// [`Normalisation::Absolute`]`(K_M)`.
///
/// Errors when the sample does not overlap the observer, when the sample or
/// the illuminant as given holds a negative value (colour-science computes
/// with them; clip measurement noise first — values that interpolation
/// makes negative between the given samples are accepted), when ASTM E308
/// is asked for data not at 1, 5, 10 or 20 nm or too few of them, when the
/// illuminant gives Σ ȳ S = 0, or when the result overflows f64. NaN and
/// infinite values cannot reach here: [`Spectrum::new`] refuses them.
///
/// ```
/// use tristimulus::colorimetry::{sd_to_xyz, Method, Normalisation, Observer};
/// use tristimulus::spectrum::Spectrum;
/// let white = Spectrum::new(vec![360.0, 830.0], vec![1.0, 1.0])?;
/// let d65 = Spectrum::named("D65")?;
/// let xyz = sd_to_xyz(&white, &Observer::cie1931_2(), Some(&d65), Method::Integration,
///                     Normalisation::PerfectDiffuser)?;
/// assert!((xyz.y - 1.0).abs() < 1e-15);
/// # Ok::<(), tristimulus::Error>(())
/// ```
pub fn sd_to_xyz(
    sample: &Spectrum,
    observer: &Observer,
    illuminant: Option<&Spectrum>,
    method: Method,
    normalisation: Normalisation,
) -> Result<Xyz> {
    match method {
        Method::Integration => {
            integration::sd_to_xyz_integration(sample, observer, illuminant, normalisation)
        }
        Method::AstmE308 => astm_e308::sd_to_xyz_astm_e308(
            sample,
            observer,
            illuminant,
            normalisation,
            astm_e308::Options::default(),
        ),
    }
}

/// Errors when `values` (on `wavelengths`) hold a negative number: a
/// reflectance, transmittance or spectral power below zero has no
/// colorimetric meaning (colour-science computes with it regardless).
pub(crate) fn check_non_negative(what: &str, wavelengths: &[f64], values: &[f64]) -> Result<()> {
    match values.iter().position(|&v| v < 0.0) {
        None => Ok(()),
        Some(i) => Err(Error::invalid(
            "spectrum",
            format!(
                "{what}: value {} at {} nm is negative; tristimulus values need non-negative spectra \
                 (clip measurement noise first, e.g. spectrum.map(|v| v.max(0.0)))",
                values[i], wavelengths[i]
            ),
        )),
    }
}

/// [`check_non_negative`] on a sample and, if given, an illuminant, as given.
pub(crate) fn check_inputs(sample: &Spectrum, illuminant: Option<&Spectrum>) -> Result<()> {
    if let Some(s) = illuminant {
        check_non_negative("illuminant", s.wavelengths(), s.values())?;
    }
    check_non_negative("sample", sample.wavelengths(), sample.values())
}

/// `xyz`, or an error where it overflowed f64 (values near `f64::MAX`, or a
/// huge absolute k).
pub(crate) fn finite_xyz(xyz: Xyz) -> Result<Xyz> {
    if xyz.x.is_finite() && xyz.y.is_finite() && xyz.z.is_finite() {
        Ok(xyz)
    } else {
        Err(Error::invalid(
            "tristimulus values",
            format!(
                "({}, {}, {}) overflow f64; scale the spectrum or k down",
                xyz.x, xyz.y, xyz.z
            ),
        ))
    }
}

/// Equal energy (S = 1) on the observer's grid: colour-science's illuminant
/// `E` when none is given.
pub(crate) fn equal_energy(shape: SpectralShape) -> Result<Spectrum> {
    Spectrum::from_fn(shape, |_| 1.0)
}

/// The illuminant on the observer's grid: aligned (its own interpolator,
/// constant extension) when its wavelengths differ, as colour-science's
/// `handle_spectral_arguments` does.
pub(crate) fn illuminant_on(
    observer: &Observer,
    illuminant: Option<&Spectrum>,
) -> Result<Spectrum> {
    let shape = observer.shape();
    match illuminant {
        None => equal_energy(shape),
        Some(s) => on_grid(s, shape, observer.wavelengths()),
    }
}

/// Errors when `spectrum` lies wholly outside the observer's wavelengths `grid`.
pub(crate) fn check_overlap(spectrum: &Spectrum, grid: &[f64]) -> Result<()> {
    let (first, last) = spectrum.range();
    let (lo, hi) = (grid[0], grid[grid.len() - 1]);
    if last < lo || first > hi {
        return Err(Error::invalid(
            "spectrum",
            format!("{first}–{last} nm does not overlap the observer's {lo}–{hi} nm"),
        ));
    }
    Ok(())
}

/// `spectrum` on exactly the wavelengths `grid` of `shape`: unchanged if it
/// is already there, else aligned to `shape` (colour-science's
/// `reshape_sd`). Where aligning cannot land on the grid — a spectrum whose
/// own grid is offset from the observer's, say 5 nm data from 382.5 nm —
/// it is sampled at the grid's wavelengths instead. colour-science then
/// either fails on mismatched array lengths (observers from 360 nm) or
/// stretches the grid (the 2015 observers from 390 nm: 390, 391.0013, ...)
/// and gives other numbers, by a few 1e-3 relative; tristimulus's are the
/// spectrum's values at the observer's wavelengths.
pub(crate) fn on_grid(spectrum: &Spectrum, shape: SpectralShape, grid: &[f64]) -> Result<Spectrum> {
    if spectrum.wavelengths() == grid {
        return Ok(spectrum.clone());
    }
    check_overlap(spectrum, grid)?;
    let aligned = spectrum.align(shape, None, None)?;
    if aligned.wavelengths() == grid {
        return Ok(aligned);
    }
    Spectrum::new(grid.to_vec(), spectrum.sample(grid)?)
}
