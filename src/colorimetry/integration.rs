//! Tristimulus values by direct integration: XYZ = k Σ R(λ) S(λ) x̄(λ) Δλ over
//! the observer's wavelengths, colour-science's `sd_to_XYZ_integration` and
//! `msds_to_XYZ_integration`.
//!
//! For many spectra on one grid the products k·S·x̄·Δλ are computed once
//! ([`Weights`]) and each spectrum then costs 3 × n multiply-adds.

use super::{Normalisation, Observer, illuminant_on, on_grid};
use crate::error::{Error, Result};
use crate::spectrum::{MultiSpectrum, Spectrum};
use crate::xyz::Xyz;

/// Tristimulus weights for integration on one grid: `wᵢ = k·S(λᵢ)·x̄(λᵢ)·Δλ`
/// (and ȳ, z̄), so that XYZ = Σ R(λᵢ)·wᵢ.
#[derive(Debug, Clone, PartialEq)]
pub struct Weights {
    wavelengths: Vec<f64>,
    /// Interleaved per wavelength: `[wx, wy, wz]`.
    w: Vec<[f64; 3]>,
}

impl Weights {
    /// The weights of `observer` under `illuminant` (E when `None`) with
    /// `normalisation`, on the observer's grid.
    ///
    /// Errors when the illuminant cannot be aligned to the observer, or when
    /// Σ ȳ S Δλ = 0 under [`Normalisation::PerfectDiffuser`] (an illuminant
    /// with no luminance has no perfect-diffuser white).
    pub fn new(
        observer: &Observer,
        illuminant: Option<&Spectrum>,
        normalisation: Normalisation,
    ) -> Result<Self> {
        let s = illuminant_on(observer, illuminant)?;
        let s = s.values();
        // colour-science's `cmfs.shape.interval`: the least spacing.
        let d_w = observer.shape().interval();
        let (x, y, z) = (observer.column(0), observer.column(1), observer.column(2));
        let k = match normalisation {
            Normalisation::PerfectDiffuser => {
                let sum: f64 = y.iter().zip(s).map(|(y, s)| y * s).sum::<f64>() * d_w;
                if sum == 0.0 || !sum.is_finite() {
                    return Err(Error::invalid(
                        "illuminant",
                        format!(
                            "Σ ȳ·S·Δλ = {sum}; the illuminant has no luminance to normalise by"
                        ),
                    ));
                }
                1.0 / sum
            }
            Normalisation::Absolute(k) => {
                if !k.is_finite() {
                    return Err(Error::invalid(
                        "normalisation",
                        format!("k = {k} is not finite"),
                    ));
                }
                k
            }
        };
        let w = (0..s.len())
            .map(|i| {
                [
                    k * s[i] * x[i] * d_w,
                    k * s[i] * y[i] * d_w,
                    k * s[i] * z[i] * d_w,
                ]
            })
            .collect();
        Ok(Weights {
            wavelengths: observer.wavelengths().to_vec(),
            w,
        })
    }

    /// The wavelengths the weights are on, nm.
    pub fn wavelengths(&self) -> &[f64] {
        &self.wavelengths
    }

    /// XYZ of values `r` given on [`Weights::wavelengths`] (as many).
    ///
    /// # Panics
    /// When `r` has another length.
    #[inline]
    pub fn apply(&self, r: &[f64]) -> Xyz {
        assert_eq!(r.len(), self.w.len(), "values and weights differ in length");
        let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
        for (r, w) in r.iter().zip(&self.w) {
            x += r * w[0];
            y += r * w[1];
            z += r * w[2];
        }
        Xyz::new(x, y, z)
    }
}

/// XYZ of `sample` by integration; see [`super::sd_to_xyz`].
pub fn sd_to_xyz_integration(
    sample: &Spectrum,
    observer: &Observer,
    illuminant: Option<&Spectrum>,
    normalisation: Normalisation,
) -> Result<Xyz> {
    let weights = Weights::new(observer, illuminant, normalisation)?;
    let r = on_grid(sample, observer.shape(), observer.wavelengths())?;
    Ok(weights.apply(r.values()))
}

/// XYZ of every column of `samples` by integration, the weights computed
/// once; colour-science's `msds_to_XYZ_integration`. Columns are spread over
/// threads (rayon) when there are many.
pub fn msds_to_xyz_integration(
    samples: &MultiSpectrum,
    observer: &Observer,
    illuminant: Option<&Spectrum>,
    normalisation: Normalisation,
) -> Result<Vec<Xyz>> {
    let weights = Weights::new(observer, illuminant, normalisation)?;
    let on_observer = if samples.wavelengths() == observer.wavelengths() {
        std::borrow::Cow::Borrowed(samples)
    } else {
        let spectra = samples
            .to_spectra()
            .iter()
            .map(|s| on_grid(s, observer.shape(), observer.wavelengths()))
            .collect::<Result<Vec<_>>>()?;
        std::borrow::Cow::Owned(MultiSpectrum::from_spectra(
            &spectra,
            samples.labels().to_vec(),
        )?)
    };
    let columns: Vec<&[f64]> = (0..on_observer.n_columns())
        .filter_map(|j| on_observer.values(j))
        .collect();
    Ok(batch(&weights, &columns))
}

/// XYZ of many spectra given as rows on the weights' wavelengths.
///
/// Errors when a row has another length or holds a non-finite value.
pub fn rows_to_xyz(weights: &Weights, rows: &[&[f64]]) -> Result<Vec<Xyz>> {
    let n = weights.wavelengths().len();
    for (i, row) in rows.iter().enumerate() {
        if row.len() != n {
            return Err(Error::invalid(
                "spectra",
                format!("row {i} has {} values for {n} wavelengths", row.len()),
            ));
        }
        if let Some(j) = row.iter().position(|v| !v.is_finite()) {
            return Err(Error::invalid(
                "spectra",
                format!(
                    "row {i}: value {} at {} nm is not finite",
                    row[j],
                    weights.wavelengths()[j]
                ),
            ));
        }
    }
    Ok(batch(weights, rows))
}

/// Below this many spectra one thread does the work.
const PARALLEL_THRESHOLD: usize = 2048;

fn batch(weights: &Weights, rows: &[&[f64]]) -> Vec<Xyz> {
    if rows.len() < PARALLEL_THRESHOLD {
        return rows.iter().map(|r| weights.apply(r)).collect();
    }
    use rayon::prelude::*;
    rows.par_iter().map(|r| weights.apply(r)).collect()
}
