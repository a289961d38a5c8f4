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
    /// The weights of x̄, ȳ and z̄, one array each.
    wx: Vec<f64>,
    wy: Vec<f64>,
    wz: Vec<f64>,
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
        // The illuminant as given must be non-negative; interpolating it onto
        // the observer's grid may overshoot below zero near a spectral line
        // (Sprague ringing), which is accepted, as colour-science accepts it.
        if let Some(s) = illuminant {
            super::check_non_negative("illuminant", s.wavelengths(), s.values())?;
        }
        let s = illuminant_on(observer, illuminant)?;
        let s = s.values();
        // colour-science's `cmfs.shape.interval`: the least spacing.
        let d_w = observer.shape().interval();
        let (x, y, z) = (observer.column(0), observer.column(1), observer.column(2));
        let k = match normalisation {
            Normalisation::PerfectDiffuser => {
                let sum: f64 = y.iter().zip(s).map(|(y, s)| y * s).sum::<f64>() * d_w;
                if !sum.is_finite() {
                    return Err(Error::invalid(
                        "illuminant",
                        format!("Σ ȳ·S·Δλ = {sum} overflows f64; scale the illuminant down"),
                    ));
                }
                if sum == 0.0 {
                    return Err(Error::invalid(
                        "illuminant",
                        "Σ ȳ·S·Δλ = 0; the illuminant has no luminance to normalise by",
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
        let weigh = |c: &[f64]| (0..s.len()).map(|i| k * s[i] * c[i] * d_w).collect();
        Ok(Weights {
            wavelengths: observer.wavelengths().to_vec(),
            wx: weigh(x),
            wy: weigh(y),
            wz: weigh(z),
        })
    }

    /// The wavelengths the weights are on, nm.
    pub fn wavelengths(&self) -> &[f64] {
        &self.wavelengths
    }

    /// XYZ of values `r` given on [`Weights::wavelengths`] (as many).
    ///
    /// Three dot products of length n, with eight partial sums each so that
    /// they vectorise; with AVX2 and FMA (detected at run time) in fused
    /// multiply-adds, else in SSE2 multiplies and adds. The two paths round
    /// differently, by a few ulps of the sum.
    ///
    /// # Panics
    /// When `r` has another length.
    #[inline]
    pub fn apply(&self, r: &[f64]) -> Xyz {
        self.apply_with_least(r).0
    }

    /// [`Weights::apply`], and the least of the values, found in the same pass.
    #[inline]
    pub(crate) fn apply_with_least(&self, r: &[f64]) -> (Xyz, f64) {
        assert_eq!(
            r.len(),
            self.wx.len(),
            "values and weights differ in length"
        );
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                // SAFETY: the CPU has just been found to support AVX2 and FMA.
                let [x, y, z, least] = unsafe { dot3_avx2_fma(r, &self.wx, &self.wy, &self.wz) };
                return (Xyz::new(x, y, z), least);
            }
        }
        let [x, y, z, least] = dot3_portable(r, &self.wx, &self.wy, &self.wz);
        (Xyz::new(x, y, z), least)
    }
}

/// Lanes of partial sums per dot product: enough independent chains to hide
/// the add latency and fill two 256-bit registers.
const LANES: usize = 8;

/// Eight partial sums per dot product, multiplies and adds (SSE2, which
/// every x86-64 has, or whatever the target offers).
fn dot3_portable(r: &[f64], wx: &[f64], wy: &[f64], wz: &[f64]) -> [f64; 4] {
    let mut lanes_least = [f64::INFINITY; LANES];
    let mut ax = [0.0f64; LANES];
    let mut ay = [0.0f64; LANES];
    let mut az = [0.0f64; LANES];
    let chunks = r
        .chunks_exact(LANES)
        .zip(wx.chunks_exact(LANES))
        .zip(wy.chunks_exact(LANES))
        .zip(wz.chunks_exact(LANES));
    for (((r, x), y), z) in chunks {
        for l in 0..LANES {
            ax[l] += r[l] * x[l];
            ay[l] += r[l] * y[l];
            az[l] += r[l] * z[l];
            lanes_least[l] = lanes_least[l].min(r[l]);
        }
    }
    let mut least = lanes_least.iter().copied().fold(f64::INFINITY, f64::min);
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    for l in 0..LANES {
        x += ax[l];
        y += ay[l];
        z += az[l];
    }
    for j in r.len() / LANES * LANES..r.len() {
        x += r[j] * wx[j];
        y += r[j] * wy[j];
        z += r[j] * wz[j];
        least = least.min(r[j]);
    }
    [x, y, z, least]
}

/// The same sums in 256-bit registers: two per dot product (eight partial
/// sums), loads unaligned.
///
/// # Safety
/// The CPU must support AVX2 and FMA, and `wx`, `wy`, `wz` must be at least
/// as long as `r`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn dot3_avx2_fma(r: &[f64], wx: &[f64], wy: &[f64], wz: &[f64]) -> [f64; 4] {
    use std::arch::x86_64::*;
    debug_assert!(wx.len() >= r.len() && wy.len() >= r.len() && wz.len() >= r.len());
    let n = r.len() / LANES * LANES;
    let (pr, px, py, pz) = (r.as_ptr(), wx.as_ptr(), wy.as_ptr(), wz.as_ptr());
    // SAFETY: every index below is under n ≤ r.len() ≤ the weights' lengths.
    unsafe {
        let mut ax = [_mm256_setzero_pd(); 2];
        let mut ay = [_mm256_setzero_pd(); 2];
        let mut az = [_mm256_setzero_pd(); 2];
        // One running minimum per half, so that neither is a chain of latencies.
        let mut least = [_mm256_set1_pd(f64::INFINITY); 2];
        let mut i = 0;
        while i < n {
            for h in 0..2 {
                let k = i + 4 * h;
                let v = _mm256_loadu_pd(pr.add(k));
                ax[h] = _mm256_fmadd_pd(v, _mm256_loadu_pd(px.add(k)), ax[h]);
                ay[h] = _mm256_fmadd_pd(v, _mm256_loadu_pd(py.add(k)), ay[h]);
                az[h] = _mm256_fmadd_pd(v, _mm256_loadu_pd(pz.add(k)), az[h]);
                least[h] = _mm256_min_pd(least[h], v);
            }
            i += LANES;
        }
        let sum = |a: [__m256d; 2]| {
            let mut lanes = [0.0f64; 4];
            _mm256_storeu_pd(lanes.as_mut_ptr(), _mm256_add_pd(a[0], a[1]));
            (lanes[0] + lanes[1]) + (lanes[2] + lanes[3])
        };
        let (mut x, mut y, mut z) = (sum(ax), sum(ay), sum(az));
        let mut lanes = [0.0f64; 4];
        _mm256_storeu_pd(lanes.as_mut_ptr(), _mm256_min_pd(least[0], least[1]));
        let mut least = lanes.iter().copied().fold(f64::INFINITY, f64::min);
        for j in n..r.len() {
            x = r[j].mul_add(wx[j], x);
            y = r[j].mul_add(wy[j], y);
            z = r[j].mul_add(wz[j], z);
            least = least.min(r[j]);
        }
        [x, y, z, least]
    }
}

/// XYZ of `sample` by integration; see [`super::sd_to_xyz`].
pub fn sd_to_xyz_integration(
    sample: &Spectrum,
    observer: &Observer,
    illuminant: Option<&Spectrum>,
    normalisation: Normalisation,
) -> Result<Xyz> {
    // The sample as given must be non-negative (interpolation overshoot on
    // the observer's grid is accepted, as for the illuminant).
    super::check_non_negative("sample", sample.wavelengths(), sample.values())?;
    let weights = Weights::new(observer, illuminant, normalisation)?;
    let r = on_grid(sample, observer.shape(), observer.wavelengths())?;
    super::finite_xyz(weights.apply(r.values()))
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
    for (j, label) in samples.labels().iter().enumerate() {
        if let Some(values) = samples.values(j) {
            super::check_non_negative(label, samples.wavelengths(), values)?;
        }
    }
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
    // Negative values were looked for in the data as given; aligning may
    // overshoot below zero, which is accepted.
    checked(&weights, &columns, batch(&weights, &columns), false)
}

/// XYZ of many spectra given as rows on the weights' wavelengths.
///
/// Errors when a row has another length or holds a NaN, infinite or
/// negative value.
pub fn rows_to_xyz(weights: &Weights, rows: &[&[f64]]) -> Result<Vec<Xyz>> {
    let n = weights.wavelengths().len();
    if let Some(i) = rows.iter().position(|row| row.len() != n) {
        return Err(Error::invalid(
            "spectra",
            format!("row {i} has {} values for {n} wavelengths", rows[i].len()),
        ));
    }
    checked(weights, rows, batch(weights, rows), true)
}

/// The XYZ of a batch, or an error naming the first row with a NaN,
/// infinite or negative value.
///
/// The least value of each row comes out of the same pass as its sums, and
/// a NaN or infinite value anywhere in a row makes its sums non-finite (∞·0
/// is NaN too), so no second pass over the data is needed; only a bad row
/// is searched for its culprit.
fn checked(
    weights: &Weights,
    rows: &[&[f64]],
    results: Vec<(Xyz, f64)>,
    refuse_negative: bool,
) -> Result<Vec<Xyz>> {
    let wavelengths = weights.wavelengths();
    for (i, (c, least)) in results.iter().enumerate() {
        if !(c.x.is_finite() && c.y.is_finite() && c.z.is_finite()) {
            let row = rows[i];
            return Err(match row.iter().position(|v| !v.is_finite()) {
                Some(j) => Error::invalid(
                    "spectra",
                    format!(
                        "row {i}: value {} at {} nm is not finite",
                        row[j], wavelengths[j]
                    ),
                ),
                None => Error::invalid("spectra", format!("row {i}: its XYZ overflows f64")),
            });
        }
        if refuse_negative && *least < 0.0 {
            super::check_non_negative(&format!("row {i}"), wavelengths, rows[i])?;
        }
    }
    Ok(results.into_iter().map(|(c, _)| c).collect())
}

/// Below this many spectra one thread does the work.
const PARALLEL_THRESHOLD: usize = 2048;

fn batch(weights: &Weights, rows: &[&[f64]]) -> Vec<(Xyz, f64)> {
    if rows.len() < PARALLEL_THRESHOLD {
        return rows.iter().map(|r| weights.apply_with_least(r)).collect();
    }
    use rayon::prelude::*;
    rows.par_iter()
        .map(|r| weights.apply_with_least(r))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both paths sum the same products in other orders and roundings: they
    /// agree with an exactly rounded sum to a few ulps of Σ|r·w|.
    #[test]
    fn portable_and_fma_paths_agree_with_an_exact_sum() {
        let n = 471;
        let mut state = 12345u64;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.25
        };
        let r: Vec<f64> = (0..n).map(|_| next()).collect();
        let w: [Vec<f64>; 3] = std::array::from_fn(|_| (0..n).map(|_| next()).collect());
        // Reference: Neumaier's compensated sum of the rounded products, within
        // an ulp or so of the exact sum.
        let reference: Vec<f64> = (0..3)
            .map(|c| {
                let (mut sum, mut comp) = (0.0f64, 0.0f64);
                for i in 0..n {
                    let p = r[i] * w[c][i];
                    let t = sum + p;
                    comp += if sum.abs() >= p.abs() {
                        (sum - t) + p
                    } else {
                        (p - t) + sum
                    };
                    sum = t;
                }
                sum + comp
            })
            .collect();
        let scale: Vec<f64> = (0..3)
            .map(|c| (0..n).map(|i| (r[i] * w[c][i]).abs()).sum())
            .collect();
        let tolerance = |c: usize| 8.0 * f64::EPSILON * scale[c];
        let portable = dot3_portable(&r, &w[0], &w[1], &w[2]);
        for c in 0..3 {
            assert!(
                (portable[c] - reference[c]).abs() <= tolerance(c),
                "portable {c}"
            );
        }
        let least = r.iter().copied().fold(f64::INFINITY, f64::min);
        assert_eq!(portable[3], least, "least value");
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: features detected just above; the weights are as long as r.
            let fused = unsafe { dot3_avx2_fma(&r, &w[0], &w[1], &w[2]) };
            for c in 0..3 {
                assert!((fused[c] - reference[c]).abs() <= tolerance(c), "fma {c}");
            }
            assert_eq!(fused[3], least);
        }
    }
}
