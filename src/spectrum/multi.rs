//! [`MultiSpectrum`]: several spectra on one set of wavelengths.

use super::{
    Extrapolator, Interpolator, SpectralShape, Spectrum, validate_values, validate_wavelengths,
};
use crate::error::{Error, Result};

/// Several spectral distributions sampled at the same wavelengths: the three
/// functions of an observer's colour-matching functions, a set of
/// reflectance measurements, the columns of a CSV file.
///
/// Each column has a label (`x_bar`, `dark skin`, or the CSV header). The
/// reshaping methods act on every column as [`Spectrum`]'s do, with one
/// interpolator and extrapolator for all.
///
/// ```
/// use tristimulus::spectrum::MultiSpectrum;
///
/// let cmfs = MultiSpectrum::named("cie1931-2")?;
/// assert_eq!(cmfs.labels(), ["x_bar", "y_bar", "z_bar"]);
/// assert_eq!(cmfs.column(1)?.value_at(555.0)?, 1.0);
/// # Ok::<(), tristimulus::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "MultiSpectrumData"))]
pub struct MultiSpectrum {
    wavelengths: Vec<f64>,
    columns: Vec<Vec<f64>>,
    labels: Vec<String>,
    interpolator: Interpolator,
    extrapolator: Extrapolator,
}

impl MultiSpectrum {
    /// Spectra from shared wavelengths (nm), one value column per spectrum,
    /// and a label for each column.
    ///
    /// Errors when there are no columns, labels and columns differ in number,
    /// or any column fails [`Spectrum::new`]'s checks.
    pub fn new(wavelengths: Vec<f64>, columns: Vec<Vec<f64>>, labels: Vec<String>) -> Result<Self> {
        validate_wavelengths(&wavelengths)?;
        if columns.is_empty() {
            return Err(Error::invalid("spectra", "no value columns"));
        }
        if labels.len() != columns.len() {
            return Err(Error::invalid(
                "spectra",
                format!("{} labels for {} columns", labels.len(), columns.len()),
            ));
        }
        for (label, column) in labels.iter().zip(&columns) {
            validate_values(label, &wavelengths, column)?;
        }
        Ok(MultiSpectrum {
            wavelengths,
            columns,
            labels,
            interpolator: Interpolator::default(),
            extrapolator: Extrapolator::default(),
        })
    }

    /// Spectra that already share their wavelengths, labelled `labels`.
    ///
    /// Errors when the wavelengths differ; align them first.
    pub fn from_spectra(spectra: &[Spectrum], labels: Vec<String>) -> Result<Self> {
        let first = spectra
            .first()
            .ok_or_else(|| Error::invalid("spectra", "no spectra"))?;
        if let Some(i) = spectra
            .iter()
            .position(|s| s.wavelengths() != first.wavelengths())
        {
            return Err(Error::invalid(
                "spectra",
                format!("spectrum {i} has other wavelengths than spectrum 0; align them first"),
            ));
        }
        let columns = spectra.iter().map(|s| s.values().to_vec()).collect();
        Ok(
            MultiSpectrum::new(first.wavelengths().to_vec(), columns, labels)?
                .with_interpolator(first.interpolator())
                .with_extrapolator(first.extrapolator()),
        )
    }

    /// The built-in dataset of this name (`cie1931-2`, `cie1964-10`,
    /// `stiles-burch1959-10`, `colorchecker-ohta`, `cie-fl`, `D65`, ...).
    /// A single-column dataset gives one column.
    pub fn named(name: &str) -> Result<Self> {
        let dataset = crate::datasets::find(name)?;
        let columns: Vec<Vec<f64>> = (0..dataset.columns().len())
            .filter_map(|j| dataset.values(j).map(<[f64]>::to_vec))
            .collect();
        Ok(MultiSpectrum {
            wavelengths: dataset.wavelengths().to_vec(),
            columns,
            labels: dataset.columns().iter().map(|s| s.to_string()).collect(),
            interpolator: dataset.interpolator(),
            extrapolator: dataset.extrapolator(),
        })
    }

    /// The same spectra with another interpolator.
    pub fn with_interpolator(mut self, interpolator: Interpolator) -> Self {
        self.interpolator = interpolator;
        self
    }

    /// The same spectra with another extrapolator.
    pub fn with_extrapolator(mut self, extrapolator: Extrapolator) -> Self {
        self.extrapolator = extrapolator;
        self
    }

    /// The shared wavelengths, nm.
    pub fn wavelengths(&self) -> &[f64] {
        &self.wavelengths
    }

    /// The columns' labels.
    pub fn labels(&self) -> &[String] {
        &self.labels
    }

    /// colour-science's `shape`: first and last wavelengths with the least
    /// interval (see [`Spectrum::bounding_shape`]); `None` for one sample.
    pub fn bounding_shape(&self) -> Option<SpectralShape> {
        let w = &self.wavelengths;
        SpectralShape::new(w[0], w[w.len() - 1], super::least_interval(w)).ok()
    }

    /// The number of spectra (columns).
    pub fn n_columns(&self) -> usize {
        self.columns.len()
    }

    /// The values of column `j`.
    pub fn values(&self, j: usize) -> Option<&[f64]> {
        self.columns.get(j).map(Vec::as_slice)
    }

    /// The interpolator used between samples.
    pub fn interpolator(&self) -> Interpolator {
        self.interpolator
    }

    /// The extrapolator used beyond the samples.
    pub fn extrapolator(&self) -> Extrapolator {
        self.extrapolator
    }

    /// Column `j` as a spectrum; errors when there is no such column.
    pub fn column(&self, j: usize) -> Result<Spectrum> {
        let values = self.columns.get(j).ok_or_else(|| {
            Error::invalid(
                "column",
                format!("no column {j}; there are {}", self.columns.len()),
            )
        })?;
        Ok(Spectrum::new(self.wavelengths.clone(), values.clone())?
            .with_interpolator(self.interpolator)
            .with_extrapolator(self.extrapolator))
    }

    /// The column labelled `label` as a spectrum.
    pub fn column_by_label(&self, label: &str) -> Result<Spectrum> {
        let j = self.labels.iter().position(|l| l == label).ok_or_else(|| {
            Error::invalid(
                "column",
                format!("no column {label:?}; the labels are {:?}", self.labels),
            )
        })?;
        self.column(j)
    }

    /// Every column as a spectrum.
    pub fn to_spectra(&self) -> Vec<Spectrum> {
        (0..self.columns.len())
            .filter_map(|j| self.column(j).ok())
            .collect()
    }

    /// Applies `op` to every column and gathers the results, which share
    /// their wavelengths because `op` depends on the wavelengths alone.
    fn per_column(&self, op: impl Fn(&Spectrum) -> Result<Spectrum>) -> Result<MultiSpectrum> {
        let spectra = self
            .to_spectra()
            .iter()
            .map(op)
            .collect::<Result<Vec<_>>>()?;
        MultiSpectrum::from_spectra(&spectra, self.labels.clone())
    }

    /// Every column resampled as [`Spectrum::interpolate`] does.
    pub fn interpolate(
        &self,
        shape: SpectralShape,
        interpolator: Option<Interpolator>,
    ) -> Result<MultiSpectrum> {
        self.per_column(|s| s.interpolate(shape, interpolator))
    }

    /// Every column extended as [`Spectrum::extrapolate`] does.
    pub fn extrapolate(
        &self,
        shape: SpectralShape,
        extrapolator: Option<Extrapolator>,
    ) -> Result<MultiSpectrum> {
        self.per_column(|s| s.extrapolate(shape, extrapolator))
    }

    /// Every column interpolated then extrapolated, as [`Spectrum::align`].
    pub fn align(
        &self,
        shape: SpectralShape,
        interpolator: Option<Interpolator>,
        extrapolator: Option<Extrapolator>,
    ) -> Result<MultiSpectrum> {
        self.per_column(|s| s.align(shape, interpolator, extrapolator))
    }

    /// Every column cut to `shape`'s bounds, as [`Spectrum::trim`].
    pub fn trim(&self, shape: SpectralShape) -> Result<MultiSpectrum> {
        self.per_column(|s| s.trim(shape))
    }

    /// Every column scaled so that its own largest value is `factor`, as
    /// colour-science's `MultiSpectralDistributions.normalise`.
    pub fn normalise(&self, factor: f64) -> Result<MultiSpectrum> {
        self.per_column(|s| s.normalise(factor))
    }
}

/// What a serialised [`MultiSpectrum`] holds; deserialising goes through
/// [`MultiSpectrum::new`]'s checks.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
struct MultiSpectrumData {
    wavelengths: Vec<f64>,
    columns: Vec<Vec<f64>>,
    labels: Vec<String>,
    #[serde(default)]
    interpolator: Interpolator,
    #[serde(default)]
    extrapolator: Extrapolator,
}

#[cfg(feature = "serde")]
impl TryFrom<MultiSpectrumData> for MultiSpectrum {
    type Error = Error;

    fn try_from(data: MultiSpectrumData) -> Result<Self> {
        Ok(
            MultiSpectrum::new(data.wavelengths, data.columns, data.labels)?
                .with_interpolator(data.interpolator)
                .with_extrapolator(data.extrapolator),
        )
    }
}
