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

/// V(λ)·Φ(λ) integrated over the spectrum's wavelengths.
fn weighted(spectrum: &Spectrum, vision: Vision) -> Result<f64> {
    let v = vision
        .efficiency_function()
        .sample(spectrum.wavelengths())?;
    let product: Vec<f64> = v
        .iter()
        .zip(spectrum.values())
        .map(|(v, s)| v * s)
        .collect();
    Ok(trapezoid(&product, spectrum.wavelengths()))
}

/// Luminous flux, lm when the spectrum is a radiant flux per nm (W/nm):
/// `k_m · ∫ V Φ dλ` with `k_m` usually [`Vision::k_m`]; colour-science's
/// `luminous_flux(sd, lef, K_m)`.
pub fn luminous_flux(spectrum: &Spectrum, vision: Vision, k_m: f64) -> Result<f64> {
    Ok(k_m * weighted(spectrum, vision)?)
}

/// Luminous efficiency `∫ V Φ dλ / ∫ Φ dλ`, 0–1; colour-science's
/// `luminous_efficiency`. Errors when ∫ Φ dλ = 0 (a single sample, or no power).
pub fn luminous_efficiency(spectrum: &Spectrum, vision: Vision) -> Result<f64> {
    let total = trapezoid(spectrum.values(), spectrum.wavelengths());
    if total == 0.0 {
        return Err(Error::invalid(
            "spectrum",
            "its integral is 0, so it has no luminous efficiency",
        ));
    }
    Ok(weighted(spectrum, vision)? / total)
}

/// Luminous efficacy of radiation, lm/W: 683 lm/W × the efficiency (for
/// either vision, as colour-science's `luminous_efficacy`, which does not
/// switch to 1700 lm/W for scotopic functions).
pub fn luminous_efficacy(spectrum: &Spectrum, vision: Vision) -> Result<f64> {
    Ok(K_M * luminous_efficiency(spectrum, vision)?)
}
