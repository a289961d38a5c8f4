//! [`Spectrum`]: one sampled spectral distribution.

use super::{
    Extrapolator, Interpolator, SpectralShape, extrapolation_wavelengths, interpolation_grid,
    normalisation_scale, resample, trim_range, validate_values, validate_wavelengths,
};
use crate::error::{Error, Result};

/// One spectral distribution sampled at strictly increasing wavelengths (nm).
///
/// Values are in whatever unit the data carry (relative power, reflectance
/// 0–1, W·sr⁻¹·m⁻²·nm⁻¹ ...). Between samples the spectrum's
/// [`Interpolator`] gives its value, beyond them its [`Extrapolator`].
///
/// ```
/// use tristimulus::spectrum::{SpectralShape, Spectrum};
///
/// let s = Spectrum::new(vec![400.0, 500.0, 600.0], vec![0.25, 0.75, 0.5])?;
/// assert_eq!(s.value_at(450.0)?, 0.5); // linear: fewer than 4 samples
/// assert_eq!(s.value_at(700.0)?, 0.5); // constant beyond the last sample
/// let d65 = Spectrum::named("D65")?;
/// assert_eq!(d65.value_at(560.0)?, 100.0);
/// # Ok::<(), tristimulus::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "SpectrumData"))]
pub struct Spectrum {
    wavelengths: Vec<f64>,
    values: Vec<f64>,
    interpolator: Interpolator,
    extrapolator: Extrapolator,
}

impl Spectrum {
    /// A spectrum from wavelengths (nm) and values, with the default
    /// interpolator (CIE 167) and extrapolator (constant).
    ///
    /// Errors when the lengths differ, there are no samples, a wavelength is
    /// not finite and positive or does not increase strictly, or a value is
    /// NaN or infinite.
    pub fn new(wavelengths: Vec<f64>, values: Vec<f64>) -> Result<Self> {
        validate_wavelengths(&wavelengths)?;
        validate_values("spectrum", &wavelengths, &values)?;
        Ok(Spectrum {
            wavelengths,
            values,
            interpolator: Interpolator::default(),
            extrapolator: Extrapolator::default(),
        })
    }

    /// A spectrum sampled on a regular grid.
    pub fn from_shape(shape: SpectralShape, values: Vec<f64>) -> Result<Self> {
        Spectrum::new(shape.wavelengths(), values)
    }

    /// A spectrum with every value `f(λ)` on `shape`'s wavelengths.
    pub fn from_fn(shape: SpectralShape, f: impl Fn(f64) -> f64) -> Result<Self> {
        let wavelengths = shape.wavelengths();
        let values = wavelengths.iter().map(|&w| f(w)).collect();
        Spectrum::new(wavelengths, values)
    }

    /// The built-in dataset of this name (`D65`, `A`, `F11`, `LED-B3`,
    /// `cie1924-photopic`, `colorchecker-ohta/dark skin`, ...), with the
    /// interpolator colour-science gives it (linear for illuminants).
    ///
    /// Errors for an unknown name and for a dataset of several columns (use
    /// [`super::MultiSpectrum::named`] for those).
    pub fn named(name: &str) -> Result<Self> {
        let dataset = crate::datasets::find(name)?;
        let columns = dataset.columns();
        if columns.len() != 1 {
            return Err(Error::DatasetShape {
                name: dataset.name().to_string(),
                columns: columns.len(),
                message: "one spectrum was asked for".into(),
            });
        }
        Ok(Spectrum {
            wavelengths: dataset.wavelengths().to_vec(),
            values: dataset.values(0).unwrap_or_default().to_vec(),
            interpolator: dataset.interpolator(),
            extrapolator: dataset.extrapolator(),
        })
    }

    /// The same spectrum with another interpolator.
    pub fn with_interpolator(mut self, interpolator: Interpolator) -> Self {
        self.interpolator = interpolator;
        self
    }

    /// The same spectrum with another extrapolator.
    pub fn with_extrapolator(mut self, extrapolator: Extrapolator) -> Self {
        self.extrapolator = extrapolator;
        self
    }

    /// The wavelengths, nm.
    pub fn wavelengths(&self) -> &[f64] {
        &self.wavelengths
    }

    /// The values, one per wavelength.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The number of samples (at least 1).
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.wavelengths.len()
    }

    /// The interpolator used between samples.
    pub fn interpolator(&self) -> Interpolator {
        self.interpolator
    }

    /// The extrapolator used beyond the samples.
    pub fn extrapolator(&self) -> Extrapolator {
        self.extrapolator
    }

    /// The first and last wavelengths, nm.
    pub fn range(&self) -> (f64, f64) {
        (self.wavelengths[0], self.wavelengths[self.len() - 1])
    }

    /// The least spacing between neighbouring samples, nm (0 for one sample);
    /// colour-science's `shape.interval`.
    pub fn interval(&self) -> f64 {
        super::least_interval(&self.wavelengths)
    }

    /// True when all neighbouring spacings are bit-for-bit equal.
    pub fn is_regular(&self) -> bool {
        super::is_uniform(&self.wavelengths)
    }

    /// The regular grid the samples lie on, if they lie on one.
    pub fn shape(&self) -> Option<SpectralShape> {
        let (start, end) = self.range();
        let interval = self.interval();
        if !self.is_regular() || interval <= 0.0 {
            return None;
        }
        SpectralShape::new(start, end, interval).ok()
    }

    /// colour-science's `sd.shape`: the first and last wavelengths with the
    /// least interval, for irregular data too (where its wavelengths are not
    /// the samples'); `None` for a single sample, which has no interval.
    /// colour-science's `sd_to_XYZ` compares this with the observer's shape
    /// to decide whether to reshape.
    pub fn bounding_shape(&self) -> Option<SpectralShape> {
        let (start, end) = self.range();
        SpectralShape::new(start, end, self.interval()).ok()
    }

    /// The wavelength (nm) and value of the largest sample (the first of equals).
    pub fn peak(&self) -> (f64, f64) {
        let mut best = 0;
        for (i, &v) in self.values.iter().enumerate() {
            if v > self.values[best] {
                best = i;
            }
        }
        (self.wavelengths[best], self.values[best])
    }

    /// The value at `lambda_nm`, interpolated or extrapolated.
    ///
    /// Errors when the spectrum's interpolator cannot serve its data
    /// (Sprague asked for on irregular data), when `lambda_nm` is not finite,
    /// or when the extrapolated value is not (a NaN fill value, a linear
    /// extension that overflows f64).
    /// Evaluating many wavelengths at once with [`Spectrum::sample`] builds
    /// the interpolant once.
    pub fn value_at(&self, lambda_nm: f64) -> Result<f64> {
        Ok(self.sample(&[lambda_nm])?[0])
    }

    /// The values at each of `wavelengths_nm`, interpolated or extrapolated.
    pub fn sample(&self, wavelengths_nm: &[f64]) -> Result<Vec<f64>> {
        resample(
            &self.wavelengths,
            &self.values,
            self.interpolator,
            self.extrapolator,
            wavelengths_nm,
        )
    }

    /// The interpolant built once, for evaluating the spectrum many times
    /// without failing or allocating (see [`super::Evaluator`]); errors only
    /// when the interpolator cannot serve the data (Sprague on irregular
    /// wavelengths, too few samples).
    pub fn evaluator(&self) -> Result<super::Evaluator<'_>> {
        super::Evaluator::new(
            &self.wavelengths,
            &self.values,
            self.interpolator,
            self.extrapolator,
        )
    }

    /// Resamples onto `shape` clipped to the data's own range;
    /// colour-science's `SpectralDistribution.interpolate`.
    ///
    /// The grid starts at `max(shape.start, first sample)` and ends at
    /// `min(shape.end, last sample)`; it is never extended (see
    /// [`Spectrum::align`]).
    ///
    /// With `interpolator` given, that one is used. Without it the choice is
    /// colour-science's: a spectrum whose own interpolator is
    /// [`Interpolator::Linear`] stays linear (the CIE illuminant tables), and
    /// any other (CIE 167, Sprague, cubic spline) means the CIE 167 choice —
    /// Sprague for regular data, the cubic spline otherwise — so a spectrum
    /// marked Sprague that turns out irregular still interpolates.
    pub fn interpolate(
        &self,
        shape: SpectralShape,
        interpolator: Option<Interpolator>,
    ) -> Result<Spectrum> {
        let (first, last) = self.range();
        let grid = interpolation_grid(first, last, shape)?;
        let kind = interpolator.unwrap_or(match self.interpolator {
            Interpolator::Linear => Interpolator::Linear,
            _ => Interpolator::Cie167,
        });
        let values = resample(
            &self.wavelengths,
            &self.values,
            kind,
            self.extrapolator,
            &grid,
        )?;
        Ok(Spectrum {
            wavelengths: grid,
            values,
            ..*self
        })
    }

    /// Extends the data beyond its ends towards `shape`'s bounds, with
    /// `extrapolator` or the spectrum's own, stepping by the data's least
    /// interval; colour-science's `SpectralDistribution.extrapolate`.
    ///
    /// Below the first sample the new wavelengths are `shape.start + k·Δ`
    /// while under the first sample; above the last they are `last + k·Δ`,
    /// `k = 1, 2, ...`, up to the first one at or past `shape.end`.
    ///
    /// Errors when that would add more than ten million samples (a tiny
    /// data interval over a wide shape) or when an extrapolated value is not
    /// finite (a NaN fill value, a linear extension that overflows).
    pub fn extrapolate(
        &self,
        shape: SpectralShape,
        extrapolator: Option<Extrapolator>,
    ) -> Result<Spectrum> {
        let kind = extrapolator.unwrap_or(self.extrapolator);
        let (below, above) = extrapolation_wavelengths(&self.wavelengths, shape)?;
        let x = &self.wavelengths;
        let y = &self.values;
        let mut wavelengths = Vec::with_capacity(below.len() + x.len() + above.len());
        let mut values = Vec::with_capacity(wavelengths.capacity());
        values.extend(below.iter().map(|&w| kind.eval(x, y, w)));
        wavelengths.extend(below);
        wavelengths.extend_from_slice(x);
        values.extend_from_slice(y);
        values.extend(above.iter().map(|&w| kind.eval(x, y, w)));
        wavelengths.extend(above);
        validate_values("extrapolation", &wavelengths, &values)?;
        Ok(Spectrum {
            wavelengths,
            values,
            ..*self
        })
    }

    /// Interpolates onto `shape` then extrapolates to its bounds;
    /// colour-science's `SpectralDistribution.align`.
    pub fn align(
        &self,
        shape: SpectralShape,
        interpolator: Option<Interpolator>,
        extrapolator: Option<Extrapolator>,
    ) -> Result<Spectrum> {
        self.interpolate(shape, interpolator)?
            .extrapolate(shape, extrapolator)
    }

    /// Keeps the samples within `shape`'s bounds, without resampling;
    /// colour-science's `SpectralDistribution.trim`.
    pub fn trim(&self, shape: SpectralShape) -> Result<Spectrum> {
        let range = trim_range(&self.wavelengths, shape)?;
        Ok(Spectrum {
            wavelengths: self.wavelengths[range.clone()].to_vec(),
            values: self.values[range].to_vec(),
            ..*self
        })
    }

    /// Scales the values so that the largest is `factor`;
    /// colour-science's `SpectralDistribution.normalise`.
    ///
    /// Errors when the largest value is not positive. colour-science returns
    /// zeros when it is 0 and divides by it when it is negative, flipping the
    /// sign (`[-1, -2]` becomes `[1, 2]`).
    pub fn normalise(&self, factor: f64) -> Result<Spectrum> {
        let scale = normalisation_scale(&self.values, factor)?;
        self.map(|v| v * scale)
    }

    /// A spectrum with `f` applied to every value; errors if a result is
    /// not finite.
    pub fn map(&self, f: impl Fn(f64) -> f64) -> Result<Spectrum> {
        let values: Vec<f64> = self.values.iter().map(|&v| f(v)).collect();
        validate_values("spectrum map", &self.wavelengths, &values)?;
        Ok(Spectrum {
            wavelengths: self.wavelengths.clone(),
            values,
            ..*self
        })
    }

    /// Every value times `k`; errors if a result is not finite.
    pub fn scaled(&self, k: f64) -> Result<Spectrum> {
        self.map(|v| v * k)
    }

    /// Combines two spectra sample by sample on this spectrum's wavelengths
    /// that lie within `other`'s range, `other` interpolated there.
    ///
    /// colour-science evaluates `other` on all of `self`'s wavelengths
    /// (extrapolating it) and marks the wavelengths the two do not share as
    /// NaN; tristimulus instead keeps only the overlap, so nothing is
    /// extrapolated silently. Errors when the ranges do not overlap or a
    /// result is not finite (division by zero).
    pub fn zip_with(&self, other: &Spectrum, op: impl Fn(f64, f64) -> f64) -> Result<Spectrum> {
        let (lo, hi) = other.range();
        let start = self.wavelengths.partition_point(|&w| w < lo);
        let end = self.wavelengths.partition_point(|&w| w <= hi);
        if start >= end {
            return Err(Error::invalid(
                "spectrum arithmetic",
                format!(
                    "{}–{} nm and {lo}–{hi} nm do not overlap",
                    self.range().0,
                    self.range().1
                ),
            ));
        }
        let wavelengths = self.wavelengths[start..end].to_vec();
        let theirs = other.sample(&wavelengths)?;
        let values: Vec<f64> = self.values[start..end]
            .iter()
            .zip(&theirs)
            .map(|(&a, &b)| op(a, b))
            .collect();
        validate_values("spectrum arithmetic", &wavelengths, &values)?;
        Ok(Spectrum {
            wavelengths,
            values,
            ..*self
        })
    }

    /// `self + other` on the overlap of their ranges (see [`Spectrum::zip_with`]).
    pub fn try_add(&self, other: &Spectrum) -> Result<Spectrum> {
        self.zip_with(other, |a, b| a + b)
    }

    /// `self − other` on the overlap of their ranges.
    pub fn try_sub(&self, other: &Spectrum) -> Result<Spectrum> {
        self.zip_with(other, |a, b| a - b)
    }

    /// `self × other` on the overlap of their ranges (a reflectance under an illuminant).
    pub fn try_mul(&self, other: &Spectrum) -> Result<Spectrum> {
        self.zip_with(other, |a, b| a * b)
    }

    /// `self ÷ other` on the overlap of their ranges; errors where `other` is 0.
    pub fn try_div(&self, other: &Spectrum) -> Result<Spectrum> {
        self.zip_with(other, |a, b| a / b)
    }
}

/// What a serialised [`Spectrum`] holds; deserialising goes through
/// [`Spectrum::new`]'s checks.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
struct SpectrumData {
    wavelengths: Vec<f64>,
    values: Vec<f64>,
    #[serde(default)]
    interpolator: Interpolator,
    #[serde(default)]
    extrapolator: Extrapolator,
}

#[cfg(feature = "serde")]
impl TryFrom<SpectrumData> for Spectrum {
    type Error = Error;

    fn try_from(data: SpectrumData) -> Result<Self> {
        Ok(Spectrum::new(data.wavelengths, data.values)?
            .with_interpolator(data.interpolator)
            .with_extrapolator(data.extrapolator))
    }
}
