//! Photometry from a spectrum: luminous flux, efficiency and efficacy, as
//! colour-science defines them.
//!
//! - luminous flux Φ_v = K_m ∫ V(λ) Φ_e,λ(λ) dλ (trapezoidal rule over the
//!   spectrum's own wavelengths);
//! - luminous efficiency ∫ V Φ / ∫ Φ (dimensionless);
//! - luminous efficacy of radiation K = 683 lm/W × efficiency.
//!
//! V(λ) is the CIE 1924 photopic function (K_m = 683 lm/W) or the CIE 1951
//! scotopic V′(λ) (K′_m = 1700 lm/W), evaluated at the spectrum's
//! wavelengths (CIE 167 interpolation) and taken as zero outside its table.
//!
//! # References
//! - CIE 015:2018 *Colorimetry*, §4 (photometric quantities).
//! - CIE 018:2019 *The Basis of Physical Photometry*, 3rd ed.

use super::{K_M, K_M_SCOTOPIC};
use crate::error::{Error, Result};
use crate::spectrum::{Extrapolator, Spectrum};

/// Which luminous efficiency function weighs the spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Vision {
    /// CIE 1924 photopic V(λ), K_m = 683 lm/W.
    #[default]
    Photopic,
    /// CIE 1951 scotopic V′(λ), K′_m = 1700 lm/W.
    Scotopic,
}

impl Vision {
    /// The luminous efficiency function, zero beyond its table.
    pub fn efficiency_function(self) -> Spectrum {
        let name = match self {
            Vision::Photopic => "cie1924-photopic",
            Vision::Scotopic => "cie1951-scotopic",
        };
        Spectrum::named(name)
            .expect("built-in luminous efficiency function")
            .with_extrapolator(Extrapolator::Fill {
                left: 0.0,
                right: 0.0,
            })
    }

    /// K_m for photopic, K′_m for scotopic vision, lm/W.
    pub fn k_m(self) -> f64 {
        match self {
            Vision::Photopic => K_M,
            Vision::Scotopic => K_M_SCOTOPIC,
        }
    }
}

/// The trapezoidal rule, `numpy.trapezoid(y, x)`.
pub(crate) fn trapezoid(y: &[f64], x: &[f64]) -> f64 {
    x.windows(2)
        .zip(y.windows(2))
        .map(|(x, y)| (x[1] - x[0]) * (y[1] + y[0]) / 2.0)
        .sum()
}

/// The checks every photometric value makes of its spectrum, as
/// [`crate::colorimetry::sd_to_xyz`] makes them of a sample: no negative
/// value (radiation has no negative power), and wavelengths that overlap
/// V(λ)'s table (a spectrum in metres, 4e-7 to 7e-7, gives 0 lm there, not
/// an answer).
fn check_spectrum(spectrum: &Spectrum, vision: Vision) -> Result<()> {
    super::check_non_negative("spectrum", spectrum.wavelengths(), spectrum.values())?;
    let v = vision.efficiency_function();
    let (lo, hi) = (
        v.wavelengths()[0],
        v.wavelengths()[v.wavelengths().len() - 1],
    );
    let w = spectrum.wavelengths();
    let (first, last) = (w[0], w[w.len() - 1]);
    if last < lo || first > hi {
        return Err(Error::invalid(
            "spectrum",
            format!(
                "its wavelengths {first}–{last} nm lie outside V(λ)'s {lo}–{hi} nm; \
                 wavelengths are in nanometres"
            ),
        ));
    }
    Ok(())
}

/// `v`, or an error where the integral overflowed f64.
fn finite(v: f64, what: &str) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::invalid(
            "spectrum",
            format!("its {what} is {v}: the values overflow f64; scale the spectrum down"),
        ))
    }
}

/// V(λ)·Φ(λ) integrated over the spectrum's wavelengths (after
/// [`check_spectrum`]), finite.
fn weighted(spectrum: &Spectrum, vision: Vision) -> Result<f64> {
    check_spectrum(spectrum, vision)?;
    let v = vision
        .efficiency_function()
        .sample(spectrum.wavelengths())?;
    let product: Vec<f64> = v
        .iter()
        .zip(spectrum.values())
        .map(|(v, s)| v * s)
        .collect();
    finite(
        trapezoid(&product, spectrum.wavelengths()),
        "V(λ)-weighted integral",
    )
}

/// Luminous flux, lm when the spectrum is a radiant flux per nm (W/nm):
/// `k_m · ∫ V Φ dλ` with `k_m` usually [`Vision::k_m`]; colour-science's
/// `luminous_flux(sd, lef, K_m)`.
///
/// Errors for a negative value, wavelengths outside V(λ)'s table (not in
/// nm), a non-finite `k_m` and a flux that overflows.
pub fn luminous_flux(spectrum: &Spectrum, vision: Vision, k_m: f64) -> Result<f64> {
    if !k_m.is_finite() {
        return Err(Error::invalid("K_m", format!("{k_m} lm/W is not finite")));
    }
    finite(k_m * weighted(spectrum, vision)?, "luminous flux")
}

/// Luminous efficiency `∫ V Φ dλ / ∫ Φ dλ`, 0–1; colour-science's
/// `luminous_efficiency`. Errors when ∫ Φ dλ = 0 (a single sample, or no power).
pub fn luminous_efficiency(spectrum: &Spectrum, vision: Vision) -> Result<f64> {
    let weighted = weighted(spectrum, vision)?;
    let total = finite(
        trapezoid(spectrum.values(), spectrum.wavelengths()),
        "integral",
    )?;
    if total == 0.0 {
        return Err(Error::invalid(
            "spectrum",
            "its integral is 0, so it has no luminous efficiency",
        ));
    }
    Ok(weighted / total)
}

/// Luminous efficacy of radiation, lm/W: 683 lm/W × the efficiency (for
/// either vision, as colour-science's `luminous_efficacy`, which does not
/// switch to 1700 lm/W for scotopic functions).
pub fn luminous_efficacy(spectrum: &Spectrum, vision: Vision) -> Result<f64> {
    Ok(K_M * luminous_efficiency(spectrum, vision)?)
}
