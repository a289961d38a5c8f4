//! Planck's law and blackbody spectra.
//!
//! Spectral radiance of a blackbody at temperature `T` in a medium of
//! refractive index `n`:
//!
//! ```text
//! L(λ, T) = c1 / (π n² λ⁵) · 1 / (exp(c2 / (n λ T)) − 1)     W·sr⁻¹·m⁻²·m⁻¹
//! ```
//!
//! with `c1 = 2πhc²` the first radiation constant (so `c1/π = 2hc²` is the
//! radiance form, often written c1L) and `c2 = hc/k` the second. `exp − 1`
//! is evaluated with `exp_m1`, which keeps its digits where `c2/(nλT)` is
//! small (long wavelengths, hot bodies) and saturates to zero radiance, not
//! NaN, where it is huge.
//!
//! # References
//! - Planck, M. (1901). Ueber das Gesetz der Energieverteilung im
//!   Normalspectrum. *Annalen der Physik* 309(3), 553–563.
//!   doi:10.1002/andp.19013090310
//! - CIE 015:2018 *Colorimetry*, 4th ed., doi:10.25039/TR.015.2018: the
//!   constants c1 = 3.741771 × 10⁻¹⁶ W·m² and c2 = 1.4388 × 10⁻² m·K
//!   (the latter as fixed by ITS-90), used for CIE illuminant A and the
//!   Planckian locus; the refractive index of air is n ≈ 1.00028, and
//!   the formula with n = 1 describes radiation in vacuum.
//! - Tiesinga, E. et al. (2021). CODATA recommended values of the fundamental
//!   physical constants: 2018. *Rev. Mod. Phys.* 93, 025010.
//!   doi:10.1103/RevModPhys.93.025010: c1 = 3.741 771 852 × 10⁻¹⁶ W·m²,
//!   c2 = 1.438 776 877 × 10⁻² m·K (exact in the 2019 SI, truncated here).

use super::{SpectralShape, Spectrum};
use crate::error::{Error, Result};

/// The constants of Planck's law.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PlanckConstants {
    /// First radiation constant c1 = 2πhc², W·m².
    pub c1: f64,
    /// Second radiation constant c2 = hc/k, m·K.
    pub c2: f64,
    /// Refractive index of the medium (1 for vacuum).
    pub n: f64,
}

impl PlanckConstants {
    /// CIE 015:2018's constants in vacuum: c1 = 3.741771e-16 W·m²,
    /// c2 = 1.4388e-2 m·K, n = 1 (colour-science's defaults).
    pub const CIE_015: PlanckConstants = PlanckConstants {
        c1: 3.741771e-16,
        c2: 1.4388e-2,
        n: 1.0,
    };

    /// CODATA 2018 constants in vacuum: c1 = 3.741771852e-16 W·m²,
    /// c2 = 1.438776877e-2 m·K, n = 1.
    pub const CODATA_2018: PlanckConstants = PlanckConstants {
        c1: 3.741771852e-16,
        c2: 1.438776877e-2,
        n: 1.0,
    };
}

impl Default for PlanckConstants {
    fn default() -> Self {
        PlanckConstants::CIE_015
    }
}

/// The root of `(x − 5)·eˣ + 5 = 0`, so that Wien's peak is at `c2 / (x·n·T)`.
const WIEN_X: f64 = 4.965_114_231_744_276;

fn check_temperature(t_k: f64) -> Result<()> {
    if !t_k.is_finite() || t_k <= 0.0 {
        return Err(Error::invalid(
            "temperature",
            format!("{t_k} K; a blackbody needs a positive finite temperature"),
        ));
    }
    Ok(())
}

fn check_constants(constants: &PlanckConstants) -> Result<()> {
    let PlanckConstants { c1, c2, n } = *constants;
    if !(c1.is_finite() && c1 > 0.0 && c2.is_finite() && c2 > 0.0 && n.is_finite() && n > 0.0) {
        return Err(Error::invalid(
            "Planck constants",
            format!("c1 = {c1}, c2 = {c2}, n = {n}; all must be positive and finite"),
        ));
    }
    Ok(())
}

/// Planck's law: spectral radiance in W·sr⁻¹·m⁻²·m⁻¹ (per metre of
/// wavelength) at `lambda_m` metres and `t_k` kelvin; colour-science's
/// `planck_law`.
///
/// Errors when the wavelength or temperature is not positive and finite, or
/// when the radiance exceeds f64. Far in the Wien tail it is 0, far in the
/// Rayleigh–Jeans tail `c1·T / (π n c2 λ⁴)`, never NaN.
///
/// ```
/// use tristimulus::spectrum::blackbody::{planck_law, PlanckConstants};
/// let l = planck_law(555e-9, 6500.0, &PlanckConstants::CIE_015)?;
/// // colour-science 0.4.7: planck_law(555e-9, 6500) = 42703527303812.36
/// assert!((l / 42703527303812.36 - 1.0).abs() < 1e-12);
/// # Ok::<(), tristimulus::Error>(())
/// ```
pub fn planck_law(lambda_m: f64, t_k: f64, constants: &PlanckConstants) -> Result<f64> {
    if !lambda_m.is_finite() || lambda_m <= 0.0 {
        return Err(Error::invalid(
            "wavelength",
            format!("{lambda_m} m; Planck's law needs a positive finite wavelength"),
        ));
    }
    check_temperature(t_k)?;
    check_constants(constants)?;
    finite_radiance(planck_unchecked(lambda_m, t_k, constants), lambda_m, t_k)
}

/// Planck's law without argument checks (inputs known positive and finite).
///
/// Where `c2/(nλT)` underflows to zero or is so small that `1/expm1` is
/// infinite, the Rayleigh–Jeans limit `c1·T / (π n c2 λ⁴)` takes over (it is
/// exact there to the last bit); where λ⁻⁵ overflows while the exponential
/// factor underflows, the exponential wins and the radiance is 0. The result
/// may still be +∞ where the radiance itself exceeds f64 (λ below ~1e-62 m at
/// huge T); the callers turn that into an error.
#[inline]
fn planck_unchecked(lambda_m: f64, t_k: f64, constants: &PlanckConstants) -> f64 {
    let PlanckConstants { c1, c2, n } = *constants;
    let d = 1.0 / (c2 / (n * lambda_m * t_k)).exp_m1();
    let l2 = lambda_m * lambda_m;
    if d.is_infinite() {
        return c1 * t_k / (std::f64::consts::PI * n * c2) / (l2 * l2);
    }
    // λ⁻⁵ by multiplication rather than `powf`: within an ulp or two of it.
    let inv_l5 = 1.0 / (l2 * l2 * lambda_m);
    let p = ((c1 / (n * n) * inv_l5) / std::f64::consts::PI) * d;
    // ∞ · 0: λ⁻⁵ overflowed and exp(−c2/nλT) underflowed; the latter wins.
    if p.is_nan() { 0.0 } else { p }
}

fn finite_radiance(value: f64, lambda_m: f64, t_k: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::invalid(
            "Planck's law",
            format!("the spectral radiance at {lambda_m} m and {t_k} K exceeds f64"),
        ))
    }
}

/// Spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹ at `lambda_nm` nanometres and `t_k`
/// kelvin, with CIE 015 constants in vacuum.
pub fn spectral_radiance(lambda_nm: f64, t_k: f64) -> Result<f64> {
    Ok(planck_law(lambda_nm * 1e-9, t_k, &PlanckConstants::CIE_015)? * 1e-9)
}

/// The wavelength of peak spectral radiance (per unit wavelength), nm, by
/// Wien's displacement law `λ_max = c2 / (x n T)` with x ≈ 4.965114.
pub fn wien_peak_nm(t_k: f64, constants: &PlanckConstants) -> Result<f64> {
    check_temperature(t_k)?;
    check_constants(constants)?;
    let peak_nm = constants.c2 / (WIEN_X * constants.n * t_k) * 1e9;
    if !peak_nm.is_finite() {
        return Err(Error::invalid(
            "temperature",
            format!("{t_k} K is so cold that its Wien peak exceeds f64"),
        ));
    }
    Ok(peak_nm)
}

/// A blackbody's spectral radiance, W·sr⁻¹·m⁻²·nm⁻¹, on `shape`;
/// colour-science's `sd_blackbody`.
pub fn blackbody(t_k: f64, shape: SpectralShape, constants: &PlanckConstants) -> Result<Spectrum> {
    check_temperature(t_k)?;
    check_constants(constants)?;
    let wavelengths = shape.wavelengths();
    let values = wavelengths
        .iter()
        .map(|&w| planck_unchecked(w * 1e-9, t_k, constants) * 1e-9)
        .collect();
    Spectrum::new(wavelengths, values)
}

impl Spectrum {
    /// A blackbody's spectral radiance, W·sr⁻¹·m⁻²·nm⁻¹, on `shape`, with
    /// CIE 015 constants in vacuum; see [`blackbody`].
    pub fn blackbody(t_k: f64, shape: SpectralShape) -> Result<Spectrum> {
        blackbody(t_k, shape, &PlanckConstants::CIE_015)
    }
}
