//! The CIE D-series daylight illuminant, from a chromaticity or a CCT.
//!
//! `S(λ) = S0(λ) + M1·S1(λ) + M2·S2(λ)` with
//!
//! ```text
//! M  = 0.0241 + 0.2562 x − 0.7341 y
//! M1 = (−1.3515 − 1.7703 x + 5.9114 y) / M
//! M2 = (0.0300 − 31.4424 x + 30.0717 y) / M
//! ```
//!
//! CIE 015:2018 rounds M1 and M2 to three decimals before use, which is how
//! the tabulated D50, D55, D65 and D75 were made; [`d_series_from_xy`] does so
//! unless asked not to.
//!
//! The chromaticity of daylight at a CCT `T_cp` is (CIE 015:2018 §4.1.2)
//!
//! ```text
//! x_D = −4.6070·10⁹/T³ + 2.9678·10⁶/T² + 0.09911·10³/T + 0.244063   4000 K ≤ T ≤ 7000 K
//! x_D = −2.0064·10⁹/T³ + 1.9018·10⁶/T² + 0.24748·10³/T + 0.237040   7000 K < T ≤ 25000 K
//! y_D = −3.000 x_D² + 2.870 x_D − 0.275
//! ```
//!
//! `T_cp` here is on today's temperature scale (second radiation constant
//! c2 = 1.4388 × 10⁻² m·K, ITS-90). The illuminants' names keep the nominal
//! temperatures of the older scale (c2 = 1.4380 × 10⁻² m·K): D65 is named for
//! 6500 K and has T_cp = 6500 × 1.4388/1.4380 ≈ 6504 K. [`d_series_from_cct`]
//! takes T_cp; [`d_series_from_nominal_cct`] takes the nominal temperature
//! and applies the factor [`C2_CORRECTION`], as colour-science's own tests do
//! to rebuild D65.
//!
//! # References
//! - Judd, D. B., MacAdam, D. L. & Wyszecki, G. (1964). Spectral distribution
//!   of typical daylight as a function of correlated color temperature.
//!   *J. Opt. Soc. Am.* 54(8), 1031–1040. doi:10.1364/JOSA.54.001031
//! - CIE 015:2018 *Colorimetry*, 4th ed., §4.1.2 and Table 6 (S0, S1, S2).
//!   doi:10.25039/TR.015.2018

use super::{Interpolator, MultiSpectrum, SpectralShape, Spectrum};
use crate::error::{Error, Result};
use crate::xyz::Xy;

/// The ratio of the current to the former second radiation constant,
/// 1.4388 / 1.4380, by which nominal D-series temperatures are scaled.
pub const C2_CORRECTION: f64 = 1.4388 / 1.4380;

/// The CCT domain of the daylight-locus formula, K.
pub const DAYLIGHT_CCT_DOMAIN: (f64, f64) = (4000.0, 25000.0);

/// The chromaticity of CIE daylight at the correlated colour temperature
/// `cct_k` (today's scale; colour-science's `CCT_to_xy_CIE_D`).
///
/// Errors outside 4000–25000 K, where CIE 015 does not define daylight
/// (colour-science warns and extrapolates the polynomial).
pub fn daylight_xy_from_cct(cct_k: f64) -> Result<Xy> {
    let (min, max) = DAYLIGHT_CCT_DOMAIN;
    if !(min..=max).contains(&cct_k) {
        return Err(Error::OutOfDomain {
            what: "CCT (K)",
            value: cct_k,
            min,
            max,
            method: "the CIE daylight locus (CIE 015:2018 §4.1.2)",
        });
    }
    let t3 = cct_k.powi(3);
    let t2 = cct_k.powi(2);
    let x = if cct_k <= 7000.0 {
        -4.607 * 1e9 / t3 + 2.9678 * 1e6 / t2 + 0.09911 * 1e3 / cct_k + 0.244063
    } else {
        -2.0064 * 1e9 / t3 + 1.9018 * 1e6 / t2 + 0.24748 * 1e3 / cct_k + 0.23704
    };
    Ok(Xy::new(x, daylight_locus_y(x)))
}

/// The x of the CIE daylight locus at 25,000 K and at 4,000 K (the ends of
/// [`DAYLIGHT_CCT_DOMAIN`]): the x range of the D series, widened by
/// [`X_ROUNDING`] so that an x computed elsewhere from the same cubic (by
/// colour-science's `CCT_to_xy_CIE_D` at exactly 4,000 K) is inside.
pub fn daylight_x_range() -> (f64, f64) {
    let (lo, hi) = DAYLIGHT_CCT_DOMAIN;
    let x = |t| daylight_xy_from_cct(t).map_or(f64::NAN, |p| p.x);
    (x(hi) - X_ROUNDING, x(lo) + X_ROUNDING)
}

/// The rounding of another evaluation of the daylight locus's cubic, far
/// above its few ulps (4e-17 at x ≈ 0.38) and far below any change of
/// temperature that matters (1e-12 in x is 4e-8 K at 4,000 K).
pub const X_ROUNDING: f64 = 1e-12;

/// The CIE daylight locus: `y = −3.000 x² + 2.870 x − 0.275`.
pub fn daylight_locus_y(x: f64) -> f64 {
    -3.000 * x * x + 2.870 * x - 0.275
}

/// The daylight illuminant with chromaticity `xy`, relative (S0 scale; near
/// 100 at 560 nm) and marked for linear interpolation afterwards;
/// colour-science's `sd_CIE_illuminant_D_series(xy, M1_M2_rounding, shape)`.
///
/// Without `shape` it lies on the basis functions' own 300–830 nm at 5 nm.
/// With `shape`, S0, S1 and S2 are first aligned to it (CIE 167
/// interpolation, Sprague on their regular 5 nm data, then constant
/// extension) and combined there, as colour-science does; this differs by
/// up to a few percent from combining at 5 nm and interpolating the result
/// linearly (3.5 % at 762 nm for D65 at 1 nm), because the basis functions
/// are smooth where the combination is not.
///
/// `round_m1_m2` rounds M1 and M2 to three decimals (ties to even, as
/// `numpy.around`), as CIE 015 does. Errors outside the D-series' domain,
/// where colour-science returns the combination regardless: for
/// non-finite xy, where `M = 0.0241 + 0.2562 x − 0.7341 y` vanishes or M1
/// and M2 are not finite, for x beyond the daylight locus's 4,000–25,000 K
/// ([`daylight_x_range`]), and where the combination is negative at some
/// wavelength (no illuminant emits negative power: (0.31, 0) gives −0.33 at
/// 300 nm).
pub fn d_series_from_xy(
    xy: Xy,
    round_m1_m2: bool,
    shape: Option<SpectralShape>,
) -> Result<Spectrum> {
    let (x, y) = (xy.x, xy.y);
    if !x.is_finite() || !y.is_finite() {
        return Err(Error::invalid(
            "chromaticity",
            format!("({x}, {y}) is not finite"),
        ));
    }
    let m = 0.0241 + 0.2562 * x - 0.7341 * y;
    if m == 0.0 {
        return Err(Error::invalid(
            "chromaticity",
            format!("({x}, {y}) makes the D-series denominator M zero"),
        ));
    }
    let mut m1 = (-1.3515 - 1.7703 * x + 5.9114 * y) / m;
    let mut m2 = (0.0300 - 31.4424 * x + 30.0717 * y) / m;
    if !(m1.is_finite() && m2.is_finite()) {
        return Err(Error::invalid(
            "chromaticity",
            format!("({x}, {y}) gives the D-series weights M1 = {m1}, M2 = {m2}"),
        ));
    }
    let (x_min, x_max) = daylight_x_range();
    if !(x_min..=x_max).contains(&x) {
        return Err(Error::invalid(
            "chromaticity",
            format!(
                "({x}, {y}): x is outside the CIE daylight locus's {x_min}–{x_max} \
                 (4000–25000 K), where the D series is defined"
            ),
        ));
    }
    if round_m1_m2 {
        m1 = (m1 * 1000.0).round_ties_even() / 1000.0;
        m2 = (m2 * 1000.0).round_ties_even() / 1000.0;
    }
    let basis = MultiSpectrum::named("d-series-basis")?;
    let basis = match shape {
        Some(shape) => basis.align(shape, None, None)?,
        None => basis,
    };
    let column = |j: usize| {
        basis
            .values(j)
            .ok_or_else(|| Error::invalid("dataset", "d-series-basis lacks S0, S1 or S2"))
    };
    let (s0, s1, s2) = (column(0)?, column(1)?, column(2)?);
    let values: Vec<f64> = (0..s0.len())
        .map(|i| s0[i] + m1 * s1[i] + m2 * s2[i])
        .collect();
    if let Some(i) = values.iter().position(|v| *v < 0.0) {
        return Err(Error::invalid(
            "chromaticity",
            format!(
                "({x}, {y}) is too far from the daylight locus: its D-series spectrum is \
                 {} at {} nm, and no illuminant emits negative power",
                values[i],
                basis.wavelengths()[i]
            ),
        ));
    }
    Ok(
        Spectrum::new(basis.wavelengths().to_vec(), values)?
            .with_interpolator(Interpolator::Linear),
    )
}

/// The daylight illuminant of correlated colour temperature `cct_k` (today's
/// scale, c2 = 1.4388e-2 m·K); D65 is very nearly `d_series_from_cct(6504.0)`.
///
/// Errors where the daylight locus is undefined (see [`daylight_xy_from_cct`]).
pub fn d_series_from_cct(
    cct_k: f64,
    round_m1_m2: bool,
    shape: Option<SpectralShape>,
) -> Result<Spectrum> {
    d_series_from_xy(daylight_xy_from_cct(cct_k)?, round_m1_m2, shape)
}

/// The daylight illuminant of nominal temperature `nominal_k` (the "6500" of
/// D65): [`d_series_from_cct`] at `nominal_k × 1.4388/1.4380`.
///
/// ```
/// use tristimulus::spectrum::{daylight::d_series_from_nominal_cct, Spectrum};
/// let d65 = Spectrum::named("D65")?;
/// let rebuilt = d_series_from_nominal_cct(6500.0, true, None)?;
/// // The CIE table is published to six significant figures (at most four
/// // decimals), its 5 nm values interpolated from the 10 nm ones, so the two
/// // agree to the table's last digit rather than bit for bit: the largest
/// // difference is 8.5e-4, at 545 nm.
/// let worst = d65
///     .values()
///     .iter()
///     .zip(rebuilt.values())
///     .map(|(a, b)| (a - b).abs())
///     .fold(0.0, f64::max);
/// assert!(worst < 1e-3);
/// # Ok::<(), tristimulus::Error>(())
/// ```
pub fn d_series_from_nominal_cct(
    nominal_k: f64,
    round_m1_m2: bool,
    shape: Option<SpectralShape>,
) -> Result<Spectrum> {
    d_series_from_cct(nominal_k * C2_CORRECTION, round_m1_m2, shape)
}

impl Spectrum {
    /// The CIE daylight illuminant of chromaticity `xy` (M1, M2 rounded to
    /// three decimals as CIE 015 does); see [`d_series_from_xy`].
    pub fn cie_daylight(xy: Xy) -> Result<Spectrum> {
        d_series_from_xy(xy, true, None)
    }
}
