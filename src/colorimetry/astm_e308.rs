//! Tristimulus values by ASTM E308 (with the weighting factors of ASTM
//! E2022), as colour-science's `sd_to_XYZ_ASTME308` computes them.
//!
//! - 1 nm data: direct integration over the practice range 360–780 nm.
//! - 5 nm data: integration at 5 nm, the observer and illuminant taken at
//!   every fifth nanometre (E308's "omission" method).
//! - 10 nm data: tristimulus weighting factors built from the 1 nm observer
//!   and illuminant with the Lagrange interpolating coefficients of E2022
//!   (cubic at the ends of the range, four-point inside), and the factors of
//!   wavelengths beyond the measured range added to the end ones.
//! - 20 nm data: first interpolated to 10 nm as E308 §7.3 prescribes (the
//!   four-point midpoint formula inside; two points beyond each end by
//!   quadratic extrapolation from three 20 nm samples, `3v₀ − 3v₁ + v₂`, of
//!   which only the nearer one is used once the data are trimmed back), then
//!   as 10 nm.
//!
//! Data at 10 or 20 nm that do not start and end on a multiple of 10 nm are
//! aligned to the observer's 1 nm grid first (ASTM E308 does not define that
//! case; colour-science does this and warns).
//!
//! # References
//! - ASTM E308-22, *Standard Practice for Computing the Colors of Objects by
//!   Using the CIE System*, §7 and Tables 5 and 6.
//! - ASTM E2022-16, *Standard Practice for Calculation of Weighting Factors
//!   for Tristimulus Integration*, §7 (Lagrange interpolating coefficients).

use super::{Normalisation, Observer, Reshape, illuminant_on, integration};
use crate::error::{Error, Result};
use crate::spectrum::{SpectralShape, Spectrum};
use crate::xyz::Xyz;

/// ASTM E308's practice range, 360–780 nm at 1 nm.
pub const PRACTICE_RANGE: SpectralShape = SpectralShape::ASTM_E308_PRACTICE;

/// The choices ASTM E308 leaves open; colour-science's defaults.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Options {
    /// Trim the observer to 360–780 nm.
    pub use_practice_range: bool,
    /// 5 nm data by integration at 5 nm (the observer's 1 nm values omitted)
    /// rather than by weighting factors.
    pub mi_5nm_omission_method: bool,
    /// 20 nm data interpolated to 10 nm first.
    pub mi_20nm_interpolation_method: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            use_practice_range: true,
            mi_5nm_omission_method: true,
            mi_20nm_interpolation_method: true,
        }
    }
}

/// The Lagrange interpolating coefficients of order `n` at `r` (`n`
/// points at 0, 1, …, n−1): `L_j(r) = Π_{i≠j} (r − i)/(j − i)`.
pub fn lagrange_coefficients(r: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|j| {
            (0..n)
                .filter(|&i| i != j)
                .map(|i| (r - i as f64) / (j as f64 - i as f64))
                .fold(None, |acc: Option<f64>, b| Some(acc.map_or(b, |a| a * b)))
                .unwrap_or(1.0)
        })
        .collect()
}

/// ASTM E2022's Lagrange coefficients for `interval` nm data: `interval − 1`
/// rows for the 1 nm points between two measured ones, three columns
/// ("boundary", the first and last intervals) or four ("inner").
///
/// An `interval` below 2 has no points in between: no rows.
pub fn lagrange_coefficients_astm_e2022(interval: usize, inner: bool) -> Vec<Vec<f64>> {
    if interval < 2 {
        return Vec::new();
    }
    let n = interval - 1;
    let (start, stop) = (1.0 / interval as f64, 1.0 - 1.0 / interval as f64);
    let step = if n > 1 {
        (stop - start) / (n - 1) as f64
    } else {
        0.0
    };
    (0..n)
        .map(|i| {
            // numpy.linspace(1/interval, 1 − 1/interval, interval − 1).
            let mut r = if i + 1 == n && n > 1 {
                stop
            } else {
                i as f64 * step + start
            };
            if inner {
                r += 1.0;
            }
            lagrange_coefficients(r, if inner { 4 } else { 3 })
        })
        .collect()
}

/// Tristimulus weighting factors (ASTM E2022) for data every `interval` nm
/// from the first wavelength of a 1 nm observer and illuminant; row `g` is
/// the factor of the `g`-th measured wavelength. Normalised so that Σ W_y =
/// 100 unless `k` is given (colour-science's
/// `tristimulus_weighting_factors_ASTME2022`).
fn weighting_factors(
    cmfs: [&[f64]; 3],
    s: &[f64],
    interval: usize,
    k: Option<f64>,
) -> Result<Vec<[f64; 3]>> {
    let w_c = s.len();
    let rows = (w_c - 1) / interval + 1;
    if rows < 4 {
        return Err(Error::unsuitable(
            "ASTM E2022 weighting factors",
            format!(
                "{w_c} nm of observer gives {rows} points at {interval} nm; at least 4 are needed"
            ),
        ));
    }
    let c_c = lagrange_coefficients_astm_e2022(interval, false);
    let c_b = lagrange_coefficients_astm_e2022(interval, true);
    let r_c = c_b.len();
    let w_lif = w_c - (w_c - 1) % interval - 1 - r_c;
    let i_cm = rows - 1;
    let mut out = vec![[0.0; 3]; rows];
    for i in 0..3 {
        let y = cmfs[i];
        let mut w: Vec<f64> = (0..rows)
            .map(|g| s[g * interval] * y[g * interval])
            .collect();
        for (h, c) in c_c.iter().enumerate() {
            for g in 0..3 {
                w[g] += c[g] * s[h + 1] * y[h + 1];
            }
        }
        for h in 0..r_c {
            for g in (i_cm - 2..=i_cm).rev() {
                w[g] += c_c[r_c - h - 1][i_cm - g] * s[h + w_lif] * y[h + w_lif];
            }
        }
        for h in 0..rows - 3 {
            for (g, c) in c_b.iter().enumerate() {
                let w_i = (r_c + 1) * (h + 1) + 1 + g;
                w[h] += c[0] * s[w_i] * y[w_i];
                w[h + 1] += c[1] * s[w_i] * y[w_i];
                w[h + 2] += c[2] * s[w_i] * y[w_i];
                w[h + 3] += c[3] * s[w_i] * y[w_i];
            }
        }
        for h in (w_c - (w_c - 1) % interval)..w_c {
            w[i_cm] += s[h] * y[h];
        }
        for (row, v) in out.iter_mut().zip(w) {
            row[i] = v;
        }
    }
    let sum_y: f64 = out.iter().map(|r| r[1]).sum();
    let k = match k {
        Some(k) => k,
        None if sum_y != 0.0 => 100.0 / sum_y,
        None => {
            return Err(Error::invalid(
                "illuminant",
                "Σ W_y = 0; the illuminant has no luminance to normalise by",
            ));
        }
    };
    for row in &mut out {
        for v in row.iter_mut() {
            *v *= k;
        }
    }
    Ok(out)
}

/// Folds the weighting factors of wavelengths outside the measured range
/// into the end ones (ASTM E308 §7.4, colour-science's
/// `adjust_tristimulus_weighting_factors_ASTME308`).
fn adjust(w: &mut Vec<[f64; 3]>, start_w: f64, end_w: f64, interval: f64, start: f64, end: f64) {
    let start_index = ((start - start_w) / interval) as usize;
    for i in 0..start_index {
        let add = w[i];
        for c in 0..3 {
            w[start_index][c] += add[c];
        }
    }
    let end_index = ((end_w - end) / interval) as usize;
    let n = w.len();
    for i in 0..end_index {
        let add = w[n - i - 1];
        for c in 0..3 {
            w[n - end_index - 1][c] += add[c];
        }
    }
    w.truncate(n - end_index);
    w.drain(..start_index);
}

/// XYZ of `sample` by ASTM E308 with `options`; see [`super::sd_to_xyz`].
pub fn sd_to_xyz_astm_e308(
    sample: &Spectrum,
    observer: &Observer,
    illuminant: Option<&Spectrum>,
    normalisation: Normalisation,
    options: Options,
) -> Result<Xyz> {
    // The illuminant on the observer's full grid, as handle_spectral_arguments.
    let s_full = illuminant_on(observer, illuminant)?;
    super::check_inputs(sample, illuminant)?;
    super::check_overlap(sample, observer.wavelengths())?;
    let mut sd = sample.clone();
    let mut interval = sd.interval();
    if ![1.0, 5.0, 10.0, 20.0].contains(&interval) {
        return Err(Error::unsuitable(
            "ASTM E308",
            format!(
                "data every {interval} nm; ASTM E308 computes from 1, 5, 10 or 20 nm data (use the integration method)"
            ),
        ));
    }
    let (first, last) = sd.range();
    if (interval == 10.0 || interval == 20.0) && (first % 10.0 != 0.0 || last % 10.0 != 0.0) {
        sd = sd.align(observer.shape(), None, None)?;
        interval = sd.interval();
    }
    let cmfs = if options.use_practice_range {
        observer.reshaped(PRACTICE_RANGE, Reshape::Trim)?
    } else {
        observer.clone()
    };
    let k = match normalisation {
        Normalisation::PerfectDiffuser => None,
        Normalisation::Absolute(k) => Some(k),
    };
    // Integration aligns the illuminant as given to its (trimmed) observer:
    // the same values as aligning s_full again, and it checks the data as
    // given rather than their interpolation onto the full grid.
    if interval == 1.0 {
        return integration::sd_to_xyz_integration(&sd, &cmfs, illuminant, normalisation);
    }
    if interval == 5.0 && options.mi_5nm_omission_method {
        let shape = cmfs.shape();
        let cmfs = if shape.interval() != 5.0 {
            cmfs.reshaped(
                SpectralShape::new(shape.start(), shape.end(), 5.0)?,
                Reshape::Interpolate,
            )?
        } else {
            cmfs
        };
        return integration::sd_to_xyz_integration(&sd, &cmfs, illuminant, normalisation);
    }
    if interval == 20.0 && options.mi_20nm_interpolation_method {
        sd = interpolate_20nm_to_10nm(&sd, &cmfs)?;
    }
    let xyz = super::finite_xyz(weighting_factor_method(&sd, &cmfs, &s_full, k)?)?;
    // Weighting factors are normalised to Σ W_y = 100; absolute k as given.
    Ok(match normalisation {
        Normalisation::PerfectDiffuser => Xyz::new(xyz.x / 100.0, xyz.y / 100.0, xyz.z / 100.0),
        Normalisation::Absolute(_) => xyz,
    })
}

/// 20 nm data to 10 nm by ASTM E308 §7.3, as colour-science does it: trim
/// to the observer's range, align to 10 nm two points beyond each end,
/// replace the two outer points at each end by quadratic extrapolation from
/// three 20 nm samples and each in-between point by the four-point formula,
/// then trim back.
fn interpolate_20nm_to_10nm(sd: &Spectrum, cmfs: &Observer) -> Result<Spectrum> {
    let shape = cmfs.shape();
    let (first, last) = sd.range();
    let sd = if (first, last) != (shape.start(), shape.end()) {
        sd.trim(shape)?
    } else {
        sd.clone()
    };
    let (first, last) = sd.range();
    let wide = SpectralShape::new(first - 20.0, last + 20.0, 10.0)?;
    let sd = sd.align(wide, None, None)?;
    let mut v = sd.values().to_vec();
    let n = v.len();
    if n < 7 {
        return Err(Error::unsuitable(
            "ASTM E308 20 nm interpolation",
            "needs at least two 20 nm samples",
        ));
    }
    for i in 0..2 {
        v[i] = 3.0 * v[i + 2] - 3.0 * v[i + 4] + v[i + 6];
        let e = n - 1 - i;
        v[e] = v[e - 6] - 3.0 * v[e - 4] + 3.0 * v[e - 2];
    }
    let mut i = 3;
    while i + 3 < n {
        v[i] = -0.0625 * v[i - 3] + 0.5625 * v[i - 1] + 0.5625 * v[i + 1] - 0.0625 * v[i + 3];
        i += 2;
    }
    Spectrum::new(sd.wavelengths().to_vec(), v)?
        .with_interpolator(sd.interpolator())
        .trim(SpectralShape::new(first, last, 10.0)?)
}

/// colour-science's `sd_to_XYZ_tristimulus_weighting_factors_ASTME308`;
/// XYZ in 0–100 (or with `k` as given).
fn weighting_factor_method(
    sd: &Spectrum,
    cmfs: &Observer,
    s_full: &Spectrum,
    k: Option<f64>,
) -> Result<Xyz> {
    let mut cmfs = cmfs.clone();
    let shape = cmfs.shape();
    if shape.interval() != 1.0 {
        cmfs = cmfs.reshaped(
            SpectralShape::new(shape.start(), shape.end(), 1.0)?,
            Reshape::Interpolate,
        )?;
    }
    let shape = cmfs.shape();
    let s = super::on_grid(s_full, shape, cmfs.wavelengths())?;
    let (first, last) = sd.range();
    let sd = if (first, last) != (shape.start(), shape.end()) {
        sd.trim(shape)?
    } else {
        sd.clone()
    };
    let interval = sd.interval();
    let step = interval.round() as usize;
    if sd.len() < 2 || step < 2 {
        return Err(Error::unsuitable(
            "ASTM E308",
            format!(
                "{} sample(s) left within the observer's {}–{} nm; weighting factors need at least two at 10 or 20 nm",
                sd.len(),
                shape.start(),
                shape.end()
            ),
        ));
    }
    let mut w = weighting_factors(
        [cmfs.column(0), cmfs.column(1), cmfs.column(2)],
        s.values(),
        step,
        k,
    )?;
    let start_w = shape.start();
    let end_w = shape.start() + interval * (w.len() - 1) as f64;
    let (first, last) = sd.range();
    adjust(&mut w, start_w, end_w, interval, first, last);
    let r = sd.values();
    if r.len() != w.len() {
        return Err(Error::unsuitable(
            "ASTM E308",
            format!(
                "{} samples at {interval} nm do not line up with the observer's {} weighting factors",
                r.len(),
                w.len()
            ),
        ));
    }
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    for (r, w) in r.iter().zip(&w) {
        x += w[0] * r;
        y += w[1] * r;
        z += w[2] * r;
    }
    Ok(Xyz::new(x, y, z))
}
