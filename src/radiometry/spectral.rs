//! Spectral radiometric quantities (per nanometre) and their photometric
//! counterparts through V(λ) and K_m.
//!
//! [`Spectral<Q>`] is a spectrum whose values are the quantity `Q` per nm
//! (W/nm for [`SpectralFlux`], W/(m²·nm) for [`SpectralIrradiance`], and so
//! on). [`Spectral::total`] integrates it to `Q`; [`Spectral::luminous`]
//! weighs it by V(λ) (or the scotopic V′(λ)) and K_m into the photometric
//! quantity: flux → lumen, irradiance → lux, intensity → candela, radiance
//! → cd/m². Both use the trapezoidal rule over the spectrum's own
//! wavelengths, as colour-science's `luminous_flux` does, so a spectrum gives
//! colour-science's number (see [`crate::colorimetry::photometry`]).
//!
//! ```
//! use tristimulus::colorimetry::photometry::Vision;
//! use tristimulus::radiometry::spectral::SpectralRadiance;
//! use tristimulus::spectrum::Spectrum;
//!
//! // 1 W/(m²·sr·nm) flat from 550 to 560 nm.
//! let s = Spectrum::new(vec![550.0, 555.0, 560.0], vec![1.0; 3]).unwrap();
//! let l = SpectralRadiance::new(s);
//! assert_eq!(l.total().value(), 10.0); // W/(m²·sr)
//! let nits = l.luminous(Vision::Photopic).unwrap(); // 683 × ∫ V L dλ
//! assert!((nits.value() - 6812.84).abs() < 0.01);
//! ```

use std::marker::PhantomData;

use super::units::{
    Illuminance, Irradiance, Luminance, LuminousFlux, LuminousIntensity, Radiance, RadiantFlux,
    RadiantIntensity,
};
use crate::colorimetry::photometry::{Vision, luminous_flux, trapezoid};
use crate::error::{Error, Result};
use crate::spectrum::Spectrum;

/// A radiometric quantity with a photometric counterpart.
pub trait Radiometric: Copy {
    /// The photometric quantity (lm, lx, cd, cd/m²).
    type Photometric: Copy;
    /// The spectral unit, as printed.
    const SPECTRAL_UNIT: &'static str;
    /// The quantity of `value` in its SI unit.
    fn of(value: f64) -> Self;
    /// The photometric quantity of `value` in its SI unit.
    fn photometric(value: f64) -> Self::Photometric;
    /// The value in its SI unit.
    fn si(self) -> f64;
    /// A photometric quantity's value in its unit (lm, lx, cd, cd/m²).
    fn photometric_value(p: Self::Photometric) -> f64;
}

macro_rules! radiometric {
    ($q:ident => $p:ident, $unit:expr) => {
        impl Radiometric for $q {
            type Photometric = $p;
            const SPECTRAL_UNIT: &'static str = $unit;
            fn of(value: f64) -> Self {
                $q::new(value)
            }
            fn photometric(value: f64) -> $p {
                $p::new(value)
            }
            fn si(self) -> f64 {
                self.value()
            }
            fn photometric_value(p: $p) -> f64 {
                p.value()
            }
        }
    };
}

radiometric!(RadiantFlux => LuminousFlux, "W/nm");
radiometric!(Irradiance => Illuminance, "W/(m²·nm)");
radiometric!(RadiantIntensity => LuminousIntensity, "W/(sr·nm)");
radiometric!(Radiance => Luminance, "W/(m²·sr·nm)");

/// A spectrum of the quantity `Q` per nm (see the module docs).
#[derive(Debug, Clone)]
pub struct Spectral<Q> {
    spectrum: Spectrum,
    quantity: PhantomData<Q>,
}

/// Spectral flux Φ_λ, W/nm.
pub type SpectralFlux = Spectral<RadiantFlux>;
/// Spectral irradiance (or exitance) E_λ, W/(m²·nm).
pub type SpectralIrradiance = Spectral<Irradiance>;
/// Spectral intensity I_λ, W/(sr·nm).
pub type SpectralIntensity = Spectral<RadiantIntensity>;
/// Spectral radiance L_λ, W/(m²·sr·nm).
pub type SpectralRadiance = Spectral<Radiance>;

impl<Q: Radiometric> Spectral<Q> {
    /// The spectrum's values read as `Q` per nm.
    pub fn new(spectrum: Spectrum) -> Self {
        Spectral {
            spectrum,
            quantity: PhantomData,
        }
    }

    /// The spectrum.
    pub fn spectrum(&self) -> &Spectrum {
        &self.spectrum
    }

    /// ∫ Q_λ dλ by the trapezoidal rule over the spectrum's wavelengths.
    pub fn total(&self) -> Q {
        Q::of(trapezoid(
            self.spectrum.values(),
            self.spectrum.wavelengths(),
        ))
    }

    /// K_m ∫ V(λ) Q_λ dλ with K_m = 683 lm/W (photopic) or 1700 lm/W
    /// (scotopic): lumens from W/nm, lux from W/(m²·nm), candela from
    /// W/(sr·nm), cd/m² from W/(m²·sr·nm).
    pub fn luminous(&self, vision: Vision) -> Result<Q::Photometric> {
        Ok(Q::photometric(luminous_flux(
            &self.spectrum,
            vision,
            vision.k_m(),
        )?))
    }

    /// The luminous efficacy of the radiation, lm/W: the photometric total
    /// over the radiometric total (K_m × V for a single line). An error when
    /// the radiometric total is zero.
    pub fn luminous_efficacy(&self, vision: Vision) -> Result<f64> {
        let total = self.total().si();
        if total == 0.0 {
            return Err(Error::invalid(
                "spectrum",
                "its integral is 0, so it has no luminous efficacy",
            ));
        }
        Ok(luminous_flux(&self.spectrum, vision, vision.k_m())? / total)
    }
}

/// The photometric value of monochromatic radiation of `q` at `lambda_nm`:
/// K_m V(λ) q (683 lm for 1 W at 555 nm, exactly 683 lm/W at 540 THz ≈
/// 555.016 nm by the SI's definition of the candela). An error outside
/// V(λ)'s table, for a wavelength that is not finite, for a negative or
/// non-finite `q` (radiation has no negative power) and where the product
/// overflows.
pub fn monochromatic<Q: Radiometric>(
    q: Q,
    lambda_nm: f64,
    vision: Vision,
) -> Result<Q::Photometric> {
    let power = q.si();
    if !(power.is_finite() && power >= 0.0) {
        return Err(Error::invalid(
            "power",
            format!("{power}; radiation's power must be finite and non-negative"),
        ));
    }
    let v = vision.efficiency_function();
    let (lo, hi) = (v.wavelengths()[0], *v.wavelengths().last().unwrap_or(&0.0));
    if !(lambda_nm.is_finite() && lambda_nm >= lo && lambda_nm <= hi) {
        return Err(Error::invalid(
            "wavelength",
            format!("{lambda_nm} nm; V(λ) is tabulated from {lo} to {hi} nm"),
        ));
    }
    let value = vision.k_m() * v.value_at(lambda_nm)? * power;
    if !value.is_finite() {
        return Err(Error::invalid(
            "power",
            format!("{power} at {lambda_nm} nm: K_m V(λ) times it overflows a double"),
        ));
    }
    Ok(Q::photometric(value))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monochromatic_555_nm_is_683_lumens_per_watt() {
        // V(555) = 1 in the CIE 1924 table.
        let lm = monochromatic(RadiantFlux::new(2.0), 555.0, Vision::Photopic).unwrap();
        assert_eq!(lm.value(), 2.0 * 683.0);
        // Scotopic V′(507) = 1, K′_m = 1700.
        let lx = monochromatic(Irradiance::new(1.0), 507.0, Vision::Scotopic).unwrap();
        assert_eq!(lx.value(), 1700.0);
        assert!(monochromatic(RadiantFlux::new(1.0), 900.0, Vision::Photopic).is_err());
        assert!(monochromatic(RadiantFlux::new(1.0), f64::NAN, Vision::Photopic).is_err());
    }

    #[test]
    fn spectral_totals_and_luminous_values_are_the_photometry_functions() {
        let s = Spectrum::new(vec![500.0, 550.0, 600.0, 650.0], vec![1.0, 2.0, 2.0, 0.5]).unwrap();
        let flux = SpectralFlux::new(s.clone());
        assert_eq!(flux.total().value(), 50.0 * (1.5 + 2.0 + 1.25));
        let lm = luminous_flux(&s, Vision::Photopic, 683.0).unwrap();
        assert_eq!(flux.luminous(Vision::Photopic).unwrap().value(), lm);
        let nits = SpectralRadiance::new(s).luminous(Vision::Photopic).unwrap();
        assert_eq!(nits.value(), lm);
        assert_eq!(Luminance::UNIT, "cd/m²");
        let zero = Spectrum::new(vec![500.0, 600.0], vec![0.0, 0.0]).unwrap();
        assert!(
            SpectralFlux::new(zero)
                .luminous_efficacy(Vision::Photopic)
                .is_err()
        );
    }

    #[test]
    fn monochromatic_refuses_negative_power_and_overflow() {
        for p in [-1.0, f64::NAN, f64::INFINITY, -0.0 - 1e-308] {
            assert!(
                monochromatic(RadiantFlux::new(p), 555.0, Vision::Photopic).is_err(),
                "{p}"
            );
        }
        // 683 × 1e308 overflows.
        assert!(monochromatic(RadiantFlux::new(1e308), 555.0, Vision::Photopic).is_err());
        assert_eq!(
            monochromatic(RadiantFlux::new(0.0), 555.0, Vision::Photopic)
                .unwrap()
                .value(),
            0.0
        );
    }
}
